// Test helper: a hand-made Slices set whose activities have phases (recognition/kasteren_substates.h
// splits classes into substates to fit them), shared by the substate and substate-selection tests.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "recognition/kasteren.h"

namespace cohabit::recognition::testing {

using kasteren::EvaluationOptions;
using kasteren::Inference;
using kasteren::Representation;
using kasteren::Slices;

constexpr int kLeave = 1;
constexpr int kBed = 4;

/// Four days of 24 hourly slices: idle 0-5, leave 6-11, idle 12-17, bed 18-23. An absence opens
/// with sensor 0 changing (hours 6-8) and closes with sensor 1 (hours 9-11); a night is sensor 2
/// throughout. Day 3's evening is idle with sensor 2 (a late night up), so the data is not all
/// one pattern.
inline Slices phased_days(int days = 4) {
  Slices s;
  s.start = 1203897600;  // 25-Feb-2008 00:00:00
  s.slice_seconds = 3600;
  s.slices_per_day = 24;
  s.days = days;
  for (int d = 0; d <= s.days; ++d) s.day_starts.push_back(static_cast<std::size_t>(24 * d));
  const Eigen::Index n = 24 * s.days;
  s.raw = FeatureMatrix::Zero(n, 14);
  s.changepoint = FeatureMatrix::Zero(n, 14);
  s.last = FeatureMatrix::Zero(n, 14);
  for (int d = 0; d < s.days; ++d)
    for (int h = 0; h < 24; ++h) {
      const Eigen::Index t = 24 * d + h;
      int label = 0;
      if (h >= 6 && h < 12) {
        label = kLeave;
        s.changepoint(t, h < 9 ? 0 : 1) = 1.0;
      } else if (h >= 18) {
        label = d == 3 && h < 21 ? 0 : kBed;
        s.changepoint(t, 2) = 1.0;
      }
      s.labels.push_back(label);
    }
  return s;
}

/// Change points alone, with `inference`: the phased days' only columns.
inline EvaluationOptions changepoint_only(Inference inference) {
  return {Representation::ChangePoint, inference, {}};
}

}  // namespace cohabit::recognition::testing
