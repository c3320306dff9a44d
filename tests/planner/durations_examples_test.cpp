// The shipped problems with uncertain durations (docs/planner.md D1-D3), checked as the fixed
// ones are: the search's policy passes the independent evaluator, its JSON carries the drawn
// duration of every situation, and Monte Carlo execution of it (which draws every duration anew)
// agrees with its value and cost within 4 standard errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "planner/space.h"
#include "tests/planner/shipped_examples.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using examples_testing::shipped;
using examples_testing::source_file;

/// plan_and_check() of tests/planner/shipped_examples.h; the policy JSON.
nlohmann::json plan_and_check(const Problem& p, double value, double cost) {
  return examples_testing::plan_and_check(p, value, cost).doc;
}

TEST(DurationsExamples, ThreeRoomsWithEveryActivityUncertain) {
  auto p = shipped("scenarios/three-rooms/uncertain.yaml");
  ASSERT_TRUE(p);
  ASSERT_TRUE(has_uncertain_durations(p->human_actions, p->agendas));
  const nlohmann::json doc = plan_and_check(*p, 1.0, 4.0);
  // Every situation says how long her current activity lasts, and several values occur in one
  // belief: the policy is over the drawn durations, not their means.
  std::size_t mixed = 0;
  for (const auto& node : doc["nodes"]) {
    std::set<int> drawn;
    for (const auto& s : node["belief"]) drawn.insert(s.at("d").get<int>());
    if (drawn.size() > 1) ++mixed;
  }
  EXPECT_GT(mixed, 10u);
}

TEST(DurationsExamples, TheTestRunWithRelaxAndTheFilmUncertain) {
  auto p = shipped("scenarios/peis-home/test-run-uncertain.yaml");
  ASSERT_TRUE(p);
  const nlohmann::json doc = plan_and_check(*p, 1.0, 22.0);
  // The root's two agendas; the news and the film begin at minute 92 and the policy learns
  // their end over minutes 144-205, not at one minute: some node's belief holds 10 situations.
  std::size_t widest = 0;
  for (const auto& node : doc["nodes"]) widest = std::max(widest, node["belief"].size());
  EXPECT_EQ(widest, 10u);
}

TEST(DurationsExamples, OnePointDistributionsAreTheFixedModel) {
  // The shipped fixed problem and the same problem with every duration written as a one-point
  // distribution plan to the same policy, expanded count included.
  std::string text = source_file("scenarios/three-rooms/problem.yaml");
  for (const char* d : {"duration: 10\n", "duration: 20\n", "duration: 24\n", "duration: 30\n"}) {
    const std::string from(d);
    const std::string minutes = from.substr(10, from.size() - 11);
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + 1))
      text.replace(at, from.size(), "duration: {" + minutes + ": 1}\n");
  }
  ASSERT_NE(text.find("{10: 1}"), std::string::npos);
  auto fixed = shipped("scenarios/three-rooms/problem.yaml");
  auto one_point = testing::problem_from_yaml(text);
  ASSERT_TRUE(fixed && one_point);
  Search a(*fixed, {}), b(*one_point, {});
  ASSERT_EQ(a.solve(), SearchStatus::Optimal);
  ASSERT_EQ(b.solve(), SearchStatus::Optimal);
  EXPECT_EQ(a.stats().expanded, b.stats().expanded);
  EXPECT_EQ(policy_json(extract_policy(a), a), policy_json(extract_policy(b), b));
}

TEST(DurationsExamples, ThreeRoomsWithTheRobotsDurationsUncertain) {
  // D3: moves of 2 or 3 minutes, a clean of 7, 10 or 13. The robot knows when its action ended,
  // so some node has edges with the same observations and different end times, each target
  // belief at one robot time.
  auto p = shipped("scenarios/three-rooms/robot-uncertain.yaml");
  ASSERT_TRUE(p);
  ASSERT_TRUE(has_uncertain_robot_durations(p->robot_actions));
  EXPECT_FALSE(has_uncertain_durations(p->human_actions, p->agendas));
  const nlohmann::json doc = plan_and_check(*p, 1.0, 4.0);
  std::size_t split_by_end = 0;
  for (const auto& node : doc["nodes"]) {
    std::set<int> ends;
    std::set<std::string> seen;
    for (const auto& e : node["edges"]) {
      ends.insert(doc["nodes"][e["target"].get<std::size_t>()]["time"].get<int>());
      seen.insert(e["observations"].dump());
    }
    if (ends.size() > 1 && seen.size() < node["edges"].size()) ++split_by_end;
    for (const auto& s : node["belief"]) EXPECT_EQ(s["rt"], node["time"]);
  }
  EXPECT_GT(split_by_end, 5u);
  // With every robot duration at its longest point the plan is the fixed model's, and slower.
  for (Action& a : p->robot_actions) a.durations.clear();
  Search fixed(*p, {});
  ASSERT_EQ(fixed.solve(), SearchStatus::Optimal);
  EXPECT_NEAR(extract_policy(fixed).root().value, 1.0, 1e-9);
}

}  // namespace
}  // namespace cohabit::planner
