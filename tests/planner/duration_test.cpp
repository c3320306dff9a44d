// Duration distributions (docs/planner.md, D1 and D2): the discretised normal's points are
// computed independently here from the erf-based CDF by bisection, not from Boost's quantile.
#include "planner/duration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace cohabit::planner {
namespace {

// The median of the i-th of k equal slices of N(mean, sigma^2), by bisection on the CDF.
double slice_median(double mean, double sigma, int i, int k) {
  const double target = (2.0 * i - 1.0) / (2.0 * k);
  double lo = mean - 40 * sigma, hi = mean + 40 * sigma;
  for (int step = 0; step < 200; ++step) {
    const double mid = (lo + hi) / 2;
    const double cdf = 0.5 * std::erfc(-(mid - mean) / (sigma * std::sqrt(2.0)));
    (cdf < target ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

TEST(Duration, TheDocumentedNormalExample) {
  const DurationDistribution d = normal_duration(30, 6, 5);
  const DurationDistribution want{{22, 0.2}, {27, 0.2}, {30, 0.2}, {33, 0.2}, {38, 0.2}};
  ASSERT_EQ(d.size(), want.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d[i].minutes, want[i].minutes) << i;
    EXPECT_NEAR(d[i].probability, 0.2, 1e-15) << i;
  }
}

TEST(Duration, NormalPointsAreSliceMediansRoundedHalfAwayFromZero) {
  for (const double mean : {3.0, 17.5, 30.0, 61.25, 240.0})
    for (const double sigma : {0.7, 2.5, 6.0, 19.0})
      for (const int k : {1, 2, 3, 5, 7, 12}) {
        const DurationDistribution d = normal_duration(mean, sigma, k);
        // Rebuild: each slice's rounded median, at least 1, equal neighbours merged.
        DurationDistribution want;
        for (int i = 1; i <= k; ++i) {
          // The middle slice's median is the mean itself; bisection would only approach it.
          const double x = 2 * i - 1 == k ? mean : slice_median(mean, sigma, i, k);
          const auto m = static_cast<Time>(std::max(1.0, std::round(x)));
          if (!want.empty() && want.back().minutes == m) want.back().probability += 1.0 / k;
          else want.push_back({m, 1.0 / k});
        }
        ASSERT_EQ(d.size(), want.size()) << mean << " " << sigma << " " << k;
        double sum = 0;
        for (std::size_t i = 0; i < d.size(); ++i) {
          EXPECT_EQ(d[i].minutes, want[i].minutes) << mean << " " << sigma << " " << k << " point " << i;
          EXPECT_NEAR(d[i].probability, want[i].probability, 1e-12);
          if (i > 0) {
            EXPECT_LT(d[i - 1].minutes, d[i].minutes);
          }
          sum += d[i].probability;
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
      }
}

TEST(Duration, NormalEdgeCases) {
  // sigma 0: every point on the mean, merged into one.
  EXPECT_EQ(normal_duration(30, 0, 5), (DurationDistribution{{30, 1.0}}));
  // Half away from zero: a mean of 12.5 with one point is 13.
  EXPECT_EQ(normal_duration(12.5, 3, 1), (DurationDistribution{{13, 1.0}}));
  // Points below one minute are raised to 1 and merged.
  const DurationDistribution low = normal_duration(1, 5, 4);
  ASSERT_FALSE(low.empty());
  EXPECT_EQ(low.front().minutes, 1);
  EXPECT_NEAR(low.front().probability, 0.5, 1e-12);  // the two lower slices' medians are below 1
  EXPECT_THROW((void)normal_duration(30, -1, 5), std::invalid_argument);
  EXPECT_THROW((void)normal_duration(30, 6, 0), std::invalid_argument);
  EXPECT_THROW((void)normal_duration(30, 6, kMaxDurationPoints + 1), std::invalid_argument);
  EXPECT_THROW((void)normal_duration(NAN, 6, 5), std::invalid_argument);
  EXPECT_THROW((void)normal_duration(30, INFINITY, 5), std::invalid_argument);
  EXPECT_THROW((void)normal_duration(2e9, 1, 3), std::invalid_argument);  // above 10^9 minutes
  EXPECT_THROW((void)normal_duration(30, 1e308, 5), std::invalid_argument);
}

TEST(Duration, FiniteDistributionsAreCheckedAndSorted) {
  EXPECT_EQ(finite_duration({{45, 0.25}, {20, 0.25}, {30, 0.5}}),
            (DurationDistribution{{20, 0.25}, {30, 0.5}, {45, 0.25}}));
  EXPECT_NO_THROW((void)finite_duration({{1, 0.5}, {2, 0.5000004}}));  // within 1e-6
  EXPECT_THROW((void)finite_duration({}), std::invalid_argument);
  EXPECT_THROW((void)finite_duration({{0, 1.0}}), std::invalid_argument);
  EXPECT_THROW((void)finite_duration({{1'000'000'001, 1.0}}), std::invalid_argument);
  EXPECT_THROW((void)finite_duration({{10, 0.5}, {10, 0.5}}), std::invalid_argument);
  EXPECT_THROW((void)finite_duration({{10, 0.0}, {20, 1.0}}), std::invalid_argument);
  EXPECT_THROW((void)finite_duration({{10, 0.5}, {20, 0.4}}), std::invalid_argument);
  EXPECT_THROW((void)finite_duration({{10, NAN}}), std::invalid_argument);
  try {
    (void)finite_duration({{10, 0.5}, {20, 0.4}});
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "duration probabilities sum to 0.9, not 1");
  }
}

TEST(Duration, ConditionedOnTimeAlreadySpent) {
  const DurationDistribution d{{20, 0.25}, {30, 0.5}, {45, 0.25}};
  EXPECT_EQ(condition_longer_than(d, 0), d);
  const DurationDistribution after20 = condition_longer_than(d, 20);  // 20 itself is over
  ASSERT_EQ(after20.size(), 2U);
  EXPECT_EQ(after20[0].minutes, 30);
  EXPECT_NEAR(after20[0].probability, 2.0 / 3, 1e-15);
  EXPECT_NEAR(after20[1].probability, 1.0 / 3, 1e-15);
  EXPECT_EQ(condition_longer_than(d, 44), (DurationDistribution{{45, 1.0}}));
  // Longer than every point: she is still at it, so it ends at the next minute.
  EXPECT_EQ(condition_longer_than(d, 45), (DurationDistribution{{46, 1.0}}));
  EXPECT_EQ(condition_longer_than(d, 90), (DurationDistribution{{91, 1.0}}));
  EXPECT_THROW((void)condition_longer_than(d, -1), std::invalid_argument);
  EXPECT_EQ(max_duration(d), 45);
  EXPECT_EQ(max_duration({}), 0);
}

// median_points: k equal-probability slices of a fine distribution, each by its median point.
TEST(Duration, MedianPointsOfAFineDistribution) {
  // Ten minutes 1..10 equally likely: three slices' medians are the points whose cumulative
  // probability first reaches 1/6, 1/2 and 5/6: 2, 5 and 9.
  DurationDistribution ten;
  for (Time m = 1; m <= 10; ++m) ten.push_back({m, 0.1});
  const DurationDistribution three = median_points(ten, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[0].minutes, 2);
  EXPECT_EQ(three[1].minutes, 5);
  EXPECT_EQ(three[2].minutes, 9);
  for (const DurationPoint& p : three) EXPECT_NEAR(p.probability, 1.0 / 3, 1e-15);
  // A heavy point takes several slices, merged; unnormalised input is read as its proportions.
  const DurationDistribution lumpy = median_points({{4, 8.0}, {20, 2.0}}, 5);
  ASSERT_EQ(lumpy.size(), 2u);
  EXPECT_EQ(lumpy[0].minutes, 4);
  EXPECT_NEAR(lumpy[0].probability, 0.8, 1e-15);
  EXPECT_EQ(lumpy[1].minutes, 20);
  // One point per slice when the input has as many equally likely points.
  EXPECT_EQ(median_points(ten, 10), ten);
  EXPECT_EQ(median_points(ten, 1), (DurationDistribution{{5, 1.0}}));
  EXPECT_THROW((void)median_points({}, 3), std::invalid_argument);
  EXPECT_THROW((void)median_points(ten, 0), std::invalid_argument);
  EXPECT_THROW((void)median_points({{3, 0.0}}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace cohabit::planner
