// The grounded summary printed by `cohabit check`: what the planner made of a problem file.
//
// After grounding, every schema is instantiated and every formula resolved, so the summary shows
// exactly what the search will see: each type with its objects, each state-variable slot with its
// range, each grounded robot and human action (duration, cost, precondition, outcomes, observations),
// the agendas, the initial states, the goals, constraints and search-control rules, and the
// numeric settings. Sections carry counts in their headers and their columns are aligned.
#pragma once

#include <string>

#include "planner/problem.h"

namespace cohabit::app {

/// A readable, multi-line description of a grounded problem, ending with a newline.
[[nodiscard]] std::string describe(const planner::Problem& problem);

}  // namespace cohabit::app
