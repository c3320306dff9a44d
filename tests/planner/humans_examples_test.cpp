// The shipped problems with two residents (docs/planner.md D5), checked as the one-human ones
// are: the search's policy passes the independent evaluator (planner/evaluator.h, written from the
// docs and sharing no code with the search), its JSON carries every human's part of every
// situation, and Monte Carlo execution of it agrees with its value and cost within 4 standard
// errors. Also: declaring the one human of a problem changes nothing but the JSON's form.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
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

using examples_testing::plan_and_check;
using examples_testing::Planned;
using examples_testing::source_file;

TEST(HumansExamples, TwoResidentsInTheThreeRoomHome) {
  auto p = testing::problem_from_yaml(source_file("scenarios/three-rooms/two-residents.yaml"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->humans.size(), 2u);
  const Planned planned = plan_and_check(*p, 1.0, 4.0, 20261224);
  EXPECT_EQ(planned.expanded, 426u);
  // Every situation lists both residents, Alice first, and the root holds the product of their
  // agendas: 2 x 2 situations.
  const auto& nodes = planned.doc["nodes"];
  ASSERT_FALSE(nodes.empty());
  EXPECT_EQ(nodes[0]["belief"].size(), 4u);
  for (const auto& node : nodes)
    for (const auto& s : node["belief"]) {
      ASSERT_TRUE(s.contains("humans"));
      EXPECT_FALSE(s.contains("ht"));
      ASSERT_EQ(s["humans"].size(), 2u);
      EXPECT_EQ(s["humans"][0]["name"], "alice");
      EXPECT_EQ(s["humans"][1]["name"], "bob");
    }
  // The policy branches on what each of them is seen doing: some edge reports Alice's walk, some
  // Bob's.
  std::set<std::string> seen;
  for (const auto& node : nodes)
    for (const auto& e : node["edges"])
      for (const auto& obs : e["observations"])
        for (const auto& lit : obs) seen.insert(lit["variable"].get<std::string>());
  EXPECT_TRUE(seen.count("human-in(alice)"));
  EXPECT_TRUE(seen.count("human-in(bob)"));
}

TEST(HumansExamples, TwoResidentsWithUncertainDurations) {
  auto p = testing::problem_from_yaml(source_file("scenarios/three-rooms/two-residents-uncertain.yaml"));
  ASSERT_TRUE(p);
  const Planned planned = plan_and_check(*p, 1.0, 4.0, 20261224);
  EXPECT_EQ(planned.expanded, 43718u);
  // Both residents' drawn durations vary within one belief.
  std::size_t both = 0;
  for (const auto& node : planned.doc["nodes"]) {
    std::set<int> alice, bob;
    for (const auto& s : node["belief"]) {
      alice.insert(s["humans"][0]["d"].get<int>());
      bob.insert(s["humans"][1]["d"].get<int>());
    }
    if (alice.size() > 1 && bob.size() > 1) ++both;
  }
  EXPECT_GT(both, 0u);
}

/// The three-room problem with one declared human: the same answers as with the implicit one.
TEST(HumansExamples, OneDeclaredHumanIsTheImplicitOne) {
  std::string implicit = source_file("scenarios/three-rooms/problem.yaml");
  auto a = testing::problem_from_yaml(implicit);
  ASSERT_TRUE(a);
  // Declare her: a type `human` with one object; agendas and actions unchanged.
  std::string declared = implicit;
  const std::size_t types = declared.find("types:\n");
  ASSERT_NE(types, std::string::npos);
  declared.insert(types + 7, "  human: {}\n");
  const std::size_t objects = declared.find("objects:\n");
  ASSERT_NE(objects, std::string::npos);
  declared.insert(objects + 9, "  human: [her]\n");
  auto b = testing::problem_from_yaml(declared);
  ASSERT_TRUE(b);
  ASSERT_EQ(b->humans.size(), 1u);
  Search sa(*a, {}), sb(*b, {});
  sa.solve();
  sb.solve();
  EXPECT_EQ(sa.stats().expanded, sb.stats().expanded);
  EXPECT_DOUBLE_EQ(sa.node(sa.root()).value, sb.node(sb.root()).value);
  EXPECT_DOUBLE_EQ(sa.node(sa.root()).cost, sb.node(sb.root()).cost);
  const std::string plan_a = format_plan(extract_policy(sa), sa.space());
  const std::string plan_b = format_plan(extract_policy(sb), sb.space());
  EXPECT_EQ(plan_a, plan_b);
}

}  // namespace
}  // namespace cohabit::planner
