// ProblemSpec -> Problem: resolves every name, grounds every schema and formula, checks the
// numbers (probabilities, weights, durations) and collects every error with its location.
//
// Data flow: ground() runs the phases of planner/grounding_phases.h in order (declare symbols
// into a SymbolTable, instantiate schemas, compile formulas, assemble settings); each reads the
// spec and the SymbolTable and appends to the Problem and to Diagnostics.
#pragma once

#include <memory>

#include "planner/problem.h"
#include "planner/spec.h"

namespace cohabit::planner {

/// Grounds a problem. Returns nullptr when any error was reported to `diags`.
std::unique_ptr<Problem> ground(const ProblemSpec& spec, Diagnostics& diags);

}  // namespace cohabit::planner
