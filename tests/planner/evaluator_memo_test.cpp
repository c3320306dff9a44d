// The evaluator's memo on policies with uncertain robot durations (docs/planner.md D3): the same
// belief reached along different orders of robot durations (a wait of 1 then 2 minutes, or 2
// then 1) has probabilities that differ in their last bits. Keyed on the exact doubles, the
// memo missed and the check re-walked every path of the policy: on this 31-node policy a
// million visits and a minute. Now a belief is recognised within 1e-12.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "planner/evaluator.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

constexpr const char* kNapWithUncertainWaits = R"(problem: nap-with-uncertain-waits
functions:
  awake: bool
robot-actions:
  - {action: wait, duration: {1: 0.45454545454545453, 2: 0.18181818181818182, 4: 0.36363636363636365}, cost: 0}
human-actions:
  - {action: nap, duration: {2: 0.29411764705882354, 5: 0.29411764705882354, 7: 0.4117647058823529}, effects: ["awake := true"]}
  - {action: idle, duration: {1: 0.1111111111111111, 6: 0.7777777777777778, 10: 0.1111111111111111}}
agendas:
  - {name: A, probability: 1, actions: [nap, idle, idle]}
initial-state: {awake: false}
goals:
  - {name: awake, formula: awake, weight: 1}
require-agendas: completed
)";

TEST(EvaluatorMemo, BeliefsReachedInDifferentOrdersOfRobotDurationsAreVisitedOnce) {
  const auto p = testing::problem_from_yaml(kNapWithUncertainWaits);
  ASSERT_TRUE(p);
  Search search(*p, {});
  ASSERT_EQ(search.solve(), SearchStatus::Optimal);
  const Policy policy = extract_policy(search);
  EXPECT_NEAR(policy.root().value, 1.0, 1e-12);
  const PolicyCheck check = check_policy(policy, search);
  std::string all;
  for (const std::string& s : check.problems) all += s + "\n";
  EXPECT_TRUE(check.ok) << all;
  EXPECT_NEAR(check.value, 1.0, 1e-12);
  // Each (node, belief) once: about one visit per node, not one per path.
  EXPECT_LE(check.visits, 4 * policy.nodes.size()) << policy.nodes.size() << " nodes";
}

}  // namespace
}  // namespace cohabit::planner
