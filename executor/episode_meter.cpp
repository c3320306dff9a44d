#include "executor/episode_meter.h"

#include "executor/policy_controller.h"
#include "executor/state_mapping.h"
#include "sim/motion.h"

namespace cohabit::executor {

EpisodeMeter::EpisodeMeter(const planner::Problem& problem, const sim::FloorPlan& plan)
    : problem_(problem), plan_(plan), defaults_(problem.initial_states.front().values) {
  for (const planner::NamedFormula& c : problem.constraints) progressed_.push_back(c.formula);
}

void EpisodeMeter::after_second(sim::HomeSim& sim) {
  const auto state = planner_state(problem_, sim, {}, defaults_);
  const auto minute = static_cast<planner::Time>(sim.now() / kMsPerMinute);
  bool violated = false;
  for (std::size_t i = 0; i < progressed_.size(); ++i) {
    progressed_[i] = problem_.pool.progress(progressed_[i], state, minute, problem_);
    if (progressed_[i] != planner::FormulaPool::kFalse) continue;
    violated = true;
    if (violations_.size() < kMaxListed)
      violations_.push_back({static_cast<double>(sim.now()) / 1000.0, problem_.constraints[i].name,
                             sim::room_name_at(plan_, sim.world().position(sim::Agent::robot)),
                             sim::room_name_at(plan_, sim.world().position(sim::Agent::human))});
    progressed_[i] = problem_.constraints[i].formula;
  }
  if (violated) ++violation_s_;
}

std::vector<bool> EpisodeMeter::goals(sim::HomeSim& sim) const {
  const auto state = planner_state(problem_, sim, {}, defaults_);
  const auto minute = static_cast<planner::Time>(sim.now() / kMsPerMinute);
  std::vector<bool> out;
  for (const planner::Goal& g : problem_.goals) out.push_back(problem_.pool.holds(g.formula, state, minute, problem_));
  return out;
}

}  // namespace cohabit::executor
