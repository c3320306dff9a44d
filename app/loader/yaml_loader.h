// The YAML problem loader: reads a problem (or domain) file into a planner::ProblemSpec.
//
// Every name, formula, effect and term comes out as a planner::Text tagged with its file:line:col
// (for quoted single-line text, the column of the first character inside the quotes), so the
// planner can point at the exact character of a mistake. A file may `include:` other files
// (paths relative to it); those are read first and their sections merged: lists concatenate,
// single values (name, horizon, ...) of the including file win. A file included twice (a diamond)
// is read once; an include cycle is an error naming the chain.
//
// All errors are collected in the Diagnostics, never only the first: YAML syntax errors (one per
// file, where yaml-cpp stops), unknown keys (with a did-you-mean), missing keys, wrong kinds of
// values, numbers that must be positive. The meaning of the text (names, formula syntax,
// probability sums) is checked by planner grounding, not here. The key reference is
// docs/domain-language.md ("Key reference").
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "planner/problem.h"
#include "planner/spec.h"

namespace cohabit::app {

/// Loads `path` and everything it includes. Returns the spec when no error was found; otherwise
/// nullopt, with every error recorded in `diags` (locations use the file paths as given, included
/// files relative to their includer). Never throws on bad input.
std::optional<planner::ProblemSpec> load_problem_file(const std::string& path, planner::Diagnostics& diags);

/// load_problem_file() on `source` as the contents of `path` (which need not exist): the file is
/// not read, its includes are, relative to `path`. For callers that hold the text already (the
/// fuzz harnesses, fuzz/).
std::optional<planner::ProblemSpec> load_problem_text(const std::string& path, const std::string& source,
                                                      planner::Diagnostics& diags);

/// load_problem_file() then planner::ground() within `budget`: the grounded problem, or nullptr
/// with the errors (or the budget that stopped it) in `diags`.
std::unique_ptr<planner::Problem> load_grounded_problem_within(const std::string& path, planner::Diagnostics& diags,
                                                               const planner::Termination& budget);
/// The same within planner::Termination's defaults: an experiments' ProblemLoader (experiments/hooks.h).
std::unique_ptr<planner::Problem> load_grounded_problem(const std::string& path, planner::Diagnostics& diags);

}  // namespace cohabit::app
