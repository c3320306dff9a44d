// Which actions emitted an observation sequence (planner/space.h, observation_sources and its
// readings): two human actions that emit the same literal are both named without splitting the
// edge, the robot's own observation names the robot action, an edge with nothing observed says
// so, and the policy carries the human actions on its edges into the plan text and JSON, each
// edge naming only the actions that emit on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/policy.h"
#include "planner/search.h"
#include "planner/space.h"
#include "tests/planner/problems.h"

namespace cohabit::planner {
namespace {

using fixtures::Builder;
using Names = std::vector<std::vector<std::string>>;

/// The human relaxes or naps (both end with her in the living room, seen as such), then cooks
/// in the kitchen (seen); the robot can wait out all of it, look where she is, or idle a minute.
std::unique_ptr<Problem> living_room() {
  Builder b("sources");
  b.type("room").objects("room", {"kitchen", "livingroom"});
  b.function("human-in", "room").function("done", "bool");
  b.robot("robot-wait", "10", "", "0", {"done := true"});
  Builder::observe(b.robot("robot-look", "1", "", "0"), "sense human-in");
  b.robot("robot-idle", "1", "", "0");
  b.human("relax", "5", {"human-in := livingroom"}, {"human-in = livingroom"});
  b.human("nap", "5", {"human-in := livingroom"}, {"human-in = livingroom"});
  b.human("cook", "2", {"human-in := kitchen"}, {"human-in = kitchen"});
  b.agenda("A", 0.5, {"relax", "cook"});
  b.agenda("B", 0.5, {"nap", "cook"});
  b.init("human-in", "kitchen").init("done", "false");
  b.goal("done", "done", 1.0);
  return fixtures::ground_or_throw(b.spec);
}

std::int32_t robot_action(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.robot_actions.size(); ++i)
    if (p.robot_actions[i].name == name) return static_cast<std::int32_t>(i);
  ADD_FAILURE() << "no robot action " << name;
  return -1;
}

class ObservationSources : public ::testing::Test {
 protected:
  /// The observation sequence of the one successor of `action` from the initial belief.
  ObservationId lone_edge(const std::string& action) {
    const Expansion ex = space_.expand(space_.initial_belief(), robot_action(*problem_, action));
    EXPECT_EQ(ex.status, ExpandStatus::Ok);
    // Who emitted what is no reason to branch: relax and nap look the same to the robot.
    EXPECT_EQ(ex.edges.size(), 1u);
    return ex.edges.empty() ? ObservationId::none() : ex.edges[0].obs;
  }

  std::unique_ptr<Problem> problem_ = living_room();
  Space space_{*problem_};
};

TEST_F(ObservationSources, TwoHumanActionsEmittingTheSameLiteralAreBothNamedOnOneEdge) {
  const ObservationId o = lone_edge("robot-wait");
  ASSERT_TRUE(o.valid());
  EXPECT_EQ(space_.observation_text(o), "[human-in = livingroom] [human-in = kitchen] []");
  EXPECT_EQ(space_.observation_sources(o), (Names{{"nap", "relax"}, {"cook"}, {"robot-wait"}}));
  EXPECT_EQ(space_.observed_actions(o), (std::vector<std::string>{"nap or relax", "cook"}));
  EXPECT_EQ(space_.observation_meaning(o),
            "nap or relax ended (human-in = livingroom); cook ended (human-in = kitchen)");
  EXPECT_EQ(observed_actions_text(space_, o), "nap or relax, cook");
}

TEST_F(ObservationSources, TheRobotsOwnObservationNamesTheRobotAction) {
  const ObservationId o = lone_edge("robot-look");
  ASSERT_TRUE(o.valid());
  EXPECT_EQ(space_.observation_sources(o), (Names{{"robot-look"}}));
  EXPECT_TRUE(space_.observed_actions(o).empty());
  EXPECT_EQ(space_.observation_meaning(o), "robot-look saw human-in = kitchen");
  EXPECT_EQ(space_.observation_meaning(o, robot_action(*problem_, "robot-look")), "robot-look saw human-in = kitchen");
  EXPECT_EQ(observed_actions_text(space_, o), "");
}

TEST_F(ObservationSources, AnEdgeWithNothingObservedSaysSo) {
  const ObservationId o = lone_edge("robot-idle");
  ASSERT_TRUE(o.valid());
  EXPECT_EQ(space_.observation_text(o), "[]");
  EXPECT_EQ(space_.observation_sources(o), (Names{{"robot-idle"}}));
  EXPECT_EQ(space_.observation_meaning(o), "nothing observed");
  EXPECT_EQ(observed_actions_text(space_, o), "");
}

TEST(ObservationSourcesInPolicies, EdgesCarryTheObservedHumanActions) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  Search s(*p, SearchOptions{});
  s.solve();
  const Policy policy = extract_policy(s);
  const nlohmann::json doc = nlohmann::json::parse(policy_json(policy, s));
  std::vector<std::vector<std::string>> branches;
  for (const PolicyNode& n : policy.nodes) {
    for (std::size_t k = 0; k < n.edges.size(); ++k) {
      const PolicyEdge& e = n.edges[k];
      EXPECT_EQ(e.observed, s.space().observed_actions(e.obs));
      EXPECT_EQ(doc["nodes"][static_cast<std::size_t>(n.id)]["edges"][k]["observed"],
                nlohmann::json(e.observed));
      if (n.edges.size() > 1) branches.push_back(e.observed);
    }
  }
  // The example branches on where the human went after breakfast.
  EXPECT_NE(std::find(branches.begin(), branches.end(), std::vector<std::string>{"go(livingroom)"}), branches.end());
  EXPECT_NE(format_plan(policy, s.space()).find("go(livingroom) ended):"), std::string::npos)
      << format_plan(policy, s.space());
}

/// The same literal from different actions on different edges: A relaxes for 5 minutes, B naps
/// for 10, both seen ending in the living room, then both cook for 5. After the robot's first 6
/// minutes only A's relax can have ended; after its next 6 only B's nap: the one sequence
/// `[human-in = livingroom] []` arises on both edges, from a different action on each.
std::unique_ptr<Problem> relax_then_nap() {
  Builder b("edge-sources");
  b.type("room").objects("room", {"kitchen", "livingroom"});
  b.function("human-in", "room").function("half", "bool").function("done", "bool");
  b.robot("robot-wait", "6", "", "0", {"half := true"});
  b.robot("robot-finish", "6", "half", "0", {"done := true"});
  b.human("relax", "5", {"human-in := livingroom"}, {"human-in = livingroom"});
  b.human("nap", "10", {"human-in := livingroom"}, {"human-in = livingroom"});
  b.human("cook", "5", {"human-in := kitchen"}, {"human-in = kitchen"});
  b.agenda("A", 0.5, {"relax", "cook"});
  b.agenda("B", 0.5, {"nap", "cook"});
  b.init("human-in", "kitchen").init("half", "false").init("done", "false");
  b.goal("done", "done", 1.0);
  return fixtures::ground_or_throw(b.spec);
}

TEST(ObservationSourcesInPolicies, AnEdgeNamesOnlyTheActionsThatEmitOnIt) {
  const auto p = relax_then_nap();
  Search s(*p, SearchOptions{});
  s.solve();
  const Policy policy = extract_policy(s);
  std::vector<std::string> seen;  // per edge whose sequence is [human-in = livingroom] []
  ObservationId shared = ObservationId::none();
  for (const PolicyNode& n : policy.nodes)
    for (const PolicyEdge& e : n.edges)
      if (s.space().observation_text(e.obs) == "[human-in = livingroom] []") {
        shared = e.obs;
        ASSERT_EQ(e.observed.size(), 1u);
        seen.push_back(e.observed.front());
      }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<std::string>{"nap", "relax"}));
  // The sequence itself, over the whole space, was emitted by either.
  ASSERT_TRUE(shared.valid());
  EXPECT_EQ(s.space().observed_actions(shared), (std::vector<std::string>{"nap or relax"}));
}

}  // namespace
}  // namespace cohabit::planner
