// The space's step memo (planner/space_steps.cpp) keeps what an action does to a state only for
// actions that read no clock. These problems reach the same state at different times with actions
// that do read it: a memo keyed on the state alone would give the first time's answer again.
#include <gtest/gtest.h>

#include "planner/search.h"
#include "planner/space.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::problem_from_yaml;

std::int32_t robot_action(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.robot_actions.size(); ++i)
    if (p.robot_actions[i].name == name) return static_cast<std::int32_t>(i);
  ADD_FAILURE() << "no robot action " << name;
  return -1;
}

/// The one successor of `b` under `action` (which must be admissible and not branch).
BeliefId only_successor(Space& space, BeliefId b, std::int32_t action) {
  const Expansion ex = space.expand(b, action);
  EXPECT_EQ(ex.status, ExpandStatus::Ok);
  EXPECT_EQ(ex.edges.size(), 1u);
  return ex.edges.empty() ? b : ex.edges.front().target;
}

Value stamp_of(const Problem& p, Space& space, BeliefId b) {
  const auto state = space.state(space.situation(space.belief(b).front().situation).state);
  for (std::size_t i = 0; i < p.slots.size(); ++i)
    if (p.slots[i].name == "stamp") return state[i];
  ADD_FAILURE() << "no slot stamp";
  return -1;
}

constexpr const char* kClock = R"yaml(
problem: clock
functions:
  stamp: int 0..1000
robot-actions:
  - action: wait
    duration: 5
  - action: late-work
    precondition: "time >= 8"
    duration: 1
  - action: stamp
    duration: 1
    effects: ["stamp := time"]
  - action: reset
    duration: 1
    effects: ["stamp := 0"]
  - action: pricey
    duration: 1
    cost: "stamp + 1"
initial-state: {stamp: 0}
horizon: 50
goals:
  - {name: stamped, formula: "stamp > 0", weight: 1}
)yaml";

TEST(StepMemo, APreconditionReadingTheClockIsEvaluatedAtEachTimeInTheSameState) {
  const auto p = problem_from_yaml(kClock);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  const std::int32_t late = robot_action(*p, "late-work");
  const std::int32_t wait = robot_action(*p, "wait");
  EXPECT_EQ(space.expand(b0, late).status, ExpandStatus::Inapplicable);  // minute 0
  const BeliefId b5 = only_successor(space, b0, wait);
  EXPECT_EQ(space.expand(b5, late).status, ExpandStatus::Inapplicable);  // minute 5, same state
  const BeliefId b10 = only_successor(space, b5, wait);
  EXPECT_EQ(space.robot_time(b10), 10);
  EXPECT_EQ(space.expand(b10, late).status, ExpandStatus::Ok);  // minute 10, same state again
}

TEST(StepMemo, AnEffectReadingTheClockGivesANewStateEachTimeFromTheSameState) {
  const auto p = problem_from_yaml(kClock);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  const std::int32_t stamp = robot_action(*p, "stamp");
  const std::int32_t reset = robot_action(*p, "reset");
  const BeliefId b1 = only_successor(space, b0, stamp);  // stamp := 1 (the action ends at minute 1)
  EXPECT_EQ(stamp_of(*p, space, b1), 1);
  const BeliefId b2 = only_successor(space, b1, reset);  // back to the initial state, at minute 2
  EXPECT_EQ(stamp_of(*p, space, b2), 0);
  const BeliefId b3 = only_successor(space, b2, stamp);  // the same (action, state), at minute 3
  EXPECT_EQ(stamp_of(*p, space, b3), 3);
}

TEST(StepMemo, ACostReadingTheStateIsTheSameFromTheMemoAsComputed) {
  const auto p = problem_from_yaml(kClock);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  const std::int32_t pricey = robot_action(*p, "pricey");
  const std::int32_t stamp = robot_action(*p, "stamp");
  EXPECT_DOUBLE_EQ(space.expand(b0, pricey).cost, 1.0);
  EXPECT_DOUBLE_EQ(space.expand(b0, pricey).cost, 1.0);  // asked again: from the memo
  const BeliefId b1 = only_successor(space, b0, stamp);
  EXPECT_DOUBLE_EQ(space.expand(b1, pricey).cost, 2.0);  // another state, another cost
}

}  // namespace
}  // namespace cohabit::planner
