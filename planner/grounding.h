// ProblemSpec -> Problem: resolves every name, grounds every schema and formula, checks the
// numbers (probabilities, weights, durations) and collects every error with its location.
#pragma once

#include <memory>

#include "planner/problem.h"
#include "planner/spec.h"

namespace cohabit::planner {

/// Grounds a problem. Returns nullptr when any error was reported to `diags`.
std::unique_ptr<Problem> ground(const ProblemSpec& spec, Diagnostics& diags);

}  // namespace cohabit::planner
