#include "executor/policy_controller.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "planner/policy.h"
#include "planner/search.h"
#include "tests/executor/three_rooms_problem.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::executor {
namespace {

using planner::testing::problem_from_yaml;

/// The problem, solved, with its policy.
struct Solved {
  std::unique_ptr<planner::Problem> problem;
  std::unique_ptr<planner::Search> search;
  planner::Policy policy;
};

Solved solve(const std::string& yaml) {
  Solved s;
  s.problem = problem_from_yaml(yaml);
  if (!s.problem) return s;
  s.search = std::make_unique<planner::Search>(*s.problem, planner::SearchOptions{});
  EXPECT_EQ(s.search->solve(), planner::SearchStatus::Optimal);
  s.policy = planner::extract_policy(*s.search);
  return s;
}

/// What one run of the policy in the sim did.
struct RunResult {
  RunOutcome outcome;
  std::vector<std::int32_t> nodes;
  std::vector<planner::ObservationSequence> observed;
  double shared_ms;
  double dirt_r1;
  std::string log;
};

RunResult run(const Solved& s, const std::string& agenda, bool walk_within = true) {
  sim::HomeSim sim(sim::test::three_rooms(), test::three_rooms_def(test::sim_agenda(*s.problem, agenda, walk_within)));
  PolicyController controller(*s.search, s.policy, sim);
  controller.run(60 * 60'000);
  RunResult r{controller.outcome(), controller.nodes_visited(), controller.observed(),
        static_cast<double>(sim.shared_room_ms()), sim.state().dirt_in("r1"), {}};
  for (const sim::Event& e : sim.log().events()) {
    if (e.who == "controller" || e.kind.rfind("activity", 0) == 0 || e.kind.rfind("robot-command", 0) == 0 ||
        e.kind.rfind("human-", 0) == 0) {
      r.log += e.to_json() + "\n";
    }
  }
  return r;
}

/// The literal `human-in = room` of problem `p`.
planner::Observation human_in(const planner::Problem& p, const std::string& room) {
  for (std::size_t i = 0; i < p.slots.size(); ++i) {
    if (p.slots[i].name != "human-in") continue;
    for (std::size_t o = 0; o < p.objects.size(); ++o) {
      if (p.objects[o] == room) return {{static_cast<planner::SlotId>(i), static_cast<planner::Value>(o)}};
    }
  }
  ADD_FAILURE() << "no human-in = " << room;
  return {};
}

/// The actions of the visited nodes.
std::vector<std::string> actions(const Solved& s, const std::vector<std::int32_t>& nodes) {
  std::vector<std::string> out;
  for (const std::int32_t n : nodes) {
    out.push_back(planner::action_name(s.policy.nodes[static_cast<std::size_t>(n)], s.search->space()));
  }
  return out;
}

TEST(PolicyController, PolicyBranchesOnTheMove) {
  const Solved s = solve(test::kThreeRoomsVacuum);
  ASSERT_TRUE(s.problem);
  EXPECT_NEAR(s.policy.root().value, 1.0, 1e-9);
  const planner::PolicyNode& root = s.policy.root();
  EXPECT_EQ(planner::action_name(root, s.search->space()), "robot-move(r1)");
  const planner::PolicyNode& clean = s.policy.nodes[static_cast<std::size_t>(root.edges.at(0).target)];
  EXPECT_EQ(planner::action_name(clean, s.search->space()), "robot-clean(r1)");
  EXPECT_EQ(clean.edges.size(), 2u);
}

TEST(PolicyController, AgendaA1TakesTheSeenInR2Branch) {
  const Solved s = solve(test::kThreeRoomsVacuum);
  ASSERT_TRUE(s.problem);
  const RunResult r = run(s, "A1");
  ASSERT_EQ(r.outcome, RunOutcome::success) << r.log;
  EXPECT_EQ(r.dirt_r1, 0.0);
  EXPECT_EQ(r.shared_ms, 0.0) << r.log;
  const std::vector<std::string> acts = actions(s, r.nodes);
  ASSERT_GE(acts.size(), 4u);
  EXPECT_EQ(acts[0], "robot-move(r1)");
  EXPECT_EQ(acts[1], "robot-clean(r1)");
  EXPECT_EQ(acts[2], "robot-wait");  // the human is in r2: wait in r1
  EXPECT_EQ(acts.back(), "success");
  // The clean saw the human enter r2; a later wait saw the human back in r3; then the dock.
  ASSERT_GE(r.observed.size(), 2u);
  const planner::ObservationSequence seen_r2{human_in(*s.problem, "r2"), {}};
  EXPECT_EQ(r.observed[1], seen_r2);
  const planner::ObservationSequence seen_r3{human_in(*s.problem, "r3"), {}};
  bool back = false;
  for (std::size_t i = 2; i < r.observed.size(); ++i) {
    if (r.observed[i] == seen_r3) {
      back = true;
      EXPECT_EQ(acts.at(i + 1), "robot-move(dock)");
    }
  }
  EXPECT_TRUE(back) << r.log;
}

TEST(PolicyController, AgendaA2TakesTheOtherBranch) {
  const Solved s = solve(test::kThreeRoomsVacuum);
  ASSERT_TRUE(s.problem);
  const RunResult r = run(s, "A2");
  ASSERT_EQ(r.outcome, RunOutcome::success) << r.log;
  EXPECT_EQ(r.dirt_r1, 0.0);
  EXPECT_EQ(r.shared_ms, 0.0);
  const std::vector<std::string> acts = actions(s, r.nodes);
  ASSERT_GE(acts.size(), 3u);
  EXPECT_EQ(acts[1], "robot-clean(r1)");
  EXPECT_EQ(acts[2], "robot-move(dock)");  // nothing seen: the human stays in r3
  ASSERT_GE(r.observed.size(), 2u);
  EXPECT_EQ(r.observed[1], planner::ObservationSequence{{}});
  EXPECT_EQ(acts.back(), "success");
}

// Once the wait at 32 sees nothing, only A3 is left and the planner, knowing the human leaves r2
// at 36, starts the move to the dock (in r2) at 34. The planner changes robot-in when a move ends,
// so the controller waits first and drives last: the robot reaches the dock when the move ends,
// after the human has left, and never shares the room with him.
TEST(PolicyController, AgendaA3WaitsLongerForTheReturn) {
  const Solved s = solve(test::kThreeRoomsVacuum);
  ASSERT_TRUE(s.problem);
  const RunResult r = run(s, "A3");
  ASSERT_EQ(r.outcome, RunOutcome::success) << r.log;
  EXPECT_EQ(r.dirt_r1, 0.0);
  EXPECT_EQ(r.shared_ms, 0.0);
  const planner::ObservationSequence seen_r2{human_in(*s.problem, "r2"), {}};
  ASSERT_GE(r.observed.size(), 2u);
  EXPECT_EQ(r.observed[1], seen_r2);
}

// Without walk_within_duration the human spends the full duration at the place after walking
// there, so the sim drifts behind the planner's timeline by the walking times: the return to r3,
// which the planner sees at the end of a wait, is only seen in the next one.
TEST(PolicyController, WalkingOutsideTheDurationDriftsIntoAnUnexpectedObservation) {
  const Solved s = solve(test::kThreeRoomsVacuum);
  ASSERT_TRUE(s.problem);
  const RunResult r = run(s, "A1", /*walk_within=*/false);
  EXPECT_EQ(r.outcome, RunOutcome::unexpected_observation) << r.log;
  EXPECT_NE(r.log.find("unexpected-observation"), std::string::npos);
  EXPECT_NE(r.log.find("human-in = r3"), std::string::npos) << r.log;  // named as expected
}

TEST(PolicyController, UnbindableActionFailsBeforeRunning) {
  std::string yaml = test::kThreeRoomsVacuum;
  yaml.replace(yaml.find("action: robot-wait"), 18, "action: robot-dance");
  const Solved s = solve(yaml);
  ASSERT_TRUE(s.problem);
  sim::HomeSim sim(sim::test::three_rooms(), test::three_rooms_def({}));
  EXPECT_THROW(PolicyController(*s.search, s.policy, sim), BindError);
  EXPECT_EQ(sim.log().size(), 0u);
}

}  // namespace
}  // namespace cohabit::executor
