#include "executor/state_mapping.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/geometry.h"
#include "sim/motion.h"

namespace cohabit::executor {

bool set_object(const planner::Problem& p, int fn, const std::string& name, std::vector<planner::Value>& state) {
  if (fn < 0 || name.empty()) return false;
  const planner::Function& f = p.functions[static_cast<std::size_t>(fn)];
  if (f.range.kind != planner::Range::Kind::Object) return false;
  const planner::ObjectId o = find_object(p, name);
  if (o < 0 || !f.range.contains(o, p.types)) return false;
  state[static_cast<std::size_t>(f.first_slot)] = o;
  return true;
}

namespace {

using planner::ObjectId;
using planner::Problem;
using planner::Range;
using planner::Value;


/// Sets the slot of 1-ary object function `fn` at `args` to the object named `name`; does
/// nothing for fn < 0, an unknown name, one outside the range or arguments without a slot.
void set_object_slot(const Problem& p, int fn, const Value (&args)[1], const std::string& name, std::vector<Value>& state) {
  if (fn < 0 || name.empty()) return;
  const planner::Function& f = p.functions[static_cast<std::size_t>(fn)];
  if (f.range.kind != Range::Kind::Object) return;
  const ObjectId o = find_object(p, name);
  const planner::SlotId s = p.slot_of(fn, args);
  if (o < 0 || s < 0 || !f.range.contains(o, p.types)) return;
  state[static_cast<std::size_t>(s)] = o;
}

/// Writes a boolean into 0-ary function `fn`.
void set_bool(const Problem& p, int fn, bool value, std::vector<Value>& state) {
  if (fn < 0) return;
  const planner::Function& f = p.functions[static_cast<std::size_t>(fn)];
  if (f.range.kind != Range::Kind::Bool) return;
  state[static_cast<std::size_t>(f.first_slot)] = value ? 1 : 0;
}

}  // namespace

int find_function(const Problem& problem, const std::string& name, std::size_t arity) {
  for (std::size_t i = 0; i < problem.functions.size(); ++i) {
    const planner::Function& f = problem.functions[i];
    if (f.name == name && f.params.size() == arity) return static_cast<int>(i);
  }
  return -1;
}

ObjectId find_object(const Problem& problem, const std::string& name) {
  const auto it = std::find(problem.objects.begin(), problem.objects.end(), name);
  return it == problem.objects.end() ? -1 : static_cast<ObjectId>(it - problem.objects.begin());
}

std::vector<Value> planner_state(const Problem& problem, sim::HomeSim& sim, const StateMapping& mapping,
                                 const std::vector<Value>& defaults) {
  if (defaults.size() != problem.slots.size()) {
    throw std::invalid_argument("planner_state: defaults have " + std::to_string(defaults.size()) +
                                " values, the problem has " + std::to_string(problem.slots.size()) + " slots");
  }
  std::vector<Value> state = defaults;
  const sim::FloorPlan& plan = sim.plan();

  // robot-in: the dock when parked on it (each robot at its own bay, sim::dock_bay), else the
  // room; robot-in(v) per declared robot v with several robots (D6).
  const bool dock_object = plan.dock && find_object(problem, mapping.dock_object) >= 0;
  auto place_of = [&](std::size_t k) {
    const sim::Vec2 at = sim.world().position(sim::Agent::robot_number(k));
    const std::optional<sim::Vec2> bay = sim.dock_bay(k);
    const bool docked = dock_object && bay && sim::distance(at, *bay) < mapping.dock_radius_m;
    return docked ? mapping.dock_object : sim::room_name_at(plan, at);
  };
  set_object(problem, find_function(problem, mapping.robot_in, 0), place_of(0), state);
  const int robot_in_of = find_function(problem, mapping.robot_in, 1);
  const int has_drink_of = find_function(problem, mapping.has_drink, 1);
  for (std::size_t k = 0; k < problem.robots.size() && k < sim.robot_count(); ++k) {
    const Value arg[] = {problem.robots[k]};
    set_object_slot(problem, robot_in_of, arg, place_of(k), state);
    if (has_drink_of >= 0)
      if (const planner::SlotId s = problem.slot_of(has_drink_of, arg); s >= 0 &&
          problem.functions[static_cast<std::size_t>(has_drink_of)].range.kind == Range::Kind::Bool)
        state[static_cast<std::size_t>(s)] =
            sim.state().drink == sim::DrinkAt::robot && sim.state().drink_carrier == k ? 1 : 0;
  }

  // human-in: the room.
  set_object(problem, find_function(problem, mapping.human_in, 0),
             sim::room_name_at(plan, sim.world().position(sim::Agent::human)), state);

  // dirt(r) for the rooms that are objects of the parameter's type.
  if (const int fn = find_function(problem, mapping.dirt, 1); fn >= 0) {
    const planner::Function& f = problem.functions[static_cast<std::size_t>(fn)];
    if (f.range.kind == Range::Kind::Int) {
      for (const sim::Room& room : plan.rooms) {
        const ObjectId o = find_object(problem, room.name);
        if (o < 0) continue;
        const Value arg[] = {o};
        const planner::SlotId s = problem.slot_of(fn, arg);
        if (s < 0) continue;
        const auto units = static_cast<Value>(std::lround(sim.state().dirt_in(room.name)));
        state[static_cast<std::size_t>(s)] = std::clamp(units, f.range.lo, f.range.hi);
      }
    }
  }

  // The drink.
  set_bool(problem, find_function(problem, mapping.wants_drink, 0), sim.state().human_wants_drink, state);
  set_bool(problem, find_function(problem, mapping.has_drink, 0), sim.state().drink == sim::DrinkAt::robot,
           state);
  return state;
}

}  // namespace cohabit::executor
