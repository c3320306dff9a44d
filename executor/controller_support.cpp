// What the policy controllers share (executor/controller_support.h).
#include "executor/controller_support.h"

#include <algorithm>
#include <utility>

#include "sim/motion.h"
#include "sim/navigation.h"
#include "sim/rng.h"

namespace cohabit::executor {

std::vector<planner::Value> mapped_state(const planner::Search& search, const planner::Policy& policy,
                                         std::int32_t node, sim::HomeSim& sim, const StateMapping& mapping) {
  const planner::Space& space = search.space();
  const planner::Problem& problem = space.problem();
  std::vector<planner::Value> defaults = problem.initial_states.front().values;
  if (node >= 0) {
    const auto belief = space.belief(policy.nodes[static_cast<std::size_t>(node)].belief);
    if (!belief.empty()) {
      const auto s = space.state(space.situation(belief.front().situation).state);
      defaults.assign(s.begin(), s.end());
    }
  }
  return planner_state(problem, sim, mapping, defaults);
}

const planner::Situation& likely_situation(const planner::Space& space, const planner::PolicyNode& node) {
  const auto belief = space.belief(node.belief);
  const auto best = std::max_element(belief.begin(), belief.end(),
                                     [](const auto& a, const auto& b) { return a.probability < b.probability; });
  return space.situation(best->situation);
}

bool ended_before(double end_minute, sim::SimTime node_start_ms) noexcept {
  return end_minute < static_cast<double>(node_start_ms) / static_cast<double>(kMsPerMinute);
}

void HumanObservations::clear() noexcept {
  obs_.clear();
  late_.clear();
}

void HumanObservations::ended(const planner::Problem& problem, sim::HomeSim& sim, const std::string& name, bool late,
                              const std::function<std::vector<planner::Value>()>& state, planner::Time t) {
  const auto it = std::find_if(problem.human_actions.begin(), problem.human_actions.end(),
                               [&](const planner::Action& a) { return a.name == name; });
  if (it == problem.human_actions.end()) {
    sim.log().record(sim.now(), "controller-unknown-activity", "controller").with("activity", name);
    return;
  }
  planner::Observation obs = observation_of(problem, *it, state(), t);
  if (obs.empty()) return;
  obs_.push_back(std::move(obs));
  late_.push_back(late);
}

planner::ObservationSequence HumanObservations::seen(const planner::ObservationSequence& own) const {
  planner::ObservationSequence out = obs_;
  out.insert(out.end(), own.begin(), own.end());
  return out;
}

planner::ObservationSequence HumanObservations::on_time(const planner::ObservationSequence& own) const {
  planner::ObservationSequence out;
  for (std::size_t i = 0; i < obs_.size(); ++i)
    if (!late_[i]) out.push_back(obs_[i]);
  out.insert(out.end(), own.begin(), own.end());
  return out;
}

planner::Observation observation_of(const planner::Problem& problem, const planner::Action& a,
                                    const std::vector<planner::Value>& state, planner::Time t) {
  const planner::FormulaPool& pool = problem.pool;
  planner::Observation out;
  for (const planner::ObservationRule& rule : a.observations) {
    if (!pool.holds(rule.when, state, t, problem)) continue;
    const planner::TermNode& target = pool.term(rule.target);
    planner::SlotId slot = -1;
    if (target.op == planner::TermOp::Slot) {
      slot = target.a;
    } else if (target.op == planner::TermOp::DynSlot) {
      const auto arg_terms = pool.term_args(rule.target, problem.arity(target.a));
      std::vector<planner::Value> args;
      for (const planner::TermId arg : arg_terms) args.push_back(pool.eval(arg, state, t, problem));
      slot = problem.slot_of(target.a, args);
    }
    if (slot < 0) continue;
    out.push_back({slot, pool.eval(rule.value, state, t, problem)});
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string sequence_text(const planner::Problem& problem, const planner::ObservationSequence& seq) {
  std::string out;
  for (const planner::Observation& obs : seq) {
    out += '[';
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (i) out += ' ';
      out += problem.slots[static_cast<std::size_t>(obs[i].slot)].name + " = " +
             problem.slot_value_name(obs[i].slot, obs[i].value);
    }
    out += ']';
  }
  return out;
}

sim::SimTime estimated_drive_ms(sim::HomeSim& sim, sim::Agent robot, const std::string& place) {
  auto spot = sim::resolve_place(sim.plan(), place);
  if (!spot) return 0;
  if (place == "dock")
    if (const auto bay = sim.dock_bay(robot.number)) spot->at = *bay;
  const auto path = sim.navigator().plan(sim.world().position(robot), spot->at);
  if (!path) return 0;
  return sim::travel_time_ms(path->length, sim.world().agent_def(robot).speed) +
         static_cast<sim::SimTime>(path->waypoints.size()) * sim.world().step_ms();
}

planner::Time drawn_minutes(const planner::Action& a, planner::Time nominal, sim::HomeSim& sim) {
  if (a.durations.size() <= 1) return nominal;
  double u = sim::uniform01(sim.rng().stream("robot-durations"));
  for (const planner::DurationPoint& dp : a.durations) {
    if (u < dp.probability) return dp.minutes;
    u -= dp.probability;
  }
  return a.durations.back().minutes;
}

namespace {

/// The robot's robot-in slot when robot-in takes a robot and `robot` is one of the problem's
/// (-1 if the problem has no such slot); nullopt when the 0-ary robot-in is the robot's. The one
/// rule with_robot_at() writes by and robot_place_in() reads by.
std::optional<planner::SlotId> per_robot_slot(const planner::Problem& problem, const StateMapping& mapping,
                                              std::optional<std::size_t> robot) {
  const int robot_in_of = robot ? find_function(problem, mapping.robot_in, 1) : -1;
  if (robot_in_of < 0 || *robot >= problem.robots.size()) return std::nullopt;
  const planner::Value arg[] = {problem.robots[*robot]};
  return problem.slot_of(robot_in_of, arg);
}

}  // namespace

std::vector<planner::Value> with_robot_at(const planner::Problem& problem, const StateMapping& mapping,
                                          std::vector<planner::Value> state, std::optional<std::size_t> robot,
                                          const std::string& robot_place) {
  const std::string target = robot_place == "dock" ? mapping.dock_object : robot_place;
  if (const auto s = per_robot_slot(problem, mapping, robot)) {
    if (const planner::ObjectId o = find_object(problem, target); o >= 0 && *s >= 0) state[static_cast<std::size_t>(*s)] = o;
  } else {
    set_object(problem, find_function(problem, mapping.robot_in, 0), target, state);
  }
  return state;
}

std::string robot_place_in(const planner::Problem& problem, const StateMapping& mapping,
                           const std::vector<planner::Value>& state, std::optional<std::size_t> robot) {
  planner::SlotId s = -1;
  if (const auto per_robot = per_robot_slot(problem, mapping, robot)) {
    s = *per_robot;
  } else if (const int fn = find_function(problem, mapping.robot_in, 0); fn >= 0) {
    s = problem.slot_of(fn, {});
  }
  if (s < 0) return {};
  const planner::Value o = state[static_cast<std::size_t>(s)];
  if (o < 0 || static_cast<std::size_t>(o) >= problem.objects.size()) return {};
  const std::string& name = problem.objects[static_cast<std::size_t>(o)];
  return name == mapping.dock_object ? std::string("dock") : name;
}

bool breaks_constraint(const planner::Problem& problem, const StateMapping& mapping, std::vector<planner::Value> state,
                       planner::Time t, const std::string& human_place, std::optional<std::size_t> robot,
                       const std::string& robot_place) {
  if (!set_object(problem, find_function(problem, mapping.human_in, 0), human_place, state)) return false;
  if (!robot_place.empty()) state = with_robot_at(problem, mapping, std::move(state), robot, robot_place);
  for (const planner::NamedFormula& c : problem.constraints)
    if (problem.pool.progress(c.formula, state, t, problem) == planner::FormulaPool::kFalse) return true;
  return false;
}

}  // namespace cohabit::executor
