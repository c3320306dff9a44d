// Tests of the reference semantics with uncertain robot durations (planner/reference.h,
// docs/planner.md D3), and of the evaluator and the Monte Carlo execution that use it:
//   - branches() unfolds each point of the robot's duration with its own end: from b0, `wait`
//     {1: 0.5, 3: 0.5} while the human's action ends at minute 2 gives a successor at rt 1 (the
//     human still busy) and one at rt 3 (she has finished); probabilities multiply with the
//     robot's outcomes and the human's duration points; a constraint that fails on the long
//     point's timeline only is a violation; a one-point distribution is the fixed duration, and
//     sample() then draws no more random numbers than it does for a fixed duration;
//   - sample() draws the robot's points about as often as branches() says;
//   - the evaluator groups successors by (observation sequence, end time), the end time of an
//     edge being its target's `time`: a correct hand-built policy checks, edges merged across end
//     times, sent to a node of the wrong time or given twice are reported; with fixed durations
//     the reports are the fixed model's, without end times;
//   - Monte Carlo follows the edge of the drawn end, its mean agreeing with the hand-computed
//     value within 4 standard errors, and a one-point robot distribution gives the very runs of a
//     fixed duration from the same seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/reference.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/problems.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::check_report;
using testing::reported;
using nlohmann::json;
using testing::problem_from_yaml;

/// One human action `ha` (`ha_duration`; h-done := true, seen as h-done = true when `observed`)
/// and robot actions of {1: 0.5, 3: 0.5} minutes: `wait` (cost 1), `try` (n + 1 with 0.9) and
/// `sweep` (swept := true, which the constraint forbids once h-done holds). Goals: h-done (0.5)
/// and `time <= 2` (0.5).
std::unique_ptr<Problem> robot_problem(bool observed, const std::string& ha_duration = "2",
                                       const std::string& robot_duration = "{1: 0.5, 3: 0.5}") {
  const std::string yaml = R"yaml(
problem: robot-durations
functions:
  h-done: bool
  swept: bool
  n: int 0..9
robot-actions:
  - action: wait
    duration: )yaml" + robot_duration + R"yaml(
    cost: 1
  - action: try
    duration: )yaml" + robot_duration + R"yaml(
    outcomes:
      - {probability: 0.9, effects: ["n := n + 1"]}
      - {probability: 0.1, effects: []}
  - action: sweep
    duration: )yaml" + robot_duration + R"yaml(
    effects: ["swept := true"]
human-actions:
  - action: ha
    duration: )yaml" + ha_duration + R"yaml(
    effects: ["h-done := true"]
)yaml" + (observed ? "    observe: [\"h-done = true\"]\n" : "") +
                           R"yaml(
agendas:
  - {name: A, probability: 1, actions: [ha]}
initial-state: {h-done: false, swept: false, n: 0}
constraints:
  - {name: not-swept-after, formula: "not (h-done = true and swept = true)"}
goals:
  - {name: done, formula: "h-done = true", weight: 0.5}
  - {name: soon, formula: "time <= 2", weight: 0.5}
horizon: 10
)yaml";
  auto p = problem_from_yaml(yaml);
  if (!p) throw std::runtime_error("the test problem does not ground");
  return p;
}

std::int32_t robot_index(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.robot_actions.size(); ++i)
    if (p.robot_actions[i].name == name) return static_cast<std::int32_t>(i);
  throw std::runtime_error("no robot action " + name);
}

/// A branch as the tests compare it; probabilities compared within 1e-12.
struct Seen {
  Time rt, ht, d;
  std::size_t agenda;  ///< actions left
  std::string state;
  std::string observations;
  double probability;
  bool violates;
  [[nodiscard]] auto tie() const { return std::tie(rt, ht, d, agenda, state, observations, violates); }
  friend bool operator<(const Seen& a, const Seen& b) { return a.tie() < b.tie(); }
};

void PrintTo(const Seen& s, std::ostream* os) {
  *os << "{rt=" << s.rt << " ht=" << s.ht << " d=" << s.d << " left=" << s.agenda << " " << s.state
      << " obs=" << s.observations << " p=" << s.probability << (s.violates ? " violates" : "") << "}";
}

Seen seen(const ReferenceModel& m, const RefBranch& b) {
  return {b.next.rt, b.next.ht, b.next.d, b.next.agenda.size(), m.problem().state_to_string(b.next.state),
          observation_text(m.key(b.observations)), b.probability, b.violates};
}

std::vector<Seen> branches_of(const ReferenceModel& m, const RefSituation& s, const std::string& action) {
  std::vector<Seen> out;
  for (const RefBranch& b : m.branches(s, robot_index(m.problem(), action))) out.push_back(seen(m, b));
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same(const std::vector<Seen>& got, std::vector<Seen> want) {
  std::sort(want.begin(), want.end());
  ASSERT_EQ(got.size(), want.size()) << ::testing::PrintToString(got);
  double total = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].tie(), want[i].tie()) << ::testing::PrintToString(got[i]) << "\nwant " << ::testing::PrintToString(want[i]);
    EXPECT_NEAR(got[i].probability, want[i].probability, 1e-12) << ::testing::PrintToString(got[i]);
    total += got[i].probability;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

std::string state(bool h_done, bool swept, int n) {
  auto t = [](bool v) { return v ? std::string("true") : std::string("false"); };
  return "h-done=" + t(h_done) + " swept=" + t(swept) + " n=" + std::to_string(n);
}

/// The situation of b0 whose human action was drawn to last `d`.
RefSituation initial_with(const ReferenceModel& m, Time d) {
  for (const auto& [s, q] : m.initial())
    if (s.d == d) return s;
  throw std::runtime_error("no initial situation with d = " + std::to_string(d));
}

TEST(ReferenceRobotDurations, TheProblemIsWhatTheTestsExpect) {
  const auto p = robot_problem(true);
  ASSERT_TRUE(has_uncertain_robot_durations(p->robot_actions));
  EXPECT_FALSE(has_uncertain_durations(p->human_actions, p->agendas));
  const Action& wait = p->robot_actions[static_cast<std::size_t>(robot_index(*p, "wait"))];
  EXPECT_EQ(wait.duration, 3);
  EXPECT_EQ(duration_points(wait), (DurationDistribution{{1, 0.5}, {3, 0.5}}));
  EXPECT_EQ(p->state_to_string(p->initial_states[0].values), state(false, false, 0));
}

TEST(ReferenceRobotDurations, EachPointEndsWhereItEnds) {
  const auto p = robot_problem(true);
  const ReferenceModel m(*p, false);
  // ha ends at 2: after 1 minute she is still at it (nothing seen); after 3 she has finished,
  // seen before the robot's own (empty) observation.
  expect_same(branches_of(m, initial_with(m, 2), "wait"),
              {{1, 0, 2, 1, state(false, false, 0), "[]", 0.5, false},
               {3, 2, 0, 0, state(true, false, 0), "[h-done = true] []", 0.5, false}});
  // Precondition and cost are read where the action starts, whatever its duration.
  EXPECT_TRUE(m.applicable(initial_with(m, 2), robot_index(*p, "wait")));
  EXPECT_EQ(m.cost(initial_with(m, 2), robot_index(*p, "wait")), 1.0);
}

TEST(ReferenceRobotDurations, RobotPointsMultiplyWithOutcomesAndHumanPoints) {
  const auto p = robot_problem(true, "{2: 0.4, 4: 0.6}");
  const ReferenceModel m(*p, false);
  ASSERT_EQ(m.initial().size(), 2u);
  std::vector<Seen> short_human, long_human;
  for (const auto& [n, po] : {std::pair{1, 0.9}, std::pair{0, 0.1}}) {
    short_human.push_back({1, 0, 2, 1, state(false, false, n), "[]", 0.5 * po, false});
    short_human.push_back({3, 2, 0, 0, state(true, false, n), "[h-done = true] []", 0.5 * po, false});
    // Drawn 4, she is still at it at either end: two successors seen alike, ending apart.
    long_human.push_back({1, 0, 4, 1, state(false, false, n), "[]", 0.5 * po, false});
    long_human.push_back({3, 0, 4, 1, state(false, false, n), "[]", 0.5 * po, false});
  }
  expect_same(branches_of(m, initial_with(m, 2), "try"), short_human);
  expect_same(branches_of(m, initial_with(m, 4), "try"), long_human);
}

TEST(ReferenceRobotDurations, AViolationOnTheLongPointOnlyStillViolates) {
  const auto p = robot_problem(true);
  const ReferenceModel m(*p, false);
  // Swept at 1, before she is done: fine. Swept at 3, after she finished at 2: a violation.
  expect_same(branches_of(m, initial_with(m, 2), "sweep"),
              {{1, 0, 2, 1, state(false, true, 0), "[]", 0.5, false},
               {3, 2, 0, 0, state(true, true, 0), "[h-done = true] []", 0.5, true}});
}

TEST(ReferenceRobotDurations, OnePointIsTheFixedDuration) {
  const auto fixed = robot_problem(true, "2", "3");
  auto one = robot_problem(true, "2", "3");
  for (Action& a : one->robot_actions) a.durations = {{3, 1.0}};  // as a grounder that kept it would
  ASSERT_FALSE(has_uncertain_robot_durations(one->robot_actions));
  const ReferenceModel mf(*fixed, false), mo(*one, false);
  for (const std::string action : {"wait", "try", "sweep"}) {
    SCOPED_TRACE(action);
    const std::vector<Seen> want = branches_of(mf, initial_with(mf, 2), action);
    const std::vector<Seen> got = branches_of(mo, initial_with(mo, 2), action);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].tie(), want[i].tie());
      EXPECT_EQ(got[i].probability, want[i].probability);
    }
  }
  // sample() consumes the same random numbers: the generators stay in step.
  std::mt19937_64 rf(11), ro(11);
  for (int i = 0; i < 200; ++i) {
    const RefBranch bf = mf.sample(initial_with(mf, 2), robot_index(*fixed, "try"), rf);
    const RefBranch bo = mo.sample(initial_with(mo, 2), robot_index(*one, "try"), ro);
    EXPECT_EQ(bf.next, bo.next);
    ASSERT_TRUE(rf == ro) << "draw " << i;
  }
}

TEST(ReferenceRobotDurations, SampleDrawsTheRobotsPoints) {
  const auto p = robot_problem(true);
  const ReferenceModel m(*p, false);
  const RefSituation s = initial_with(m, 2);
  const std::int32_t attempt = robot_index(*p, "try");
  std::map<Seen, double> expected;
  for (const RefBranch& b : m.branches(s, attempt)) {
    Seen k = seen(m, b);
    k.probability = 0;
    expected[k] = b.probability;
  }
  ASSERT_EQ(expected.size(), 4u);
  constexpr int kDraws = 40000;
  std::map<Seen, int> count;
  std::mt19937_64 rng(20240602);
  for (int i = 0; i < kDraws; ++i) {
    Seen k = seen(m, m.sample(s, attempt, rng));
    const double q = k.probability;
    k.probability = 0;
    const auto it = expected.find(k);
    ASSERT_NE(it, expected.end()) << "sampled a branch branches() does not have: " << ::testing::PrintToString(k);
    EXPECT_NEAR(q, it->second, 1e-12);
    ++count[k];
  }
  for (const auto& [k, q] : expected)  // the standard error is at most 0.0025
    EXPECT_NEAR(static_cast<double>(count[k]) / kDraws, q, 0.01) << ::testing::PrintToString(k);
}

json situation(double p, Time rt, Time ht, bool h_done, bool agenda_left) {
  return json{{"probability", p},
              {"rt", rt},
              {"ht", ht},
              {"state", {{"h-done", h_done}, {"swept", false}, {"n", 0}}},
              {"agenda", agenda_left ? json::array({"ha"}) : json::array()}};
}

json node(int id, const std::string& action, double value, double cost, Time time, json belief, json edges = json::array()) {
  return json{{"id", id}, {"action", action}, {"value", value}, {"cost", cost},
              {"time", time}, {"belief", std::move(belief)}, {"edges", std::move(edges)}};
}

const json kNothingSeen = json::array({json::array()});

json edge(double p, int target) { return json{{"observations", kNothingSeen}, {"probability", p}, {"target", target}}; }

/// `wait`, and after the short wait `wait` again, for robot_problem(false) (ha unseen, ending at
/// 2; every successor is seen as [] and only its end tells them apart):
///   node 0 (t 0) wait: 1 -> node 1 (t 1, she is still at it), 3 -> node 2 (t 3, done: 0.5);
///   node 1 (t 1) wait: 1 -> node 3 (t 2, done, soon: 1), 3 -> node 4 (t 4, done: 0.5).
/// Node 1 is worth 0.75 (stopping there 0.5, soon only), node 0 0.5 * 0.75 + 0.5 * 0.5 = 0.625;
/// the cost is 1 + 0.5 * 1 = 1.5.
json hand_policy() {
  json nodes = json::array(
      {node(0, "wait", 0.625, 1.5, 0, json::array({situation(1, 0, 0, false, true)}), json::array({edge(0.5, 1), edge(0.5, 2)})),
       node(1, "wait", 0.75, 1.0, 1, json::array({situation(1, 1, 0, false, true)}), json::array({edge(0.5, 3), edge(0.5, 4)})),
       node(2, "success", 0.5, 0.0, 3, json::array({situation(1, 3, 2, true, false)})),
       node(3, "success", 1.0, 0.0, 2, json::array({situation(1, 2, 2, true, false)})),
       node(4, "success", 0.5, 0.0, 4, json::array({situation(1, 4, 2, true, false)}))});
  return json{{"problem", "robot-durations"}, {"root", 0}, {"value", 0.625}, {"cost", 1.5}, {"nodes", nodes}};
}

TEST(ReferenceRobotDurationsEvaluator, AHandBuiltPolicyChecks) {
  const auto p = robot_problem(false);
  const PolicyCheck c = check_policy(*p, hand_policy(), false);
  EXPECT_TRUE(c.ok) << check_report(c);
  EXPECT_NEAR(c.value, 0.625, kCheckEps);
  EXPECT_NEAR(c.cost, 1.5, kCheckEps);
  EXPECT_EQ(c.visits, 5u);
}

TEST(ReferenceRobotDurationsEvaluator, EdgesMergedAcrossEndTimesAreReported) {
  const auto p = robot_problem(false);
  json policy = hand_policy();
  policy["nodes"][0]["edges"] = json::array({edge(1.0, 1)});
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "node 0 (wait): edge [] ending at t=1 has probability 1, recomputed 0.5")) << check_report(c);
  EXPECT_TRUE(reported(c, "node 0 (wait): no edge for the observation sequence [] ending at t=3 (p=0.5)")) << check_report(c);
}

TEST(ReferenceRobotDurationsEvaluator, AnEdgeToANodeOfTheWrongTimeIsReported) {
  const auto p = robot_problem(false);
  json policy = hand_policy();
  policy["nodes"][1]["time"] = 2;  // the short wait ends at 1
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "node 0 (wait): no edge for the observation sequence [] ending at t=1 (p=0.5)")) << check_report(c);
  EXPECT_TRUE(reported(c, "node 0 (wait): edge [] ending at t=2 is not a possible observation sequence and end time")) << check_report(c);

  // The two targets' times swapped: each edge now stands for the other end.
  json swapped = hand_policy();
  swapped["nodes"][1]["time"] = 3;
  swapped["nodes"][2]["time"] = 1;
  const PolicyCheck s = check_policy(*p, swapped, false);
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(reported(s, "the belief differs from the recomputed one")) << check_report(s);
}

TEST(ReferenceRobotDurationsEvaluator, TwoEdgesWithTheSameSequenceAndEndAreReported) {
  const auto p = robot_problem(false);
  json policy = hand_policy();
  policy["nodes"][0]["edges"].push_back(edge(0.5, 2));
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "node 0 (wait): two edges for [] ending at t=3")) << check_report(c);
}

TEST(ReferenceRobotDurationsEvaluator, AnActionViolatingOnOnePointOnlyIsReported) {
  const auto p = robot_problem(false);
  json policy = hand_policy();
  policy["nodes"][0]["action"] = "sweep";
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "node 0 (sweep): violates an interaction constraint")) << check_report(c);
}

TEST(ReferenceRobotDurationsEvaluator, FixedDurationsReportAsBefore) {
  // `wait` of 1 minute: one successor at t 1, she still at it; the edge given twice.
  const auto p = robot_problem(false, "2", "1");
  ASSERT_FALSE(has_uncertain_robot_durations(p->robot_actions));
  json nodes = json::array({node(0, "wait", 0.5, 1.0, 0, json::array({situation(1, 0, 0, false, true)}),
                                 json::array({edge(1.0, 1), edge(1.0, 1)})),
                            node(1, "success", 0.5, 0.0, 1, json::array({situation(1, 1, 0, false, true)}))});
  const json policy{{"problem", "robot-durations"}, {"root", 0}, {"value", 0.5}, {"cost", 1.0}, {"nodes", nodes}};
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.problems, std::vector<std::string>{"node 0 (wait): two edges for []"}) << check_report(c);
}

/// `mean` agrees with `expected` within 4 standard errors, the error above 0.
void expect_agrees(double mean, double se, double expected, const char* what) {
  EXPECT_GT(se, 0.0) << what;
  EXPECT_LE(std::fabs(mean - expected), 4 * se) << what << ": mean " << mean << " +- " << se << ", expected " << expected;
}

TEST(ReferenceRobotDurationsMonteCarlo, RunsFollowTheEdgeOfTheDrawnEnd) {
  // A run scores 1 only when both waits are short (0.25), else 0.5: 0.625; it costs 2 when the
  // first is short, else 1: 1.5. A run that ignored the end would find two edges alike and follow
  // one of them whatever the truth, and its situation would not be the node's.
  const auto p = robot_problem(false);
  const MonteCarloResult r = simulate_policy(*p, hand_policy(), 20240603, 4000);
  EXPECT_EQ(r.runs, 4000);
  expect_agrees(r.mean_value, r.value_stderr, 0.625, "value");
  expect_agrees(r.mean_cost, r.cost_stderr, 1.5, "cost");
}

TEST(ReferenceRobotDurationsMonteCarlo, NoEdgeForTheDrawnEndIsAnError) {
  const auto p = robot_problem(false);
  json policy = hand_policy();
  policy["nodes"][1]["time"] = 2;
  try {
    (void)simulate_policy(*p, policy, 5, 200);  // a short first wait is drawn in about half the runs
    FAIL() << "ran a policy with no edge for the short wait";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node 0 (wait): no edge matches the observations [] ending at t=1"), std::string::npos)
        << e.what();
  }
}

TEST(ReferenceRobotDurationsMonteCarlo, PlannerPoliciesCheckAndAgree) {
  // The search's own policies (planner/space.cpp unfolds robot points too): worth 0.625 on the
  // unseen problem, as hand_policy() (`try` costs nothing, so the planner may take it instead of
  // `wait`); every one passes the evaluator and Monte Carlo agrees with it.
  struct Case {
    bool observed;
    const char* ha;
  };
  for (const Case& k : {Case{false, "2"}, Case{true, "2"}, Case{true, "{2: 0.4, 4: 0.6}"}, Case{false, "{2: 0.4, 4: 0.6}"}}) {
    SCOPED_TRACE(std::string(k.observed ? "seen, ha " : "unseen, ha ") + k.ha);
    const auto p = robot_problem(k.observed, k.ha);
    const fixtures::Planned planned = fixtures::plan(*p, false);
    if (!k.observed && std::string(k.ha) == "2") {
      EXPECT_NEAR(planned.value, 0.625, 1e-12);
      // The root has two edges seen alike, [], apart in their targets' times only.
      const json& root = planned.policy.at("nodes").at(0);
      ASSERT_EQ(root.at("edges").size(), 2u);
      EXPECT_EQ(root.at("edges")[0].at("observations"), root.at("edges")[1].at("observations"));
    }
    const PolicyCheck c = check_policy(*p, planned.policy, false);
    EXPECT_TRUE(c.ok) << check_report(c);
    EXPECT_NEAR(c.value, planned.value, kCheckEps);
    EXPECT_NEAR(c.cost, planned.cost, kCheckEps);
    const MonteCarloResult r = simulate_policy(*p, planned.policy, 20240604, 4000);
    for (const auto& [mean, se, expected, what] : {std::tuple{r.mean_value, r.value_stderr, planned.value, "value"},
                                                   std::tuple{r.mean_cost, r.cost_stderr, planned.cost, "cost"}}) {
      if (se == 0.0) {
        EXPECT_NEAR(mean, expected, 1e-9) << what;
      } else {
        EXPECT_LE(std::fabs(mean - expected), 4 * se) << what << ": " << mean << " +- " << se << ", expected " << expected;
      }
    }
  }
}

TEST(ReferenceRobotDurationsMonteCarlo, OnePointGivesTheRunsOfAFixedDuration) {
  // vacuum_slippery: probabilistic robot outcomes, so runs consume random numbers as they go.
  const auto fixed = fixtures::ground_or_throw(fixtures::vacuum_slippery().spec);
  auto one = fixtures::ground_or_throw(fixtures::vacuum_slippery().spec);
  for (Action& a : one->robot_actions) a.durations = {{a.duration, 1.0}};
  const fixtures::Planned planned = fixtures::plan(*fixed, false);
  const MonteCarloResult a = simulate_policy(*fixed, planned.policy, 7, 1000);
  const MonteCarloResult b = simulate_policy(*one, planned.policy, 7, 1000);
  EXPECT_GT(a.value_stderr + a.cost_stderr, 0.0);
  EXPECT_EQ(a.mean_value, b.mean_value);
  EXPECT_EQ(a.value_stderr, b.value_stderr);
  EXPECT_EQ(a.mean_cost, b.mean_cost);
  EXPECT_EQ(a.cost_stderr, b.cost_stderr);
}

}  // namespace
}  // namespace cohabit::planner
