// Tests of the reference semantics with several humans (planner/reference.h, docs/planner.md D5),
// and of the evaluator and the Monte Carlo execution that use it. Every expectation is computed
// by hand from the docs (the comments show the arithmetic):
//   - initial() is the product of the initial states, of each human's agendas and of each first
//     action's duration points, the first human's varying slowest; `joint-agendas` replace the
//     product; three humans multiply out too;
//   - branches(): the humans complete in the order of their actions' ends, interleaved (one human
//     may complete twice before the other once); two humans ending at the same minute complete in
//     declaration order (not name or agenda order); a human ending when the robot's action does
//     completes before the robot's outcome (which then reads what the human did); three humans
//     and the robot all at one minute; observations come in completion order, unobserved actions
//     leaving none; a constraint broken only in an intermediate state of the merged timeline
//     (each human's own moves would not break it) is a violation; both humans' durations drawn,
//     the successors' duration points branching per human;
//   - may_stop(): `completed` needs every human's agenda finished, `not-completed` none;
//   - sample() draws each branch about as often as branches() says;
//   - declaring one human gives the implicit human's situations;
//   - the evaluator checks a hand-built two-human policy (the `humans` list of each situation)
//     and reports a missing list, an entry without `d`, humans out of order, observations out of
//     completion order and a stop before every agenda is finished; Monte Carlo runs the policy
//     (mean within 4 standard errors of the hand-computed value) and refuses the edge with the
//     observations out of order;
//   - policies the real search plans (two humans with independent agendas, with joint agendas,
//     three humans; uncertain human and robot durations, a constraint against each human) pass the
//     evaluator, and Monte Carlo's means are within 4 standard errors of their values and costs.
//
// The problems are written in YAML, with `human:` on agendas and `joint-agendas` (the grounding of
// D5); durations are set on the grounded Problem, as in reference_durations_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/reference.h"
#include "planner/search.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::check_report;
using testing::reported;
using nlohmann::json;
using testing::problem_from_yaml;

// --- Problems ------------------------------------------------------------------------------------

struct AgendaLine {
  std::string name;
  std::string human;
  double probability = 1.0;  ///< ignored with joint agendas
  std::vector<std::string> actions;
};

struct JointLine {
  std::string name;
  double probability = 1.0;
  std::vector<std::pair<std::string, std::string>> agendas;  ///< (human, agenda name)
};

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

/// A YAML flow list, each item quoted (an action's arguments have commas).
std::string list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", \"" : "\"") + items[i] + "\"";
  return out + "]";
}

ObjectId object_id(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.objects.size(); ++i)
    if (p.objects[i] == name) return static_cast<ObjectId>(i);
  throw std::runtime_error("no object " + name);
}

/// Grounds `body` (everything but the agendas) with `agendas` (`human:` naming each one's owner)
/// and `joint` (`joint-agendas`; the agendas then carry no probability), checking that the
/// problem's humans are `humans` (the objects of type human, in declaration order).
std::unique_ptr<Problem> with_agendas(const std::string& body, const std::vector<std::string>& humans,
                                      const std::vector<AgendaLine>& agendas, const std::vector<JointLine>& joint = {}) {
  std::string yaml = body + "agendas:\n";
  for (const AgendaLine& a : agendas) {
    yaml += "  - {name: \"" + a.name + "\", human: " + a.human;
    if (joint.empty()) yaml += ", probability: " + number(a.probability);
    yaml += ", actions: " + list(a.actions) + "}\n";
  }
  if (!joint.empty()) {
    yaml += "joint-agendas:\n";
    for (const JointLine& j : joint) {
      yaml += "  - {name: " + j.name + ", probability: " + number(j.probability) + ", agendas: {";
      for (std::size_t i = 0; i < j.agendas.size(); ++i)
        yaml += (i ? ", " : "") + j.agendas[i].first + ": \"" + j.agendas[i].second + "\"";
      yaml += "}}\n";
    }
  }
  auto p = problem_from_yaml(yaml);
  if (!p) throw std::runtime_error("the test problem does not ground");
  if (p->humans.size() != humans.size()) throw std::runtime_error("the grounder found other humans");
  for (std::size_t h = 0; h < humans.size(); ++h)
    if (p->humans[h] != object_id(*p, humans[h])) throw std::runtime_error("the humans are in another order");
  return p;
}

/// The home of every test: rooms hall, den and attic; each human `h` is somewhere (`where(h)`,
/// everyone in the hall at first) and may have done their work (`done(h)`); `last` is who
/// completed an action last (`nobody` at first) and `saw` what the robot's `check` read of it.
///
/// Human actions (all set `last := h`): go 4 minutes, stroll 6, amble 10 (each `where(h) := to`,
/// seen as where(h) = to), work 6 (done(h) := true, seen as done(h) = true) and nap 6 (unseen).
/// Robot actions: wait 10 (cost 1), check 10 (cost 2, saw := last), short 3 and pause 5 (cost 1).
/// Goals: done(bob) (0.5; done(alice) without bob) and where(alice) = den (0.5). `extra` is appended (constraints,
/// require-agendas, initial-states).
std::string home(const std::vector<std::string>& humans, const std::string& extra = "") {
  std::string yaml = R"yaml(
problem: humans
types:
  human: {}
  who: {includes: [human]}
  room: {}
objects:
  human: )yaml" + list(humans) +
                     R"yaml(
  who: [nobody]
  room: [hall, den, attic]
functions:
  where(human): room
  done(human): bool
  last: who
  saw: who
robot-actions:
  - {action: wait, duration: 10, cost: 1}
  - {action: check, duration: 10, cost: 2, effects: ["saw := last"]}
  - {action: short, duration: 3, cost: 1}
  - {action: pause, duration: 5, cost: 1}
human-actions:
  - action: "go(h: human, to: room)"
    duration: 4
    effects: ["where(h) := to", "last := h"]
    observe: ["where(h) = to"]
  - action: "stroll(h: human, to: room)"
    duration: 6
    effects: ["where(h) := to", "last := h"]
    observe: ["where(h) = to"]
  - action: "amble(h: human, to: room)"
    duration: 10
    effects: ["where(h) := to", "last := h"]
    observe: ["where(h) = to"]
  - action: "work(h: human)"
    duration: 6
    effects: ["done(h) := true", "last := h"]
    observe: ["done(h) = true"]
  - action: "nap(h: human)"
    duration: 6
    effects: ["last := h"]
initial-state:
  last: nobody
  saw: nobody
)yaml";
  for (const std::string& h : humans) yaml += "  where(" + h + "): hall\n  done(" + h + "): false\n";
  // bob's work, or alice's when there is no bob.
  const std::string worker = std::find(humans.begin(), humans.end(), "bob") != humans.end() ? "bob" : "alice";
  yaml += "goals:\n  - {name: work-done, formula: \"done(" + worker + ") = true\", weight: 0.5}\n";
  yaml += R"yaml(  - {name: alice-in-den, formula: "where(alice) = den", weight: 0.5}
horizon: 40
)yaml";
  return yaml + extra;
}

const std::vector<std::string> kAliceBob{"alice", "bob"};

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

/// Gives human action `name` the distribution `points` (sorted), its duration the largest point.
void set_durations(Problem& p, const std::string& name, DurationDistribution points) {
  Action& a = p.human_actions[static_cast<std::size_t>(human_index(p, name))];
  a.duration = max_duration(points);
  a.durations = std::move(points);
}

// --- What the tests compare ----------------------------------------------------------------------

/// One human's part of a situation: ht, d and the remaining actions' names.
struct Part {
  Time ht, d;
  std::vector<std::string> agenda;
  [[nodiscard]] auto tie() const { return std::tie(ht, d, agenda); }
  friend bool operator==(const Part& a, const Part& b) { return a.tie() == b.tie(); }
  friend bool operator<(const Part& a, const Part& b) { return a.tie() < b.tie(); }
};

void PrintTo(const Part& h, std::ostream* os) {
  *os << "(ht=" << h.ht << " d=" << h.d << " [";
  for (const auto& a : h.agenda) *os << a << ' ';
  *os << "])";
}

/// A situation or branch; probabilities compared within 1e-12.
struct Seen {
  Time rt;
  std::vector<Part> humans;
  std::string state;
  std::string observations;  ///< observation_text of a branch's sequence ("" for situations)
  double probability;
  bool violates = false;
  [[nodiscard]] auto tie() const { return std::tie(rt, humans, state, observations, violates); }
  friend bool operator<(const Seen& a, const Seen& b) { return a.tie() < b.tie(); }
};

void PrintTo(const Seen& s, std::ostream* os) {
  *os << "{rt=" << s.rt;
  for (const Part& h : s.humans) {
    *os << " (ht=" << h.ht << " d=" << h.d << " [";
    for (const auto& a : h.agenda) *os << a << ' ';
    *os << "])";
  }
  *os << " " << s.state << " obs=" << s.observations << " p=" << s.probability << (s.violates ? " violates" : "") << "}";
}

Seen seen(const Problem& p, const RefSituation& s, double probability, std::string observations = "", bool violates = false) {
  Seen out{s.rt, {}, p.state_to_string(s.state), std::move(observations), probability, violates};
  for (std::size_t h = 0; h < s.human_count(); ++h) {
    Part part{s.ht_of(h), s.d_of(h), {}};
    for (std::int32_t a : s.agenda_of(h)) part.agenda.push_back(p.human_actions[static_cast<std::size_t>(a)].name);
    out.humans.push_back(std::move(part));
  }
  return out;
}

std::vector<Seen> initial_of(const ReferenceModel& m) {
  std::vector<Seen> out;
  for (const auto& [s, q] : m.initial()) out.push_back(seen(m.problem(), s, q));
  return out;  // in initial()'s order
}

std::vector<Seen> branches_of(const ReferenceModel& m, const RefSituation& s, const std::string& action) {
  std::vector<Seen> out;
  for (const RefBranch& b : m.branches(s, robot_index(m.problem(), action)))
    out.push_back(seen(m.problem(), b.next, b.probability, observation_text(m.key(b.observations)), b.violates));
  std::sort(out.begin(), out.end());
  return out;
}

/// `got` is `want` (in order when `ordered`, else as sets), probabilities summing to 1.
void expect_same(std::vector<Seen> got, std::vector<Seen> want, bool ordered = false) {
  if (!ordered) {
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
  }
  ASSERT_EQ(got.size(), want.size()) << ::testing::PrintToString(got);
  double total = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].tie(), want[i].tie()) << "at " << i << "\n got  " << ::testing::PrintToString(got[i]) << "\n want "
                                           << ::testing::PrintToString(want[i]);
    EXPECT_NEAR(got[i].probability, want[i].probability, 1e-12) << ::testing::PrintToString(got[i]);
    total += got[i].probability;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

/// The state text with the initial state's values changed as `changes` says (variable, value).
std::string state(const Problem& p, const std::vector<std::pair<std::string, std::string>>& changes,
                  std::size_t initial = 0) {
  std::vector<Value> v = p.initial_states.at(initial).values;
  for (const auto& [name, value] : changes) {
    std::size_t slot = 0;
    while (slot < p.slots.size() && p.slots[slot].name != name) ++slot;
    if (slot == p.slots.size()) throw std::runtime_error("no variable " + name);
    const Range& r = p.functions[p.slots[slot].function].range;
    if (r.kind == Range::Kind::Bool) v[slot] = value == "true" ? 1 : 0;
    else if (r.kind == Range::Kind::Object) v[slot] = object_id(p, value);
    else v[slot] = std::stoi(value);
  }
  return p.state_to_string(v);
}

/// The one situation of b0 (fails when there are several).
RefSituation only_initial(const ReferenceModel& m) {
  const auto b0 = m.initial();
  if (b0.size() != 1) throw std::runtime_error("b0 has " + std::to_string(b0.size()) + " situations");
  return b0.front().first;
}

/// The situation of b0 whose humans drew `ds` (in declaration order).
RefSituation initial_with(const ReferenceModel& m, const std::vector<Time>& ds) {
  for (const auto& [s, q] : m.initial()) {
    bool same = s.human_count() == ds.size();
    for (std::size_t h = 0; same && h < ds.size(); ++h) same = s.d_of(h) == ds[h];
    if (same) return s;
  }
  throw std::runtime_error("no such initial situation");
}

using Names = std::vector<std::string>;
const Names kNone{};

// --- The initial belief --------------------------------------------------------------------------

/// alice: A1 (0.6) = work(alice) lasting 3 or 7 minutes (0.5 each), A2 (0.4) = go(alice,den), 4
/// minutes; bob: B1 (0.7) = go(bob,den), 2 (0.2) or 5 (0.8) minutes, B2 (0.3) = work(bob), 6.
/// Two initial states: saw = alice (0.25) or nobody (0.75).
std::unique_ptr<Problem> four_agendas(const std::vector<JointLine>& joint = {}) {
  const std::string states = R"yaml(initial-states:
  - {probability: 0.25, state: {saw: alice}}
  - {probability: 0.75, state: {}}
)yaml";
  auto p = with_agendas(home(kAliceBob, states), kAliceBob,
                        {{"A1", "alice", 0.6, {"work(alice)"}},
                         {"A2", "alice", 0.4, {"go(alice,den)"}},
                         {"B1", "bob", 0.7, {"go(bob,den)"}},
                         {"B2", "bob", 0.3, {"work(bob)"}}},
                        joint);
  set_durations(*p, "work(alice)", {{3, 0.5}, {7, 0.5}});
  set_durations(*p, "go(bob,den)", {{2, 0.2}, {5, 0.8}});
  return p;
}

TEST(ReferenceHumans, InitialIsTheProductOfStatesAgendasAndFirstDurations) {
  const auto p = four_agendas();
  ASSERT_EQ(p->human_count(), 2u);
  const ReferenceModel m(*p, false);
  const Names wa{"work(alice)"}, ga{"go(alice,den)"}, gb{"go(bob,den)"}, wb{"work(bob)"};
  std::vector<Seen> want;
  // Per state, the agendas with alice's varying slowest, then per combination alice's point
  // slowest: (A1,B1) 4 points, (A1,B2) 2, (A2,B1) 2, (A2,B2) 1.
  for (const auto& [i, ps] : {std::pair<std::size_t, double>{0, 0.25}, std::pair<std::size_t, double>{1, 0.75}}) {
    const std::string s = state(*p, {}, i);
    for (const Time da : {3, 7})
      for (const auto& [db, pb] : {std::pair{2, 0.2}, std::pair{5, 0.8}})
        want.push_back({0, {{0, da, wa}, {0, db, gb}}, s, "", ps * 0.6 * 0.7 * 0.5 * pb});
    for (const Time da : {3, 7}) want.push_back({0, {{0, da, wa}, {0, 6, wb}}, s, "", ps * 0.6 * 0.3 * 0.5});
    for (const auto& [db, pb] : {std::pair{2, 0.2}, std::pair{5, 0.8}})
      want.push_back({0, {{0, 4, ga}, {0, db, gb}}, s, "", ps * 0.4 * 0.7 * pb});
    want.push_back({0, {{0, 4, ga}, {0, 6, wb}}, s, "", ps * 0.4 * 0.3});
  }
  expect_same(initial_of(m), want, true);
}

TEST(ReferenceHumans, JointAgendasReplaceTheProduct) {
  // together (0.25): A1 with B2; apart (0.75): A2 with B1. (A1, B1) and (A2, B2) never happen.
  const auto p = four_agendas({{"together", 0.25, {{"alice", "A1"}, {"bob", "B2"}}},
                               {"apart", 0.75, {{"alice", "A2"}, {"bob", "B1"}}}});
  ASSERT_EQ(p->joint_agendas.size(), 2u);
  const ReferenceModel m(*p, false);
  const Names wa{"work(alice)"}, ga{"go(alice,den)"}, gb{"go(bob,den)"}, wb{"work(bob)"};
  std::vector<Seen> want;
  for (const auto& [i, ps] : {std::pair<std::size_t, double>{0, 0.25}, std::pair<std::size_t, double>{1, 0.75}}) {
    const std::string s = state(*p, {}, i);
    for (const Time da : {3, 7}) want.push_back({0, {{0, da, wa}, {0, 6, wb}}, s, "", ps * 0.25 * 0.5});
    for (const auto& [db, pb] : {std::pair{2, 0.2}, std::pair{5, 0.8}})
      want.push_back({0, {{0, 4, ga}, {0, db, gb}}, s, "", ps * 0.75 * pb});
  }
  expect_same(initial_of(m), want, true);
}

TEST(ReferenceHumans, ThreeHumansMultiplyOut) {
  // alice: A (0.5) = go(alice,den) 4 or A' (0.5) = stroll(alice,den) 6; bob: B = work(bob) of 3 or 9
  // minutes (0.5 each); carol: C (0.1) = nap(carol) of 1, 2 or 4 minutes (0.25, 0.25, 0.5) or
  // C' (0.9) = nothing (d = 0).
  const Names three{"alice", "bob", "carol"};
  auto p = with_agendas(home(three), three,
                        {{"A", "alice", 0.5, {"go(alice,den)"}},
                         {"A'", "alice", 0.5, {"stroll(alice,den)"}},
                         {"B", "bob", 1.0, {"work(bob)"}},
                         {"C", "carol", 0.1, {"nap(carol)"}},
                         {"C'", "carol", 0.9, {}}});
  set_durations(*p, "work(bob)", {{3, 0.5}, {9, 0.5}});
  set_durations(*p, "nap(carol)", {{1, 0.25}, {2, 0.25}, {4, 0.5}});
  ASSERT_EQ(p->human_count(), 3u);
  const ReferenceModel m(*p, false);
  const std::string s = state(*p, {});
  std::vector<Seen> want;
  // The agenda combinations (A,B,C), (A,B,C'), (A',B,C), (A',B,C'), each with its points, the
  // first human's slowest.
  for (const auto& [da, first] : {std::pair<Time, std::string>{4, "go(alice,den)"}, {6, "stroll(alice,den)"}}) {
    for (const Time db : {3, 9})
      for (const auto& [dc, pc] : {std::pair{1, 0.25}, std::pair{2, 0.25}, std::pair{4, 0.5}})
        want.push_back({0, {{0, da, {first}}, {0, db, {"work(bob)"}}, {0, dc, {"nap(carol)"}}}, s, "", 0.5 * 0.5 * 0.1 * pc});
    for (const Time db : {3, 9})
      want.push_back({0, {{0, da, {first}}, {0, db, {"work(bob)"}}, {0, 0, kNone}}, s, "", 0.5 * 0.5 * 0.9});
  }
  expect_same(initial_of(m), want, true);
}

TEST(ReferenceHumans, OneDeclaredHumanIsTheImplicitOne) {
  // The same problem with and without `humans` set: the same situations, branch for branch.
  const Names one{"alice"};
  const auto build = [&] {
    auto p = with_agendas(home(one), one,
                          {{"A", "alice", 0.5, {"go(alice,den)", "stroll(alice,attic)"}},
                           {"A'", "alice", 0.5, {"work(alice)", "go(alice,den)"}}});
    set_durations(*p, "go(alice,den)", {{3, 0.5}, {7, 0.5}});
    return p;
  };
  auto declared = build(), implicit = build();
  ASSERT_EQ(declared->humans.size(), 1u);
  implicit->humans.clear();
  const ReferenceModel md(*declared, false), mi(*implicit, false);
  const auto bd = md.initial(), bi = mi.initial();
  ASSERT_EQ(bd.size(), bi.size());
  ASSERT_EQ(bd.size(), 3u);  // A with d = 3 or 7, A' with 6
  for (std::size_t i = 0; i < bd.size(); ++i) {
    EXPECT_EQ(bd[i].first, bi[i].first);
    EXPECT_EQ(bd[i].second, bi[i].second);
    EXPECT_TRUE(bd[i].first.others.empty());
    for (const char* a : {"wait", "check", "short", "pause"}) {
      const auto x = md.branches(bd[i].first, robot_index(*declared, a));
      const auto y = mi.branches(bi[i].first, robot_index(*implicit, a));
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t k = 0; k < x.size(); ++k) {
        EXPECT_EQ(x[k].next, y[k].next);
        EXPECT_EQ(x[k].probability, y[k].probability);
        EXPECT_EQ(x[k].observations, y[k].observations);
      }
    }
  }
}

// --- Completion order ----------------------------------------------------------------------------

TEST(ReferenceHumans, HumansCompleteInTheOrderOfTheirEnds) {
  // alice: stroll(alice,den) (6), then go(alice,attic) (4), ending at 6 and 10; bob: go(bob,den)
  // (4), then nap(bob) (6), ending at 4 and 10.
  auto p = with_agendas(home(kAliceBob), kAliceBob,
                        {{"A", "alice", 1.0, {"stroll(alice,den)", "go(alice,attic)"}},
                         {"B", "bob", 1.0, {"go(bob,den)", "nap(bob)"}}});
  const ReferenceModel m(*p, false);
  const RefSituation s0 = only_initial(m);
  const Names alice{"stroll(alice,den)", "go(alice,attic)"}, bob{"go(bob,den)", "nap(bob)"};
  ASSERT_EQ(seen(*p, s0, 1).humans, (std::vector<Part>{{0, 6, alice}, {0, 4, bob}}));

  // short (3): nobody completes.
  expect_same(branches_of(m, s0, "short"), {{3, {{0, 6, alice}, {0, 4, bob}}, state(*p, {}), "[]", 1.0}});
  // pause (5): bob at 4 only; his nap (6) then runs until 10.
  expect_same(branches_of(m, s0, "pause"),
              {{5, {{0, 6, alice}, {4, 6, {"nap(bob)"}}}, state(*p, {{"where(bob)", "den"}, {"last", "bob"}}),
                "[where(bob) = den] []", 1.0}});
  // check (10): bob at 4, alice at 6, then at 10 alice's go and bob's nap tie: alice (declared
  // first) completes first, then bob's nap (unobserved: no empty observation), then the robot's
  // check reads last = bob.
  expect_same(branches_of(m, s0, "check"),
              {{10,
                {{10, 0, kNone}, {10, 0, kNone}},
                state(*p, {{"where(alice)", "attic"}, {"where(bob)", "den"}, {"last", "bob"}, {"saw", "bob"}}),
                "[where(bob) = den] [where(alice) = den] [where(alice) = attic] []",
                1.0}});
}

TEST(ReferenceHumans, OneHumanMayCompleteTwiceBeforeTheOther) {
  // alice: go(alice,den), go(alice,attic) (ending at 4 and 8); bob: amble(bob,den) (10).
  auto p = with_agendas(home(kAliceBob), kAliceBob,
                        {{"A", "alice", 1.0, {"go(alice,den)", "go(alice,attic)"}}, {"B", "bob", 1.0, {"amble(bob,den)"}}});
  const ReferenceModel m(*p, false);
  expect_same(branches_of(m, only_initial(m), "check"),
              {{10,
                {{8, 0, kNone}, {10, 0, kNone}},
                state(*p, {{"where(alice)", "attic"}, {"where(bob)", "den"}, {"last", "bob"}, {"saw", "bob"}}),
                "[where(alice) = den] [where(alice) = attic] [where(bob) = den] []",
                1.0}});
}

TEST(ReferenceHumans, ATieBetweenHumansGoesToTheFirstDeclared) {
  // Both go (4 minutes): alice to the den, bob to the attic; pause ends at 5.
  const std::vector<AgendaLine> agendas{{"B", "bob", 1.0, {"go(bob,attic)"}}, {"A", "alice", 1.0, {"go(alice,den)"}}};
  {
    // alice declared first (bob's agenda first in the file does not matter): alice, then bob.
    auto p = with_agendas(home(kAliceBob), kAliceBob, agendas);
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), "pause"),
                {{5,
                  {{4, 0, kNone}, {4, 0, kNone}},
                  state(*p, {{"where(alice)", "den"}, {"where(bob)", "attic"}, {"last", "bob"}}),
                  "[where(alice) = den] [where(bob) = attic] []",
                  1.0}});
  }
  {
    // bob declared first: bob, then alice (last = alice). The humans are listed bob first.
    const Names bob_alice{"bob", "alice"};
    auto p = with_agendas(home(bob_alice), bob_alice, agendas);
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), "pause"),
                {{5,
                  {{4, 0, kNone}, {4, 0, kNone}},
                  state(*p, {{"where(alice)", "den"}, {"where(bob)", "attic"}, {"last", "alice"}}),
                  "[where(bob) = attic] [where(alice) = den] []",
                  1.0}});
  }
}

TEST(ReferenceHumans, AHumanEndingWithTheRobotCompletesBeforeIt) {
  // alice: amble(alice,den) ends at 10, with check; bob: stroll(bob,den), stroll(bob,attic), ending
  // at 6 and 12. check reads last = alice: her completion came before the robot's outcome. bob's
  // second stroll is under way at 10.
  auto p = with_agendas(home(kAliceBob), kAliceBob,
                        {{"A", "alice", 1.0, {"amble(alice,den)"}}, {"B", "bob", 1.0, {"stroll(bob,den)", "stroll(bob,attic)"}}});
  const ReferenceModel m(*p, false);
  expect_same(branches_of(m, only_initial(m), "check"),
              {{10,
                {{10, 0, kNone}, {6, 6, {"stroll(bob,attic)"}}},
                state(*p, {{"where(alice)", "den"}, {"where(bob)", "den"}, {"last", "alice"}, {"saw", "alice"}}),
                "[where(bob) = den] [where(alice) = den] []",
                1.0}});
}

TEST(ReferenceHumans, ThreeHumansAndTheRobotAtOneMinute) {
  // Everyone's action ends at 10 (amble for alice and carol, stroll then go for bob), and so does
  // check: alice, bob, carol in declaration order, then the robot (saw = carol).
  const Names three{"alice", "bob", "carol"};
  auto p = with_agendas(home(three), three,
                        {{"C", "carol", 1.0, {"amble(carol,attic)"}},
                         {"B", "bob", 1.0, {"stroll(bob,attic)", "go(bob,den)"}},
                         {"A", "alice", 1.0, {"amble(alice,den)"}}});
  const ReferenceModel m(*p, false);
  expect_same(branches_of(m, only_initial(m), "check"),
              {{10,
                {{10, 0, kNone}, {10, 0, kNone}, {10, 0, kNone}},
                state(*p, {{"where(alice)", "den"}, {"where(bob)", "den"}, {"where(carol)", "attic"}, {"last", "carol"},
                           {"saw", "carol"}}),
                "[where(bob) = attic] [where(alice) = den] [where(bob) = den] [where(carol) = attic] []",
                1.0}});
}

// --- Constraints and stopping --------------------------------------------------------------------

TEST(ReferenceHumans, AConstraintBrokenOnlyOnTheMergedTimelineIsAViolation) {
  // Never both in the den. alice goes to the den (at 4) and back to the hall (at 8); bob strolls to
  // the den, arriving at 6: from 6 to 8 both are there, though neither's own moves (the other in
  // the hall) nor the state at 10 break the constraint.
  const std::string never = R"yaml(constraints:
  - {name: not-both-in-the-den, formula: "not (where(alice) = den and where(bob) = den)"}
)yaml";
  const AgendaLine alice{"A", "alice", 1.0, {"go(alice,den)", "go(alice,hall)"}};
  auto p = with_agendas(home(kAliceBob, never), kAliceBob, {alice, {"B", "bob", 1.0, {"stroll(bob,den)"}}});
  const ReferenceModel m(*p, false);
  const std::string end = state(*p, {{"where(bob)", "den"}, {"last", "alice"}});
  Seen broken{10, {{8, 0, kNone}, {6, 0, kNone}}, end, "[where(alice) = den] [where(bob) = den] [where(alice) = hall] []", 1.0,
              true};
  expect_same(branches_of(m, only_initial(m), "wait"), {broken});
  // pause (5): alice alone in the den.
  expect_same(branches_of(m, only_initial(m), "pause"),
              {{5, {{4, 4, {"go(alice,hall)"}}, {0, 6, {"stroll(bob,den)"}}}, state(*p, {{"where(alice)", "den"}, {"last", "alice"}}),
                "[where(alice) = den] []", 1.0}});

  // bob ambling instead (arriving at 10, after alice left at 8): no violation.
  auto q = with_agendas(home(kAliceBob, never), kAliceBob, {alice, {"B", "bob", 1.0, {"amble(bob,den)"}}});
  const ReferenceModel mq(*q, false);
  expect_same(branches_of(mq, only_initial(mq), "wait"),
              {{10, {{8, 0, kNone}, {10, 0, kNone}}, state(*q, {{"where(bob)", "den"}, {"last", "bob"}}),
                "[where(alice) = den] [where(alice) = hall] [where(bob) = den] []", 1.0}});
}

TEST(ReferenceHumans, StoppingNeedsEveryAgendaOrNone) {
  // alice: go(alice,den) ends at 4; bob: stroll(bob,den) at 6. After pause (5) only alice has
  // finished; after wait (10) both have.
  for (const auto& [requirement, want] : {std::pair<std::string, std::vector<bool>>{"completed", {false, false, true}},
                                          {"not-completed", {true, false, false}},
                                          {"any", {true, true, true}}}) {
    SCOPED_TRACE(requirement);
    auto p = with_agendas(home(kAliceBob, "require-agendas: " + requirement + "\n"), kAliceBob,
                          {{"A", "alice", 1.0, {"go(alice,den)"}}, {"B", "bob", 1.0, {"stroll(bob,den)"}}});
    const ReferenceModel m(*p, false);
    const RefSituation s0 = only_initial(m);
    const auto after = [&](const std::string& action) {
      const auto b = m.branches(s0, robot_index(*p, action));
      if (b.size() != 1) throw std::runtime_error("expected one branch");
      return b.front().next;
    };
    const RefSituation half = after("pause"), both = after("wait");
    ASSERT_TRUE(half.agenda_of(0).empty());
    ASSERT_FALSE(half.agenda_of(1).empty());
    ASSERT_TRUE(both.agenda_of(0).empty() && both.agenda_of(1).empty());
    EXPECT_EQ(m.may_stop(s0), want[0]);
    EXPECT_EQ(m.may_stop(half), want[1]);
    EXPECT_EQ(m.may_stop(both), want[2]);
  }
}

// --- Uncertain durations of both humans ----------------------------------------------------------

/// alice: go(alice,den) of 3 or 7 minutes (0.5 each), then go(alice,attic) (4); bob: go(bob,den)
/// of 2 (0.2) or 5 (0.8) minutes, then nap(bob) of 1 or 6 (0.5 each).
std::unique_ptr<Problem> both_uncertain() {
  auto p = with_agendas(home(kAliceBob), kAliceBob,
                        {{"A", "alice", 1.0, {"go(alice,den)", "go(alice,attic)"}}, {"B", "bob", 1.0, {"go(bob,den)", "nap(bob)"}}});
  set_durations(*p, "go(alice,den)", {{3, 0.5}, {7, 0.5}});
  set_durations(*p, "go(bob,den)", {{2, 0.2}, {5, 0.8}});
  set_durations(*p, "nap(bob)", {{1, 0.5}, {6, 0.5}});
  return p;
}

TEST(ReferenceHumans, BothHumansDurationsAreDrawn) {
  const auto p = both_uncertain();
  const ReferenceModel m(*p, false);
  const Names alice{"go(alice,den)", "go(alice,attic)"}, bob{"go(bob,den)", "nap(bob)"};
  const Names attic{"go(alice,attic)"}, nap{"nap(bob)"};
  expect_same(initial_of(m),
              {{0, {{0, 3, alice}, {0, 2, bob}}, state(*p, {}), "", 0.5 * 0.2},
               {0, {{0, 3, alice}, {0, 5, bob}}, state(*p, {}), "", 0.5 * 0.8},
               {0, {{0, 7, alice}, {0, 2, bob}}, state(*p, {}), "", 0.5 * 0.2},
               {0, {{0, 7, alice}, {0, 5, bob}}, state(*p, {}), "", 0.5 * 0.8}},
              true);
  const std::string den_den = "[where(bob) = den] [where(alice) = den] []";

  // alice 3, bob 5: alice at 3 (attic then ends at 7), bob at 5; his nap drawn 1 ends at 6, before
  // alice's 7; drawn 6 it ends at 11, after the robot.
  expect_same(branches_of(m, initial_with(m, {3, 5}), "wait"),
              {{10, {{7, 0, kNone}, {6, 0, kNone}}, state(*p, {{"where(alice)", "attic"}, {"where(bob)", "den"}, {"last", "alice"}}),
                "[where(alice) = den] [where(bob) = den] [where(alice) = attic] []", 0.5},
               {10, {{7, 0, kNone}, {5, 6, nap}}, state(*p, {{"where(alice)", "attic"}, {"where(bob)", "den"}, {"last", "alice"}}),
                "[where(alice) = den] [where(bob) = den] [where(alice) = attic] []", 0.5}});

  // alice 7, bob 2: bob at 2; nap drawn 1 ends at 3 (before alice's 7), drawn 6 at 8 (after it);
  // alice's attic walk (7 + 4 = 11) is under way at 10 either way.
  expect_same(branches_of(m, initial_with(m, {7, 2}), "wait"),
              {{10, {{7, 4, attic}, {3, 0, kNone}}, state(*p, {{"where(alice)", "den"}, {"where(bob)", "den"}, {"last", "alice"}}),
                den_den, 0.5},
               {10, {{7, 4, attic}, {8, 0, kNone}}, state(*p, {{"where(alice)", "den"}, {"where(bob)", "den"}, {"last", "bob"}}),
                den_den, 0.5}});

  // alice 3, bob 2: bob at 2; nap drawn 1 ends at 3, tying with alice's arrival: alice (declared
  // first) completes first, then bob's nap, then alice at 7 (last = alice); drawn 6: alice at 3
  // and 7, bob's nap at 8 (last = bob).
  const std::string all = "[where(bob) = den] [where(alice) = den] [where(alice) = attic] []";
  expect_same(branches_of(m, initial_with(m, {3, 2}), "wait"),
              {{10, {{7, 0, kNone}, {3, 0, kNone}}, state(*p, {{"where(alice)", "attic"}, {"where(bob)", "den"}, {"last", "alice"}}),
                all, 0.5},
               {10, {{7, 0, kNone}, {8, 0, kNone}}, state(*p, {{"where(alice)", "attic"}, {"where(bob)", "den"}, {"last", "bob"}}),
                all, 0.5}});

  // The same tie with the robot's end as well: short (3) from (alice 3, bob 2). Nap drawn 1: bob
  // at 2, then alice's arrival and bob's nap both at 3, alice first (last = bob), both before the
  // robot; drawn 6: the nap runs until 8 (last = alice).
  expect_same(branches_of(m, initial_with(m, {3, 2}), "short"),
              {{3, {{3, 4, attic}, {3, 0, kNone}}, state(*p, {{"where(alice)", "den"}, {"where(bob)", "den"}, {"last", "bob"}}),
                den_den, 0.5},
               {3, {{3, 4, attic}, {2, 6, nap}}, state(*p, {{"where(alice)", "den"}, {"where(bob)", "den"}, {"last", "alice"}}),
                den_den, 0.5}});
}

TEST(ReferenceHumans, SampleDrawsBothHumansDurations) {
  const auto p = both_uncertain();
  const ReferenceModel m(*p, false);
  const std::int32_t wait = robot_index(*p, "wait");
  constexpr int kDraws = 20000;
  std::mt19937_64 rng(20250101);
  for (const auto& [s, q] : m.initial()) {
    std::map<Seen, double> expected;
    for (const RefBranch& b : m.branches(s, wait))
      expected[seen(*p, b.next, 0.0, observation_text(m.key(b.observations)))] = b.probability;
    ASSERT_EQ(expected.size(), 2u);
    std::map<Seen, int> count;
    for (int i = 0; i < kDraws; ++i) {
      const RefBranch b = m.sample(s, wait, rng);
      const Seen k = seen(*p, b.next, 0.0, observation_text(m.key(b.observations)));
      const auto it = expected.find(k);
      ASSERT_NE(it, expected.end()) << "sampled a branch branches() does not have: " << ::testing::PrintToString(k);
      EXPECT_NEAR(b.probability, it->second, 1e-12);
      ++count[k];
    }
    for (const auto& [k, want] : expected)  // the standard error is about 0.0035
      EXPECT_NEAR(static_cast<double>(count[k]) / kDraws, want, 0.02) << ::testing::PrintToString(k);
  }
}

// --- The evaluator and Monte Carlo ---------------------------------------------------------------

/// alice goes to the den (A1, 0.5) or the attic (A2, 0.5), 4 minutes; bob works, 6 or 12 minutes
/// (0.5 each), seen when done. Every agenda must be completed; goals: bob's work done (0.5) and
/// alice in the den (0.5).
std::unique_ptr<Problem> policy_problem() {
  auto p = with_agendas(home(kAliceBob, "require-agendas: completed\n"), kAliceBob,
                        {{"A1", "alice", 0.5, {"go(alice,den)"}},
                         {"A2", "alice", 0.5, {"go(alice,attic)"}},
                         {"B", "bob", 1.0, {"work(bob)"}}});
  set_durations(*p, "work(bob)", {{6, 0.5}, {12, 0.5}});
  return p;
}

/// A situation of policy_problem() as policy JSON writes it: alice in `room` (hall, den, attic),
/// bob's work `done`, `last`, and the humans' (ht, d, agenda).
json situation(double p, Time rt, const std::string& room, bool done, const std::string& last, const Part& alice,
               const Part& bob) {
  json state{{"where(alice)", room}, {"where(bob)", "hall"}, {"done(alice)", false},
             {"done(bob)", done},    {"last", last},         {"saw", "nobody"}};
  auto human = [](const std::string& name, const Part& h) {
    return json{{"name", name}, {"ht", h.ht}, {"d", h.d}, {"agenda", h.agenda}};
  };
  return json{{"probability", p}, {"state", state}, {"rt", rt}, {"humans", json::array({human("alice", alice), human("bob", bob)})}};
}

json node(int id, const std::string& action, double value, double cost, Time time, json belief, json edges = json::array()) {
  return json{{"id", id},     {"action", action}, {"value", value}, {"cost", cost},
              {"time", time}, {"belief", belief}, {"edges", edges}};
}

json edge(json observations, double p, int target) {
  return json{{"observations", std::move(observations)}, {"probability", p}, {"target", target}};
}

json literal(const std::string& variable, const std::string& value) {
  return json::array({json{{"variable", variable}, {"value", value}}});
}

/// The policy `wait; if bob is not seen done, wait again` written by hand for policy_problem().
/// b0: (A1 or A2) x (bob's work 6 or 12), 0.25 each. After the first wait (t = 10): alice arrived
/// at 4, seen; bob done at 6 seen after her (node 1: A1, node 3: A2) or still at it (2, 4). Nodes 2
/// and 4 wait again: bob done at 12 (5, 6). Values: den 1, attic 0.5 (bob done everywhere at the
/// end); value 0.25 * (1 + 1 + 0.5 + 0.5) = 0.75; cost 1 + 0.25 + 0.25 = 1.5.
json two_human_policy() {
  const Names gd{"go(alice,den)"}, ga{"go(alice,attic)"}, wb{"work(bob)"};
  const Part bob6{0, 6, wb}, bob12{0, 12, wb};
  json b0 = json::array({situation(0.25, 0, "hall", false, "nobody", {0, 4, gd}, bob6),
                         situation(0.25, 0, "hall", false, "nobody", {0, 4, gd}, bob12),
                         situation(0.25, 0, "hall", false, "nobody", {0, 4, ga}, bob6),
                         situation(0.25, 0, "hall", false, "nobody", {0, 4, ga}, bob12)});
  const json den = literal("where(alice)", "den"), attic = literal("where(alice)", "attic"), done = literal("done(bob)", "true");
  const json none = json::array();
  json n0 = node(0, "wait", 0.75, 1.5, 0, b0,
                 json::array({edge(json::array({den, done, none}), 0.25, 1), edge(json::array({den, none}), 0.25, 2),
                              edge(json::array({attic, done, none}), 0.25, 3), edge(json::array({attic, none}), 0.25, 4)}));
  json n1 = node(1, "success", 1.0, 0.0, 10, json::array({situation(1.0, 10, "den", true, "bob", {4, 0, kNone}, {6, 0, kNone})}));
  json n2 = node(2, "wait", 1.0, 1.0, 10, json::array({situation(1.0, 10, "den", false, "alice", {4, 0, kNone}, bob12)}),
                 json::array({edge(json::array({done, none}), 1.0, 5)}));
  json n3 = node(3, "success", 0.5, 0.0, 10, json::array({situation(1.0, 10, "attic", true, "bob", {4, 0, kNone}, {6, 0, kNone})}));
  json n4 = node(4, "wait", 0.5, 1.0, 10, json::array({situation(1.0, 10, "attic", false, "alice", {4, 0, kNone}, bob12)}),
                 json::array({edge(json::array({done, none}), 1.0, 6)}));
  json n5 = node(5, "success", 1.0, 0.0, 20, json::array({situation(1.0, 20, "den", true, "bob", {4, 0, kNone}, {12, 0, kNone})}));
  json n6 = node(6, "success", 0.5, 0.0, 20, json::array({situation(1.0, 20, "attic", true, "bob", {4, 0, kNone}, {12, 0, kNone})}));
  return json{{"problem", "humans"}, {"status", "optimal"}, {"root", 0}, {"value", 0.75}, {"cost", 1.5},
              {"expanded", 5},       {"nodes", json::array({n0, n1, n2, n3, n4, n5, n6})}};
}

TEST(ReferenceHumansEvaluator, AHandBuiltTwoHumanPolicyChecks) {
  const auto p = policy_problem();
  const PolicyCheck c = check_policy(*p, two_human_policy(), false);
  EXPECT_TRUE(c.ok) << check_report(c);
  EXPECT_NEAR(c.value, 0.75, kCheckEps);
  EXPECT_NEAR(c.cost, 1.5, kCheckEps);
  EXPECT_EQ(c.visits, 7u);
}

TEST(ReferenceHumansEvaluator, TheHumansListIsRequiredAndChecked) {
  const auto p = policy_problem();
  {
    // The one-human fields instead of the list.
    json policy = two_human_policy();
    json& s = policy["nodes"][1]["belief"][0];
    s.erase("humans");
    s["ht"] = 6;
    s["agenda"] = json::array();
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (success): 1 situation(s) without the list \"humans\"")) << check_report(c);
    EXPECT_FALSE(reported(c, "malformed")) << check_report(c);
    EXPECT_NEAR(c.value, 0.75, kCheckEps);  // the rest was still checked
  }
  {
    // An entry without its d, even with fixed durations.
    json policy = two_human_policy();
    policy["nodes"][1]["belief"][0]["humans"][0].erase("d");
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (success): 1 human(s) in \"humans\" without the drawn duration \"d\"")) << check_report(c);
  }
  {
    // The humans out of declaration order.
    json policy = two_human_policy();
    json& humans = policy["nodes"][2]["belief"][0]["humans"];
    std::swap(humans[0], humans[1]);
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 2 (wait): the belief differs from the recomputed one in 2 situation(s)")) << check_report(c);
  }
  {
    // A wrong ht of the second human.
    json policy = two_human_policy();
    policy["nodes"][5]["belief"][0]["humans"][1]["ht"] = 13;
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 5 (success): the belief differs from the recomputed one in 2 situation(s)")) << check_report(c);
  }
}

TEST(ReferenceHumansEvaluator, ObservationsOutOfCompletionOrderAreNoEdge) {
  // alice arrives at 4, bob's work is done at 6: the sequence is [den] [done] [], not [done] [den] [].
  const auto p = policy_problem();
  json policy = two_human_policy();
  json& obs = policy["nodes"][0]["edges"][0]["observations"];
  std::swap(obs[0], obs[1]);
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_TRUE(reported(c, "node 0 (wait): no edge for the observation sequence [where(alice) = den] [done(bob) = true] []")) << check_report(c);
  EXPECT_TRUE(reported(c, "node 0 (wait): edge [done(bob) = true] [where(alice) = den] [] is not a possible observation sequence"))
      << check_report(c);
  EXPECT_THROW(simulate_policy(*p, policy, 3, 200), std::runtime_error);
}

TEST(ReferenceHumansEvaluator, StoppingBeforeEveryAgendaIsFinishedIsWorthNothing) {
  // Node 2 stops while bob is still at work: with `completed` that is worth 0, not alice's 0.5.
  const auto p = policy_problem();
  json policy = two_human_policy();
  json& n2 = policy["nodes"][2];
  n2["action"] = "success";
  n2["value"] = 0.5;
  n2["cost"] = 0.0;
  n2["edges"] = json::array();
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_TRUE(reported(c, "node 2 (success): marked success with value 0")) << check_report(c);
  EXPECT_NEAR(c.value, 0.5, kCheckEps);  // 0.25 * (1 + 0 + 0.5 + 0.5)
}

TEST(ReferenceHumansMonteCarlo, RunsTheTwoHumanPolicy) {
  const auto p = policy_problem();
  const MonteCarloResult r = simulate_policy(*p, two_human_policy(), 11, 4000);
  EXPECT_EQ(r.runs, 4000);
  EXPECT_GT(r.value_stderr, 0.0);
  EXPECT_LE(std::fabs(r.mean_value - 0.75), 4 * r.value_stderr) << r.mean_value << " +- " << r.value_stderr;
  EXPECT_GT(r.cost_stderr, 0.0);
  EXPECT_LE(std::fabs(r.mean_cost - 1.5), 4 * r.cost_stderr) << r.mean_cost << " +- " << r.cost_stderr;
}

// --- The real search -----------------------------------------------------------------------------

/// A robot (starting in r5) cleaning r1 and r3 around residents it may never share a room with:
/// the humans' walks and stays have uncertain durations, and so does the robot's clean. `humans`
/// are the residents, starting in r1 (the first), r3 (the second) and r2 (a third); `agendas` and
/// `joint` as with_agendas() takes them.
std::unique_ptr<Problem> residents(const std::vector<std::string>& humans, const std::vector<AgendaLine>& agendas,
                                   const std::vector<JointLine>& joint = {}) {
  const std::vector<std::string> start{"r1", "r3", "r2"};
  std::string yaml = R"yaml(
problem: residents
types:
  human: {}
  room: {}
objects:
  human: )yaml" + list(humans) +
                     R"yaml(
  room: [r1, r2, r3, r4, r5]
functions:
  robot-in: room
  where(human): room
  dirt(room): int 0..1
robot-actions:
  - action: "move(to: room)"
    precondition: "not (robot-in = to)"
    duration: 2
    cost: 1
    effects: ["robot-in := to"]
  - action: "clean(r: room)"
    precondition: "robot-in = r and dirt(r) > 0"
    duration: {3: 0.5, 5: 0.5}
    cost: 2
    effects: ["dirt(r) := 0"]
  - {action: wait, duration: 2, cost: 0}
human-actions:
  - action: "go(h: human, to: room)"
    duration: {2: 0.5, 5: 0.5}
    effects: ["where(h) := to"]
    observe: ["where(h) = to"]
  - action: "stay(h: human)"
    duration: {4: 0.5, 8: 0.5}
initial-state:
  robot-in: r5
  dirt(r1): 1
  dirt(r2): 0
  dirt(r3): 1
  dirt(r4): 0
  dirt(r5): 0
)yaml";
  for (std::size_t h = 0; h < humans.size(); ++h) yaml += "  where(" + humans[h] + "): " + start.at(h) + "\n";
  yaml += R"yaml(constraints:
  - {name: apart, formula: "forall h in human: not (robot-in = where(h))"}
goals:
  - {name: r1-clean, formula: "dirt(r1) = 0", weight: 0.5}
  - {name: r3-clean, formula: "dirt(r3) = 0", weight: 0.5}
require-agendas: completed
horizon: 24
)yaml";
  return with_agendas(yaml, humans, agendas, joint);
}

/// Plans `p` with the real search and checks the policy with the evaluator and Monte Carlo.
void plan_and_check(const Problem& p, std::uint64_t seed) {
  Search search(p, {});
  ASSERT_EQ(search.solve(), SearchStatus::Optimal);
  const Policy policy = extract_policy(search);
  const json doc = json::parse(policy_json(policy, search));
  ASSERT_TRUE(doc.at("nodes").at(0).at("belief").at(0).contains("humans")) << "the policy JSON has no humans";
  const PolicyCheck check = check_policy(p, doc, false);
  EXPECT_TRUE(check.ok) << check_report(check);
  EXPECT_NEAR(check.value, doc.at("value").get<double>(), kCheckEps);
  EXPECT_NEAR(check.cost, doc.at("cost").get<double>(), kCheckEps);
  EXPECT_GT(check.value, 0.0);  // the policy does something
  EXPECT_GT(doc.at("nodes").size(), 3u);
  const MonteCarloResult mc = simulate_policy(p, doc, seed, 4000);
  EXPECT_LE(std::fabs(mc.mean_value - check.value), 4 * mc.value_stderr + 1e-12) << mc.mean_value << " +- " << mc.value_stderr;
  EXPECT_LE(std::fabs(mc.mean_cost - check.cost), 4 * mc.cost_stderr + 1e-12) << mc.mean_cost << " +- " << mc.cost_stderr;
}

const std::vector<AgendaLine> kResidentAgendas{{"A1", "alice", 0.5, {"stay(alice)", "go(alice,r2)"}},
                                               {"A2", "alice", 0.5, {"go(alice,r3)", "stay(alice)"}},
                                               {"B1", "bob", 0.6, {"go(bob,r1)", "stay(bob)"}},
                                               {"B2", "bob", 0.4, {"stay(bob)", "go(bob,r2)"}}};

TEST(ReferenceHumansSearch, APlannedTwoHumanPolicyChecks) {
  plan_and_check(*residents(kAliceBob, kResidentAgendas), 20250614);
}

TEST(ReferenceHumansSearch, APlannedPolicyWithJointAgendasChecks) {
  plan_and_check(*residents(kAliceBob, kResidentAgendas,
                            {{"early", 0.3, {{"alice", "A1"}, {"bob", "B2"}}}, {"late", 0.7, {{"alice", "A2"}, {"bob", "B1"}}}}),
                 20250615);
}

TEST(ReferenceHumansSearch, APlannedThreeHumanPolicyChecks) {
  const Names three{"alice", "bob", "carol"};
  std::vector<AgendaLine> agendas = kResidentAgendas;
  agendas.push_back({"C1", "carol", 0.5, {"stay(carol)", "go(carol,r4)"}});
  agendas.push_back({"C2", "carol", 0.5, {"stay(carol)"}});
  plan_and_check(*residents(three, agendas), 20250616);
}

}  // namespace
}  // namespace cohabit::planner
