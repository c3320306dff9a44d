// The step memo: what an action does to a state, computed once per (action, state) for the
// actions that read no clock (see Space::StepEntry).
#include <algorithm>

#include "planner/space.h"

namespace cohabit::planner {

void Space::analyse_steps() {
  const FormulaPool& pool = problem_.pool;
  auto time_free = [&](const Action& a, bool robot) {
    // A robot action's precondition and cost are read from the memo too; a human action's are not used.
    if (robot && (pool.node(a.precondition).mentions_time || pool.term_mentions_time(a.cost))) return false;
    for (const Outcome& o : a.outcomes)
      for (const Assignment& e : o.effects)
        if (pool.term_mentions_time(e.target) || pool.term_mentions_time(e.value)) return false;
    for (const ObservationRule& r : a.observations)
      if (pool.node(r.when).mentions_time || pool.term_mentions_time(r.target) || pool.term_mentions_time(r.value))
        return false;
    return true;
  };
  robot_count_ = static_cast<std::int32_t>(problem_.robot_actions.size());
  for (const Action& a : problem_.robot_actions) step_time_free_.push_back(time_free(a, true) ? 1 : 0);
  for (const Action& a : problem_.human_actions) step_time_free_.push_back(time_free(a, false) ? 1 : 0);
}

std::uint32_t Space::step_entry(std::int32_t index, bool robot, StateId state) {
  std::uint32_t* slot = nullptr;
  if (robot) {
    // Robot actions: a dense row per state, since every robot action is tried in every state the
    // search expands (a hash probe per try was the cost).
    if (state.index() >= step_rows_.size()) step_rows_.resize(state.index() + 1, kNoEntry);
    std::uint32_t& row = step_rows_[state.index()];
    if (row == kNoEntry) {
      row = static_cast<std::uint32_t>(step_slots_.size());
      step_slots_.resize(step_slots_.size() + static_cast<std::size_t>(robot_count_), kNoEntry);
    }
    slot = &step_slots_[row + static_cast<std::uint32_t>(index)];
  } else {
    // Human actions: few of them in any one state, so a sparse table.
    const auto code = static_cast<std::uint64_t>(index);
    const std::uint64_t key = code << 32 | static_cast<std::uint32_t>(state.value());
    const auto [found, added] = step_index_.try_emplace(key, static_cast<std::uint32_t>(step_entries_.size()));
    if (!added) return found;
  }
  if (slot != nullptr && *slot != kNoEntry) return *slot;
  // A new entry (its slot, for a robot action, filled below; a human action's index has it already).
  const Action& act = robot ? problem_.robot_actions[static_cast<std::size_t>(index)]
                            : problem_.human_actions[static_cast<std::size_t>(index)];
  const auto fresh = static_cast<std::uint32_t>(step_entries_.size());
  StepEntry e;
  e.first_outcome = static_cast<std::uint32_t>(step_outcomes_.size());
  step_entries_.push_back(e);
  step_outcomes_.resize(step_outcomes_.size() + act.outcomes.size());
  if (slot != nullptr) *slot = fresh;
  return fresh;
}

double Space::action_cost(std::int32_t action, const Situation& from, std::uint32_t entry) {
  const Action& a = problem_.robot_actions[static_cast<std::size_t>(action)];
  auto cost = [&] { return static_cast<double>(std::max<Value>(0, problem_.pool.eval(a.cost, state(from.state), from.rt, problem_))); };
  if (entry == kNoEntry) return cost();
  StepEntry& e = step_entries_[entry];
  if (!e.cost_known) {
    e.cost = cost();
    e.cost_known = true;
  }
  return e.cost;
}

std::uint32_t Space::step_outcome(std::uint32_t entry, const Action& act, std::size_t k, StateId state,
                                                Time t) {
  const std::size_t at = step_entries_[entry].first_outcome + k;
  if (!step_outcomes_[at].next.valid()) {
    apply(act.outcomes[k], this->state(state), t, scratch_state_);
    const StateId next{states_.intern(scratch_state_)};
    const auto begin = static_cast<std::uint32_t>(step_obs_.size());
    observe(act, this->state(next), t, step_obs_);
    OutcomeRecord& r = step_outcomes_[at];
    r.next = next;
    r.obs_begin = begin;
    r.obs_size = static_cast<std::uint32_t>(step_obs_.size()) - begin;
  }
  return static_cast<std::uint32_t>(at);
}

}  // namespace cohabit::planner
