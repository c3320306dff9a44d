#include "executor/scenario_check.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <set>
#include <string>

#include "planner/reference.h"
#include "planner/suggest.h"
#include "sim/geometry.h"
#include "sim/motion.h"
#include "sim/world.h"

namespace cohabit::executor {

namespace {

using planner::SourceLoc;
using planner::Value;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string number_text(double v) { return sim::format_number(v); }

/// The checker of one scenario: its inputs, and the set of (activity, kind) already reported so
/// that an action that occurs in six agendas is reported once.
class Checker {
 public:
  Checker(const planner::Problem& problem, const sim::FloorPlan& plan, const ScenarioDef& def,
          const ScenarioSources& where, planner::Diagnostics& diags)
      : problem_(problem), plan_(plan), def_(def), where_(where), diags_(diags) {}

  void error(const SourceLoc& at, std::string message) {
    diags_.error(at.line > 0 ? at : where_.file, std::move(message));
    ok_ = false;
  }
  /// error() once per activity and kind of problem.
  void error_once(const std::string& activity, const char* kind, const SourceLoc& at, std::string message) {
    if (reported_.insert(activity + '\n' + kind).second) error(at, std::move(message));
  }
  [[nodiscard]] bool ok() const { return ok_; }

  [[nodiscard]] const ActivitySources* sources(const std::string& activity) const {
    const auto it = where_.per_activity.find(activity);
    return it == where_.per_activity.end() ? nullptr : &it->second;
  }
  [[nodiscard]] SourceLoc place_loc(const std::string& activity) const {
    const ActivitySources* s = sources(activity);
    return s && s->place.line > 0 ? s->place : where_.activities;
  }

  void agenda_and_names();
  void places_and_appliances();
  void initial_positions();
  void dock();
  void walk_agendas(std::vector<std::string>& notes);

 private:
  /// The room (index into plan_.rooms) a planner object stands for, or -1.
  [[nodiscard]] int room_of_object(Value v) const {
    if (v < 0 || static_cast<std::size_t>(v) >= problem_.objects.size()) return -1;
    const auto spot = sim::resolve_place(plan_, problem_.objects[static_cast<std::size_t>(v)]);
    return spot ? spot->room : -1;
  }
  void check_step(const planner::Action& action, const std::vector<Value>& before, const std::vector<Value>& after);

  const planner::Problem& problem_;
  const sim::FloorPlan& plan_;
  const ScenarioDef& def_;
  const ScenarioSources& where_;
  planner::Diagnostics& diags_;
  std::set<std::string> reported_;
  bool ok_ = true;
};

void Checker::agenda_and_names() {
  std::vector<std::string> agendas;
  for (const planner::Agenda& a : problem_.agendas) agendas.push_back(a.name);
  if (!def_.true_agenda.empty() && std::find(agendas.begin(), agendas.end(), def_.true_agenda) == agendas.end()) {
    std::string names;
    for (const std::string& a : agendas) names += (names.empty() ? "" : ", ") + a;
    error(where_.agenda, "the problem has no agenda " + quoted(def_.true_agenda) + " (it has " + names + ")");
  }
  std::vector<std::string> actions;
  for (const planner::Action& a : problem_.human_actions) actions.push_back(a.name);
  // The grounder keeps only the instances the agendas use: `go(bedroom)` is fine beside `go(hall)`.
  const auto base = [](const std::string& n) { return n.substr(0, n.find('(')); };
  for (const auto& entry : def_.places) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
    const std::string& name = entry.first;
    if (std::find(actions.begin(), actions.end(), name) != actions.end()) continue;
    if (name.find('(') != std::string::npos &&
        std::any_of(actions.begin(), actions.end(), [&](const std::string& a) { return base(a) == base(name); }))
      continue;
    const ActivitySources* s = sources(name);
    error(s ? s->key : where_.activities, "the problem has no human action " + quoted(name) +
                                              planner::did_you_mean(name, actions));
  }
  // Every action of every agenda needs a place: --agenda may choose any of them.
  for (const planner::Agenda& a : problem_.agendas)
    for (const std::int32_t i : a.actions) {
      const std::string& name = problem_.human_actions[static_cast<std::size_t>(i)].name;
      if (!def_.places.count(name))
        error_once(name, "missing", where_.activities,
                   "no place for the human action " + quoted(name) + " of agenda " + quoted(a.name) +
                       " (add it under human: activities:)");
    }
}

void Checker::places_and_appliances() {
  for (const auto& entry : def_.places) {
    const std::string& name = entry.first;  // no structured binding: captured below (clang 14)
    const auto& place = entry.second;
    const ActivitySources* s = sources(name);
    const std::optional<sim::PlaceSpot> spot = sim::resolve_place(plan_, place.place);
    if (!spot) {
      error(place_loc(name), "the home has no room or item " + quoted(place.place) + " (the place of " + quoted(name) + ")");
      continue;
    }
    if (place.appliance.empty()) continue;
    const SourceLoc at = s && s->appliance.line > 0 ? s->appliance : place_loc(name);
    const auto item = std::find_if(plan_.items.begin(), plan_.items.end(),
                                   [&](const sim::Item& i) { return i.name == place.appliance; });
    if (item == plan_.items.end()) {
      const bool room = sim::room_index(plan_, place.appliance) >= 0;
      error(at, room ? quoted(place.appliance) + " is a room, not an appliance (the appliance of " + quoted(name) +
                           " must be an item of kind tv, stove, fridge or other)"
                     : "the home has no item " + quoted(place.appliance) + " (the appliance of " + quoted(name) + ")");
      continue;
    }
    if (!is_appliance(item->kind)) {
      error(at, quoted(place.appliance) + " is a " + std::string(sim::to_string(item->kind)) +
                    ", not an appliance (the appliance of " + quoted(name) + " must be an item of kind tv, stove, fridge or other)");
      continue;
    }
    const int room = sim::room_at(plan_, item->position);
    if (room >= 0 && spot->room >= 0 && room != spot->room)
      error(at, "the " + quoted(place.appliance) + " is in " + quoted(plan_.rooms[static_cast<std::size_t>(room)].name) +
                    ", but " + quoted(name) + " happens in " + quoted(plan_.rooms[static_cast<std::size_t>(spot->room)].name) +
                    " (at " + quoted(place.place) + ")");
  }
}

void Checker::initial_positions() {
  const int robot_fn = find_function(problem_, def_.mapping.robot_in, 0);
  const int human_fn = find_function(problem_, def_.mapping.human_in, 0);
  for (const planner::InitialState& is : problem_.initial_states) {
    for (const auto& [fn, robot] : {std::pair{robot_fn, true}, std::pair{human_fn, false}}) {
      const std::string who = robot ? "robot" : "human";
      if (fn < 0) continue;
      const planner::Function& f = problem_.functions[static_cast<std::size_t>(fn)];
      if (f.range.kind != planner::Range::Kind::Object) continue;
      const Value v = is.values[static_cast<std::size_t>(f.first_slot)];
      const std::string& object = problem_.objects[static_cast<std::size_t>(v)];
      if (robot && object == def_.mapping.dock_object) {
        if (!plan_.dock)
          error_once(object, "dock", where_.home,
                     "the problem starts the robot on the dock (" + f.name + ": " + object + "), but the home " +
                         where_.home_file + " has no dock");
        continue;
      }
      if (room_of_object(v) < 0)
        error_once(object, who.c_str(), where_.problem,
                   "the problem starts the " + who + " in " + quoted(object) + " (" + f.name +
                       "), which is no room or item of the home " + where_.home_file);
    }
  }
}

void Checker::dock() {
  if (!plan_.dock) return;
  const sim::Dock& d = *plan_.dock;
  const std::string dock_at = where_.home_file + ":" + std::to_string(d.line) + ":" + std::to_string(d.col);
  const double radius = sim::WorldDef{}.robot.radius;
  double nearest = std::numeric_limits<double>::infinity();
  for (const sim::Segment& w : sim::walls(plan_)) nearest = std::min(nearest, sim::distance_to_segment(d.position, w));
  if (nearest < radius) {
    error(where_.home, "the home's dock (" + dock_at + ") is " + number_text(nearest) +
                           " m from a wall: the robot (a disc of radius " + number_text(radius) +
                           " m) cannot stand on it; move the dock into the room");
    return;
  }
  // The rooms the robot can reach from the dock through doors wide enough for it.
  const int start = sim::room_at(plan_, d.position);
  if (start < 0) return;  // validate() reports a dock outside every room
  const sim::DoorGraph graph = sim::door_graph(plan_);
  std::vector<bool> seen(plan_.rooms.size(), false);
  std::vector<int> todo{start};
  seen[static_cast<std::size_t>(start)] = true;
  std::string narrow;
  while (!todo.empty()) {
    const int r = todo.back();
    todo.pop_back();
    for (const sim::DoorLink& link : graph[static_cast<std::size_t>(r)]) {
      const sim::Door& door = plan_.doors[static_cast<std::size_t>(link.door)];
      if (door.width <= 2 * radius) {
        if (narrow.empty()) narrow = door.name + " is " + number_text(door.width) + " m wide";
        continue;
      }
      if (seen[static_cast<std::size_t>(link.room)]) continue;
      seen[static_cast<std::size_t>(link.room)] = true;
      todo.push_back(link.room);
    }
  }
  for (std::size_t r = 0; r < plan_.rooms.size(); ++r) {
    if (seen[r]) continue;
    error(where_.home, "the robot cannot get from the dock (" + dock_at + ") to room " + quoted(plan_.rooms[r].name) +
                           ": no way through doors wider than the robot (" + number_text(2 * radius) + " m)" +
                           (narrow.empty() ? std::string() : "; door " + narrow));
    return;
  }
}

void Checker::check_step(const planner::Action& action, const std::vector<Value>& before,
                         const std::vector<Value>& after) {
  const auto it = def_.places.find(action.name);
  if (it == def_.places.end()) return;  // reported by agenda_and_names()
  const ActivityPlace& place = it->second;
  const std::optional<sim::PlaceSpot> spot = sim::resolve_place(plan_, place.place);
  if (!spot || spot->room < 0) return;  // reported by places_and_appliances()
  const std::string& room = plan_.rooms[static_cast<std::size_t>(spot->room)].name;
  const std::string at = quoted(place.place) + (place.place == room ? "" : " (in " + quoted(room) + ")");

  if (const int fn = find_function(problem_, def_.mapping.human_in, 0); fn >= 0) {
    const planner::Function& f = problem_.functions[static_cast<std::size_t>(fn)];
    if (f.range.kind == planner::Range::Kind::Object) {
      const Value v = after[static_cast<std::size_t>(f.first_slot)];
      const int human_room = room_of_object(v);
      const std::string& object = problem_.objects[static_cast<std::size_t>(v)];
      if (human_room < 0)
        error_once(action.name, "room", place_loc(action.name),
                   "the planner's " + quoted(action.name) + " leaves the human in " + quoted(object) +
                       ", which is no room of the home " + where_.home_file);
      else if (human_room != spot->room)
        error_once(action.name, "room", place_loc(action.name),
                   quoted(action.name) + " happens at " + at + ", but the planner's " + quoted(action.name) +
                       " has the human in " + quoted(object) + " (" + f.name + " = " + object + ")");
    }
  }

  const int fn = find_function(problem_, def_.mapping.dirt, 1);
  if (fn < 0) return;
  const planner::Function& f = problem_.functions[static_cast<std::size_t>(fn)];
  if (f.range.kind != planner::Range::Kind::Int) return;
  const ActivitySources* s = sources(action.name);
  const SourceLoc dirt_at = s && s->dirt.line > 0 ? s->dirt : place_loc(action.name);
  for (std::size_t r = 0; r < plan_.rooms.size(); ++r) {
    const planner::ObjectId o = find_object(problem_, plan_.rooms[r].name);
    if (o < 0) continue;
    const Value arg[] = {o};
    const planner::SlotId slot = problem_.slot_of(fn, arg);
    if (slot < 0) continue;
    const auto i = static_cast<std::size_t>(slot);
    const double added = static_cast<double>(static_cast<std::int64_t>(after[i]) - before[i]);
    const double left = static_cast<int>(r) == spot->room ? place.dirt : 0.0;
    // A variable at the top of its range cannot show more dirt: no contradiction to see there.
    if (added == left || (after[i] == f.range.hi && added < left)) continue;
    const std::string var = problem_.slots[i].name;
    if (left > 0 && added == 0)
      error_once(action.name, "dirt", dirt_at,
                 quoted(action.name) + " leaves " + number_text(left) + " dirt in " + quoted(plan_.rooms[r].name) +
                     " (at " + quoted(place.place) + "), but the planner's " + quoted(action.name) + " adds none to " + var);
    else if (left == 0 && static_cast<int>(r) != spot->room)
      error_once(action.name, "dirt", dirt_at,
                 "the planner's " + quoted(action.name) + " adds " + number_text(added) + " to " + var +
                     ", but the scenario's " + quoted(action.name) + " happens at " + at +
                     (place.dirt > 0 ? " and leaves its dirt there" : " and leaves no dirt"));
    else
      error_once(action.name, "dirt", dirt_at,
                 quoted(action.name) + " leaves " + (left > 0 ? number_text(left) + " dirt" : std::string("no dirt")) +
                     " in " + quoted(plan_.rooms[r].name) + " (at " + quoted(place.place) + "), but the planner's " +
                     quoted(action.name) + " adds " + number_text(added) + " to " + var);
  }
}

void Checker::walk_agendas(std::vector<std::string>& notes) {
  const planner::ReferenceModel model(problem_, false);
  for (const planner::Agenda& agenda : problem_.agendas) {
    std::set<std::vector<Value>> states;
    for (const planner::InitialState& is : problem_.initial_states)
      if (is.probability > 0) states.insert(is.values);
    std::int64_t t = agenda.start_or(problem_.human_time);
    bool capped = false;
    for (const std::int32_t index : agenda.actions) {
      const planner::Action& action = problem_.human_actions[static_cast<std::size_t>(index)];
      // The clock only feeds effects that read `time`; it saturates rather than overflows.
      t = std::min<std::int64_t>(t + action.duration, planner::kMaxTimeValue);
      std::set<std::vector<Value>> next;
      for (const std::vector<Value>& before : states)
        for (const planner::Outcome& outcome : action.outcomes) {
          if (outcome.probability <= 0) continue;
          std::vector<Value> after = model.apply(outcome, before, static_cast<planner::Time>(t));
          check_step(action, before, after);
          if (next.size() < kMaxWalkStates) next.insert(std::move(after));
          else capped = true;
        }
      states = std::move(next);
    }
    if (capped)
      notes.push_back("agenda " + agenda.name + ": places and dirt checked along the first " +
                      std::to_string(kMaxWalkStates) + " states of each step only");
  }
}

}  // namespace

bool is_appliance(sim::ItemKind kind) noexcept {
  return kind == sim::ItemKind::tv || kind == sim::ItemKind::stove || kind == sim::ItemKind::fridge ||
         kind == sim::ItemKind::other;
}

ScenarioCheck check_scenario(const planner::Problem& problem, const sim::FloorPlan& plan, const ScenarioDef& def,
                             const ScenarioSources& where, planner::Diagnostics& diags, std::size_t max_beliefs) {
  ScenarioCheck out;
  Checker c(problem, plan, def, where, diags);
  c.agenda_and_names();
  c.places_and_appliances();
  c.initial_positions();
  c.dock();
  c.walk_agendas(out.notes);
  // The way out is searched over one robot's actions; several robots (D6) are left to the
  // planner, which finds a policy or says why it cannot.
  if (problem.several_robots())
    out.notes.push_back("the robots' way out along each agenda is not checked with several robots (the planner's "
                        "policy shows it)");
  for (std::size_t a = 0; a < problem.agendas.size() && !problem.several_robots(); ++a) {
    AgendaReach r = agenda_reach(problem, a, max_beliefs);
    const planner::Agenda& agenda = problem.agendas[a];
    if (r.verdict == AgendaReach::Verdict::initial_violation) {
      // The same for every agenda: once.
      if (a == 0) c.error(where.problem, "the problem " + where.problem_file + " starts in a state the robot may not be in: " + r.why);
    } else if (r.verdict == AgendaReach::Verdict::cornered) {
      const std::size_t step = std::min(r.survived, agenda.actions.size() - 1);
      const std::string& name = problem.human_actions[static_cast<std::size_t>(agenda.actions[step])].name;
      c.error(c.place_loc(name),
              "agenda " + quoted(agenda.name) + " corners the robot: whatever it does, an interaction constraint fails by the end of " +
                  quoted(name) + " (action " + std::to_string(step + 1) + " of " + std::to_string(agenda.actions.size()) +
                  "; the planner's semantics, " + std::to_string(r.beliefs) + " belief situations searched)");
    } else if (r.verdict == AgendaReach::Verdict::undecided) {
      out.notes.push_back("agenda " + agenda.name + ": the robot's way out was not decided within " +
                          std::to_string(max_beliefs) + " belief situations");
    }
    out.reach.push_back(std::move(r));
  }
  out.ok = c.ok();
  return out;
}

}  // namespace cohabit::executor
