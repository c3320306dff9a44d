// Tests of the reference semantics with several robots (planner/reference.h, docs/planner.md D6),
// of its brute-force optimum, and of the evaluator and the Monte Carlo execution that use it.
// Every expectation is computed by hand from the docs (the comments show the arithmetic):
//   - choices(): robots in declaration order, the first varying slowest, each idle robot's `stop`
//     first and then its actions in grounding order; a busy robot has no option, so the all-stop
//     choice at a node with a busy robot is an ordinary one and the terminal stop is absent; an
//     idle robot at t >= horizon can only stop while a busy one finishes;
//   - choice_branches(): two robots of different durations (the slower one busy across the next
//     node); both ending at one minute, outcomes in declaration order (declaring them the other way
//     round changes the state and the observations); a human ending at t' completes first; a
//     constraint broken only between the two robots' steps; uncertain durations of a busy robot
//     (one belief holding different ends, its successors apart by t'); choice_sample() draws what
//     choice_branches() says;
//   - the brute-force optimum: cost summed over robots, tie order, a dead end (a node with a busy
//     robot and no admissible choice has no value, the choice leading there is inadmissible), the
//     horizon; one declared robot is the implicit robot;
//   - the evaluator checks hand-built policies (joint choices, `robots` of every situation, edges
//     with `ended`) and reports wrong robot states, a wrong end, a missing `ended`, edges of
//     different ending sets merged, a wrong cost, and malformed choices; Monte Carlo agrees with
//     the hand-computed value within 4 standard errors and refuses the merged edge;
//   - the real search (planner/search.h, written by someone else from the same docs) on the
//     hand-computed problems, the shipped two-robot examples and 60 generated problems (two or
//     three robots, uncertain robot and human durations, constraints): its value and cost are the
//     brute force's, its policy passes the evaluator and Monte Carlo within 4 standard errors;
//     one declared robot plans as the implicit robot (same value, cost, expanded count).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <random>
#include <set>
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
using Names = std::vector<std::string>;

// --- Problems ------------------------------------------------------------------------------------

/// How a test problem differs from the default one.
struct HomeSetup {
  Names robots{"vac", "table"};              ///< the objects of type robot, in declaration order
  Names schemas{"inc", "dbl", "move", "look"};  ///< which robot action schemas, in this file order
  std::string walk = "5";                    ///< the human's walk to r2
  std::string extra;                         ///< constraints, goals, horizon, ...
};

/// Two robots (vac, table) in rooms r1 and r2, both in r1; a counter n = 1; `last` says who
/// changed n last (nobody at first); the human is in r1 and walks to r2 (`walk`, seen as
/// h-at = r2), her only action. Robot actions, each of any robot r:
///   inc(r)      3 minutes, cost 1: n := n + 1, last := r, senses n;
///   dbl(r)      3 minutes, cost 2: n := n + n, last := r, senses n;
///   move(r, to) 2 minutes, cost 1, not (at(r) = to): at(r) := to, sees nothing;
///   look(r)     3 minutes, cost 0: saw := h-at, senses h-at.
/// Grounding order (schemas in file order, first parameter slowest): inc(vac), inc(table),
/// dbl(vac), dbl(table), move(vac,r1), move(vac,r2), move(table,r1), move(table,r2), look(vac),
/// look(table).
std::string yaml(const HomeSetup& s) {
  std::string robots;
  for (const std::string& r : s.robots) robots += (robots.empty() ? "" : ", ") + r;
  std::string y = R"yaml(
problem: robots
types:
  robot: {}
  who: {includes: [robot]}
  room: {}
objects:
  robot: [)yaml" + robots + R"yaml(]
  who: [nobody]
  room: [r1, r2]
functions:
  at(robot): room
  n: int 0..99
  last: who
  h-at: room
  saw: room
robot-actions:
)yaml";
  for (const std::string& schema : s.schemas) {
    if (schema == "inc")
      y += R"yaml(  - action: "inc(r: robot)"
    duration: 3
    cost: 1
    effects: ["n := n + 1", "last := r"]
    observe: ["sense n"]
)yaml";
    if (schema == "dbl")
      y += R"yaml(  - action: "dbl(r: robot)"
    duration: 3
    cost: 2
    effects: ["n := n + n", "last := r"]
    observe: ["sense n"]
)yaml";
    if (schema == "move")
      y += R"yaml(  - action: "move(r: robot, to: room)"
    precondition: "not (at(r) = to)"
    duration: 2
    cost: 1
    effects: ["at(r) := to"]
)yaml";
    if (schema == "look")
      y += R"yaml(  - action: "look(r: robot)"
    duration: 3
    cost: 0
    effects: ["saw := h-at"]
    observe: ["sense h-at"]
)yaml";
  }
  y += R"yaml(human-actions:
  - action: walk
    duration: )yaml" + s.walk + R"yaml(
    effects: ["h-at := r2"]
    observe: ["h-at = r2"]
agendas:
  - {name: A, probability: 1, actions: [walk]}
initial-state:
  n: 1
  last: nobody
  h-at: r1
  saw: r1
)yaml";
  for (const std::string& r : s.robots) y += "  at(" + r + "): r1\n";
  return y + s.extra;
}

/// The text of a file of the source tree.
std::string read_source(const std::string& path) {
  std::ifstream in(testing::source_path(path));
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

ObjectId object_id(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.objects.size(); ++i)
    if (p.objects[i] == name) return static_cast<ObjectId>(i);
  throw std::runtime_error("no object " + name);
}

/// Grounds the problem of `s`, checking that its robots are `s.robots` in that order.
std::unique_ptr<Problem> robots_problem(const HomeSetup& s) {
  auto p = problem_from_yaml(yaml(s));
  if (!p) throw std::runtime_error("the test problem does not ground");
  if (p->robots.size() != s.robots.size()) throw std::runtime_error("the grounder found other robots");
  for (std::size_t r = 0; r < s.robots.size(); ++r)
    if (p->robots[r] != object_id(*p, s.robots[r])) throw std::runtime_error("the robots are in another order");
  return p;
}

std::int32_t robot_index(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.robot_actions.size(); ++i)
    if (p.robot_actions[i].name == name) return static_cast<std::int32_t>(i);
  throw std::runtime_error("no robot action " + name);
}

/// Gives robot action `name` the duration `points` (one point: a fixed duration).
void set_durations(Problem& p, const std::string& name, DurationDistribution points) {
  Action& a = p.robot_actions[static_cast<std::size_t>(robot_index(p, name))];
  a.duration = max_duration(points);
  a.durations = points.size() > 1 ? std::move(points) : DurationDistribution{};
}

/// A joint choice by names, one per robot in declaration order: an action, or `stop` (also for a
/// robot that is not idle).
RefChoice choice(const Problem& p, const Names& options) {
  RefChoice c;
  for (const std::string& o : options) c.push_back(o == "stop" ? kRefStop : robot_index(p, o));
  return c;
}

// --- What the tests compare ----------------------------------------------------------------------

std::string robots_text(const Problem& p, const RefSituation& s) {
  std::string out;
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const RefRobot& x = s.robots[r];
    out += (out.empty() ? "" : " ") + p.objects[static_cast<std::size_t>(p.robots[r])] + ":";
    if (x.state == RefRobotState::Idle) out += "idle";
    if (x.state == RefRobotState::Stopped) out += "stopped";
    if (x.state == RefRobotState::Busy)
      out += p.robot_actions[static_cast<std::size_t>(x.action)].name + "@" + std::to_string(x.start) + ".." +
             std::to_string(x.end);
  }
  return out;
}

/// A branch as the tests compare it; probabilities compared within 1e-12.
struct Seen {
  Time rt;
  std::string robots;  ///< robots_text
  std::string state;
  std::string observations;
  Names ended;
  double probability;
  bool violates = false;
  Time ht = 0;
  std::size_t agenda = 0;  ///< the human's actions left
  [[nodiscard]] auto tie() const { return std::tie(rt, robots, state, observations, ended, violates, ht, agenda); }
  friend bool operator<(const Seen& a, const Seen& b) { return a.tie() < b.tie(); }
};

void PrintTo(const Seen& s, std::ostream* os) {
  *os << "{rt=" << s.rt << " " << s.robots << " | " << s.state << " obs=" << s.observations << " ended=[";
  for (const auto& e : s.ended) *os << e << ' ';
  *os << "] p=" << s.probability << (s.violates ? " violates" : "") << " ht=" << s.ht << " left=" << s.agenda << "}";
}

Seen seen(const ReferenceModel& m, const RefBranch& b) {
  const Problem& p = m.problem();
  Names ended;
  for (const std::int32_t r : b.ended) ended.push_back(m.robot_name(static_cast<std::size_t>(r)));
  return {b.next.rt,      robots_text(p, b.next), p.state_to_string(b.next.state), observation_text(m.key(b.observations)),
          ended,          b.probability,          b.violates,                     b.next.ht,
          b.next.agenda.size()};
}

/// A situation of a belief as a branch that reached it, for seen().
RefBranch as_branch(const std::pair<RefSituation, double>& entry) {
  RefBranch b;
  b.probability = entry.second;
  b.next = entry.first;
  return b;
}

std::vector<Seen> branches_of(const ReferenceModel& m, const RefSituation& s, const RefChoice& c) {
  std::vector<Seen> out;
  for (const RefBranch& b : m.choice_branches(s, c)) out.push_back(seen(m, b));
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same(const std::vector<Seen>& got, std::vector<Seen> want) {
  std::sort(want.begin(), want.end());
  ASSERT_EQ(got.size(), want.size()) << ::testing::PrintToString(got);
  double total = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].tie(), want[i].tie()) << "\n got  " << ::testing::PrintToString(got[i]) << "\n want "
                                           << ::testing::PrintToString(want[i]);
    EXPECT_NEAR(got[i].probability, want[i].probability, 1e-12) << ::testing::PrintToString(got[i]);
    total += got[i].probability;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

/// The state text with the initial state's values changed as `changes` says.
std::string state(const Problem& p, const std::vector<std::pair<std::string, std::string>>& changes) {
  std::vector<Value> v = p.initial_states.at(0).values;
  for (const auto& [name, value] : changes) {
    std::size_t slot = 0;
    while (slot < p.slots.size() && p.slots[slot].name != name) ++slot;
    if (slot == p.slots.size()) throw std::runtime_error("no variable " + name);
    const Range& r = p.functions[p.slots[slot].function].range;
    v[slot] = r.kind == Range::Kind::Object ? object_id(p, value) : std::stoi(value);
  }
  return p.state_to_string(v);
}

RefSituation only_initial(const ReferenceModel& m) {
  const auto b0 = m.initial();
  if (b0.size() != 1) throw std::runtime_error("b0 has " + std::to_string(b0.size()) + " situations");
  return b0.front().first;
}

RefBelief initial_belief(const ReferenceModel& m) { return canonical_belief(m.initial()); }

/// The one successor of `c` in `b` (fails the test when there are several).
RefBelief only_successor(const ReferenceModel& m, const RefBelief& b, const RefChoice& c) {
  const RefExpansion x = expand_choice(m, b, c);
  EXPECT_TRUE(x.admissible);
  if (x.successors.size() != 1) throw std::runtime_error(std::to_string(x.successors.size()) + " successors");
  return x.successors.front().belief;
}

std::vector<std::string> choice_texts(const ReferenceModel& m, const RefSituation& s) {
  std::vector<std::string> out;
  for (const RefChoice& c : m.choices(s)) out.push_back(m.choice_text(s, c));
  return out;
}

// --- Joint choices -------------------------------------------------------------------------------

TEST(ReferenceRobots, TheProblemIsWhatTheTestsExpect) {
  const auto p = robots_problem({});
  ASSERT_TRUE(p->several_robots());
  ASSERT_EQ(p->robot_count(), 2u);
  const ReferenceModel m(*p, false);
  EXPECT_EQ(m.robot_name(0), "vac");
  EXPECT_EQ(m.robot_name(1), "table");
  // Each robot's actions in grounding order, by their first argument.
  auto names = [&](std::size_t r) {
    Names out;
    for (const std::int32_t a : m.actions_of(r)) out.push_back(p->robot_actions[static_cast<std::size_t>(a)].name);
    return out;
  };
  EXPECT_EQ(names(0), (Names{"inc(vac)", "dbl(vac)", "move(vac,r1)", "move(vac,r2)", "look(vac)"}));
  EXPECT_EQ(names(1), (Names{"inc(table)", "dbl(table)", "move(table,r1)", "move(table,r2)", "look(table)"}));
  // b0: every robot idle at robot-time.
  const RefSituation s0 = only_initial(m);
  EXPECT_EQ(robots_text(*p, s0), "vac:idle table:idle");
  EXPECT_EQ(s0.rt, 0);
  EXPECT_FALSE(m.busy(s0));
}

TEST(ReferenceRobots, ChoicesComeInTieOrder) {
  const auto p = robots_problem({.schemas = {"inc", "move"}, .extra = "horizon: 10\n"});
  const ReferenceModel m(*p, false);
  const RefSituation s0 = only_initial(m);
  // vac varies slowest; each robot's stop first, then inc(r), move(r,r1), move(r,r2) (the
  // precondition is not read here: move(r,r1) is listed though both are in r1).
  const Names vac{"stop(vac)", "inc(vac)", "move(vac,r1)", "move(vac,r2)"};
  const Names table{"stop(table)", "inc(table)", "move(table,r1)", "move(table,r2)"};
  std::vector<std::string> want;
  for (const auto& v : vac)
    for (const auto& t : table) want.push_back(v + " + " + t);
  EXPECT_EQ(choice_texts(m, s0), want);
  const std::vector<RefChoice> all = m.choices(s0);
  EXPECT_EQ(all.front(), (RefChoice{kRefStop, kRefStop}));
  EXPECT_TRUE(m.ends_policy(s0, all.front()));  // nobody busy: the all-stop is the terminal stop
  EXPECT_FALSE(m.ends_policy(s0, all[1]));
  EXPECT_FALSE(m.choice_applicable(s0, choice(*p, {"move(vac,r1)", "stop"})));
  EXPECT_TRUE(m.choice_applicable(s0, choice(*p, {"move(vac,r2)", "inc(table)"})));
}

TEST(ReferenceRobots, DifferentDurationsKeepTheSlowerRobotBusyAcrossTheNextNode) {
  const auto p = robots_problem({.schemas = {"inc", "move"}, .extra = "horizon: 10\n"});
  const ReferenceModel m(*p, false);
  const RefSituation s0 = only_initial(m);
  // inc(vac) (3 minutes) with move(table,r2) (2): the next node is at 2, where the table's move
  // ended (seen: its empty observation) and vac is still busy until 3. The walk (5) goes on.
  const RefChoice c = choice(*p, {"inc(vac)", "move(table,r2)"});
  EXPECT_EQ(m.choice_text(s0, c), "inc(vac) + move(table,r2)");
  EXPECT_EQ(m.choice_cost(s0, c), 2.0);  // 1 + 1
  expect_same(branches_of(m, s0, c),
              {{2, "vac:inc(vac)@0..3 table:idle", state(*p, {{"at(table)", "r2"}}), "[]", {"table"}, 1.0, false, 0, 1}});

  // At t = 2 only the table decides: stop first, then its actions; the all-stop is an ordinary
  // choice (vac is busy), not the end of the policy.
  const RefBelief b2 = only_successor(m, initial_belief(m), c);
  const RefSituation& s2 = b2.front().first;
  EXPECT_TRUE(m.busy(s2));
  EXPECT_EQ(choice_texts(m, s2), (Names{"stop(table)", "inc(table)", "move(table,r1)", "move(table,r2)"}));
  const RefChoice stop = m.choices(s2).front();
  EXPECT_FALSE(m.ends_policy(s2, stop));
  EXPECT_EQ(m.choice_cost(s2, stop), 0.0);
  // Stopping the table: vac's inc ends at 3 (n = 2, sensed), the table stays stopped.
  expect_same(branches_of(m, s2, stop), {{3, "vac:idle table:stopped", state(*p, {{"at(table)", "r2"}, {"n", "2"}, {"last", "vac"}}),
                                          "[n = 2]", {"vac"}, 1.0, false, 0, 1}});
  // Or the table moves back (2 minutes, ending at 4): vac's inc still ends first, at 3.
  expect_same(branches_of(m, s2, choice(*p, {"stop", "move(table,r1)"})),
              {{3, "vac:idle table:move(table,r1)@2..4", state(*p, {{"at(table)", "r2"}, {"n", "2"}, {"last", "vac"}}),
                "[n = 2]", {"vac"}, 1.0, false, 0, 1}});
  // At 3, after the stop, no robot is busy: vac's stop ends the policy.
  const RefBelief b3 = only_successor(m, b2, stop);
  EXPECT_EQ(choice_texts(m, b3.front().first), (Names{"stop(vac)", "inc(vac)", "move(vac,r1)", "move(vac,r2)"}));
  EXPECT_TRUE(m.ends_policy(b3.front().first, m.choices(b3.front().first).front()));
}

TEST(ReferenceRobots, RobotsEndingTogetherApplyTheirOutcomesInDeclarationOrder) {
  {
    // vac declared first: inc(vac) then dbl(table), both ending at 3: n = (1 + 1) * 2 = 4, each
    // observation sensed right after its own step; last = table.
    const auto p = robots_problem({.schemas = {"inc", "dbl"}, .extra = ""});
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), choice(*p, {"inc(vac)", "dbl(table)"})),
                {{3, "vac:idle table:idle", state(*p, {{"n", "4"}, {"last", "table"}}), "[n = 2] [n = 4]", {"vac", "table"}, 1.0,
                  false, 0, 1}});
  }
  {
    // table declared first: dbl(table) then inc(vac): n = 1 * 2 + 1 = 3; last = vac.
    const auto p = robots_problem({.robots = {"table", "vac"}, .schemas = {"inc", "dbl"}, .extra = ""});
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), choice(*p, {"dbl(table)", "inc(vac)"})),
                {{3, "table:idle vac:idle", state(*p, {{"n", "3"}, {"last", "vac"}}), "[n = 2] [n = 3]", {"table", "vac"}, 1.0,
                  false, 0, 1}});
  }
}

TEST(ReferenceRobots, AConstraintIsCheckedBetweenTheRobotsSteps) {
  // Both move to r2, ending at 2. Forbidden: vac in r2 while the table is in r1. With vac
  // declared first its step comes first and the state between the steps breaks the constraint,
  // though the final state (both in r2) does not; with the table first it never does.
  const std::string extra = "constraints:\n  - {name: c, formula: \"not (at(vac) = r2 and at(table) = r1)\"}\n";
  {
    const auto p = robots_problem({.schemas = {"move"}, .extra = extra});
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), choice(*p, {"move(vac,r2)", "move(table,r2)"})),
                {{2, "vac:idle table:idle", state(*p, {{"at(vac)", "r2"}, {"at(table)", "r2"}}), "[] []", {"vac", "table"}, 1.0,
                  true, 0, 1}});
  }
  {
    const auto p = robots_problem({.robots = {"table", "vac"}, .schemas = {"move"}, .extra = extra});
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), choice(*p, {"move(table,r2)", "move(vac,r2)"})),
                {{2, "table:idle vac:idle", state(*p, {{"at(vac)", "r2"}, {"at(table)", "r2"}}), "[] []", {"table", "vac"}, 1.0,
                  false, 0, 1}});
  }
}

TEST(ReferenceRobots, AHumanEndingAtTheNextNodeCompletesFirst) {
  {
    // The walk ends at 3 with vac's look: she arrives in r2 first (seen), then the look reads
    // h-at = r2 and senses it.
    const auto p = robots_problem({.schemas = {"look"}, .walk = "3", .extra = ""});
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), choice(*p, {"look(vac)", "stop"})),
                {{3, "vac:idle table:stopped", state(*p, {{"h-at", "r2"}, {"saw", "r2"}}), "[h-at = r2] [h-at = r2]", {"vac"}, 1.0,
                  false, 3, 0}});
  }
  {
    // A walk of 4 is still under way at 3: the look reads r1, nothing else is seen.
    const auto p = robots_problem({.schemas = {"look"}, .walk = "4", .extra = ""});
    const ReferenceModel m(*p, false);
    expect_same(branches_of(m, only_initial(m), choice(*p, {"look(vac)", "stop"})),
                {{3, "vac:idle table:stopped", state(*p, {}), "[h-at = r1]", {"vac"}, 1.0, false, 0, 1}});
  }
}

TEST(ReferenceRobots, ABusyRobotsUncertainEndsShareABeliefUntilTheyPart) {
  auto p = robots_problem({.schemas = {"inc", "move"}, .extra = "horizon: 10\n"});
  set_durations(*p, "inc(vac)", {{3, 0.5}, {4, 0.5}});
  const ReferenceModel m(*p, false);
  const RefSituation s0 = only_initial(m);
  // Both of vac's points end after the table's move (2): the robots know only that the table
  // finished, so both ends are in one successor, apart in vac's end.
  const RefChoice c = choice(*p, {"inc(vac)", "move(table,r2)"});
  const std::string moved = state(*p, {{"at(table)", "r2"}});
  expect_same(branches_of(m, s0, c), {{2, "vac:inc(vac)@0..3 table:idle", moved, "[]", {"table"}, 0.5, false, 0, 1},
                                      {2, "vac:inc(vac)@0..4 table:idle", moved, "[]", {"table"}, 0.5, false, 0, 1}});
  const RefExpansion x = expand_choice(m, initial_belief(m), c);
  ASSERT_TRUE(x.admissible);
  ASSERT_EQ(x.successors.size(), 1u);
  EXPECT_EQ(x.successors[0].key.time, 2);
  EXPECT_EQ(x.successors[0].key.ended, (std::vector<std::int32_t>{1}));
  const RefBelief& b2 = x.successors[0].belief;
  ASSERT_EQ(b2.size(), 2u);
  EXPECT_EQ(b2[0].second, 0.5);
  EXPECT_EQ(b2[1].second, 0.5);
  EXPECT_NE(b2[0].first.robots[0].end, b2[1].first.robots[0].end);
  // The table stops: vac ends at 3 or at 4, seen alike but at different times, so two
  // successors of probability 0.5.
  const RefExpansion y = expand_choice(m, b2, choice(*p, {"stop", "stop"}));
  ASSERT_TRUE(y.admissible);
  ASSERT_EQ(y.successors.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(y.successors[i].key.time, static_cast<Time>(3 + i));
    EXPECT_EQ(observation_text(y.successors[i].key.observations), "[n = 2]");
    EXPECT_EQ(y.successors[i].key.ended, (std::vector<std::int32_t>{0}));
    EXPECT_NEAR(y.successors[i].probability, 0.5, 1e-12);
    ASSERT_EQ(y.successors[i].belief.size(), 1u);
    EXPECT_EQ(robots_text(*p, y.successors[i].belief[0].first), "vac:idle table:stopped");
  }
}

TEST(ReferenceRobots, NewlyStartedPointsMultiplyTheFirstRobotsSlowest) {
  auto p = robots_problem({.schemas = {"move"}, .extra = ""});
  set_durations(*p, "move(vac,r2)", {{2, 0.5}, {3, 0.5}});
  set_durations(*p, "move(table,r2)", {{2, 0.25}, {3, 0.75}});
  const ReferenceModel m(*p, false);
  const RefSituation s0 = only_initial(m);
  const RefChoice c = choice(*p, {"move(vac,r2)", "move(table,r2)"});
  // (vac, table) = (2, 2): both at 2; (2, 3): vac at 2, the table busy; (3, 2): the table at 2;
  // (3, 3): both at 3. In that order (the first robot's points slowest).
  const std::vector<RefBranch> raw = m.choice_branches(s0, c);
  ASSERT_EQ(raw.size(), 4u);
  const std::string both = state(*p, {{"at(vac)", "r2"}, {"at(table)", "r2"}});
  const std::vector<Seen> want{{2, "vac:idle table:idle", both, "[] []", {"vac", "table"}, 0.125, false, 0, 1},
                               {2, "vac:idle table:move(table,r2)@0..3", state(*p, {{"at(vac)", "r2"}}), "[]", {"vac"}, 0.375,
                                false, 0, 1},
                               {2, "vac:move(vac,r2)@0..3 table:idle", state(*p, {{"at(table)", "r2"}}), "[]", {"table"}, 0.125,
                                false, 0, 1},
                               {3, "vac:idle table:idle", both, "[] []", {"vac", "table"}, 0.375, false, 0, 1}};
  for (std::size_t i = 0; i < raw.size(); ++i) {
    EXPECT_EQ(seen(m, raw[i]).tie(), want[i].tie()) << ::testing::PrintToString(seen(m, raw[i]));
    EXPECT_NEAR(raw[i].probability, want[i].probability, 1e-12);
  }
}

TEST(ReferenceRobots, SampleDrawsWhatBranchesSay) {
  auto p = robots_problem({.schemas = {"move"}, .extra = ""});
  set_durations(*p, "move(vac,r2)", {{2, 0.5}, {3, 0.5}});
  set_durations(*p, "move(table,r2)", {{2, 0.25}, {3, 0.75}});
  const ReferenceModel m(*p, false);
  const RefSituation s0 = only_initial(m);
  const RefChoice c = choice(*p, {"move(vac,r2)", "move(table,r2)"});
  std::map<Seen, double> expected;
  for (const RefBranch& b : m.choice_branches(s0, c)) {
    Seen k = seen(m, b);
    k.probability = 0;
    expected[k] = b.probability;
  }
  ASSERT_EQ(expected.size(), 4u);
  constexpr int kDraws = 20000;
  std::mt19937_64 rng(77);
  std::map<Seen, int> count;
  for (int i = 0; i < kDraws; ++i) {
    const RefBranch b = m.choice_sample(s0, c, rng);
    Seen k = seen(m, b);
    k.probability = 0;
    const auto it = expected.find(k);
    ASSERT_NE(it, expected.end()) << "sampled a branch choice_branches() does not have: " << ::testing::PrintToString(k);
    EXPECT_NEAR(b.probability, it->second, 1e-12);
    ++count[k];
  }
  for (const auto& [k, want] : expected)  // standard errors at most 0.0035
    EXPECT_NEAR(static_cast<double>(count[k]) / kDraws, want, 0.02) << ::testing::PrintToString(k);
}

// --- The horizon, dead ends and the optimum ------------------------------------------------------

TEST(ReferenceRobots, AtTheHorizonAnIdleRobotOnlyStopsWhileABusyOneFinishes) {
  // Horizon 2. At 0: inc(vac) (3) and move(table,r2) (2). At 2 the table is idle but may only
  // stop (2 >= 2); vac finishes at 3 all the same; at 3 nobody is busy and every option is the
  // terminal stop.
  const auto p = robots_problem({.schemas = {"inc", "dbl", "move"},
                                 .extra = "goals:\n  - {name: counted, formula: \"n >= 2\", weight: 0.5}\n"
                                          "  - {name: moved, formula: \"at(table) = r2\", weight: 0.5}\nhorizon: 2\n"});
  const ReferenceModel m(*p, false);
  const RefBelief b2 = only_successor(m, initial_belief(m), choice(*p, {"inc(vac)", "move(table,r2)"}));
  const RefSituation& s2 = b2.front().first;
  ASSERT_EQ(s2.rt, 2);
  ASSERT_EQ(m.choices(s2).size(), 1u);
  EXPECT_EQ(m.choice_text(s2, m.choices(s2).front()), "stop(table)");
  EXPECT_FALSE(m.ends_policy(s2, m.choices(s2).front()));
  // An action started at 2 is inadmissible.
  EXPECT_FALSE(expand_choice(m, b2, choice(*p, {"stop", "inc(table)"})).admissible);
  const RefBelief b3 = only_successor(m, b2, m.choices(s2).front());
  EXPECT_EQ(robots_text(*p, b3.front().first), "vac:idle table:stopped");
  EXPECT_EQ(b3.front().first.rt, 3);
  ASSERT_EQ(m.choices(b3.front().first).size(), 1u);
  EXPECT_TRUE(m.ends_policy(b3.front().first, m.choices(b3.front().first).front()));
  // The optimum: only the first node acts, both robots at once: inc(vac) + move(table,r2),
  // value 0.5 + 0.5, cost 1 + 1 (dbl(vac) would do as well for 1 more).
  ReferenceSolver solver(*p, false);
  const RefValue v = solver.solve_initial();
  EXPECT_NEAR(v.value, 1.0, 1e-12);
  EXPECT_NEAR(v.cost, 2.0, 1e-12);
  EXPECT_EQ(solver.model().choice_text(only_initial(m), v.choice), "inc(vac) + move(table,r2)");
}

TEST(ReferenceRobots, ANodeWithABusyRobotAndNoAdmissibleChoiceIsADeadEnd) {
  // vac's move takes 4 minutes, the table's 2. She walks into r2 at 3, and vac may not be in r2
  // with her. Goal: the table in r2.
  const std::string extra =
      "constraints:\n  - {name: c, formula: \"not (at(vac) = r2 and h-at = r2)\"}\n"
      "goals:\n  - {name: g, formula: \"at(table) = r2\", weight: 1}\nhorizon: 10\n";
  auto build = [&](const std::string& walk, const std::string& goals = "") {
    auto p = robots_problem({.schemas = {"move"}, .walk = walk, .extra = goals.empty() ? extra : goals});
    set_durations(*p, "move(vac,r1)", {{4, 1.0}});
    set_durations(*p, "move(vac,r2)", {{4, 1.0}});
    return p;
  };
  const auto p = build("3");
  ReferenceSolver solver(*p, false);
  const ReferenceModel& m = solver.model();
  // move(vac,r2) + move(table,r2): nothing breaks until the table's move ends at 2, so the choice
  // reaches a node ...
  const RefChoice both = choice(*p, {"move(vac,r2)", "move(table,r2)"});
  const RefBelief b2 = only_successor(m, initial_belief(m), both);
  ASSERT_EQ(robots_text(*p, b2.front().first), "vac:move(vac,r2)@0..4 table:idle");
  // ... where every choice breaks the constraint when vac arrives at 4 (the table's moves end at
  // 4 at the earliest; move(table,r2) is not applicable): a dead end, with no value.
  for (const RefChoice& c : m.choices(b2.front().first))
    EXPECT_FALSE(expand_choice(m, b2, c).admissible) << m.choice_text(b2.front().first, c);
  EXPECT_FALSE(solver.solve(b2).has_value());
  // So the choice that leads there is inadmissible, and the root moves the table alone: value 1,
  // cost 1.
  const RefValue v = solver.solve_initial();
  EXPECT_NEAR(v.value, 1.0, 1e-12);
  EXPECT_NEAR(v.cost, 1.0, 1e-12);
  EXPECT_EQ(m.choice_text(only_initial(m), v.choice), "stop(vac) + move(table,r2)");
  // When she arrives only at 20 the same node has a value: the table stops, vac arrives at 4,
  // and the policy ends there with the table in r2 (value 1, nothing more spent).
  const auto late = build("20");
  ReferenceSolver late_solver(*late, false);
  const RefBelief late2 = only_successor(late_solver.model(), initial_belief(late_solver.model()), both);
  const auto value = late_solver.solve(late2);
  ASSERT_TRUE(value.has_value());
  EXPECT_NEAR(value->value, 1.0, 1e-12);
  EXPECT_NEAR(value->cost, 0.0, 1e-12);

  // A dead end behind one branch only still makes the choice inadmissible. She walks in 1 or 20
  // minutes (0.5 each); vac in r2 is worth 0.7, the table 0.3. Both moving: at 2 the robots have
  // seen her arrive (a dead end, as above) or not (the table stops, vac arrives at 4: worth 1).
  // Counting the dead end as worth 0 would make that 0.5 and the best; but it is inadmissible,
  // vac cannot wait (an idle robot acts or stops for good) and moving it alone meets her: the
  // best is the table alone, 0.3 at cost 1.
  const auto split = build("{1: 0.5, 20: 0.5}",
                           "constraints:\n  - {name: c, formula: \"not (at(vac) = r2 and h-at = r2)\"}\n"
                           "goals:\n  - {name: v, formula: \"at(vac) = r2\", weight: 0.7}\n"
                           "  - {name: t, formula: \"at(table) = r2\", weight: 0.3}\nhorizon: 10\n");
  ReferenceSolver split_solver(*split, false);
  const ReferenceModel& sm = split_solver.model();
  const RefExpansion x = expand_choice(sm, initial_belief(sm), both);
  ASSERT_TRUE(x.admissible);
  ASSERT_EQ(x.successors.size(), 2u);
  std::vector<std::string> outcomes;
  for (const RefSuccessor& next : x.successors) {
    EXPECT_NEAR(next.probability, 0.5, 1e-12);
    const auto w = split_solver.solve(next.belief);
    outcomes.push_back(observation_text(next.key.observations) + (w ? " worth " + std::to_string(w->value) : " dead end"));
  }
  std::sort(outcomes.begin(), outcomes.end());
  EXPECT_EQ(outcomes, (std::vector<std::string>{"[] worth 1.000000", "[h-at = r2] [] dead end"}));
  const RefValue best = split_solver.solve_initial();
  EXPECT_NEAR(best.value, 0.3, 1e-12);
  EXPECT_NEAR(best.cost, 1.0, 1e-12);
  EXPECT_EQ(sm.choice_text(initial_belief(sm).front().first, best.choice), "stop(vac) + move(table,r2)");
}

TEST(ReferenceRobots, TheCostOfAPolicyIsSummedOverRobots) {
  const auto p = robots_problem({.schemas = {"inc", "dbl", "move"}, .extra = ""});
  const ReferenceModel m(*p, false);
  // A joint choice costs the sum of its actions' costs: inc 1 + dbl 2.
  EXPECT_EQ(m.choice_cost(only_initial(m), choice(*p, {"inc(vac)", "dbl(table)"})), 3.0);
  EXPECT_EQ(m.choice_cost(only_initial(m), choice(*p, {"stop", "dbl(table)"})), 2.0);
  // Both robots to r2 (0.5 each): both move at once, cost 1 + 1. Stopping either robot leaves
  // its half undone for ever.
  const auto q = robots_problem({.schemas = {"move"},
                                 .extra = "goals:\n  - {name: v, formula: \"at(vac) = r2\", weight: 0.5}\n"
                                          "  - {name: t, formula: \"at(table) = r2\", weight: 0.5}\nhorizon: 10\n"});
  ReferenceSolver solver(*q, false);
  const RefValue v = solver.solve_initial();
  EXPECT_NEAR(v.value, 1.0, 1e-12);
  EXPECT_NEAR(v.cost, 2.0, 1e-12);
  EXPECT_EQ(solver.model().choice_text(only_initial(solver.model()), v.choice), "move(vac,r2) + move(table,r2)");
}

TEST(ReferenceRobots, TiesGoToTheFirstChoiceInDeclarationOrder) {
  // Goal n >= 4 from n = 1 (horizon 10). The cheapest is 3: +1 three times, or +1 then x2, by
  // either robot or both at once. The first option worth 1 at cost 3 is, with vac declared
  // first (varying slowest, its stop first), `stop(vac) + inc(table)`: the table does it alone.
  const std::string extra = "goals:\n  - {name: four, formula: \"n >= 4\", weight: 1}\nhorizon: 10\n";
  {
    const auto p = robots_problem({.schemas = {"inc", "dbl"}, .extra = extra});
    ReferenceSolver solver(*p, false);
    const RefValue v = solver.solve_initial();
    EXPECT_NEAR(v.value, 1.0, 1e-12);
    EXPECT_NEAR(v.cost, 3.0, 1e-12);
    EXPECT_FALSE(v.ends);
    EXPECT_EQ(solver.model().choice_text(only_initial(solver.model()), v.choice), "stop(vac) + inc(table)");
  }
  {
    // Declared the other way round, vac does it alone.
    const auto p = robots_problem({.robots = {"table", "vac"}, .schemas = {"inc", "dbl"}, .extra = extra});
    ReferenceSolver solver(*p, false);
    const RefValue v = solver.solve_initial();
    EXPECT_NEAR(v.value, 1.0, 1e-12);
    EXPECT_NEAR(v.cost, 3.0, 1e-12);
    EXPECT_EQ(solver.model().choice_text(only_initial(solver.model()), v.choice), "stop(table) + inc(vac)");
  }
  {
    // Nothing to gain (goal already met): the terminal stop, the first option, at cost 0.
    const auto p = robots_problem({.schemas = {"inc", "dbl"}, .extra = "goals:\n  - {name: one, formula: \"n >= 1\", weight: 1}\n"});
    ReferenceSolver solver(*p, false);
    const RefValue v = solver.solve_initial();
    EXPECT_TRUE(v.ends);
    EXPECT_NEAR(v.value, 1.0, 1e-12);
    EXPECT_NEAR(v.cost, 0.0, 1e-12);
  }
}

/// One robot, with its name (`robot: [vac]`, actions of `r: robot`) or without (the implicit
/// robot, the same actions without the parameter): counting to 3 and getting to r2 without meeting
/// her where she walks (at 2 or 4 minutes).
std::string one_robot(bool declared) {
  return std::string(R"yaml(
problem: one-robot
types:
)yaml") + (declared ? "  robot: {}\n" : "") +
                  R"yaml(  room: {}
objects:
)yaml" + (declared ? "  robot: [vac]\n" : "") +
                  R"yaml(  room: [r1, r2]
functions:
  pos: room
  n: int 0..9
  h-at: room
robot-actions:
  - action: ")yaml" + (declared ? "inc(r: robot)" : "inc") + R"yaml("
    duration: {2: 0.5, 3: 0.5}
    cost: 1
    effects: ["n := n + 1"]
    observe: ["sense n"]
  - action: ")yaml" + (declared ? "move(r: robot, to: room)" : "move(to: room)") + R"yaml("
    precondition: "not (pos = to)"
    duration: 2
    cost: 2
    effects: ["pos := to"]
human-actions:
  - action: walk
    duration: {2: 0.5, 4: 0.5}
    effects: ["h-at := r2"]
    observe: ["h-at = r2"]
agendas:
  - {name: A, probability: 1, actions: [walk]}
initial-state: {pos: r1, n: 0, h-at: r1}
constraints:
  - {name: apart, formula: "not (pos = r2 and h-at = r2)"}
goals:
  - {name: three, formula: "n >= 3", weight: 0.5}
  - {name: there, formula: "pos = r2", weight: 0.5}
horizon: 9
)yaml";
}

TEST(ReferenceRobots, OneDeclaredRobotIsTheImplicitRobot) {
  const auto declared = problem_from_yaml(one_robot(true));
  const auto implicit = problem_from_yaml(one_robot(false));
  ASSERT_TRUE(declared && implicit);
  ASSERT_EQ(declared->robots.size(), 1u);
  ASSERT_TRUE(implicit->robots.empty());
  EXPECT_FALSE(declared->several_robots());
  ASSERT_EQ(declared->robot_actions.size(), implicit->robot_actions.size());
  const ReferenceModel md(*declared, false), mi(*implicit, false);
  EXPECT_EQ(md.robot_name(0), "vac");
  // The same situations, branch for branch (no robots in them), by names: `vac` is an object of
  // the one and not of the other, so object ids differ.
  const auto bd = md.initial(), bi = mi.initial();
  ASSERT_EQ(bd.size(), bi.size());
  for (std::size_t i = 0; i < bd.size(); ++i) {
    EXPECT_EQ(seen(md, as_branch(bd[i])).tie(), seen(mi, as_branch(bi[i])).tie());
    EXPECT_TRUE(bd[i].first.robots.empty());
    ASSERT_EQ(md.choices(bd[i].first), mi.choices(bi[i].first));
    for (const RefChoice& c : md.choices(bd[i].first)) {
      if (md.ends_policy(bd[i].first, c)) continue;
      const auto x = md.choice_branches(bd[i].first, c);
      const auto y = mi.branches(bi[i].first, c.front());
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t k = 0; k < x.size(); ++k) {
        EXPECT_EQ(seen(md, x[k]).tie(), seen(mi, y[k]).tie());
        EXPECT_EQ(x[k].probability, y[k].probability);
        EXPECT_EQ(x[k].violates, y[k].violates);
        EXPECT_TRUE(x[k].ended.empty());
      }
    }
  }
  // The same optimum, belief for belief. (0.5 with cost 3: she is in r2 from minute 2 or 4 on,
  // so the robot can be there only in a policy that ends before, with n short of 3; counting to
  // 3 by minute 9 is the best.)
  ReferenceSolver sd(*declared, false), si(*implicit, false);
  const RefValue vd = sd.solve_initial(), vi = si.solve_initial();
  EXPECT_EQ(vd.value, vi.value);
  EXPECT_EQ(vd.cost, vi.cost);
  EXPECT_EQ(vd.choice, vi.choice);
  EXPECT_EQ(sd.beliefs(), si.beliefs());
  EXPECT_NEAR(vd.value, 0.5, 1e-12);
  EXPECT_NEAR(vd.cost, 3.0, 1e-12);
}

// --- The evaluator and Monte Carlo ---------------------------------------------------------------

json robot_entry(const std::string& name, const std::string& state, const std::string& action = "", Time start = 0,
                 Time end = 0) {
  json r{{"name", name}, {"state", state}};
  if (state == "busy") {
    r["action"] = action;
    r["start"] = start;
    r["end"] = end;
  }
  return r;
}

/// A situation of the base problem as policy JSON writes it (one implicit human, fixed human
/// durations: ht and agenda, no d).
json situation(double p, Time rt, const std::map<std::string, json>& changes, Time ht, const Names& agenda, json robots) {
  json state{{"at(vac)", "r1"}, {"at(table)", "r1"}, {"n", 1}, {"last", "nobody"}, {"h-at", "r1"}, {"saw", "r1"}};
  for (const auto& [k, v] : changes) state[k] = v;
  return json{{"probability", p}, {"state", state}, {"rt", rt}, {"ht", ht}, {"agenda", agenda}, {"robots", std::move(robots)}};
}

json node(int id, const std::string& action, json choice, double value, double cost, Time time, json belief,
          json edges = json::array()) {
  json n{{"id", id},     {"action", action}, {"value", value}, {"cost", cost},
         {"time", time}, {"belief", belief}, {"edges", edges}};
  if (!choice.is_null()) n["choice"] = std::move(choice);
  return n;
}

json pick(const std::string& robot, const std::string& action) { return json{{"robot", robot}, {"action", action}}; }

json edge(json observations, const Names& ended, double p, int target) {
  return json{{"observations", std::move(observations)}, {"ended", ended}, {"probability", p}, {"target", target}};
}

json literal(const std::string& variable, const std::string& value) {
  return json::array({json{{"variable", variable}, {"value", value}}});
}

/// The problem of the first hand-built policy: inc and move; vac's inc lasts 3 or 6 minutes
/// (0.5 each), the walk 5; goals: the table in r2 (0.5), she in r1 (0.5).
std::unique_ptr<Problem> policy_problem() {
  auto p = robots_problem({.schemas = {"inc", "move"},
                           .extra = "goals:\n  - {name: moved, formula: \"at(table) = r2\", weight: 0.5}\n"
                                    "  - {name: home, formula: \"h-at = r1\", weight: 0.5}\nhorizon: 10\n"});
  set_durations(*p, "inc(vac)", {{3, 0.5}, {6, 0.5}});
  return p;
}

/// `inc(vac) + move(table,r2)`, then `stop(table)` while vac is busy, then stop. At 2 the table's
/// move has ended (node 1: vac busy until 3 or 6, one belief); vac's inc ends at 3 (node 2: she is
/// still walking, both goals: 1) or at 6 after she arrived in r2 at 5 (node 3: 0.5). Value 0.75,
/// cost 1 + 1.
json robot_policy() {
  const json idle2 = json::array({robot_entry("vac", "idle"), robot_entry("table", "idle")});
  const json b0 = json::array({situation(1.0, 0, {}, 0, {"walk"}, idle2)});
  const json b1 = json::array(
      {situation(0.5, 2, {{"at(table)", "r2"}}, 0, {"walk"},
                 json::array({robot_entry("vac", "busy", "inc(vac)", 0, 3), robot_entry("table", "idle")})),
       situation(0.5, 2, {{"at(table)", "r2"}}, 0, {"walk"},
                 json::array({robot_entry("vac", "busy", "inc(vac)", 0, 6), robot_entry("table", "idle")}))});
  const json done = json::array({robot_entry("vac", "idle"), robot_entry("table", "stopped")});
  const json b2 = json::array({situation(1.0, 3, {{"at(table)", "r2"}, {"n", 2}, {"last", "vac"}}, 0, {"walk"}, done)});
  const json b3 =
      json::array({situation(1.0, 6, {{"at(table)", "r2"}, {"n", 2}, {"last", "vac"}, {"h-at", "r2"}}, 5, {}, done)});
  const json none = json::array();
  json n0 = node(0, "inc(vac) + move(table,r2)", json::array({pick("vac", "inc(vac)"), pick("table", "move(table,r2)")}), 0.75, 2.0,
                 0, b0, json::array({edge(json::array({none}), {"table"}, 1.0, 1)}));
  json n1 = node(1, "stop(table)", json::array({pick("table", "stop")}), 0.75, 0.0, 2, b1,
                 json::array({edge(json::array({literal("n", "2")}), {"vac"}, 0.5, 2),
                              edge(json::array({literal("h-at", "r2"), literal("n", "2")}), {"vac"}, 0.5, 3)}));
  json n2 = node(2, "success", nullptr, 1.0, 0.0, 3, b2);
  json n3 = node(3, "success", nullptr, 0.5, 0.0, 6, b3);
  return json{{"problem", "robots"}, {"status", "optimal"}, {"root", 0}, {"value", 0.75}, {"cost", 2.0},
              {"expanded", 2},       {"nodes", json::array({n0, n1, n2, n3})}};
}

TEST(ReferenceRobotsEvaluator, AHandBuiltTwoRobotPolicyChecks) {
  const auto p = policy_problem();
  const PolicyCheck c = check_policy(*p, robot_policy(), false);
  EXPECT_TRUE(c.ok) << check_report(c);
  EXPECT_NEAR(c.value, 0.75, kCheckEps);
  EXPECT_NEAR(c.cost, 2.0, kCheckEps);
  EXPECT_EQ(c.visits, 4u);
}

TEST(ReferenceRobotsEvaluator, WrongRobotsAreReported) {
  const auto p = policy_problem();
  {
    // The table stopped at node 1, but node 2 says it is idle.
    json policy = robot_policy();
    policy["nodes"][2]["belief"][0]["robots"][1]["state"] = "idle";
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 2 (success): the belief differs from the recomputed one in 2 situation(s)")) << check_report(c);
  }
  {
    // vac's long point ends at 6, not 7.
    json policy = robot_policy();
    policy["nodes"][1]["belief"][1]["robots"][0]["end"] = 7;
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (stop(table)): the belief differs from the recomputed one in 2 situation(s)")) << check_report(c);
  }
  {
    // No list at all, and a busy entry without its end.
    json policy = robot_policy();
    policy["nodes"][0]["belief"][0].erase("robots");
    policy["nodes"][1]["belief"][0]["robots"][0].erase("end");
    policy["nodes"][3]["belief"][0]["robots"][1]["start"] = 2;
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 0 (inc(vac) + move(table,r2)): 1 situation(s) without the list \"robots\"")) << check_report(c);
    EXPECT_TRUE(reported(c, "node 1 (stop(table)): \"robots\" has busy robot vac without \"end\"")) << check_report(c);
    EXPECT_TRUE(reported(c, "node 3 (success): \"robots\" has stopped robot table with \"start\" (only a busy robot has one)"))
        << check_report(c);
    EXPECT_FALSE(reported(c, "malformed")) << check_report(c);
    EXPECT_NEAR(c.value, 0.75, kCheckEps);  // the rest was still checked
  }
}

TEST(ReferenceRobotsEvaluator, EdgesNeedTheRobotsThatEnded) {
  const auto p = policy_problem();
  {
    json policy = robot_policy();
    policy["nodes"][0]["edges"][0].erase("ended");
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 0 (inc(vac) + move(table,r2)): edge [] to node 1 has no list \"ended\"")) << check_report(c);
    EXPECT_TRUE(reported(c, "node 0 (inc(vac) + move(table,r2)): no edge for the observation sequence [] at t=2 (ended: table)"))
        << check_report(c);
  }
  {
    // The wrong robot named.
    json policy = robot_policy();
    policy["nodes"][0]["edges"][0]["ended"] = Names{"vac"};
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "no edge for the observation sequence [] at t=2 (ended: table)")) << check_report(c);
    EXPECT_TRUE(reported(c, "edge [] at t=2 (ended: vac) is not a possible observation sequence, time and robots ending"))
        << check_report(c);
  }
}

TEST(ReferenceRobotsEvaluator, AWrongCostIsReported) {
  const auto p = policy_problem();
  json policy = robot_policy();
  policy["nodes"][0]["cost"] = 3.0;
  policy["cost"] = 3.0;
  const PolicyCheck c = check_policy(*p, policy, false);
  EXPECT_TRUE(reported(c, "node 0 (inc(vac) + move(table,r2)): cost 3, recomputed 2")) << check_report(c);
  EXPECT_NEAR(c.cost, 2.0, kCheckEps);
}

TEST(ReferenceRobotsEvaluator, JointChoicesAreChecked) {
  const auto p = policy_problem();
  {
    // The text is not the choice written out.
    json policy = robot_policy();
    policy["nodes"][1]["action"] = "stop";
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (stop): the action is not its choice written out, 'stop(table)'")) << check_report(c);
  }
  {
    // The busy robot listed as well.
    json policy = robot_policy();
    policy["nodes"][1]["choice"] = json::array({pick("vac", "stop"), pick("table", "stop")});
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (stop(table)): \"choice\" has 2 entries, but the idle robots are [table]")) << check_report(c);
  }
  {
    // Another robot's action.
    json policy = robot_policy();
    policy["nodes"][0]["choice"][1]["action"] = "inc(vac)";
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 0 (inc(vac) + move(table,r2)): 'inc(vac)' is not an action of robot table")) << check_report(c);
  }
  {
    // The table is in r2 already at node 1: move(table,r2) is not applicable.
    json policy = robot_policy();
    policy["nodes"][1]["action"] = "move(table,r2)";
    policy["nodes"][1]["choice"] = json::array({pick("table", "move(table,r2)")});
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (move(table,r2)): the precondition of move(table,r2) fails in")) << check_report(c);
  }
  {
    // With the horizon at 2 the table may not start anything at node 1 (vac may finish).
    auto early = policy_problem();
    early->horizon = 2;
    json policy = robot_policy();
    policy["nodes"][1]["action"] = "move(table,r1)";
    policy["nodes"][1]["choice"] = json::array({pick("table", "move(table,r1)")});
    const PolicyCheck c = check_policy(*early, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (move(table,r1)): starts move(table,r1) at t=2, not before the horizon 2")) << check_report(c);
    EXPECT_TRUE(check_policy(*early, robot_policy(), false).ok) << check_report(check_policy(*early, robot_policy(), false));
  }
  {
    // No choice.
    json policy = robot_policy();
    policy["nodes"][0].erase("choice");
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 0 (inc(vac) + move(table,r2)): no \"choice\"")) << check_report(c);
  }
  {
    // Stopping while vac is busy: there is no terminal stop at node 1.
    json policy = robot_policy();
    json& n1 = policy["nodes"][1];
    n1["action"] = "success";
    n1.erase("choice");
    n1["edges"] = json::array();
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 1 (success): the policy ends while robot vac is busy")) << check_report(c);
  }
  {
    // The all-stop with nobody busy is the terminal stop, not a choice with edges.
    json policy = robot_policy();
    json& n2 = policy["nodes"][2];
    n2["action"] = "stop(vac)";
    n2["choice"] = json::array({pick("vac", "stop")});
    const PolicyCheck c = check_policy(*p, policy, false);
    EXPECT_TRUE(reported(c, "node 2 (stop(vac)): every idle robot stops and none is busy, which ends the policy")) << check_report(c);
  }
}

/// Both robots move to r2, each in 2 or 3 minutes (0.5 each); goals: both in r2 (0.5 each); she
/// walks for 20 minutes.
std::unique_ptr<Problem> merge_problem() {
  auto p = robots_problem({.schemas = {"move"},
                           .walk = "20",
                           .extra = "goals:\n  - {name: v, formula: \"at(vac) = r2\", weight: 0.5}\n"
                                    "  - {name: t, formula: \"at(table) = r2\", weight: 0.5}\nhorizon: 10\n"});
  set_durations(*p, "move(vac,r2)", {{2, 0.5}, {3, 0.5}});
  set_durations(*p, "move(table,r2)", {{2, 0.5}, {3, 0.5}});
  return p;
}

/// Both move; the successors (0.25 each): both at 2 (node 1), vac alone at 2 (node 2, vac then
/// stops and the table arrives at 3: node 5), the table alone at 2 (node 3, then vac at 3: node
/// 6), both at 3 (node 4). Nodes 2 and 3 are seen alike ([] at 2) but differ in who ended. Every
/// end is worth 1; cost 2.
json merge_policy() {
  const json none = json::array();
  const std::map<std::string, json> both{{"at(vac)", "r2"}, {"at(table)", "r2"}};
  auto one = [&](int id, Time t, const std::map<std::string, json>& changes, json robots, const std::string& action, json choice,
                 json edges) {
    return node(id, action, std::move(choice), 1.0, 0.0, t, json::array({situation(1.0, t, changes, 0, {"walk"}, std::move(robots))}),
                std::move(edges));
  };
  const json idle2 = json::array({robot_entry("vac", "idle"), robot_entry("table", "idle")});
  json n0 = node(0, "move(vac,r2) + move(table,r2)", json::array({pick("vac", "move(vac,r2)"), pick("table", "move(table,r2)")}), 1.0,
                 2.0, 0, json::array({situation(1.0, 0, {}, 0, {"walk"}, idle2)}),
                 json::array({edge(json::array({none, none}), {"vac", "table"}, 0.25, 1), edge(json::array({none}), {"vac"}, 0.25, 2),
                              edge(json::array({none}), {"table"}, 0.25, 3),
                              edge(json::array({none, none}), {"vac", "table"}, 0.25, 4)}));
  json n1 = one(1, 2, both, idle2, "success", nullptr, json::array());
  json n2 = one(2, 2, {{"at(vac)", "r2"}},
                json::array({robot_entry("vac", "idle"), robot_entry("table", "busy", "move(table,r2)", 0, 3)}), "stop(vac)",
                json::array({pick("vac", "stop")}), json::array({edge(json::array({none}), {"table"}, 1.0, 5)}));
  json n3 = one(3, 2, {{"at(table)", "r2"}},
                json::array({robot_entry("vac", "busy", "move(vac,r2)", 0, 3), robot_entry("table", "idle")}), "stop(table)",
                json::array({pick("table", "stop")}), json::array({edge(json::array({none}), {"vac"}, 1.0, 6)}));
  json n4 = one(4, 3, both, idle2, "success", nullptr, json::array());
  json n5 = one(5, 3, both, json::array({robot_entry("vac", "stopped"), robot_entry("table", "idle")}), "success", nullptr,
                json::array());
  json n6 = one(6, 3, both, json::array({robot_entry("vac", "idle"), robot_entry("table", "stopped")}), "success", nullptr,
                json::array());
  return json{{"problem", "robots"}, {"status", "optimal"}, {"root", 0}, {"value", 1.0}, {"cost", 2.0},
              {"expanded", 3},       {"nodes", json::array({n0, n1, n2, n3, n4, n5, n6})}};
}

TEST(ReferenceRobotsEvaluator, EdgesOfDifferentEndingSetsAreNotMerged) {
  const auto p = merge_problem();
  {
    const PolicyCheck c = check_policy(*p, merge_policy(), false);
    EXPECT_TRUE(c.ok) << check_report(c);
    EXPECT_NEAR(c.value, 1.0, kCheckEps);
    EXPECT_NEAR(c.cost, 2.0, kCheckEps);
    EXPECT_EQ(c.visits, 7u);
  }
  // The table-alone successor merged into vac-alone's edge (seen alike, at the same minute).
  json policy = merge_policy();
  json& edges = policy["nodes"][0]["edges"];
  edges[1]["probability"] = 0.5;
  edges.erase(2);
  const PolicyCheck c = check_policy(*p, policy, false);
  const std::string at = "node 0 (move(vac,r2) + move(table,r2)): ";
  EXPECT_TRUE(reported(c, at + "no edge for the observation sequence [] at t=2 (ended: table) (p=0.25)")) << check_report(c);
  EXPECT_TRUE(reported(c, at + "edge [] at t=2 (ended: vac) has probability 0.5, recomputed 0.25")) << check_report(c);
  EXPECT_TRUE(reported(c, "node 3 is not reachable from the root")) << check_report(c);
  EXPECT_THROW(simulate_policy(*p, policy, 5, 200), std::runtime_error);
  // The same merged edge sent to node 3 instead (the other robot's): a belief that differs.
  json swapped = merge_policy();
  swapped["nodes"][0]["edges"][1]["target"] = 3;
  swapped["nodes"][0]["edges"][2]["target"] = 2;
  const PolicyCheck d = check_policy(*p, swapped, false);
  EXPECT_TRUE(reported(d, "node 3 (stop(table)): the belief differs from the recomputed one in 2 situation(s)")) << check_report(d);
}

TEST(ReferenceRobotsMonteCarlo, RunsTheHandBuiltPolicies) {
  {
    const auto p = policy_problem();
    const MonteCarloResult r = simulate_policy(*p, robot_policy(), 20250701, 4000);
    EXPECT_EQ(r.runs, 4000);
    EXPECT_GT(r.value_stderr, 0.0);
    EXPECT_LE(std::fabs(r.mean_value - 0.75), 4 * r.value_stderr) << r.mean_value << " +- " << r.value_stderr;
    EXPECT_EQ(r.mean_cost, 2.0);  // every run pays both robots' actions
  }
  {
    const auto p = merge_problem();
    const MonteCarloResult r = simulate_policy(*p, merge_policy(), 20250702, 2000);
    EXPECT_EQ(r.mean_value, 1.0);
    EXPECT_EQ(r.mean_cost, 2.0);
  }
}

TEST(ReferenceRobotsMonteCarlo, RefusesAChoiceThatDoesNotFitTheRobots) {
  const auto p = policy_problem();
  json policy = robot_policy();
  // The busy vac given an option at node 1.
  policy["nodes"][1]["choice"] = json::array({pick("vac", "stop"), pick("table", "stop")});
  EXPECT_THROW(simulate_policy(*p, policy, 1, 10), std::runtime_error);
  // The table left out at node 0.
  json left = robot_policy();
  left["nodes"][0]["choice"] = json::array({pick("vac", "inc(vac)")});
  EXPECT_THROW(simulate_policy(*p, left, 1, 10), std::runtime_error);
}

TEST(ReferenceRobotsEvaluator, TheOptimumOfTheHandBuiltProblemIsAtLeastThePolicys) {
  // The brute force over the same problem: the table's move is worth 0.5 for sure, she is home
  // only while she walks (until 5), so the best ends by then: move the table (2 minutes) and stop
  // at 2 with both goals, value 1, cost 1.
  const auto p = policy_problem();
  ReferenceSolver solver(*p, false);
  const RefValue v = solver.solve_initial();
  EXPECT_NEAR(v.value, 1.0, 1e-12);
  EXPECT_NEAR(v.cost, 1.0, 1e-12);
  EXPECT_EQ(solver.model().choice_text(only_initial(solver.model()), v.choice), "stop(vac) + move(table,r2)");
}

// --- The real search -----------------------------------------------------------------------------

/// Plans `p` with the real search and checks its policy: the JSON has the robots' fields, the
/// evaluator accepts it, Monte Carlo's means are within 4 standard errors of its value and cost
/// and, when `brute` is set, the brute-force optimum over the reference has its value and cost.
json plan_and_check(const Problem& p, std::uint64_t seed, bool brute = true) {
  Search search(p, {});
  EXPECT_EQ(search.solve(), SearchStatus::Optimal);
  const Policy policy = extract_policy(search);
  const json doc = json::parse(policy_json(policy, search));
  if (p.several_robots()) {
    const std::string root = doc.at("nodes").at(0).at("action").get<std::string>();
    if (root != "success" && root != "failure") {
      EXPECT_TRUE(doc.at("nodes").at(0).contains("choice")) << "the policy JSON has no joint choices";
    }
    EXPECT_TRUE(doc.at("nodes").at(0).at("belief").at(0).contains("robots")) << "the policy JSON has no robots";
  }
  const PolicyCheck check = check_policy(p, doc, false);
  EXPECT_TRUE(check.ok) << check_report(check);
  EXPECT_NEAR(check.value, doc.at("value").get<double>(), kCheckEps);
  EXPECT_NEAR(check.cost, doc.at("cost").get<double>(), kCheckEps);
  const MonteCarloResult mc = simulate_policy(p, doc, seed, 4000);
  EXPECT_LE(std::fabs(mc.mean_value - check.value), 4 * mc.value_stderr + 1e-12) << mc.mean_value << " +- " << mc.value_stderr;
  EXPECT_LE(std::fabs(mc.mean_cost - check.cost), 4 * mc.cost_stderr + 1e-12) << mc.mean_cost << " +- " << mc.cost_stderr;
  if (brute) {
    ReferenceSolver solver(p, false);
    const RefValue best = solver.solve_initial();
    EXPECT_NEAR(doc.at("value").get<double>(), best.value, kCheckEps);
    EXPECT_NEAR(doc.at("cost").get<double>(), best.cost, kCheckEps);
    // The root's choice too, where the optimum is unique up to the tie order both follow.
    EXPECT_EQ(doc.at("nodes").at(0).at("action").get<std::string>(),
              best.ends ? (best.value > kCheckEps ? "success" : "failure")
                        : solver.model().choice_text(canonical_belief(solver.model().initial()).front().first, best.choice));
  }
  return doc;
}

TEST(ReferenceRobotsSearch, TheSearchPlansTheHandComputedProblems) {
  const std::string four = "goals:\n  - {name: four, formula: \"n >= 4\", weight: 1}\nhorizon: 10\n";
  {
    SCOPED_TRACE("ties: the table counts alone");
    const json doc = plan_and_check(*robots_problem({.schemas = {"inc", "dbl"}, .extra = four}), 1);
    EXPECT_EQ(doc.at("nodes").at(0).at("action"), "stop(vac) + inc(table)");
  }
  {
    SCOPED_TRACE("ties, the robots declared the other way round");
    const json doc = plan_and_check(*robots_problem({.robots = {"table", "vac"}, .schemas = {"inc", "dbl"}, .extra = four}), 2);
    EXPECT_EQ(doc.at("nodes").at(0).at("action"), "stop(table) + inc(vac)");
  }
  {
    SCOPED_TRACE("the horizon");
    const json doc = plan_and_check(
        *robots_problem({.schemas = {"inc", "dbl", "move"},
                         .extra = "goals:\n  - {name: counted, formula: \"n >= 2\", weight: 0.5}\n"
                                  "  - {name: moved, formula: \"at(table) = r2\", weight: 0.5}\nhorizon: 2\n"}),
        3);
    EXPECT_EQ(doc.at("value"), 1.0);
    EXPECT_EQ(doc.at("cost"), 2.0);
  }
  {
    SCOPED_TRACE("the hand-built policy's problem");
    plan_and_check(*policy_problem(), 4);
  }
  {
    SCOPED_TRACE("edges apart in who ended");
    plan_and_check(*merge_problem(), 5);
  }
}

TEST(ReferenceRobotsSearch, TheSearchAvoidsADeadEndBehindOneBranch) {
  // The split dead end of ANodeWithABusyRobotAndNoAdmissibleChoiceIsADeadEnd: 0.3 at cost 1, not
  // the 0.5 that counting the dead end as worth nothing would give.
  auto p = robots_problem({.schemas = {"move"},
                           .walk = "{1: 0.5, 20: 0.5}",
                           .extra = "constraints:\n  - {name: c, formula: \"not (at(vac) = r2 and h-at = r2)\"}\n"
                                    "goals:\n  - {name: v, formula: \"at(vac) = r2\", weight: 0.7}\n"
                                    "  - {name: t, formula: \"at(table) = r2\", weight: 0.3}\nhorizon: 10\n"});
  set_durations(*p, "move(vac,r1)", {{4, 1.0}});
  set_durations(*p, "move(vac,r2)", {{4, 1.0}});
  const json doc = plan_and_check(*p, 6);
  EXPECT_NEAR(doc.at("value").get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(doc.at("cost").get<double>(), 1.0, 1e-12);
}

TEST(ReferenceRobotsSearch, OneDeclaredRobotPlansAsTheImplicitRobot) {
  const auto declared = problem_from_yaml(one_robot(true));
  const auto implicit = problem_from_yaml(one_robot(false));
  ASSERT_TRUE(declared && implicit);
  const json d = plan_and_check(*declared, 7), i = plan_and_check(*implicit, 7);
  EXPECT_EQ(d.at("value"), i.at("value"));
  EXPECT_EQ(d.at("cost"), i.at("cost"));
  EXPECT_EQ(d.at("expanded"), i.at("expanded"));
  EXPECT_EQ(d.at("nodes").size(), i.at("nodes").size());
  EXPECT_FALSE(d.at("nodes").at(0).contains("choice"));  // the one-robot JSON
  EXPECT_FALSE(d.at("nodes").at(0).at("belief").at(0).contains("robots"));
}

TEST(ReferenceRobotsSearch, TheShippedTwoRobotExamplesCheck) {
  {
    SCOPED_TRACE("scenarios/three-rooms/two-robots.yaml");
    const auto p = problem_from_yaml(read_source("scenarios/three-rooms/two-robots.yaml"));
    ASSERT_TRUE(p);
    const json doc = plan_and_check(*p, 8);  // the brute force too: 0.3 s
    EXPECT_NEAR(doc.at("value").get<double>(), 1.0, 1e-9);  // as the file says
    EXPECT_NEAR(doc.at("cost").get<double>(), 9.5, 1e-9);
  }
  {
    SCOPED_TRACE("scenarios/peis-home/two-residents-two-robots.yaml");
    const auto p = problem_from_yaml(read_source("scenarios/peis-home/two-residents-two-robots.yaml"));
    ASSERT_TRUE(p);
    const json doc = plan_and_check(*p, 9);  // the brute force too: 18 289 beliefs, 0.6 s
    EXPECT_NEAR(doc.at("value").get<double>(), 0.9, 1e-9);  // as the file says
  }
}


/// Generated problems of the test home: two or three robots in a random declaration order, some
/// of the schemas, each grounded robot action of 1 or 2 duration points, her walk fixed or
/// uncertain, a constraint or none, random goals and horizon. The search must find the brute
/// force's value and cost, and its policy must pass the evaluator and Monte Carlo.
TEST(ReferenceRobotsSearch, GeneratedProblemsAgreeWithTheBruteForce) {
  std::mt19937_64 rng(20260101);
  auto below = [&](std::size_t n) { return static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)); };
  const std::vector<std::string> walks{"3", "5", "{2: 0.5, 4: 0.5}", "{1: 0.3, 6: 0.7}"};
  const std::vector<std::string> constraints{
      "", "not (at(vac) = r2 and h-at = r2)", "not (n >= 3 and h-at = r1)",
      "not (at(vac) = r2 and at(table) = r2)"};
  const std::vector<std::string> goals{"n >= 3", "at(table) = r2", "at(vac) = r2", "saw = r2", "last = vac", "n >= 2"};
  int acting = 0, branching = 0, several_ends = 0, stops_while_busy = 0;
  for (int k = 0; k < 60; ++k) {
    HomeSetup setup;
    setup.robots = {"vac", "table"};
    const bool three = below(4) == 0;
    if (three) setup.robots.push_back("arm");
    std::shuffle(setup.robots.begin(), setup.robots.end(), rng);
    setup.schemas.clear();
    for (const std::string schema : {"inc", "dbl", "move", "look"})
      if (below(2) == 0) setup.schemas.push_back(schema);
    if (setup.schemas.empty()) setup.schemas.push_back("move");
    if (three)
      while (setup.schemas.size() > 2) setup.schemas.erase(setup.schemas.begin() + static_cast<std::ptrdiff_t>(below(setup.schemas.size())));
    setup.walk = walks[below(walks.size())];
    const std::string c = constraints[below(constraints.size())];
    if (!c.empty()) setup.extra += "constraints:\n  - {name: c, formula: \"" + c + "\"}\n";
    // Goals with weights summing to 1: a few of the list, with n >= 1 (always met) among them.
    std::vector<std::pair<std::string, std::size_t>> chosen{{"n >= 1", 1}};
    for (const std::string& g : goals)
      if (below(3) == 0) chosen.emplace_back(g, 1 + below(4));
    std::size_t total = 0;
    for (const auto& g : chosen) total += g.second;
    setup.extra += "goals:\n";
    for (std::size_t g = 0; g < chosen.size(); ++g) {
      std::ostringstream w;
      w.precision(17);
      w << static_cast<double>(chosen[g].second) / static_cast<double>(total);
      setup.extra += "  - {name: g" + std::to_string(g) + ", formula: \"" + chosen[g].first + "\", weight: " + w.str() + "}\n";
    }
    if (below(4) == 0) setup.extra += "require-agendas: completed\n";
    setup.extra += "horizon: " + std::to_string(5 + below(4)) + "\n";
    auto p = robots_problem(setup);
    for (Action& a : p->robot_actions) {
      const Time first = static_cast<Time>(1 + below(3));
      if (below(2) == 0) {
        a.durations = {{first, 0.5}, {static_cast<Time>(first + 1 + below(2)), 0.5}};
        a.duration = max_duration(a.durations);
      } else {
        a.durations.clear();
        a.duration = first;
      }
    }
    SCOPED_TRACE("problem " + std::to_string(k) + ":\n" + yaml(setup));
    const json doc = plan_and_check(*p, 100 + static_cast<std::uint64_t>(k));
    if (doc.at("nodes").size() > 1) ++acting;
    for (const json& n : doc.at("nodes")) {
      if (n.at("edges").size() > 1) ++branching;
      std::set<std::vector<std::string>> ended;
      for (const json& e : n.at("edges")) ended.insert(e.at("ended").get<std::vector<std::string>>());
      if (ended.size() > 1) ++several_ends;
      const std::string action = n.at("action").get<std::string>();
      if (action != "success" && action != "failure" && n.contains("choice")) {
        bool all_stop = true;
        for (const json& o : n.at("choice")) all_stop = all_stop && o.at("action") == "stop";
        if (all_stop) ++stops_while_busy;
      }
    }
  }
  // Most generated policies act, some branch, and on who ended too.
  EXPECT_GT(acting, 30);
  EXPECT_GT(branching, 10);
  EXPECT_GT(several_ends, 0);
  EXPECT_GT(stops_while_busy, 3);
  std::printf("generated: %d policies act, %d nodes branch, %d on who ended, %d stop while a robot is busy\n", acting,
              branching, several_ends, stops_while_busy);
}

}  // namespace
}  // namespace cohabit::planner
