// Golden tests: small problems whose answers are worked out by hand in the comments, among them
// the paper's own Figure 1 transition.
#include <gtest/gtest.h>

#include "planner/evaluator.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "planner/space.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::problem_from_yaml;

/// Solves `p` and checks the policy with the independent evaluator.
void expect_verified(Search& search) {
  const PolicyCheck check = check_policy(extract_policy(search), search);
  std::string all;
  for (const std::string& s : check.problems) all += s + "\n";
  EXPECT_TRUE(check.ok) << all;
}

std::int32_t action_index(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.robot_actions.size(); ++i)
    if (p.robot_actions[i].name == name) return static_cast<std::int32_t>(i);
  ADD_FAILURE() << "no robot action " << name;
  return -1;
}

// Figure 1: states s, s', s'' (phase 0, 1, 2); clean takes 5 minutes and leads to s''; watchTV
// (4 min) leads from s to s', eatDinner (4 min) from s' to s''. From <s, 5, 3, (watchTV,
// eatDinner)>, clean ends at 10; watchTV ends at 3 + 4 = 7 <= 10 and happens first; eatDinner
// would end at 11 > 10 and is still to come: <s'', 10, 7, (eatDinner)> with probability 1.0.
constexpr const char* kFigure1 = R"yaml(
problem: figure-1
functions:
  phase: int 0..2
robot-actions:
  - action: clean
    duration: 5
    effects: ["phase := 2"]
human-actions:
  - action: watchTV
    duration: 4
    effects: ["phase := 1"]
  - action: eatDinner
    duration: 4
    effects: ["phase := 2"]
agendas:
  - name: evening
    probability: 1
    actions: [watchTV, eatDinner]
initial-state: {phase: 0}
robot-time: 5
human-time: 3
goals:
  - {name: done, formula: "phase = 2", weight: 1}
)yaml";

TEST(Golden, Figure1Transition) {
  auto p = problem_from_yaml(kFigure1);
  ASSERT_TRUE(p);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  ASSERT_EQ(space.belief(b0).size(), 1u);
  const Situation s0 = space.situation(space.belief(b0)[0].situation);
  EXPECT_EQ(s0.rt, 5);
  EXPECT_EQ(s0.ht, 3);
  EXPECT_EQ(space.remaining(s0.rest).size(), 2u);

  std::vector<Space::Branch> out;
  ASSERT_EQ(space.transition(s0, action_index(*p, "clean"), out), ExpandStatus::Ok);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].probability, 1.0);
  EXPECT_EQ(out[0].next.rt, 10);
  EXPECT_EQ(out[0].next.ht, 7);
  const auto rest = space.remaining(out[0].next.rest);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(p->human_actions[static_cast<std::size_t>(rest[0])].name, "eatDinner");
  EXPECT_EQ(space.state(out[0].next.state)[0], 2);  // s''
}

// A tie counts as the human first (the paper's first case: ht'' <= rt + t_a).
TEST(Golden, TieMeansHumanFirst) {
  std::string yaml = kFigure1;
  yaml.replace(yaml.find("human-time: 3"), 13, "human-time: 6");  // watchTV ends at 10 = rt + 5
  auto p = problem_from_yaml(yaml);
  ASSERT_TRUE(p);
  Space space(*p);
  const Situation s0 = space.situation(space.belief(space.initial_belief())[0].situation);
  std::vector<Space::Branch> out;
  ASSERT_EQ(space.transition(s0, 0, out), ExpandStatus::Ok);
  EXPECT_EQ(out[0].next.ht, 10);
  EXPECT_EQ(space.remaining(out[0].next.rest).size(), 1u);
}

// Two agendas that must be told apart by an observation. The human leaves room a at t=5 for b
// (A1, p=0.7) or for c (A2, p=0.3) and sits there until the horizon (65). b and c are dirty;
// clean(b) is worth 0.6, clean(c) 0.4. Cleaning takes 10 minutes, so a robot that starts cleaning
// b or c before t=5 risks the human walking in: not admissible. The best policy waits (5 min,
// cost 0), sees where the human went (the move is observable), then moves (cost 1) to and cleans
// (cost 2) the other room:
//   value = 0.7 * 0.4 + 0.3 * 0.6 = 0.46,   cost = 0 + 1 + 2 = 3.
constexpr const char* kTwoAgendas = R"yaml(
problem: two-agendas
types:
  room: {}
  location: {includes: [room]}
objects:
  room: [a, b, c]
  location: [dock]
functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..1
robot-actions:
  - action: "move(to: location)"
    precondition: "robot-in != to"
    duration: 1
    cost: 1
    effects: ["robot-in := to"]
  - action: "clean(r: room)"
    precondition: "robot-in = r and dirt(r) > 0"
    duration: 10
    cost: 2
    effects: ["dirt(r) := 0"]
  - action: wait
    duration: 5
human-actions:
  - action: "go(to: room)"
    duration: 5
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: sit
    duration: 60
agendas:
  - {name: A1, probability: 0.7, actions: [go(b), sit]}
  - {name: A2, probability: 0.3, actions: [go(c), sit]}
initial-state: {robot-in: dock, human-in: a, dirt(a): 0, dirt(b): 1, dirt(c): 1}
goals:
  - {name: b-clean, formula: "dirt(b) = 0", weight: 0.6}
  - {name: c-clean, formula: "dirt(c) = 0", weight: 0.4}
constraints:
  - {name: apart, formula: "forall r: not (robot-in = r and human-in = r)"}
)yaml";

TEST(Golden, TwoAgendasBranchOnObservation) {
  auto p = problem_from_yaml(kTwoAgendas);
  ASSERT_TRUE(p);
  Search search(*p, {});
  EXPECT_EQ(search.solve(), SearchStatus::Optimal);
  expect_verified(search);
  const Policy policy = extract_policy(search);
  EXPECT_NEAR(policy.root().value, 0.46, 1e-12);
  EXPECT_NEAR(policy.root().cost, 3.0, 1e-12);
  EXPECT_EQ(action_name(policy.root(), search.space()), "wait");
  ASSERT_EQ(policy.root().edges.size(), 2u);
  for (const PolicyEdge& e : policy.root().edges) {
    const auto seq = search.space().observations(e.obs);
    ASSERT_EQ(seq.size(), 2u);  // the human's move, then the robot's (empty) observation
    ASSERT_EQ(seq[0].size(), 1u);
    EXPECT_TRUE(seq[1].empty());
    const std::string where = p->objects[static_cast<std::size_t>(seq[0][0].value)];
    EXPECT_NEAR(e.probability, where == "b" ? 0.7 : 0.3, 1e-12);
    const PolicyNode& next = policy.nodes[static_cast<std::size_t>(e.target)];
    EXPECT_EQ(action_name(next, search.space()), where == "b" ? "move(c)" : "move(b)");
    EXPECT_NEAR(next.value, where == "b" ? 0.4 : 0.6, 1e-12);
  }
  // The brute force agrees.
  SearchOptions brute;
  brute.prune = false;
  Search exhaustive(*p, brute);
  exhaustive.solve();
  expect_verified(exhaustive);
  EXPECT_NEAR(exhaustive.node(exhaustive.root()).value, 0.46, 1e-12);
  EXPECT_NEAR(exhaustive.node(exhaustive.root()).cost, 3.0, 1e-12);
  EXPECT_GE(exhaustive.stats().expanded, search.stats().expanded);
}

TEST(Golden, ConstraintMakesEarlyCleaningInadmissible) {
  auto p = problem_from_yaml(kTwoAgendas);
  ASSERT_TRUE(p);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  const Expansion to_b = space.expand(b0, action_index(*p, "move(b)"));
  ASSERT_EQ(to_b.status, ExpandStatus::Ok);
  ASSERT_EQ(to_b.edges.size(), 1u);  // nothing observable happens in the first minute
  // Cleaning b from t=1 to t=11: in A1 the human enters b at t=5.
  EXPECT_EQ(space.expand(to_b.edges[0].target, action_index(*p, "clean(b)")).status, ExpandStatus::Violates);
  // Moving into the human's room is not admissible either.
  EXPECT_EQ(space.expand(b0, action_index(*p, "move(a)")).status, ExpandStatus::Violates);
}

// The human only passes through b (t=2..4) while the robot cleans it (t=1..11): both ends of the
// robot's action are fine, the state in between is not.
TEST(Golden, IntermediateStateViolation) {
  std::string yaml = kTwoAgendas;
  yaml.replace(yaml.find("  - {name: A1, probability: 0.7, actions: [go(b), sit]}\n"
                         "  - {name: A2, probability: 0.3, actions: [go(c), sit]}\n"),
               std::string("  - {name: A1, probability: 0.7, actions: [go(b), sit]}\n"
                           "  - {name: A2, probability: 0.3, actions: [go(c), sit]}\n").size(),
               "  - {name: through, probability: 1, actions: [hop(b), hop(a), sit]}\n");
  yaml.replace(yaml.find("  - action: sit\n"), 16,
               "  - action: \"hop(to: room)\"\n    duration: 2\n    effects: [\"human-in := to\"]\n  - action: sit\n");
  auto p = problem_from_yaml(yaml);
  ASSERT_TRUE(p);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  const Expansion to_b = space.expand(b0, action_index(*p, "move(b)"));
  ASSERT_EQ(to_b.status, ExpandStatus::Ok);
  EXPECT_EQ(space.expand(to_b.edges[0].target, action_index(*p, "clean(b)")).status, ExpandStatus::Violates);
  // The human is back in a at t=4 and stays there: waiting in b until then and cleaning after is fine.
  const Expansion wait = space.expand(to_b.edges[0].target, action_index(*p, "wait"));
  EXPECT_EQ(wait.status, ExpandStatus::Violates);  // t=1..6 in b while the human passes
}

// Value comes first, then cost: the cheap action reaches a goal worth 0.3, the expensive one the
// goal worth 0.7; among equal values the cheaper way wins.
constexpr const char* kCostTieBreak = R"yaml(
problem: cost-tie-break
types:
  spot: {}
objects:
  spot: [home, near, far]
functions:
  at: spot
robot-actions:
  - action: "walk(to: spot)"
    precondition: "at != to"
    duration: 1
    cost: 1
    effects: ["at := to"]
  - action: "taxi(to: spot)"
    precondition: "at != to"
    duration: 1
    cost: 5
    effects: ["at := to"]
initial-state: {at: home}
goals:
  - {name: near, formula: "at = near", weight: 0.3}
  - {name: far, formula: "at = far", weight: 0.7}
horizon: 10
)yaml";

TEST(Golden, ValueFirstThenCost) {
  auto p = problem_from_yaml(kCostTieBreak);
  ASSERT_TRUE(p);
  Search search(*p, {});
  search.solve();
  expect_verified(search);
  const Policy policy = extract_policy(search);
  EXPECT_NEAR(policy.root().value, 0.7, 1e-12);
  EXPECT_NEAR(policy.root().cost, 1.0, 1e-12);  // walk(far), not taxi(far)
  EXPECT_EQ(action_name(policy.root(), search.space()), "walk(far)");
  ASSERT_EQ(policy.nodes.size(), 2u);
  EXPECT_TRUE(policy.nodes[1].terminal());
}

// With "agendas completed" a success node needs the human's agenda done (30 minutes); the robot's
// only way to pass time is a 10-minute wait costing 1: three waits, cost 3. Without the
// requirement the goal already holds: stop at once, cost 0.
constexpr const char* kAgendaRequirement = R"yaml(
problem: agenda-requirement
functions:
  docked: bool
robot-actions:
  - {action: wait, duration: 10, cost: 1}
human-actions:
  - {action: read, duration: 30}
agendas:
  - {name: only, probability: 1, actions: [read]}
initial-state: {docked: true}
goals:
  - {name: docked, formula: "docked", weight: 1}
)yaml";

TEST(Golden, AgendasCompletedRequirement) {
  auto free = problem_from_yaml(kAgendaRequirement);
  ASSERT_TRUE(free);
  Search s1(*free, {});
  s1.solve();
  expect_verified(s1);
  EXPECT_NEAR(s1.node(s1.root()).value, 1.0, 1e-12);
  EXPECT_NEAR(s1.node(s1.root()).cost, 0.0, 1e-12);
  EXPECT_EQ(s1.node(s1.root()).action, -1);

  auto done = problem_from_yaml(std::string(kAgendaRequirement) + "require-agendas: completed\n");
  ASSERT_TRUE(done);
  Search s2(*done, {});
  s2.solve();
  expect_verified(s2);
  EXPECT_NEAR(s2.node(s2.root()).value, 1.0, 1e-12);
  EXPECT_NEAR(s2.node(s2.root()).cost, 3.0, 1e-12);

  // "not completed": stopping after the agenda has ended is worth 0, so stop before it.
  auto open = problem_from_yaml(std::string(kAgendaRequirement) + "require-agendas: not-completed\n");
  ASSERT_TRUE(open);
  Search s3(*open, {});
  s3.solve();
  expect_verified(s3);
  EXPECT_NEAR(s3.node(s3.root()).value, 1.0, 1e-12);
  EXPECT_EQ(s3.node(s3.root()).action, -1);
}

// The horizon bounds when a robot action may start: two 10-minute cleanings fit when the second
// may start at t=10 < H=15, not when H=10.
constexpr const char* kHorizon = R"yaml(
problem: horizon
types:
  room: {}
objects:
  room: [a, b]
functions:
  dirt(room): int 0..1
robot-actions:
  - action: "clean(r: room)"
    precondition: "dirt(r) > 0"
    duration: 10
    cost: 1
    effects: ["dirt(r) := 0"]
initial-state: {dirt(a): 1, dirt(b): 1}
goals:
  - {name: a, formula: "dirt(a) = 0", weight: 0.5}
  - {name: b, formula: "dirt(b) = 0", weight: 0.5}
)yaml";

TEST(Golden, Horizon) {
  auto wide = problem_from_yaml(std::string(kHorizon) + "horizon: 15\n");
  ASSERT_TRUE(wide);
  Search s1(*wide, {});
  s1.solve();
  expect_verified(s1);
  EXPECT_NEAR(s1.node(s1.root()).value, 1.0, 1e-12);
  EXPECT_NEAR(s1.node(s1.root()).cost, 2.0, 1e-12);

  auto narrow = problem_from_yaml(std::string(kHorizon) + "horizon: 10\n");
  ASSERT_TRUE(narrow);
  Search s2(*narrow, {});
  s2.solve();
  expect_verified(s2);
  EXPECT_NEAR(s2.node(s2.root()).value, 0.5, 1e-12);
  EXPECT_NEAR(s2.node(s2.root()).cost, 1.0, 1e-12);

  // No agenda and no horizon: the horizon defaults to the longest agenda's end, 0 here.
  auto none = problem_from_yaml(kHorizon);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->horizon, 0);
}

// Budgets stop the search with the best policy found so far, which is still a valid policy.
TEST(Golden, BudgetReturnsBestSoFar) {
  auto p = problem_from_yaml(kTwoAgendas);
  ASSERT_TRUE(p);
  Search search(*p, SearchOptions{});
  EXPECT_EQ(search.solve(Termination::nodes(5)), SearchStatus::Budget);
  expect_verified(search);
  const Policy policy = extract_policy(search);
  EXPECT_LE(policy.root().value, 0.46 + 1e-12);
  for (const PolicyNode& n : policy.nodes) {
    EXPECT_TRUE(search.node(n.belief).solved);
    for (const PolicyEdge& e : n.edges) EXPECT_LT(static_cast<std::size_t>(e.target), policy.nodes.size());
  }
  // Memory and time budgets end the same way.
  Termination tiny;
  tiny.max_bytes = 1;
  Search small(*p, SearchOptions{});
  EXPECT_EQ(small.solve(tiny), SearchStatus::Budget);
  expect_verified(small);
  Search quick(*p, SearchOptions{});
  EXPECT_EQ(quick.solve(Termination::seconds(0)), SearchStatus::Budget);
  expect_verified(quick);
}

// The success threshold: stop at the first policy of value >= succ.
TEST(Golden, SuccessThreshold) {
  auto p = problem_from_yaml(kCostTieBreak);
  ASSERT_TRUE(p);
  SearchOptions opt;
  opt.success_threshold = 0.25;
  Search search(*p, opt);
  const SearchStatus st = search.solve();
  EXPECT_TRUE(st == SearchStatus::Threshold || st == SearchStatus::Optimal);
  EXPECT_GE(search.node(search.root()).value, 0.25);
  // A threshold above the optimum: the search falls back to the exact optimum.
  opt.success_threshold = 0.9;
  Search high(*p, opt);
  EXPECT_EQ(high.solve(), SearchStatus::Optimal);
  expect_verified(high);
  EXPECT_NEAR(high.node(high.root()).value, 0.7, 1e-12);
  EXPECT_NEAR(high.node(high.root()).cost, 1.0, 1e-12);
}

}  // namespace
}  // namespace cohabit::planner
