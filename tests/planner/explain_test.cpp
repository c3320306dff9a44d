// Why a plan fails (planner/explain.h, issue 15): the diagnosis names the causes, and each named
// cause is checked to be true of the problem: removing the named constraint raises the value,
// the named minute is where the robot's admissible actions run out, the named constraint alone
// forbids the actions it is said to forbid, a lost goal comes back with a longer horizon.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "planner/explain.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::problem_from_yaml;
using testing::source_path;

std::string read(const std::string& rel) {
  std::ifstream in(source_path(rel));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `yaml` without the constraint named `name` (its `- name:` line and the formula line after it).
std::string without_constraint(const std::string& yaml, const std::string& name) {
  return std::regex_replace(yaml, std::regex("  - name: " + name + "\n    formula: [^\n]*\n"), "");
}

double value_of(const std::string& yaml) {
  const auto p = problem_from_yaml(yaml);
  if (!p) return -1;
  Search s(*p, {});
  s.solve();
  return s.node(s.root()).value;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string summary_text(const Explanation& e) {
  std::string out;
  for (const std::string& line : explanation_summary(e)) out += line + "\n";
  return out;
}

/// Every robot action in `b` is inadmissible.
bool no_admissible_action(Space& space, BeliefId b) {
  for (std::size_t a = 0; a < space.problem().robot_actions.size(); ++a)
    if (space.expand(b, static_cast<std::int32_t>(a)).status == ExpandStatus::Ok) return false;
  return true;
}

/// Each breach is true of the semantics: in the dead end's situations of the breach's agendas,
/// the named constraint alone (as a fresh `always`: the test problems' constraints are state
/// formulas) forbids the action.
void expect_breaches_true(const Problem& p, Space& space, const DeadEnd& d) {
  std::vector<Space::Branch> out;
  for (const ActionBlock& block : d.actions) {
    const auto a = static_cast<std::int32_t>(std::find_if(p.robot_actions.begin(), p.robot_actions.end(),
                                                          [&](const Action& x) { return x.name == block.action; }) -
                                             p.robot_actions.begin());
    for (const Breach& br : block.breaches) {
      const auto c = std::find_if(p.constraints.begin(), p.constraints.end(),
                                  [&](const NamedFormula& x) { return x.name == br.constraint; });
      ASSERT_NE(c, p.constraints.end()) << br.constraint;
      bool forbidden_somewhere = false;
      for (const Weighted& w : space.belief(d.belief)) {
        Situation s = space.situation(w.situation);
        s.ic = c->formula;
        forbidden_somewhere = forbidden_somewhere || space.transition(s, a, out) == ExpandStatus::Violates;
        s.ic = FormulaPool::kTrue;
        EXPECT_NE(space.transition(s, a, out), ExpandStatus::Violates) << block.action;
      }
      EXPECT_TRUE(forbidden_somewhere) << block.action << " is said to break " << br.constraint;
    }
  }
}

TEST(Explain, InitialSituationViolatingAConstraintIsNamed) {
  const std::string yaml = read("tests/data/explain/initial-violation.yaml");
  const auto p = problem_from_yaml(yaml);
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  const Explanation e = explain(s);
  EXPECT_DOUBLE_EQ(e.value, 0);
  EXPECT_EQ(s.stats().expanded, 1u);
  ASSERT_EQ(e.initial.size(), 1u);
  EXPECT_EQ(e.initial[0].constraint, "the-dock-is-in-the-hall");
  EXPECT_EQ(e.initial[0].agendas, (std::vector<std::string>{"early", "late"}));
  const std::string text = summary_text(e);
  EXPECT_TRUE(contains(text, "the initial situation violates the-dock-is-in-the-hall in agendas early, late")) << text;
  EXPECT_TRUE(contains(text, "robot-in=dock human-in=hall")) << text;
  // True: without that constraint the problem is solvable; without the other one it is not.
  EXPECT_DOUBLE_EQ(value_of(without_constraint(yaml, "the-dock-is-in-the-hall")), 1.0);
  EXPECT_DOUBLE_EQ(value_of(without_constraint(yaml, "never-in-the-same-room")), 0.0);
}

TEST(Explain, DeadEndTheHumanWalksIntoAtMinuteOneIsNamed) {
  const std::string yaml = read("tests/data/explain/dead-end.yaml");
  const auto p = problem_from_yaml(yaml);
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  const Explanation e = explain(s);
  EXPECT_TRUE(e.initial.empty());
  ASSERT_TRUE(e.dead_end);
  EXPECT_EQ(e.dead_end->minute, 0);
  EXPECT_EQ(e.dead_end->agendas(), std::vector<std::string>{"early"});
  ASSERT_FALSE(e.dead_end->actions.empty());
  for (const ActionBlock& a : e.dead_end->actions) {
    ASSERT_EQ(a.breaches.size(), 1u) << a.action;
    EXPECT_EQ(a.breaches[0].constraint, "the-dock-is-in-the-hall");
    EXPECT_EQ(a.breaches[0].trigger, "go(hall)");
    EXPECT_EQ(a.breaches[0].minute, 1);
    EXPECT_EQ(a.breaches[0].agendas, std::vector<std::string>{"early"});
  }
  const std::string text = summary_text(e);
  EXPECT_TRUE(contains(text, "by minute 0")) << text;
  EXPECT_TRUE(contains(text, "in agenda early (go(hall) under way): go(hall) ends at minute 1 with robot-in=dock "
                             "human-in=hall, which the-dock-is-in-the-hall forbids")) << text;
  // True: the root is where the admissible actions run out; each breach holds; the constraint
  // and the agenda named are the cause.
  EXPECT_EQ(e.dead_end->belief, s.root());
  EXPECT_TRUE(no_admissible_action(s.space(), s.root()));
  expect_breaches_true(*p, s.space(), *e.dead_end);
  EXPECT_DOUBLE_EQ(value_of(without_constraint(yaml, "the-dock-is-in-the-hall")), 1.0);
  EXPECT_DOUBLE_EQ(value_of(std::regex_replace(yaml, std::regex("actions: \\[go\\(hall\\), go\\(kitchen\\), cook\\]"),
                                               "actions: [sleep, go(hall), go(kitchen), cook]")),
                   1.0);
}

TEST(Explain, PeisSixAgendasWithOnlyRelaxObservableSaysWhichAgendaAndMinute) {
  // The test run's six agendas, but the robot sees only the end of RELAX (tv-on = false): it no
  // longer sees the human's walks.
  const std::string yaml = std::regex_replace(read("scenarios/peis-home/test-run-problem.yaml"),
                                              std::regex("\n    observe: \\[\"human-in = to\"\\]"), "");
  ASSERT_FALSE(contains(yaml, "observe: [\"human-in = to\"]"));
  const auto p = problem_from_yaml(yaml);
  ASSERT_TRUE(p);
  Search s(*p, {});
  ASSERT_EQ(s.solve(), SearchStatus::Optimal);
  const Explanation e = explain(s);
  EXPECT_DOUBLE_EQ(e.value, 0);
  ASSERT_TRUE(e.dead_end);
  EXPECT_TRUE(e.complete);
  const DeadEnd& d = *e.dead_end;
  EXPECT_EQ(s.space().robot_time(d.belief), d.minute);
  EXPECT_TRUE(no_admissible_action(s.space(), d.belief));
  ASSERT_FALSE(d.agendas().empty());
  expect_breaches_true(*p, s.space(), d);
  const std::string text = summary_text(e);
  EXPECT_TRUE(contains(text, "by minute " + std::to_string(d.minute))) << text;
  EXPECT_TRUE(contains(text, "agenda " + d.agendas().front()) || contains(text, "agendas " + d.agendas().front())) << text;
  EXPECT_TRUE(contains(text, "never-in-the-same-room")) << text;
  // Each agenda's first blocking point is a real dead end no later than the one the robot cannot avoid.
  ASSERT_FALSE(e.per_agenda.empty());
  for (const auto& [agenda, first] : e.per_agenda) {
    EXPECT_LE(first.minute, d.minute) << agenda;
    EXPECT_TRUE(no_admissible_action(s.space(), first.belief)) << agenda;
    const std::vector<std::string> names = first.agendas();
    EXPECT_NE(std::find(names.begin(), names.end(), agenda), names.end()) << agenda;
  }
}

constexpr const char* kFlat = R"yaml(
problem: far-bedroom
types: {room: {}, location: {includes: [room]}}
objects: {room: [hall, kitchen, bedroom], location: [dock]}
functions: {robot-in: location, human-in: location, "dirt(room)": int 0..9, "adjacent(location, location)": bool}
robot-actions:
  - {action: "robot-move(to: location)", precondition: "adjacent(robot-in, to)", duration: 2, cost: 1, effects: ["robot-in := to"]}
  - {action: "robot-clean(r: room)", precondition: "dirt(r) > 0 and robot-in = r", duration: 4, cost: 2, effects: ["dirt(r) := dirt(r) - 1"]}
human-actions:
  - {action: sleep, duration: 30}
agendas:
  - {name: asleep, probability: 1, actions: [sleep]}
initial-state:
  robot-in: dock
  human-in: HUMAN
  dirt(bedroom): 1
  adjacent(dock, hall): true
  adjacent(hall, dock): true
  adjacent(hall, bedroom): true
  adjacent(bedroom, hall): true
constraints:
  - {name: never-in-the-same-room, formula: "forall r: (not((robot-in=r)and(human-in=r)))"}
goals:
  - {name: bedroom-clean, formula: "dirt(bedroom) = 0", weight: 1}
)yaml";

std::string flat(const std::string& human, const std::string& horizon) {
  std::string y = std::regex_replace(kFlat, std::regex("HUMAN"), human);
  return horizon.empty() ? y : y + "horizon: " + horizon + "\n";
}

TEST(Explain, GoalsUnreachableWithinAShortHorizon) {
  // Two moves to the bedroom take until minute 4; with horizon 3 no clean can start.
  const auto p = problem_from_yaml(flat("kitchen", "3"));
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  const Explanation e = explain(s);
  EXPECT_FALSE(e.dead_end);
  ASSERT_EQ(e.goals.size(), 1u);
  EXPECT_EQ(e.goals[0].goal, "bedroom-clean");
  EXPECT_EQ(e.goals[0].why, LostGoal::Why::Horizon);
  EXPECT_DOUBLE_EQ(e.goals[0].lost, 1.0);
  const std::string text = summary_text(e);
  EXPECT_TRUE(contains(text, "goal bedroom-clean unreachable within the horizon (minute 3)")) << text;
  // True: with the robot's time for two moves the clean can start.
  EXPECT_DOUBLE_EQ(value_of(flat("kitchen", "5")), 1.0);
}

TEST(Explain, GoalsReachableOnlyThroughForbiddenSituations) {
  // The human sleeps in the bedroom through the horizon: cleaning it means sharing it.
  const auto p = problem_from_yaml(flat("bedroom", "20"));
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  const Explanation e = explain(s);
  ASSERT_EQ(e.goals.size(), 1u);
  EXPECT_EQ(e.goals[0].why, LostGoal::Why::Constraints);
  EXPECT_TRUE(contains(summary_text(e), "goal bedroom-clean reachable only through situations the constraints forbid"));
  // True: with the constraint made vacuous the bedroom is cleaned.
  const std::string vacuous = std::regex_replace(flat("bedroom", "20"), std::regex("forall r: \\(not\\(\\(robot-in=r\\)and\\(human-in=r\\)\\)\\)"), "true");
  ASSERT_NE(vacuous, flat("bedroom", "20"));
  EXPECT_DOUBLE_EQ(value_of(vacuous), 1.0);
}

TEST(Explain, BestValueIsSilent) {
  const auto p = problem_from_yaml(flat("kitchen", "10"));
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  ASSERT_DOUBLE_EQ(s.node(s.root()).value, 1.0);
  const Explanation e = explain(s);
  EXPECT_TRUE(e.silent());
  EXPECT_TRUE(explanation_summary(e).empty());
  EXPECT_TRUE(explanation_detail(e).empty());
  EXPECT_TRUE(explanation_json(e).is_null());
  EXPECT_EQ(e.examined, 0u);
}

TEST(Explain, ATimeLimitCutsItShortAndSaysSo) {
  // The diagnosis re-expands beliefs at the search's own cost, so cohabit plan bounds it by what
  // is left of --max-seconds: past its limit it stops, claims no proven reason, and says so.
  const auto p = problem_from_yaml(flat("bedroom", "20"));
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  const Explanation full = explain(s);
  ASSERT_TRUE(full.complete);
  ASSERT_EQ(full.stopped_by, StopReason::none);
  ExplainOptions o;
  o.max_seconds = 1e-9;
  const Explanation cut = explain(s, o);
  EXPECT_FALSE(cut.complete);
  ASSERT_EQ(cut.stopped_by, StopReason::seconds);
  EXPECT_DOUBLE_EQ(cut.limit, 1e-9);
  // The lost goal is still named (that needs no re-expansion), without the reason only the
  // reachability checks could prove.
  ASSERT_EQ(cut.goals.size(), 1u);
  EXPECT_EQ(cut.goals[0].goal, full.goals[0].goal);
  EXPECT_DOUBLE_EQ(cut.goals[0].lost, full.goals[0].lost);
  EXPECT_EQ(cut.goals[0].why, LostGoal::Why::Plan);
  EXPECT_TRUE(contains(summary_text(cut), "(the diagnosis stopped at its time limit of 1e-09 s, having looked at ")) << summary_text(cut);
  EXPECT_TRUE(contains(explanation_detail(cut), "the diagnosis' time limit of 1e-09 s cut it short"));
  EXPECT_EQ(explanation_json(cut).at("time_limit_seconds").get<double>(), 1e-9);
  EXPECT_FALSE(explanation_json(full).contains("time_limit_seconds"));
  EXPECT_FALSE(explanation_json(cut).contains("memory_limit_bytes"));
}

TEST(Explain, AMemoryLimitCutsItShortAndSaysSo) {
  // Its re-expansions grow the search's space: under --max-memory they may add what is left.
  const auto p = problem_from_yaml(flat("bedroom", "20"));
  ASSERT_TRUE(p);
  Search s(*p, {});
  s.solve();
  ExplainOptions o;
  o.max_bytes = 0;
  const Explanation cut = explain(s, o);
  EXPECT_FALSE(cut.complete);
  ASSERT_EQ(cut.stopped_by, StopReason::bytes);
  EXPECT_DOUBLE_EQ(cut.limit, 0);
  ASSERT_EQ(cut.goals.size(), 1u);
  EXPECT_EQ(cut.goals[0].why, LostGoal::Why::Plan);
  EXPECT_TRUE(contains(summary_text(cut), "(the diagnosis stopped at its memory limit of 0.0 MiB, having looked at ")) << summary_text(cut);
  EXPECT_EQ(explanation_json(cut).at("memory_limit_bytes").get<std::uint64_t>(), 0u);
  EXPECT_FALSE(explanation_json(cut).contains("time_limit_seconds"));
  // A limit it stays within changes nothing.
  o.max_bytes = std::size_t{1} << 30;
  const Explanation roomy = explain(s, o);
  EXPECT_TRUE(roomy.complete);
  EXPECT_EQ(roomy.stopped_by, StopReason::none);
  EXPECT_EQ(summary_text(roomy), summary_text(explain(s)));
}

TEST(Explain, ItsTimeIsWhatTheBudgetLeavesButATenthAtLeast) {
  EXPECT_TRUE(std::isinf(explain_within(Termination{}, 5, 0).max_seconds));
  EXPECT_DOUBLE_EQ(explain_within(Termination::seconds(10), 4, 0).max_seconds, 6);
  EXPECT_DOUBLE_EQ(explain_within(Termination::seconds(10), 9.5, 0).max_seconds, 1);
  EXPECT_DOUBLE_EQ(explain_within(Termination::seconds(10), 30, 0).max_seconds, 1);
  EXPECT_EQ(explain_within(Termination::nodes(3), 1, 0).max_beliefs, ExplainOptions{}.max_beliefs);
  Termination memory;
  memory.max_bytes = 1000;
  EXPECT_EQ(explain_within(memory, 0, 400).max_bytes, 600u);
  EXPECT_EQ(explain_within(memory, 0, 950).max_bytes, 100u);
  EXPECT_EQ(explain_within(memory, 0, 5000).max_bytes, 100u);
}

}  // namespace
}  // namespace cohabit::planner
