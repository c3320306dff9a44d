// Tests of the reference semantics with uncertain human durations (planner/reference.h,
// docs/planner.md D2), and of the evaluator and the Monte Carlo execution that use it:
//   - initial() branches over the first action's duration points, multiplying P(s)P(A)P(d), and
//     takes an agenda's `first_durations` instead of its first action's own when given;
//   - branches() on a two-action agenda: a first action whose drawn d ends before the robot does
//     completes (outcome, observation at ht + d) and its successor branches over its own points;
//     one that ends later does not; a tie (ht + d == end) completes the human first; outcome and
//     duration probabilities multiply and sum to 1; observations come in completion order;
//   - with one-point durations, d is the fixed duration of the first remaining action and the
//     branches are the hand-computed ones of the fixed model;
//   - sample() draws each combination about as often as branches() says;
//   - the evaluator keys situations by d exactly when durations are uncertain (a situation without
//     d is then reported, not a crash) and ignores d otherwise; Monte Carlo draws d in b0.
// The durations are set on the grounded Problem: the grounder's own reading of them is tested
// elsewhere, and this keeps the reference tests independent of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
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

namespace cohabit::planner {
namespace {

using testing::check_report;
using testing::reported;
using nlohmann::json;

std::int32_t human_index(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.human_actions.size(); ++i)
    if (p.human_actions[i].name == name) return static_cast<std::int32_t>(i);
  throw std::runtime_error("no human action " + name);
}

std::int32_t robot_index(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.robot_actions.size(); ++i)
    if (p.robot_actions[i].name == name) return static_cast<std::int32_t>(i);
  throw std::runtime_error("no robot action " + name);
}

std::size_t agenda_index(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.agendas.size(); ++i)
    if (p.agendas[i].name == name) return i;
  throw std::runtime_error("no agenda " + name);
}

/// Gives human action `name` the distribution `points` (sorted), its duration the largest point.
void set_durations(Problem& p, const std::string& name, DurationDistribution points) {
  Action& a = p.human_actions[static_cast<std::size_t>(human_index(p, name))];
  a.duration = max_duration(points);
  a.durations = std::move(points);
}

/// Two human actions: `ha` (10 minutes; marks a-done and sometimes spills, seen as a-done = true)
/// and `hb` (20 minutes; marks b-done, seen as b-done = true). Agenda A = (ha, hb) with 0.6, B =
/// (hb) with 0.4; `count` is 0 (0.3) or 1 (0.7). The robot can `wait` 12 minutes, `try` for 12
/// (count + 1 with 0.9) or wait `long`, 40 minutes.
std::unique_ptr<Problem> two_actions() {
  fixtures::Builder b("durations");
  b.function("a-done", "bool").function("b-done", "bool").function("spill", "bool").function("count", "int 0..9");
  ActionSpec& ha = b.human("ha", "10");
  fixtures::Builder::outcome(ha, 0.8, {"a-done := true"});
  fixtures::Builder::outcome(ha, 0.2, {"a-done := true", "spill := true"});
  fixtures::Builder::observe(ha, "a-done = true");
  b.human("hb", "20", {"b-done := true"}, {"b-done = true"});
  b.robot("wait", "12", "", "0");
  ActionSpec& attempt = b.robot("try", "12", "", "1");
  fixtures::Builder::outcome(attempt, 0.9, {"count := count + 1"});
  fixtures::Builder::outcome(attempt, 0.1, {});
  b.robot("long", "40", "", "0");
  b.agenda("A", 0.6, {"ha", "hb"});
  b.agenda("B", 0.4, {"hb"});
  b.init("a-done", "false").init("b-done", "false").init("spill", "false");
  b.initial(0.3, {{"count", "0"}});
  b.initial(0.7, {{"count", "1"}});
  b.goal("done", "b-done = true", 1.0);
  b.horizon(100);
  return fixtures::ground_or_throw(b.spec);
}

/// two_actions() with ha lasting 8, 12 or 15 minutes (0.25, 0.25, 0.5) and hb 3, 25 or 30 (0.2,
/// 0.3, 0.5).
std::unique_ptr<Problem> uncertain() {
  auto p = two_actions();
  set_durations(*p, "ha", {{8, 0.25}, {12, 0.25}, {15, 0.5}});
  set_durations(*p, "hb", {{3, 0.2}, {25, 0.3}, {30, 0.5}});
  return p;
}

/// A situation or branch as the tests compare it; probabilities compared within 1e-12 apart.
struct Seen {
  Time rt, ht, d;
  std::vector<std::string> agenda;
  std::string state;
  std::string observations;  ///< observation_text of the branch's sequence ("" for situations)
  double probability;
  [[nodiscard]] auto tie() const { return std::tie(rt, ht, d, agenda, state, observations); }
  friend bool operator<(const Seen& a, const Seen& b) { return a.tie() < b.tie(); }
};

std::ostream& operator<<(std::ostream& os, const Seen& s) {
  os << "{rt=" << s.rt << " ht=" << s.ht << " d=" << s.d << " agenda=[";
  for (const auto& a : s.agenda) os << a << ' ';
  return os << "] " << s.state << " obs=" << s.observations << " p=" << s.probability << "}";
}

Seen seen(const Problem& p, const RefSituation& s, double probability, std::string observations = "") {
  Seen out{s.rt, s.ht, s.d, {}, p.state_to_string(s.state), std::move(observations), probability};
  for (std::int32_t a : s.agenda) out.agenda.push_back(p.human_actions[static_cast<std::size_t>(a)].name);
  return out;
}

std::vector<Seen> sorted(std::vector<Seen> v) {
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<Seen> initial_of(const ReferenceModel& m) {
  std::vector<Seen> out;
  for (const auto& [s, q] : m.initial()) out.push_back(seen(m.problem(), s, q));
  return sorted(out);
}

std::vector<Seen> branches_of(const ReferenceModel& m, const RefSituation& s, const std::string& action) {
  std::vector<Seen> out;
  for (const RefBranch& b : m.branches(s, robot_index(m.problem(), action)))
    out.push_back(seen(m.problem(), b.next, b.probability, observation_text(m.key(b.observations))));
  return sorted(out);
}

void expect_same(const std::vector<Seen>& got, std::vector<Seen> want) {
  want = sorted(std::move(want));
  ASSERT_EQ(got.size(), want.size()) << ::testing::PrintToString(got);
  double total = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].tie(), want[i].tie()) << "got " << got[i] << "\nwant " << want[i];
    EXPECT_NEAR(got[i].probability, want[i].probability, 1e-12) << got[i];
    total += got[i].probability;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

/// The state text of two_actions() (slots in declaration order).
std::string state(bool a, bool b, bool spill, int count) {
  auto t = [](bool v) { return v ? std::string("true") : std::string("false"); };
  return "a-done=" + t(a) + " b-done=" + t(b) + " spill=" + t(spill) + " count=" + std::to_string(count);
}

/// The situation of b0 with count `count`, agenda `agenda` (by its first action) and drawn `d`.
RefSituation initial_situation(const ReferenceModel& m, int count, const std::string& first, Time d) {
  for (const auto& [s, q] : m.initial()) {
    const Problem& p = m.problem();
    if (s.state[3] == count && s.d == d && p.human_actions[static_cast<std::size_t>(s.agenda.front())].name == first)
      return s;
  }
  throw std::runtime_error("no such initial situation");
}

const std::vector<std::string> kAB{"ha", "hb"};
const std::vector<std::string> kB{"hb"};
const std::vector<std::string> kNone{};

TEST(ReferenceDurations, TheStateTextIsWhatTheTestsExpect) {
  const auto p = two_actions();
  EXPECT_EQ(p->state_to_string(p->initial_states[0].values), state(false, false, false, 0));
}

TEST(ReferenceDurations, InitialBranchesOverTheFirstActionsPoints) {
  const auto p = uncertain();
  const ReferenceModel m(*p, false);
  std::vector<Seen> want;
  for (const auto& [count, ps] : {std::pair{0, 0.3}, std::pair{1, 0.7}}) {
    const std::string s = state(false, false, false, count);
    for (const auto& [d, pd] : {std::pair{8, 0.25}, std::pair{12, 0.25}, std::pair{15, 0.5}})
      want.push_back({0, 0, d, kAB, s, "", ps * 0.6 * pd});
    for (const auto& [d, pd] : {std::pair{3, 0.2}, std::pair{25, 0.3}, std::pair{30, 0.5}})
      want.push_back({0, 0, d, kB, s, "", ps * 0.4 * pd});
  }
  expect_same(initial_of(m), want);
}

TEST(ReferenceDurations, InitialTakesTheAgendasFirstDurationsAndStart) {
  auto p = uncertain();
  p->agendas[agenda_index(*p, "A")].first_durations = {{13, 0.4}, {20, 0.6}};
  p->agendas[agenda_index(*p, "B")].start = -5;
  const ReferenceModel m(*p, false);
  std::vector<Seen> want;
  for (const auto& [count, ps] : {std::pair{0, 0.3}, std::pair{1, 0.7}}) {
    const std::string s = state(false, false, false, count);
    // ha's own points (8, 12, 15) are not used for A's first action.
    for (const auto& [d, pd] : {std::pair{13, 0.4}, std::pair{20, 0.6}}) want.push_back({0, 0, d, kAB, s, "", ps * 0.6 * pd});
    for (const auto& [d, pd] : {std::pair{3, 0.2}, std::pair{25, 0.3}, std::pair{30, 0.5}})
      want.push_back({0, -5, d, kB, s, "", ps * 0.4 * pd});
  }
  expect_same(initial_of(m), want);

  // The forecast is the first action's only: once ha completes (at 13), hb draws from its own
  // points. `long` ends at 40: hb ending at 16 or 38 completes, at 43 not.
  const RefSituation s = initial_situation(m, 0, "ha", 13);
  std::vector<Seen> after;
  for (const auto& [spill, po] : {std::pair{false, 0.8}, std::pair{true, 0.2}}) {
    after.push_back({40, 16, 0, kNone, state(true, true, spill, 0), "[a-done = true] [b-done = true] []", po * 0.2});
    after.push_back({40, 38, 0, kNone, state(true, true, spill, 0), "[a-done = true] [b-done = true] []", po * 0.3});
    after.push_back({40, 13, 30, kB, state(true, false, spill, 0), "[a-done = true] []", po * 0.5});
  }
  expect_same(branches_of(m, s, "long"), after);
}

TEST(ReferenceDurations, ADrawnDurationEndingBeforeTheRobotCompletesAndTheNextBranches) {
  const auto p = uncertain();
  const ReferenceModel m(*p, false);
  // ha drawn 8: it ends at 8 (both outcomes), hb starts at 8 and draws 3 (ends at 11 <= 12, so it
  // completes too, seen after ha), 25 or 30 (still under way at 12).
  std::vector<Seen> want;
  for (const auto& [spill, po] : {std::pair{false, 0.8}, std::pair{true, 0.2}}) {
    want.push_back({12, 11, 0, kNone, state(true, true, spill, 0), "[a-done = true] [b-done = true] []", po * 0.2});
    want.push_back({12, 8, 25, kB, state(true, false, spill, 0), "[a-done = true] []", po * 0.3});
    want.push_back({12, 8, 30, kB, state(true, false, spill, 0), "[a-done = true] []", po * 0.5});
  }
  expect_same(branches_of(m, initial_situation(m, 0, "ha", 8), "wait"), want);

  // ha drawn 15 ends after the robot: nothing completes, the situation keeps its d.
  expect_same(branches_of(m, initial_situation(m, 0, "ha", 15), "wait"),
              {{12, 0, 15, kAB, state(false, false, false, 0), "[]", 1.0}});
}

TEST(ReferenceDurations, RobotOutcomesMultiplyWithDurations) {
  const auto p = uncertain();
  const ReferenceModel m(*p, false);
  std::vector<Seen> want;
  for (const auto& [spill, po] : {std::pair{false, 0.8}, std::pair{true, 0.2}})
    for (const auto& [count, pr] : {std::pair{1, 0.9}, std::pair{0, 0.1}}) {
      want.push_back({12, 11, 0, kNone, state(true, true, spill, count), "[a-done = true] [b-done = true] []", po * 0.2 * pr});
      want.push_back({12, 8, 25, kB, state(true, false, spill, count), "[a-done = true] []", po * 0.3 * pr});
      want.push_back({12, 8, 30, kB, state(true, false, spill, count), "[a-done = true] []", po * 0.5 * pr});
    }
  expect_same(branches_of(m, initial_situation(m, 0, "ha", 8), "try"), want);
}

TEST(ReferenceDurations, ATieCompletesTheHumanFirst) {
  const auto p = uncertain();
  const ReferenceModel m(*p, false);
  // ha drawn 12 ends exactly when `wait` does: it completes; hb then ends at 15, 37 or 42.
  std::vector<Seen> want;
  for (const auto& [spill, po] : {std::pair{false, 0.8}, std::pair{true, 0.2}})
    for (const auto& [d, pd] : {std::pair{3, 0.2}, std::pair{25, 0.3}, std::pair{30, 0.5}})
      want.push_back({12, 12, d, kB, state(true, false, spill, 0), "[a-done = true] []", po * pd});
  expect_same(branches_of(m, initial_situation(m, 0, "ha", 12), "wait"), want);

  // A tie of the successor: ha drawn 15, hb drawn 25 ends at 40, when `long` does.
  std::vector<Seen> longer;
  for (const auto& [spill, po] : {std::pair{false, 0.8}, std::pair{true, 0.2}}) {
    longer.push_back({40, 18, 0, kNone, state(true, true, spill, 0), "[a-done = true] [b-done = true] []", po * 0.2});
    longer.push_back({40, 40, 0, kNone, state(true, true, spill, 0), "[a-done = true] [b-done = true] []", po * 0.3});
    longer.push_back({40, 15, 30, kB, state(true, false, spill, 0), "[a-done = true] []", po * 0.5});
  }
  expect_same(branches_of(m, initial_situation(m, 0, "ha", 15), "long"), longer);
}

TEST(ReferenceDurations, FixedDurationsGiveTheFixedModel) {
  const auto p = two_actions();
  ASSERT_FALSE(has_uncertain_durations(p->human_actions, p->agendas));
  const ReferenceModel m(*p, false);
  // d is the first action's duration: 10 for ha, 20 for hb.
  expect_same(initial_of(m), {{0, 0, 10, kAB, state(false, false, false, 0), "", 0.18},
                              {0, 0, 20, kB, state(false, false, false, 0), "", 0.12},
                              {0, 0, 10, kAB, state(false, false, false, 1), "", 0.42},
                              {0, 0, 20, kB, state(false, false, false, 1), "", 0.28}});
  // wait (12): ha ends at 10, hb then runs until 30.
  const RefSituation a = initial_situation(m, 0, "ha", 10);
  expect_same(branches_of(m, a, "wait"), {{12, 10, 20, kB, state(true, false, false, 0), "[a-done = true] []", 0.8},
                                          {12, 10, 20, kB, state(true, false, true, 0), "[a-done = true] []", 0.2}});
  // long (40): both end, at 10 and 30; the finished agenda has d = 0.
  expect_same(branches_of(m, a, "long"),
              {{40, 30, 0, kNone, state(true, true, false, 0), "[a-done = true] [b-done = true] []", 0.8},
               {40, 30, 0, kNone, state(true, true, true, 0), "[a-done = true] [b-done = true] []", 0.2}});
  // hb first (B): still under way at 12.
  expect_same(branches_of(m, initial_situation(m, 1, "hb", 20), "try"),
              {{12, 0, 20, kB, state(false, false, false, 2), "[]", 0.9}, {12, 0, 20, kB, state(false, false, false, 1), "[]", 0.1}});
}

TEST(ReferenceDurations, WithFixedDurationsDIsAlwaysTheFirstRemainingActionsDuration) {
  // Every situation three robot actions deep in the shipped examples.
  for (auto build : {fixtures::vacuum_example, fixtures::vacuum_uncertain, fixtures::moving_table_sticky}) {
    const auto p = fixtures::ground_or_throw(build().spec);
    SCOPED_TRACE(p->name);
    ASSERT_FALSE(has_uncertain_durations(p->human_actions, p->agendas));
    const ReferenceModel m(*p, false);
    auto expected_d = [&](const RefSituation& s) {
      return s.agenda.empty() ? 0 : p->human_actions[static_cast<std::size_t>(s.agenda.front())].duration;
    };
    std::vector<RefSituation> level;
    for (const auto& [s, q] : m.initial()) {
      EXPECT_EQ(s.d, expected_d(s));
      level.push_back(s);
    }
    std::size_t checked = 0;
    for (int depth = 0; depth < 3; ++depth) {
      std::vector<RefSituation> next;
      for (const RefSituation& s : level)
        for (std::size_t a = 0; a < p->robot_actions.size(); ++a) {
          if (!m.applicable(s, static_cast<std::int32_t>(a))) continue;
          double total = 0;
          for (RefBranch& b : m.branches(s, static_cast<std::int32_t>(a))) {
            EXPECT_EQ(b.next.d, expected_d(b.next));
            total += b.probability;
            ++checked;
            if (next.size() < 2000) next.push_back(std::move(b.next));
          }
          EXPECT_NEAR(total, 1.0, 1e-12);
        }
      level = std::move(next);
    }
    EXPECT_GT(checked, 100u);
  }
}

TEST(ReferenceDurations, SampleDrawsDurationsWithTheirProbabilities) {
  const auto p = uncertain();
  const ReferenceModel m(*p, false);
  const RefSituation s = initial_situation(m, 0, "ha", 8);
  const std::int32_t attempt = robot_index(*p, "try");
  std::map<Seen, double> expected;
  for (const RefBranch& b : m.branches(s, attempt))
    expected[seen(*p, b.next, 0.0, observation_text(m.key(b.observations)))] = b.probability;
  ASSERT_EQ(expected.size(), 12u);
  constexpr int kDraws = 40000;
  std::map<Seen, int> count;
  std::map<Time, int> hb_d;  // d drawn for hb, 0 when it completed
  std::mt19937_64 rng(20240601);
  for (int i = 0; i < kDraws; ++i) {
    const RefBranch b = m.sample(s, attempt, rng);
    const Seen k = seen(*p, b.next, 0.0, observation_text(m.key(b.observations)));
    const auto it = expected.find(k);
    ASSERT_NE(it, expected.end()) << "sampled a branch branches() does not have: " << k;
    EXPECT_NEAR(b.probability, it->second, 1e-12) << k;
    ++count[k];
    ++hb_d[b.next.d];
  }
  for (const auto& [k, q] : expected)  // the standard error is at most 0.0025
    EXPECT_NEAR(static_cast<double>(count[k]) / kDraws, q, 0.01) << k;
  EXPECT_NEAR(hb_d[0] / double{kDraws}, 0.2, 0.01);
  EXPECT_NEAR(hb_d[25] / double{kDraws}, 0.3, 0.01);
  EXPECT_NEAR(hb_d[30] / double{kDraws}, 0.5, 0.01);
}

/// The evaluator's problem: ha (observed as a-done = true) then hb (unobserved), the robot waits
/// 12 minutes at cost 1; the goal is b-done.
std::unique_ptr<Problem> evaluator_problem(bool uncertain_durations) {
  fixtures::Builder b("durations-policy");
  b.function("a-done", "bool").function("b-done", "bool");
  b.human("ha", "10", {"a-done := true"}, {"a-done = true"});
  b.human("hb", "20", {"b-done := true"});
  b.robot("wait", "12", "", "1");
  b.agenda("A", 1.0, {"ha", "hb"});
  b.init("a-done", "false").init("b-done", "false");
  b.goal("done", "b-done = true", 1.0);
  auto p = fixtures::ground_or_throw(b.spec);
  if (uncertain_durations) {
    set_durations(*p, "ha", {{8, 0.5}, {15, 0.5}});
    set_durations(*p, "hb", {{3, 0.5}, {30, 0.5}});
  }
  return p;
}

json situation(double p, bool a, bool b, Time ht, std::optional<Time> d, std::vector<std::string> agenda) {
  json s{{"probability", p}, {"rt", 0}, {"ht", ht}, {"state", {{"a-done", a}, {"b-done", b}}}, {"agenda", agenda}};
  if (d) s["d"] = *d;
  return s;
}

json at(json s, Time rt) {
  s["rt"] = rt;
  return s;
}

json edge(json observations, double p, int target) {
  return json{{"observations", std::move(observations)}, {"probability", p}, {"target", target}};
}

const json kSeenA = json::array({json::array({{{"variable", "a-done"}, {"value", "true"}}}), json::array()});

/// The policy `wait, then stop` written by hand for evaluator_problem(true): from ha drawn 8 (0.5),
/// ha ends at 8, seen, and hb drawn 3 ends at 11 (goal) or drawn 30 does not; from ha drawn 15
/// (0.5) nothing ends. Value 0.5 * 0.5 = 0.25, cost 1.
json uncertain_policy() {
  json n0{{"id", 0}, {"action", "wait"}, {"value", 0.25}, {"cost", 1.0}, {"time", 0}};
  n0["belief"] = json::array({situation(0.5, false, false, 0, 8, kAB), situation(0.5, false, false, 0, 15, kAB)});
  n0["edges"] = json::array({edge(kSeenA, 0.5, 1), edge(json::array({json::array()}), 0.5, 2)});
  json n1{{"id", 1}, {"action", "success"}, {"value", 0.5}, {"cost", 0.0}, {"time", 12}, {"edges", json::array()}};
  n1["belief"] = json::array({at(situation(0.5, true, true, 11, 0, kNone), 12), at(situation(0.5, true, false, 8, 30, kB), 12)});
  json n2{{"id", 2}, {"action", "failure"}, {"value", 0.0}, {"cost", 0.0}, {"time", 12}, {"edges", json::array()}};
  n2["belief"] = json::array({at(situation(1.0, false, false, 0, 15, kAB), 12)});
  return json{{"problem", "durations-policy"}, {"status", "optimal"}, {"root", 0}, {"value", 0.25},
              {"cost", 1.0},                   {"expanded", 1},        {"nodes", json::array({n0, n1, n2})}};
}

TEST(ReferenceDurationsEvaluator, APolicyWithDrawnDurationsChecks) {
  const auto p = evaluator_problem(true);
  const PolicyCheck c = check_policy(*p, uncertain_policy(), false);
  EXPECT_TRUE(c.ok) << check_report(c);
  EXPECT_NEAR(c.value, 0.25, kCheckEps);
  EXPECT_NEAR(c.cost, 1.0, kCheckEps);
}

TEST(ReferenceDurationsEvaluator, UncertainDurationsRequireD) {
  const auto p = evaluator_problem(true);
  json policy = uncertain_policy();
  policy["nodes"][1]["belief"][1].erase("d");
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(reported(c, "node 1 (success): 1 situation(s) without the drawn duration \"d\"")) << check_report(c);
  EXPECT_FALSE(reported(c, "malformed")) << check_report(c);
  EXPECT_NEAR(c.value, 0.25, kCheckEps);  // the rest was still checked

  json wrong = uncertain_policy();
  wrong["nodes"][1]["belief"][1]["d"] = 25;
  const PolicyCheck w = check_policy(*p, wrong, false);
  EXPECT_TRUE(reported(w, "node 1 (success): the belief differs from the recomputed one in 2 situation(s)")) << check_report(w);
}

TEST(ReferenceDurationsEvaluator, FixedDurationsIgnoreD) {
  const auto p = evaluator_problem(false);
  // ha ends at 10, seen; hb runs until 30: stopping at 12 is worth 0.
  json n0{{"id", 0}, {"action", "wait"}, {"value", 0.0}, {"cost", 1.0}, {"time", 0}};
  n0["belief"] = json::array({situation(1.0, false, false, 0, std::nullopt, kAB)});
  n0["edges"] = json::array({edge(kSeenA, 1.0, 1)});
  json n1{{"id", 1}, {"action", "failure"}, {"value", 0.0}, {"cost", 0.0}, {"time", 12}, {"edges", json::array()}};
  n1["belief"] = json::array({at(situation(1.0, true, false, 10, std::nullopt, kB), 12)});
  json policy{{"problem", "durations-policy"}, {"root", 0}, {"value", 0.0}, {"cost", 1.0}, {"nodes", json::array({n0, n1})}};
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_TRUE(c.ok) << check_report(c);
  // A `d`, even a wrong one, is not part of a situation there.
  policy["nodes"][0]["belief"][0]["d"] = 999;
  policy["nodes"][1]["belief"][0]["d"] = 999;
  const PolicyCheck e = check_policy(*p, policy, false);
  EXPECT_TRUE(e.ok) << check_report(e);
}

TEST(ReferenceDurationsMonteCarlo, RunsDrawTheFirstAndLaterDurations) {
  // Only ha drawn 8 (b0) and then hb drawn 3 (during `wait`) reach the goal: 0.25. A b0 draw that
  // ignored d, or a run that kept hb at one point, would not average 0.25.
  const auto p = evaluator_problem(true);
  const MonteCarloResult r = simulate_policy(*p, uncertain_policy(), 7, 4000);
  EXPECT_EQ(r.runs, 4000);
  EXPECT_GT(r.value_stderr, 0.0);
  EXPECT_LE(std::fabs(r.mean_value - 0.25), 4 * r.value_stderr) << r.mean_value << " +- " << r.value_stderr;
  EXPECT_NEAR(r.mean_cost, 1.0, 1e-12);
}

}  // namespace
}  // namespace cohabit::planner
