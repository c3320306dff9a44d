// ProblemSpec -> Problem: resolves every name, grounds every schema and formula, checks the
// numbers (probabilities, weights, durations) and collects every error with its location.
//
// Data flow: ground() runs the phases of planner/grounding_phases.h in order (declare symbols
// into a SymbolTable, instantiate schemas, compile formulas, assemble settings); each reads the
// spec and the SymbolTable and appends to the Problem and to Diagnostics. Every phase counts its
// work and memory against the caller's Termination (planner/grounding_budget.h).
#pragma once

#include <memory>

#include "planner/problem.h"
#include "planner/spec.h"
#include "planner/termination.h"

namespace cohabit::planner {

/// Grounds a problem within `termination`'s memory, time and cancel budgets (its node budget is
/// the search's). Returns nullptr when any error was reported to `diags`, or when a budget ran
/// out: then `diags.budget_stop()` names it and what was being grounded, and where.
std::unique_ptr<Problem> ground(const ProblemSpec& spec, Diagnostics& diags, const Termination& termination = {});

}  // namespace cohabit::planner
