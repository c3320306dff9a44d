#include "sim/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/event_log.h"

namespace cohabit::sim {
namespace {

std::vector<std::uint64_t> draws(std::mt19937_64& gen, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(gen());
  return out;
}

TEST(Rng, FixedHashes) {
  EXPECT_EQ(fnv1a64(""), 14695981039346656037ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);  // published FNV-1a test vector
  EXPECT_EQ(fnv1a64(fnv1a64("foo"), "bar"), fnv1a64("foobar"));
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);  // SplitMix64's first output from 0
  EXPECT_NE(stream_seed(1, "human"), stream_seed(2, "human"));
  EXPECT_NE(stream_seed(1, "human"), stream_seed(1, "sensor"));
}

TEST(Rng, AStreamIsSeededFromTheSeedAndItsNameOnly) {
  RngStreams a(42);
  std::mt19937_64 expected(stream_seed(42, "human"));
  EXPECT_EQ(draws(a.stream("human"), 5), draws(expected, 5));
  EXPECT_EQ(&a.stream("human"), &a.stream("human")) << "created once";
  EXPECT_EQ(a.size(), 1u);
}

TEST(Rng, AddingAStreamDoesNotChangeAnother) {
  RngStreams alone(7);
  const std::vector<std::uint64_t> ref = draws(alone.stream("human"), 20);

  RngStreams crowded(7);
  crowded.stream("sensor-kitchen")();  // created and used before
  std::mt19937_64& human = crowded.stream("human");
  std::vector<std::uint64_t> got = draws(human, 10);
  draws(crowded.stream("sensor-bedroom"), 100);  // interleaved draws elsewhere
  const std::vector<std::uint64_t> rest = draws(human, 10);
  got.insert(got.end(), rest.begin(), rest.end());
  EXPECT_EQ(got, ref);
  EXPECT_NE(draws(crowded.stream("sensor-kitchen"), 5), draws(RngStreams(7).stream("human"), 5));
  EXPECT_NE(draws(RngStreams(8).stream("human"), 5), draws(RngStreams(7).stream("human"), 5));
}

TEST(Rng, UniformAndNormalDraws) {
  std::mt19937_64 gen(stream_seed(3, "test"));
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(gen);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  for (int i = 0; i < n; ++i) {
    const double x = normal(gen, 10.0, 2.0);
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 10.0, 0.1);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 0.1);
  std::mt19937_64 g1(99), g2(99);
  EXPECT_EQ(format_number(normal(g1, 0, 1)), format_number(normal(g2, 0, 1))) << "reproducible";
}

}  // namespace
}  // namespace cohabit::sim
