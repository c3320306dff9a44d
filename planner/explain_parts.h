// The pieces of planner/explain.h's diagnosis that describe one situation or one dead end in the
// problem's terms (explain_breach.cpp); explain.cpp finds where they are.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "planner/explain.h"

namespace cohabit::planner::explain_parts {

/// The agendas a situation can be a branch of: those whose actions end with its remaining agenda
/// and whose actions done so far bring the human's clock to its `ht`.
[[nodiscard]] std::vector<std::string> agendas_of(const Space& space, const Situation& s);

/// The human action under way in `s` (the first of its remaining agenda), "" when none is left.
[[nodiscard]] std::string under_way(const Space& space, const Situation& s);

/// The state variables `f` reads with their values in `state`: `robot-in=dock human-in=hall`.
[[nodiscard]] std::string read_state(const Problem& problem, FormulaId f, std::span<const Value> state);

/// Every constraint an initial situation of `root` violates, one entry per constraint and state
/// (the agendas that share it together).
[[nodiscard]] std::vector<Breach> initial_breaches(Space& space, BeliefId root);

/// One step of a branch from the root: the robot action taken and the observations of the edge.
struct Step {
  std::int32_t action = 0;
  ObservationId obs{0};
  Time minute = 0;
};

/// The dead end at `b`, reached from the root by `path`: each robot action's reason, with the
/// constraint named by replaying `path` in a space that checks that constraint alone.
[[nodiscard]] DeadEnd describe_dead_end(Search& search, BeliefId b, const std::vector<Step>& path);

}  // namespace cohabit::planner::explain_parts
