#include "planner/problem.h"

#include <algorithm>
#include <string>

namespace cohabit::planner {

bool Range::contains(Value v, const std::vector<Type>& types) const {
  switch (kind) {
    case Kind::Object: return v >= 0 && static_cast<std::size_t>(v) < types[type].index.size() && types[type].index[v] >= 0;
    case Kind::Bool: return v == 0 || v == 1;
    case Kind::Int: return v >= lo && v <= hi;
  }
  return false;
}

std::int64_t Agenda::duration(const std::vector<Action>& human) const {
  std::int64_t t = 0;
  for (std::size_t i = 0; i < actions.size(); ++i)
    t += i == 0 && !first_durations.empty() ? max_duration(first_durations) : human[actions[i]].duration;
  return t;
}

DurationDistribution duration_points(const Action& a) {
  if (a.durations.empty()) return {DurationPoint{a.duration, 1.0}};
  return a.durations;
}

std::vector<std::int64_t> action_starts(const Problem& problem, const Agenda& agenda, std::size_t done) {
  // Distinct sums only, so the set stays as small as the clock allows (not points^done).
  std::vector<std::int64_t> ends{agenda.start_or(problem.human_time)};
  std::vector<std::int64_t> next;
  for (std::size_t i = 0; i < done && i < agenda.actions.size(); ++i) {
    const DurationDistribution points =
        i == 0 && !agenda.first_durations.empty()
            ? agenda.first_durations
            : duration_points(problem.human_actions[static_cast<std::size_t>(agenda.actions[i])]);
    next.clear();
    for (const std::int64_t t : ends)
      for (const DurationPoint& dp : points) next.push_back(t + dp.minutes);
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    ends.swap(next);
  }
  return ends;
}

bool has_uncertain_durations(const std::vector<Action>& human, const std::vector<Agenda>& agendas) {
  for (const Action& a : human)
    if (a.durations.size() > 1) return true;
  for (const Agenda& ag : agendas)
    if (ag.first_durations.size() > 1) return true;
  return false;
}

bool has_uncertain_robot_durations(const std::vector<Action>& robot) {
  return std::any_of(robot.begin(), robot.end(), [](const Action& a) { return a.durations.size() > 1; });
}

SlotId Problem::slot_of(std::int32_t fn, std::span<const Value> args) const {
  const Function& f = functions[fn];
  std::size_t idx = 0;
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    const Type& t = types[f.params[i]];
    const Value a = args[i];
    if (a < 0 || static_cast<std::size_t>(a) >= t.index.size() || t.index[a] < 0) return -1;
    idx = idx * t.objects.size() + static_cast<std::size_t>(t.index[a]);
  }
  return f.first_slot + static_cast<SlotId>(idx);
}

std::size_t Problem::arity(std::int32_t fn) const { return functions[fn].params.size(); }

std::string Problem::slot_value_name(SlotId s, Value v) const {
  const Range& r = functions[slots[s].function].range;
  switch (r.kind) {
    case Range::Kind::Object:
      return v >= 0 && static_cast<std::size_t>(v) < objects.size() ? objects[v] : std::to_string(v);
    case Range::Kind::Bool: return v ? "true" : "false";
    case Range::Kind::Int: return std::to_string(v);
  }
  return std::to_string(v);
}

const Range* Problem::range_of_term(TermId t) const {
  const TermNode& n = pool.term(t);
  if (n.op == TermOp::Slot) return &functions[slots[n.a].function].range;
  if (n.op == TermOp::DynSlot) return &functions[n.a].range;
  return nullptr;
}

std::string Problem::value_name(TermId other, Value v) const {
  if (const Range* r = range_of_term(other)) {
    if (r->kind == Range::Kind::Object && v >= 0 && static_cast<std::size_t>(v) < objects.size()) return objects[v];
    if (r->kind == Range::Kind::Bool) return v ? "true" : "false";
  }
  return std::to_string(v);
}

std::string Problem::argument_name(std::int32_t fn, std::size_t i, Value v) const {
  // Function parameters are object types: a constant argument is an object.
  if (fn >= 0 && static_cast<std::size_t>(fn) < functions.size() && i < functions[static_cast<std::size_t>(fn)].params.size() &&
      v >= 0 && static_cast<std::size_t>(v) < objects.size())
    return objects[static_cast<std::size_t>(v)];
  return std::to_string(v);
}

std::string Problem::state_to_string(std::span<const Value> state) const {
  std::string out;
  for (std::size_t s = 0; s < slots.size(); ++s) {
    if (!out.empty()) out += ' ';
    out += slots[s].name + "=" + slot_value_name(static_cast<SlotId>(s), state[s]);
  }
  return out;
}

std::int64_t Problem::longest_agenda_end_exact() const {
  std::int64_t longest = human_time;
  for (const Agenda& a : agendas) longest = std::max(longest, a.start_or(human_time) + a.duration(human_actions));
  return longest;
}

std::string Problem::under_way_error() const {
  if (under_way.empty()) return "";
  if (!several_robots()) return "a robot under way at robot-time needs two or more declared robots";
  std::vector<bool> seen(robots.size(), false);
  for (const RobotUnderWay& u : under_way) {
    if (u.robot < 0 || static_cast<std::size_t>(u.robot) >= robots.size())
      return "robot under way: no robot " + std::to_string(u.robot);
    const std::string& who = objects[static_cast<std::size_t>(robots[static_cast<std::size_t>(u.robot)])];
    if (seen[static_cast<std::size_t>(u.robot)]) return "robot " + who + " is under way twice";
    seen[static_cast<std::size_t>(u.robot)] = true;
    if (u.action < 0 || static_cast<std::size_t>(u.action) >= robot_actions.size())
      return "robot " + who + " under way: no robot action " + std::to_string(u.action);
    const Action& a = robot_actions[static_cast<std::size_t>(u.action)];
    if (a.robot != u.robot) return "robot " + who + " under way with " + a.name + ", another robot's action";
    if (u.start < 0 || u.start > robot_time)
      return "robot " + who + " under way with " + a.name + " from minute " + std::to_string(u.start) +
             ": it must have begun by robot-time (" + std::to_string(robot_time) + ")";
    if (u.end <= robot_time)
      return "robot " + who + " under way with " + a.name + " until minute " + std::to_string(u.end) +
             ": it must end after robot-time (" + std::to_string(robot_time) + ")";
    // The end is a point of the action's duration: the robot knows what it drew.
    const std::int64_t took = std::int64_t{u.end} - u.start;
    const bool point = a.durations.empty() ? took == a.duration
                                           : std::any_of(a.durations.begin(), a.durations.end(),
                                                         [&](const DurationPoint& d) { return d.minutes == took; });
    if (!point)
      return "robot " + who + " under way with " + a.name + " from minute " + std::to_string(u.start) + " to " +
             std::to_string(u.end) + ": " + std::to_string(took) + " minutes is not one of its durations";
  }
  return "";
}

std::vector<JointAgenda> Problem::initial_agendas() const {
  if (!joint_agendas.empty()) return joint_agendas;
  const std::size_t n = human_count();
  // Each human's agendas in file order; the product is built with the first human slowest.
  std::vector<std::vector<std::int32_t>> own(n);
  for (std::size_t i = 0; i < agendas.size(); ++i)
    own[static_cast<std::size_t>(agendas[i].human)].push_back(static_cast<std::int32_t>(i));
  std::vector<JointAgenda> out{JointAgenda{"", 1.0, {}}};
  for (std::size_t h = 0; h < n; ++h) {
    std::vector<JointAgenda> next;
    for (const JointAgenda& j : out)
      for (const std::int32_t a : own[h]) {
        const Agenda& ag = agendas[static_cast<std::size_t>(a)];
        JointAgenda k = j;
        k.name += (h == 0 ? "" : "+") + ag.name;
        k.probability *= ag.probability;
        k.agendas.push_back(a);
        next.push_back(std::move(k));
      }
    out = std::move(next);
  }
  return out;
}

Time Problem::longest_agenda_end() const {
  return static_cast<Time>(std::min<std::int64_t>(longest_agenda_end_exact(), kMaxMinutes));
}

namespace {

/// Heap bytes of a string beyond its object (none while it fits the short-string buffer).
std::size_t heap(const std::string& s) { return s.capacity() > 15 ? s.capacity() + 1 : 0; }

/// Bytes of `n` actions as large as `last`.
std::size_t action_bytes(const std::vector<Action>& actions) {
  if (actions.empty()) return actions.capacity() * sizeof(Action);
  const Action& a = actions.back();
  std::size_t one = heap(a.name) + a.outcomes.capacity() * sizeof(Outcome) +
                    a.observations.capacity() * sizeof(ObservationRule);
  for (const Outcome& o : a.outcomes) one += o.effects.capacity() * sizeof(Assignment);
  return actions.capacity() * sizeof(Action) + actions.size() * one;
}

}  // namespace

std::size_t Problem::bytes_estimate() const {
  std::size_t b = pool.bytes() + action_bytes(robot_actions) + action_bytes(human_actions);
  // Every type holds an index entry per object, and at most every object.
  b += types.capacity() * sizeof(Type) + types.size() * objects.size() * (sizeof(std::int32_t) + sizeof(ObjectId));
  b += objects.capacity() * (sizeof(std::string) + sizeof(TypeId)) + (objects.empty() ? 0 : objects.size() * heap(objects.back()));
  b += slots.capacity() * sizeof(Slot);
  if (!slots.empty())
    b += slots.size() * (slots.back().args.capacity() * sizeof(ObjectId) + heap(slots.back().name));
  b += initial_states.size() * slots.size() * sizeof(Value);
  return b;
}

}  // namespace cohabit::planner
