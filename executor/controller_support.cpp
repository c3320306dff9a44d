// What the policy controllers share (executor/controller_support.h).
#include "executor/controller_support.h"

#include <algorithm>

#include "sim/motion.h"
#include "sim/navigation.h"
#include "sim/rng.h"

namespace cohabit::executor {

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
    if (const auto bay = sim::dock_bay(sim.plan(), robot.number)) spot->at = *bay;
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

}  // namespace cohabit::executor
