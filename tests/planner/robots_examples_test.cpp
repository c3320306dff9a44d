// The shipped problems with several robots (docs/planner.md D6), checked as the one-robot ones
// are: the search's policy passes the independent evaluator (planner/evaluator.h, written from the
// docs and sharing no code with the search), brute force finds the same value and cost, its JSON
// carries every robot's part of every situation and a joint choice per acting node, and Monte
// Carlo execution agrees with its value and cost within 4 standard errors. Also what makes the
// examples worth shipping: the robots really act at the same time, and a branch is told apart by
// which robots' actions ended.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "planner/evaluator.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/shipped_examples.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using examples_testing::plan_and_check;
using examples_testing::Planned;
using examples_testing::source_file;

/// How many acting nodes start an action while another robot's is under way, and how many start
/// two or more actions at once.
struct Concurrency {
  std::size_t while_busy = 0;
  std::size_t together = 0;
};

Concurrency concurrency(const nlohmann::json& doc) {
  Concurrency c;
  for (const auto& node : doc["nodes"]) {
    if (!node.contains("choice")) continue;
    std::size_t acting = 0;
    for (const auto& opt : node["choice"]) acting += opt["action"] != "stop" ? 1 : 0;
    bool busy = false;
    for (const auto& r : node["belief"][0]["robots"]) busy = busy || r["state"] == "busy";
    if (acting > 0 && busy) ++c.while_busy;
    if (acting > 1) ++c.together;
  }
  return c;
}

void expect_robot_parts(const nlohmann::json& doc, const std::vector<std::string>& names) {
  for (const auto& node : doc["nodes"]) {
    for (const auto& s : node["belief"]) {
      ASSERT_TRUE(s.contains("robots"));
      ASSERT_EQ(s["robots"].size(), names.size());
      for (std::size_t r = 0; r < names.size(); ++r) {
        EXPECT_EQ(s["robots"][r]["name"], names[r]);
        EXPECT_EQ(s["robots"][r].contains("end"), s["robots"][r]["state"] == "busy");
      }
    }
    EXPECT_EQ(node.contains("choice"), node["action"] != "success" && node["action"] != "failure");
    for (const auto& e : node["edges"]) {
      ASSERT_TRUE(e.contains("ended"));
      // One observation per robot ending, after the humans'.
      EXPECT_GE(e["observations"].size(), e["ended"].size());
      EXPECT_EQ(e["observations"].size(), e["observed"].size() + e["ended"].size());
    }
  }
}

double brute_force_value(const Problem& p, double* cost) {
  SearchOptions o;
  o.prune = false;
  Search s(p, o);
  EXPECT_EQ(s.solve(), SearchStatus::Optimal);
  *cost = s.node(s.root()).cost;
  return s.node(s.root()).value;
}

TEST(RobotsExamples, TwoVacuumsInTheThreeRoomHome) {
  auto p = testing::problem_from_yaml(source_file("scenarios/three-rooms/two-robots.yaml"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->robots.size(), 2u);
  const Planned planned = plan_and_check(*p, 1.0, 9.5, 20261224);
  EXPECT_EQ(planned.expanded, 13270u);
  expect_robot_parts(planned.doc, {"v1", "v2"});
  const Concurrency c = concurrency(planned.doc);
  EXPECT_GT(c.together, 0u) << "both vacuums clean at once when she goes out";
  // Their actions take the same minutes, so neither is ever busy when the other chooses.
  EXPECT_EQ(c.while_busy, 0u);
  double cost = 0;
  EXPECT_NEAR(brute_force_value(*p, &cost), 1.0, 1e-9);
  EXPECT_NEAR(cost, 9.5, 1e-9);
}

TEST(RobotsExamples, TwoResidentsTheVacuumAndTheMovingTableInThePeisHome) {
  auto p = testing::problem_from_yaml(source_file("scenarios/peis-home/two-residents-two-robots.yaml"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->robots.size(), 2u);
  ASSERT_EQ(p->humans.size(), 2u);
  const Planned planned = plan_and_check(*p, 0.9, 19.5, 20261224);
  EXPECT_EQ(planned.expanded, 18114u);
  expect_robot_parts(planned.doc, {"vac", "table"});
  const Concurrency c = concurrency(planned.doc);
  EXPECT_GT(c.together, 0u);
  EXPECT_GT(c.while_busy, 0u) << "the table serves while the vacuum cleans";
  // The policy branches on both residents.
  std::set<std::string> seen;
  for (const auto& node : planned.doc["nodes"])
    for (const auto& e : node["edges"])
      for (const auto& obs : e["observations"])
        for (const auto& lit : obs) seen.insert(lit["variable"].get<std::string>());
  EXPECT_TRUE(seen.count("human-in(alice)"));
  EXPECT_TRUE(seen.count("wants-drink(bob)") || seen.count("human-in(bob)"));
  double cost = 0;
  EXPECT_NEAR(brute_force_value(*p, &cost), 0.9, 1e-9);
  EXPECT_NEAR(cost, 19.5, 1e-9);
}

/// The text plan names each robot's option and whose actions ended on a branch.
TEST(RobotsExamples, ThePlanPrintsJointChoicesAndWhoseActionsEnded) {
  auto p = testing::problem_from_yaml(source_file("scenarios/three-rooms/two-robots.yaml"));
  ASSERT_TRUE(p);
  Search s(*p, SearchOptions{});
  ASSERT_EQ(s.solve(), SearchStatus::Optimal);
  const std::string text = format_plan(extract_policy(s), s.space());
  EXPECT_NE(text.find("robot-clean(v1,r1) + robot-clean(v2,r2)"), std::string::npos) << text;
  EXPECT_NE(text.find("stop(v2)"), std::string::npos) << text;
  EXPECT_NE(text.find("ended: v1, v2"), std::string::npos) << text;
}

/// `robots-under-way` in a problem file (D6, "Robots under way at the start"): v1 half-way
/// through the move the policy of two-robots.yaml starts at minute 10. The plan from minute 11 is
/// that policy's rest: the same value, its cost less the move already paid for, checked as every
/// policy is, brute force included.
TEST(RobotsExamples, ARobotUnderWayInTheProblemFile) {
  auto p = testing::problem_from_file(testing::source_path("scenarios/three-rooms/two-robots-under-way.yaml"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->under_way.size(), 1u);
  EXPECT_EQ(p->under_way[0], (RobotUnderWay{0, p->under_way[0].action, 10, 12}));
  EXPECT_EQ(p->robot_actions[static_cast<std::size_t>(p->under_way[0].action)].name, "robot-move(v1,r2)");
  const Planned planned = plan_and_check(*p, 1.0, 9.5 - 1.0, 20261225);
  expect_robot_parts(planned.doc, {"v1", "v2"});
  // At the root v1 is busy with its move and only v2 chooses.
  const auto& root = planned.doc["nodes"][0];
  EXPECT_EQ(root["time"], 11);
  EXPECT_EQ(root["belief"][0]["robots"][0]["state"], "busy");
  EXPECT_EQ(root["belief"][0]["robots"][0]["end"], 12);
  EXPECT_EQ(root["action"], "robot-wait(v2)");
  double cost = 0;
  EXPECT_NEAR(brute_force_value(*p, &cost), 1.0, 1e-9);
  EXPECT_NEAR(cost, 8.5, 1e-9);
}

/// A move under way that ends in her room: the start is a dead end, the policy is empty, and the
/// evaluator accepts that only because the reference's brute force finds the start a dead end too.
TEST(RobotsExamples, ARobotUnderWayIntoHerRoomLeavesNoPolicy) {
  auto p = testing::problem_from_file(testing::source_path("scenarios/three-rooms/two-robots-under-way-early.yaml"));
  ASSERT_TRUE(p);
  for (const bool prune : {true, false}) {
    SearchOptions o;
    o.prune = prune;
    Search s(*p, o);
    EXPECT_EQ(s.solve(), SearchStatus::Optimal);
    EXPECT_EQ(s.node(s.root()).action, kDeadEnd);
    const Policy policy = extract_policy(s);
    EXPECT_TRUE(policy.nodes.empty());
    const PolicyCheck check = check_policy(policy, s);
    std::string all;
    for (const std::string& problem : check.problems) all += problem + "\n";
    EXPECT_TRUE(check.ok) << all;
    EXPECT_EQ(format_plan(policy, s.space()),
              "no policy: at t=10 every joint choice breaks a constraint or leads to a dead end before the actions "
              "under way end: robot-move(v1,r2) (until t=11)\n");
    const nlohmann::json doc = nlohmann::json::parse(policy_json(policy, s));
    EXPECT_EQ(doc["root"], -1);
    EXPECT_TRUE(doc["value"].is_null());
  }
}

}  // namespace
}  // namespace cohabit::planner
