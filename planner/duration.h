// Duration distributions (docs/planner.md, "Semantics beyond the paper", D1 and D2).
//
// Data flow: the grounder turns an action's `duration` key into a DurationDistribution (a term
// gives one point; `{20: 0.25, ...}` goes through finite_duration, `{normal: M, sigma: S,
// points: K}` through normal_duration); the planner branches over its points when the action
// starts, and the monitor, which knows how long the activity under way has lasted, hands the
// planner condition_longer_than of the recognizer's forecast. Everything here is a pure function
// of its arguments, so the search and the independent reference can share no code and still be
// handed the same points.
#pragma once

#include <vector>

#include "planner/types.h"

namespace cohabit::planner {

/// One possible duration and its probability.
struct DurationPoint {
  Time minutes = 1;          ///< whole minutes, 1..kMaxMinutes
  double probability = 1.0;  ///< in (0, 1]
  friend bool operator==(const DurationPoint&, const DurationPoint&) = default;
};

/// A finite duration distribution: points in strictly increasing order of minutes, probabilities
/// summing to 1 (within kSumTolerance for what a file gave).
using DurationDistribution = std::vector<DurationPoint>;

/// The most points a discretised normal may have.
inline constexpr int kMaxDurationPoints = 99;

/// The distribution a file wrote as `{minutes: probability, ...}`: the points sorted by minutes.
/// Throws std::invalid_argument, with a message saying what was expected, when a point is not in
/// 1..kMaxMinutes, appears twice, has a probability outside (0, 1], or the probabilities do not
/// sum to 1 within 1e-6.
[[nodiscard]] DurationDistribution finite_duration(std::vector<DurationPoint> points);

/// `{normal: mean, sigma: sigma, points: k}`: point i (1..k) is the median of the i-th of k
/// equal-probability slices of N(mean, sigma^2), mean + sigma * quantile((2i - 1) / 2k), rounded
/// to whole minutes half away from zero and raised to 1, with probability 1/k; equal points are
/// merged. Throws std::invalid_argument when mean or sigma is not finite, sigma < 0, k is not in
/// 1..kMaxDurationPoints, or a point exceeds kMaxMinutes.
[[nodiscard]] DurationDistribution normal_duration(double mean, double sigma, int points);

/// The distribution of an activity that has already lasted `elapsed` minutes: the points above
/// `elapsed`, their probabilities divided by their sum; {elapsed + 1: 1} when none is above (she
/// is still at it, and the next minute is the earliest she can stop). `elapsed` >= 0.
[[nodiscard]] DurationDistribution condition_longer_than(const DurationDistribution& d, Time elapsed);

/// `points` equally likely points standing for `d` (sorted by minutes, probabilities summing to
/// more than 0, not necessarily to 1): point i (1..points) is the median of the i-th of `points`
/// equal-probability slices, the smallest point of `d` whose cumulative probability reaches
/// (2i - 1) / (2 points); equal points are merged. The monitor hands the planner the recognizer's
/// minute-by-minute forecast this way, as D1 discretises a normal. Throws std::invalid_argument
/// when `d` is empty or `points` is not in 1..kMaxDurationPoints.
[[nodiscard]] DurationDistribution median_points(const DurationDistribution& d, int points);

/// The largest point (what the default horizon adds up); 0 for an empty distribution.
[[nodiscard]] Time max_duration(const DurationDistribution& d);

}  // namespace cohabit::planner
