// Tests of Monte Carlo policy execution (planner/montecarlo.h): on the shipped examples and their
// variants (probabilistic robot outcomes, sensing, uncertain initial states, several agendas) the
// mean success of sampled runs agrees with the policy's value within 4 standard errors, exactly
// when every run scores the same, and likewise for the cost; runs are reproducible from the seed;
// a policy that cannot be executed is an error.
#include "planner/montecarlo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <string>

#include "planner/evaluator.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/problems.h"

namespace cohabit::planner {
namespace {

using nlohmann::json;

using fixtures::Planned;
using fixtures::plan;

/// `mean` agrees with `expected` within 4 standard errors, or exactly when the error is 0.
void expect_agrees(double mean, double se, double expected, const char* what) {
  if (se == 0.0) {
    EXPECT_NEAR(mean, expected, 1e-9) << what << ": every run scored the same";
  } else {
    EXPECT_LE(std::fabs(mean - expected), 4 * se) << what << ": mean " << mean << " +- " << se << ", expected " << expected;
  }
}

struct Case {
  const char* name;
  fixtures::Builder (*build)();
  bool control;
  bool deterministic;  ///< every run has the same success and cost
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class MonteCarloTest : public ::testing::TestWithParam<Case> {};

TEST_P(MonteCarloTest, MeanAgreesWithThePolicyValue) {
  const Case& c = GetParam();
  const auto p = fixtures::ground_or_throw(c.build().spec);
  const Planned planned = plan(*p, c.control);
  ASSERT_TRUE(check_policy(*p, planned.policy, c.control).ok);
  const MonteCarloResult r = simulate_policy(*p, planned.policy, 20090919, 4000);
  EXPECT_EQ(r.runs, 4000);
  expect_agrees(r.mean_value, r.value_stderr, planned.value, "value");
  expect_agrees(r.mean_cost, r.cost_stderr, planned.cost, "cost");
  if (c.deterministic) {
    EXPECT_EQ(r.value_stderr, 0.0);
    EXPECT_EQ(r.cost_stderr, 0.0);
  } else {
    EXPECT_GT(r.value_stderr + r.cost_stderr, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, MonteCarloTest,
    ::testing::Values(Case{"vacuum", fixtures::vacuum_example, false, true},
                      Case{"vacuum_control", fixtures::vacuum_example, true, true},
                      Case{"vacuum_slippery", fixtures::vacuum_slippery, false, false},
                      Case{"vacuum_uncertain", fixtures::vacuum_uncertain, false, false},
                      Case{"moving_table", fixtures::moving_table_example, false, false},
                      Case{"moving_table_sticky", fixtures::moving_table_sticky, false, false},
                      Case{"moving_table_sticky_control", fixtures::moving_table_sticky, true, false}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(MonteCarloRunTest, ReproducibleFromTheSeed) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_slippery().spec);
  const Planned planned = plan(*p, false);
  const MonteCarloResult a = simulate_policy(*p, planned.policy, 7, 500);
  const MonteCarloResult b = simulate_policy(*p, planned.policy, 7, 500);
  const MonteCarloResult c = simulate_policy(*p, planned.policy, 8, 500);
  EXPECT_EQ(a.mean_value, b.mean_value);
  EXPECT_EQ(a.mean_cost, b.mean_cost);
  EXPECT_NE(a.mean_cost, c.mean_cost);
}

TEST(MonteCarloRunTest, TheExamplePolicyScoresOneInEveryRun) {
  // Both agendas are served completely (value 1); the two branches cost the same, 11.
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  const MonteCarloResult r = simulate_policy(*p, plan(*p, false).policy, 1, 200);
  EXPECT_EQ(r.mean_value, 1.0);
  EXPECT_EQ(r.value_stderr, 0.0);
  EXPECT_NEAR(r.mean_cost, 11.0, 1e-12);
}

TEST(MonteCarloRunTest, NoRunsMeasureNothing) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  const MonteCarloResult r = simulate_policy(*p, plan(*p, false).policy, 1, 0);
  EXPECT_EQ(r.runs, 0);
  EXPECT_EQ(r.mean_value, 0.0);
}

TEST(MonteCarloRunTest, AMissingEdgeIsAnError) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  json policy = plan(*p, false).policy;
  for (json& n : policy["nodes"])
    if (n["edges"].size() > 1) n["edges"].erase(0);
  try {
    (void)simulate_policy(*p, policy, 3, 100);
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no edge matches the observations [human-in = livingroom] []"), std::string::npos)
        << e.what();
  }
}

TEST(MonteCarloRunTest, AnInadmissibleActionIsAnError) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  json policy = plan(*p, false).policy;
  policy["nodes"][0]["action"] = "robot-clean(bedroom)";
  EXPECT_THROW((void)simulate_policy(*p, policy, 3, 10), std::runtime_error);
  policy["nodes"][0]["action"] = "robot-move(kitchen)";  // into the human's room
  EXPECT_THROW((void)simulate_policy(*p, policy, 3, 10), std::runtime_error);
  policy["nodes"][0]["action"] = "robot-teleport";
  EXPECT_THROW((void)simulate_policy(*p, policy, 3, 10), std::runtime_error);
}

}  // namespace
}  // namespace cohabit::planner
