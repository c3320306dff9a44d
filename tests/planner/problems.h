// Test helper: the shipped example problems (scenarios/vacuum/example.yaml and
// scenarios/moving-table/example.yaml, with their domain files) rebuilt as ProblemSpecs in C++, a
// few variants of them (probabilistic robot outcomes, sensing, uncertain initial states, more
// agendas), and the small builder they are written with. test_planner does not link the YAML
// loader, so problems are written here the way a loader would fill them in.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/grounding.h"
#include "planner/policy.h"
#include "planner/problem.h"
#include "planner/search.h"
#include "planner/spec.h"

namespace cohabit::planner::fixtures {

/// Text / Number located in the fictitious file "fixture.yaml".
inline Text text(std::string s) { return Text{std::move(s), SourceLoc{"fixture.yaml", 1, 1}, 1}; }
inline Number number(double v) { return Number{v, SourceLoc{"fixture.yaml", 1, 1}}; }

/// Builds a ProblemSpec with plain strings.
struct Builder {
  ProblemSpec spec;

  explicit Builder(std::string name) { spec.name = std::move(name); }

  Builder& type(const std::string& name, const std::vector<std::string>& includes = {}) {
    TypeSpec t{text(name), {}};
    for (const auto& i : includes) t.includes.push_back(text(i));
    spec.types.push_back(std::move(t));
    return *this;
  }
  Builder& objects(const std::string& type, const std::vector<std::string>& names) {
    ObjectsSpec o{text(type), {}};
    for (const auto& n : names) o.names.push_back(text(n));
    spec.objects.push_back(std::move(o));
    return *this;
  }
  Builder& function(const std::string& signature, const std::string& range) {
    spec.functions.push_back({text(signature), text(range)});
    return *this;
  }
  Builder& definition(const std::string& name, const std::string& body) {
    spec.definitions.push_back({text(name), text(body)});
    return *this;
  }
  /// An action; `effects` (when given) make its one certain outcome.
  static ActionSpec action(const std::string& signature, const std::string& duration, const std::string& precondition,
                           const std::string& cost, const std::vector<std::string>& effects) {
    ActionSpec a;
    a.signature = text(signature);
    a.duration = text(duration);
    if (!precondition.empty()) a.precondition = text(precondition);
    if (!cost.empty()) a.cost = text(cost);
    if (!effects.empty()) outcome(a, 1.0, effects);
    return a;
  }
  static void outcome(ActionSpec& a, double p, const std::vector<std::string>& effects) {
    OutcomeSpec o{number(p), {}, {}};
    for (const auto& e : effects) o.effects.push_back(text(e));
    a.outcomes.push_back(std::move(o));
  }
  static void observe(ActionSpec& a, const std::string& literal, const std::string& when = "") {
    ObservationSpec o{text(literal), std::nullopt};
    if (!when.empty()) o.when = text(when);
    a.observations.push_back(std::move(o));
  }
  ActionSpec& robot(const std::string& signature, const std::string& duration, const std::string& precondition = "",
                    const std::string& cost = "", const std::vector<std::string>& effects = {}) {
    spec.robot_actions.push_back(action(signature, duration, precondition, cost, effects));
    return spec.robot_actions.back();
  }
  ActionSpec& human(const std::string& signature, const std::string& duration, const std::vector<std::string>& effects = {},
                    const std::vector<std::string>& observations = {}) {
    spec.human_actions.push_back(action(signature, duration, "", "", effects));
    for (const auto& o : observations) observe(spec.human_actions.back(), o);
    return spec.human_actions.back();
  }
  Builder& agenda(const std::string& name, double p, const std::vector<std::string>& actions) {
    AgendaSpec a{text(name), number(p), {}, {}, std::nullopt};
    for (const auto& x : actions) a.actions.push_back(text(x));
    spec.agendas.push_back(std::move(a));
    return *this;
  }
  Builder& init(const std::string& variable, const std::string& value) {
    spec.initial_state.emplace_back(text(variable), text(value));
    return *this;
  }
  Builder& initial(double p, const std::vector<std::pair<std::string, std::string>>& assignments) {
    InitialStateSpec s;
    s.probability = number(p);
    for (const auto& [var, value] : assignments) s.assignments.emplace_back(text(var), text(value));
    spec.initial_states.push_back(std::move(s));
    return *this;
  }
  Builder& goal(const std::string& name, const std::string& formula, double weight) {
    spec.goals.push_back({text(name), text(formula), number(weight), {}});
    return *this;
  }
  Builder& constraint(const std::string& name, const std::string& formula) {
    spec.constraints.push_back({text(name), text(formula), std::nullopt, {}});
    return *this;
  }
  Builder& control(const std::string& name, const std::string& formula) {
    spec.search_control.push_back({text(name), text(formula), std::nullopt, {}});
    return *this;
  }
  Builder& horizon(double h) {
    spec.horizon = number(h);
    return *this;
  }
  Builder& clocks(double robot_time, double human_time) {
    spec.robot_time = number(robot_time);
    spec.human_time = number(human_time);
    return *this;
  }
  Builder& require(AgendaRequirement r) {
    spec.require_agendas = r;
    return *this;
  }
};

/// Grounds `spec`; throws std::runtime_error with the diagnostics when it has errors.
inline std::unique_ptr<Problem> ground_or_throw(const ProblemSpec& spec) {
  Diagnostics d;
  auto p = ground(spec, d);
  if (!p || !d.ok()) throw std::runtime_error("problem '" + spec.name + "' does not ground:\n" + d.format());
  return p;
}

/// scenarios/vacuum/domain.yaml.
inline Builder vacuum_domain(std::string name) {
  Builder b(std::move(name));
  b.type("room").type("location", {"room"});
  b.function("robot-in", "location").function("human-in", "location").function("dirt(room)", "int 0..9");
  b.robot("robot-move(to: location)", "2", "not (robot-in = to)", "1", {"robot-in := to"});
  b.robot("robot-clean(r: room)", "10", "room(r) and dirt(r) > 0 and robot-in = r", "2", {"dirt(r) := dirt(r) - 1"});
  b.robot("robot-wait", "5", "", "0");
  b.robot("robot-wait-long", "20", "", "0");
  b.constraint("never-in-the-same-room", "forall r: (not((robot-in=r)and(human-in=r)))");
  b.control("clean-whenever-possible",
            "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and [next ((dirt(r)=d) and (not "
            "(human-in=r)))]))");
  return b;
}

/// The robot-clean action of a vacuum builder (the second robot action).
inline ActionSpec& vacuum_clean(Builder& b) { return b.spec.robot_actions[1]; }

/// scenarios/vacuum/example.yaml: value 1, cost 11.
inline Builder vacuum_example() {
  Builder b = vacuum_domain("vacuum-morning");
  b.objects("room", {"kitchen", "livingroom", "bedroom"}).objects("location", {"dock"});
  b.human("breakfast", "15", {"dirt(kitchen) := dirt(kitchen) + 1"});
  b.human("go(to: room)", "1", {"human-in := to"}, {"human-in = to"});
  b.human("relax", "50");
  b.human("nap", "45");
  b.agenda("A1", 0.6, {"breakfast", "go(livingroom)", "relax"});
  b.agenda("A2", 0.4, {"breakfast", "go(bedroom)", "nap", "go(livingroom)", "relax"});
  b.init("robot-in", "dock").init("human-in", "kitchen");
  b.init("dirt(kitchen)", "0").init("dirt(livingroom)", "1").init("dirt(bedroom)", "1");
  b.goal("kitchen-clean", "dirt(kitchen) = 0", 0.3);
  b.goal("living-room-clean", "dirt(livingroom) = 0", 0.25);
  b.goal("bedroom-clean", "dirt(bedroom) = 0", 0.25);
  b.goal("back-at-dock", "robot-in = dock", 0.2);
  b.require(AgendaRequirement::Completed);
  return b;
}

/// The vacuum example with a slippery floor: cleaning removes the dirt with probability 0.7 only,
/// and the robot senses the room's dirt afterwards.
inline Builder vacuum_slippery() {
  Builder b = vacuum_example();
  b.spec.name = "vacuum-slippery";
  ActionSpec& clean = vacuum_clean(b);
  clean.outcomes.clear();
  Builder::outcome(clean, 0.7, {"dirt(r) := dirt(r) - 1"});
  Builder::outcome(clean, 0.3, {});
  Builder::observe(clean, "sense dirt(r)");
  return b;
}

/// Two rooms, an uncertain initial state (the bedroom may or may not be dirty, unobserved) and
/// three agendas, one of which never leaves the kitchen; breakfast makes the kitchen dirty only
/// sometimes, and the human's moves are seen only when he goes to the bedroom. The robot can look at
/// the dirt of the room it is in. Horizon 40, the agendas must be finished.
inline Builder vacuum_uncertain() {
  Builder b = vacuum_domain("vacuum-uncertain");
  b.objects("room", {"kitchen", "bedroom"}).objects("location", {"dock"});
  Builder::observe(b.robot("robot-look(r: room)", "1", "robot-in = r", "0"), "sense dirt(r)");
  ActionSpec& breakfast = b.human("breakfast", "8");
  Builder::outcome(breakfast, 0.5, {"dirt(kitchen) := dirt(kitchen) + 1"});
  Builder::outcome(breakfast, 0.5, {});
  ActionSpec& go = b.human("go(to: room)", "1", {"human-in := to"});
  Builder::observe(go, "human-in = to", "human-in = bedroom");
  b.human("rest", "12");
  b.agenda("stay", 0.5, {"breakfast", "rest"});
  b.agenda("bed", 0.3, {"breakfast", "go(bedroom)", "rest"});
  b.agenda("back", 0.2, {"go(bedroom)", "go(kitchen)", "rest"});
  b.init("robot-in", "dock").init("human-in", "kitchen").init("dirt(kitchen)", "0");
  b.initial(0.6, {{"dirt(bedroom)", "1"}});
  b.initial(0.4, {{"dirt(bedroom)", "0"}});
  b.goal("kitchen-clean", "dirt(kitchen) = 0", 0.4);
  b.goal("bedroom-clean", "dirt(bedroom) = 0", 0.4);
  b.goal("back-at-dock", "robot-in = dock", 0.2);
  b.horizon(40);
  b.require(AgendaRequirement::Completed);
  return b;
}

/// scenarios/moving-table/domain.yaml.
inline Builder moving_table_domain(std::string name) {
  Builder b(std::move(name));
  b.type("room").type("location", {"room"});
  b.function("robot-in", "location").function("human-in", "location").function("fridge-in", "room");
  b.function("human-wants-drink", "bool").function("robot-has-drink", "bool").function("request-time", "int 0..100000");
  b.definition("time-elapsed-since-request", "time - request-time");
  b.robot("robot-move(to: location)", "2", "not (robot-in = to)", "2", {"robot-in := to"});
  b.robot("robot-stay", "5", "", "2");
  b.robot("robot-sleep", "15", "", "1");
  b.robot("robot-get-drink", "2", "robot-in = fridge-in and not robot-has-drink", "1", {"robot-has-drink := true"});
  b.robot("robot-deliver", "1", "robot-has-drink and human-wants-drink and robot-in = human-in", "1",
          {"robot-has-drink := false", "human-wants-drink := false"});
  b.constraint("drink-within-ten-minutes", "always ((not(human-wants-drink=t)) or (time-elapsed-since-request<=10))");
  b.control("purposeful-moves",
            "always (forall l in location: ((robot-in != l) and next (robot-in = l)) implies (l = dock or (l = "
            "human-in and human-wants-drink) or (l = fridge-in and not robot-has-drink)))");
  return b;
}

/// scenarios/moving-table/example.yaml: value 1, cost 11.5.
inline Builder moving_table_example() {
  Builder b = moving_table_domain("moving-table-afternoon");
  b.objects("room", {"kitchen", "livingroom", "bedroom"}).objects("location", {"dock"});
  b.human("read", "20");
  b.human("go(to: room)", "1", {"human-in := to"});
  b.human("start-tv", "3", {"human-wants-drink := true", "request-time := time"}, {"human-wants-drink = true"});
  b.human("watch-tv", "40");
  b.human("nap", "40");
  b.agenda("tv", 0.5, {"read", "start-tv", "watch-tv"});
  b.agenda("nap", 0.5, {"read", "go(bedroom)", "nap"});
  b.init("robot-in", "dock").init("human-in", "livingroom").init("fridge-in", "kitchen");
  b.init("human-wants-drink", "false").init("robot-has-drink", "false").init("request-time", "0");
  b.goal("docked", "robot-in = dock", 1.0);
  b.require(AgendaRequirement::Completed);
  return b;
}

/// The moving table whose drink-fetching may fail (the fridge sticks: 0.25) and is sensed, with
/// three agendas.
inline Builder moving_table_sticky() {
  Builder b = moving_table_example();
  b.spec.name = "moving-table-sticky";
  ActionSpec& get = b.spec.robot_actions[3];
  get.outcomes.clear();
  Builder::outcome(get, 0.75, {"robot-has-drink := true"});
  Builder::outcome(get, 0.25, {});
  Builder::observe(get, "sense robot-has-drink");
  b.spec.agendas.clear();
  b.agenda("tv", 0.4, {"read", "start-tv", "watch-tv"});
  b.agenda("nap", 0.4, {"read", "go(bedroom)", "nap"});
  b.agenda("early-tv", 0.2, {"start-tv", "watch-tv"});
  return b;
}

/// A solved problem's policy as JSON, with the root's value and cost.
struct Planned {
  nlohmann::json policy;
  double value = 0;
  double cost = 0;
};

/// Solves `p` (with or without search control, pruned or brute force) and writes its policy.
inline Planned plan(const Problem& p, bool use_control, bool prune = true) {
  SearchOptions o;
  o.use_control = use_control;
  o.prune = prune;
  Search s(p, o);
  s.solve();
  const Policy policy = extract_policy(s);
  return {nlohmann::json::parse(policy_json(policy, s)), policy.root().value, policy.root().cost};
}

}  // namespace cohabit::planner::fixtures
