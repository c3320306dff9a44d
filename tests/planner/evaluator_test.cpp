// Tests of the independent policy checker (planner/evaluator.h): every policy the planner produces
// for the shipped examples and their variants passes it, with and without search control, when
// optimal, stopped by a budget or satisfied by a success threshold, and it
// catches policies tampered with: a wrong value, cost or probability, a missing or extra edge, a
// wrong belief, an action whose precondition fails, one that violates the interaction constraint,
// one that search control prunes, a terminal node with edges, an unreachable node, bad JSON; and
// that it walks a policy as deep as a long horizon makes it without recursion.
#include "planner/evaluator.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/problems.h"
#include "tests/planner/spec_builder.h"

namespace cohabit::planner {
namespace {

using testing::check_report;
using testing::reported;
using nlohmann::json;

using fixtures::Planned;
using fixtures::plan;

json& node(json& policy, int id) {
  for (json& n : policy["nodes"])
    if (n["id"] == id) return n;
  throw std::runtime_error("no node " + std::to_string(id));
}

/// The first node with more than one edge.
json& branching(json& policy) {
  for (json& n : policy["nodes"])
    if (n["edges"].size() > 1) return n;
  throw std::runtime_error("no branching node");
}

struct Example {
  const char* name;
  fixtures::Builder (*build)();
};
void PrintTo(const Example& e, std::ostream* os) { *os << e.name; }

class ExampleTest : public ::testing::TestWithParam<Example> {};

TEST_P(ExampleTest, EveryPolicyPassesTheCheck) {
  const auto p = fixtures::ground_or_throw(GetParam().build().spec);
  for (const bool control : {false, true}) {
    SCOPED_TRACE(control ? "with search control" : "without search control");
    SearchOptions o;
    o.use_control = control;
    Search s(*p, o);
    s.solve();
    const Policy policy = extract_policy(s);
    const PolicyCheck c = check_policy(policy, s);
    EXPECT_TRUE(c.ok) << check_report(c);
    EXPECT_NEAR(c.value, policy.root().value, kCheckEps);
    EXPECT_NEAR(c.cost, policy.root().cost, kCheckEps);
    EXPECT_GT(c.visits, 0u);
    // The JSON route gives the same verdict.
    const PolicyCheck j = check_policy(*p, json::parse(policy_json(policy, s)), control);
    EXPECT_TRUE(j.ok) << check_report(j);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ExampleTest,
                         ::testing::Values(Example{"vacuum", fixtures::vacuum_example},
                                           Example{"vacuum_slippery", fixtures::vacuum_slippery},
                                           Example{"vacuum_uncertain", fixtures::vacuum_uncertain},
                                           Example{"moving_table", fixtures::moving_table_example},
                                           Example{"moving_table_sticky", fixtures::moving_table_sticky}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_P(ExampleTest, StoppedAndThresholdPoliciesPassTheCheck) {
  // A search cut short (budget) or satisfied early (threshold) still writes a consistent policy.
  const auto p = fixtures::ground_or_throw(GetParam().build().spec);
  for (const std::uint64_t budget : {1u, 5u, 40u, 300u}) {
    Search s(*p, SearchOptions{});
    EXPECT_EQ(s.solve(Termination::nodes(budget)), SearchStatus::Budget) << budget;
    const PolicyCheck c = check_policy(extract_policy(s), s);
    EXPECT_TRUE(c.ok) << "budget " << budget << "\n" << check_report(c);
  }
  for (const double threshold : {0.3, 0.7, 0.95}) {
    SearchOptions o;
    o.success_threshold = threshold;
    Search s(*p, o);
    s.solve();
    const PolicyCheck c = check_policy(extract_policy(s), s);
    EXPECT_TRUE(c.ok) << "threshold " << threshold << "\n" << check_report(c);
  }
}

TEST(EvaluatorTest, ShippedExamplesHaveTheirDocumentedValues) {
  const auto vacuum = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  const Planned v = plan(*vacuum, false);
  EXPECT_NEAR(v.value, 1.0, 1e-12);
  EXPECT_NEAR(v.cost, 11.0, 1e-12);
  const auto table = fixtures::ground_or_throw(fixtures::moving_table_example().spec);
  const Planned t = plan(*table, false);
  EXPECT_NEAR(t.value, 1.0, 1e-12);
  EXPECT_NEAR(t.cost, 11.5, 1e-12);
  EXPECT_TRUE(check_policy(*table, t.policy, false).ok);
}

class TamperTest : public ::testing::Test {
 protected:
  void SetUp() override {
    problem = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
    policy = plan(*problem, false).policy;
    ASSERT_TRUE(check_policy(*problem, policy, false).ok);
  }
  PolicyCheck check(bool control = false) const { return check_policy(*problem, policy, control); }
  std::unique_ptr<Problem> problem;
  json policy;
};

TEST_F(TamperTest, WrongNodeValue) {
  node(policy, 2)["value"] = 0.9;
  const PolicyCheck c = check();
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "node 2 (robot-move(dock)): value 0.9, recomputed 1")) << check_report(c);
  EXPECT_NEAR(c.value, 1.0, kCheckEps);  // recomputed from the problem, not from the JSON
}

TEST_F(TamperTest, WrongCostAndPolicyValue) {
  node(policy, 0)["cost"] = 10.0;
  policy["value"] = 0.5;
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "cost 10, recomputed 11")) << check_report(c);
  EXPECT_TRUE(reported(c, "the policy's value/cost 0.5/11 are not its root's")) << check_report(c);
}

TEST_F(TamperTest, MissingEdge) {
  json& n = branching(policy);
  n["edges"].erase(1);
  const PolicyCheck c = check();
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "no edge for the observation sequence [human-in = bedroom] [] (p=0.4)")) << check_report(c);
  EXPECT_TRUE(reported(c, "is not reachable from the root")) << check_report(c);
  EXPECT_NEAR(c.value, 0.6, kCheckEps);
}

TEST_F(TamperTest, ExtraAndDuplicateEdges) {
  json& n = branching(policy);
  json extra = n["edges"][0];
  extra["observations"][0][0]["value"] = "kitchen";
  n["edges"].push_back(extra);
  n["edges"].push_back(n["edges"][1]);
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "edge [human-in = kitchen] [] is not a possible observation sequence")) << check_report(c);
  EXPECT_TRUE(reported(c, "two edges for [human-in = bedroom] []")) << check_report(c);
}

TEST_F(TamperTest, WrongEdgeProbability) {
  json& n = branching(policy);
  n["edges"][0]["probability"] = 0.5;
  const PolicyCheck c = check();
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "edge [human-in = livingroom] [] has probability 0.5, recomputed 0.6")) << check_report(c);
}

TEST_F(TamperTest, WrongBelief) {
  node(policy, 1)["belief"][0]["state"]["dirt(bedroom)"] = 0;
  node(policy, 2)["belief"][0]["probability"] = 0.75;
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "node 1 (robot-clean(livingroom)): the belief differs")) << check_report(c);
  EXPECT_TRUE(reported(c, "node 2 (robot-move(dock)): the belief differs")) << check_report(c);
}

TEST_F(TamperTest, ActionWhosePreconditionFails) {
  // At the root the robot is at the dock: it cannot clean the bedroom.
  node(policy, 0)["action"] = "robot-clean(bedroom)";
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "node 0 (robot-clean(bedroom)): the precondition fails")) << check_report(c);
}

TEST_F(TamperTest, ActionThatViolatesTheConstraint) {
  // The human has breakfast in the kitchen: the robot may not go there.
  node(policy, 0)["action"] = "robot-move(kitchen)";
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "node 0 (robot-move(kitchen)): violates an interaction constraint")) << check_report(c);
}

TEST_F(TamperTest, ActionThatSearchControlPrunes) {
  // In the dirty living room, waiting leaves the dirt as it is with the human elsewhere.
  node(policy, 1)["action"] = "robot-wait";
  EXPECT_TRUE(reported(check(true), "node 1 (robot-wait): pruned by search control")) << check_report(check(true));
  EXPECT_FALSE(reported(check(false), "pruned by search control"));
}

TEST_F(TamperTest, UnknownActionAndTerminalWithEdges) {
  node(policy, 1)["action"] = "robot-fly";
  json& last = policy["nodes"].back();
  ASSERT_TRUE(last["edges"].empty());
  last["edges"].push_back(node(policy, 0)["edges"][0]);
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "'robot-fly' is not a robot action")) << check_report(c);
}

TEST_F(TamperTest, TerminalNodeWithEdges) {
  for (json& n : policy["nodes"])
    if (n["action"] == "success") n["edges"].push_back(node(policy, 1)["edges"][0]);
  EXPECT_TRUE(reported(check(), "a terminal node has 1 edge(s)")) << check_report(check());
}

TEST_F(TamperTest, StoppingEarlyIsCaughtAsAWrongValue) {
  // Marking an acting node `success` changes its value to the stop value (0: agendas unfinished).
  node(policy, 2)["action"] = "success";
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "marked success with value 0")) << check_report(c);
  EXPECT_TRUE(reported(c, "a terminal node has 1 edge(s)")) << check_report(c);
}

TEST_F(TamperTest, MalformedJson) {
  node(policy, 3).erase("edges");
  const PolicyCheck c = check();
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "malformed policy JSON")) << check_report(c);
  EXPECT_FALSE(check_policy(*problem, json::object(), false).ok);
}

TEST_F(TamperTest, WrongProblemOrTime) {
  policy["problem"] = "other";
  node(policy, 1)["time"] = 3;
  const PolicyCheck c = check();
  EXPECT_TRUE(reported(c, "the policy is for problem 'other'")) << check_report(c);
  EXPECT_TRUE(reported(c, "node 1 (robot-clean(livingroom)): time 3, but the robot's time is 2")) << check_report(c);
}

TEST(EvaluatorDepth, APolicyTwentyThousandActionsDeepChecks) {
  // A counter the robot ticks up one minute at a time: the only policy that reaches the goal is
  // 20 000 ticks long. The checker walked it with three frames per node and overflowed the stack.
  constexpr int kTicks = 20000;
  test::SpecBuilder b;
  b.function("count", "int 0..20000");
  test::SpecBuilder::effects(b.robot_action("tick", "1"), {"count := count + 1"});
  b.goal("done", "count = 20000", 1.0);
  b.spec.horizon = test::N(kTicks, 7, 10);
  const auto p = test::ground_ok(b);
  ASSERT_TRUE(p);
  Search s(*p, SearchOptions{});
  s.solve();
  const Policy policy = extract_policy(s);
  ASSERT_EQ(policy.nodes.size(), static_cast<std::size_t>(kTicks) + 1);
  const PolicyCheck c = check_policy(policy, s);
  EXPECT_TRUE(c.ok) << check_report(c);
  EXPECT_NEAR(c.value, 1.0, kCheckEps);
  EXPECT_NEAR(c.cost, 0.0, kCheckEps);
  EXPECT_EQ(c.visits, static_cast<std::size_t>(kTicks) + 1);
}

}  // namespace
}  // namespace cohabit::planner
