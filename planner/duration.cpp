// Duration distributions: validation, the discretised normal, conditioning on time already spent.
#include "planner/duration.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/grounding_phases.h"  // kSumTolerance, format_number

namespace cohabit::planner {

DurationDistribution finite_duration(std::vector<DurationPoint> points) {
  if (points.empty()) throw std::invalid_argument("a duration distribution needs at least one point");
  double sum = 0;
  for (const DurationPoint& p : points) {
    if (p.minutes < 1 || p.minutes > kMaxMinutes)
      throw std::invalid_argument("a duration must be a whole number of minutes in 1.." + std::to_string(kMaxMinutes) +
                                  ", got " + std::to_string(p.minutes));
    if (!(p.probability > 0 && p.probability <= 1))
      throw std::invalid_argument("the probability of duration " + std::to_string(p.minutes) +
                                  " must be in (0, 1], got " + format_number(p.probability));
    sum += p.probability;
  }
  std::sort(points.begin(), points.end(),
            [](const DurationPoint& a, const DurationPoint& b) { return a.minutes < b.minutes; });
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].minutes == points[i - 1].minutes)
      throw std::invalid_argument("duration " + std::to_string(points[i].minutes) + " is given twice");
  if (std::fabs(sum - 1.0) > kSumTolerance)
    throw std::invalid_argument("duration probabilities sum to " + format_number(sum) + ", not 1");
  return points;
}

DurationDistribution normal_duration(double mean, double sigma, int points) {
  if (!std::isfinite(mean)) throw std::invalid_argument("the mean of a normal duration must be a finite number");
  if (!std::isfinite(sigma) || sigma < 0)
    throw std::invalid_argument("sigma must be a finite number >= 0, got " + format_number(sigma));
  if (points < 1 || points > kMaxDurationPoints)
    throw std::invalid_argument("points must be a whole number in 1.." + std::to_string(kMaxDurationPoints) +
                                ", got " + std::to_string(points));
  DurationDistribution out;
  const double share = 1.0 / points;
  for (int i = 1; i <= points; ++i) {
    const double q = (2.0 * i - 1.0) / (2.0 * points);
    // quantile() needs sigma > 0; sigma 0 puts every point on the mean.
    double x = mean;
    if (sigma > 0) {
      try {
        x = boost::math::quantile(boost::math::normal(mean, sigma), q);
      } catch (const std::exception&) {  // Boost.Math reports overflow (sigma near 1e308) by throwing
        throw std::invalid_argument("a normal duration with sigma " + format_number(sigma) + " has no finite points");
      }
    }
    const double rounded = std::round(x);  // half away from zero
    if (!(rounded <= static_cast<double>(kMaxMinutes)))
      throw std::invalid_argument("a normal duration's point " + format_number(rounded) + " exceeds " +
                                  std::to_string(kMaxMinutes) + " minutes");
    const auto minutes = static_cast<Time>(std::max(1.0, rounded));
    // Quantiles increase with i, so equal points are neighbours.
    if (!out.empty() && out.back().minutes == minutes) out.back().probability += share;
    else out.push_back({minutes, share});
  }
  return out;
}

DurationDistribution condition_longer_than(const DurationDistribution& d, Time elapsed) {
  if (elapsed < 0) throw std::invalid_argument("elapsed time must be >= 0");
  DurationDistribution out;
  double mass = 0;
  for (const DurationPoint& p : d)
    if (p.minutes > elapsed) {
      out.push_back(p);
      mass += p.probability;
    }
  if (out.empty() || mass <= 0) {
    if (std::int64_t{elapsed} + 1 > kMaxMinutes) throw std::invalid_argument("elapsed time exceeds the largest duration");
    return {{elapsed + 1, 1.0}};
  }
  for (DurationPoint& p : out) p.probability /= mass;
  return out;
}

DurationDistribution median_points(const DurationDistribution& d, int points) {
  if (d.empty()) throw std::invalid_argument("an empty distribution has no median points");
  if (points < 1 || points > kMaxDurationPoints)
    throw std::invalid_argument("points must be a whole number in 1.." + std::to_string(kMaxDurationPoints) +
                                ", got " + std::to_string(points));
  double total = 0;
  for (const DurationPoint& p : d) total += p.probability;
  if (!(total > 0)) throw std::invalid_argument("a distribution's probabilities must sum to more than 0");
  DurationDistribution out;
  const double share = 1.0 / points;
  std::size_t at = 0;
  double below = d.front().probability / total;  // P(D <= d[at])
  for (int i = 1; i <= points; ++i) {
    // The slice's median: the smallest point whose cumulative probability reaches its middle
    // (a hair's tolerance, so that a middle landing on a point's exact total stays on it).
    const double q = (2.0 * i - 1.0) / (2.0 * points);
    while (below < q - 1e-12 && at + 1 < d.size()) below += d[++at].probability / total;
    if (!out.empty() && out.back().minutes == d[at].minutes) out.back().probability += share;
    else out.push_back({d[at].minutes, share});
  }
  return out;
}

Time max_duration(const DurationDistribution& d) { return d.empty() ? 0 : d.back().minutes; }

}  // namespace cohabit::planner
