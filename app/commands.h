// The subcommands of `cohabit`, each registered from its own file (app/cmd_<name>.cpp).
//
// main() builds the CLI11 app and calls every register_* function; each one adds its subcommand,
// options and a callback. The callback runs after a successful parse and stores the command's
// result (an app/exit_codes.h code) in `exit_code`, which main returns. A new subcommand adds one
// declaration here, one file, and one call in main.cpp.
#pragma once

#include <string>

#include "planner/termination.h"

namespace CLI {
class App;
}  // namespace CLI

namespace cohabit::app {

/// `cohabit check FILE`: load and ground a problem file; print the grounded summary on success,
/// the errors (exit 2) otherwise.
void register_check(CLI::App& app, int& exit_code);

/// `cohabit plan PROBLEM`: solve a problem, print the plan and figures, write JSON/DOT.
void register_plan(CLI::App& app, int& exit_code);

/// `cohabit generate --setup NAME --out DIR`: write the problems of one of the paper's experimental
/// setups (experiments/generate.h) as YAML problem files plus DIR/index.csv.
void register_generate(CLI::App& app, int& exit_code);

/// `cohabit bench --setup NAME --out DIR`: generate (or take) a setup's problems, solve each with
/// and without search control over worker threads, write results.csv, summary.md and a box plot.
void register_bench(CLI::App& app, int& exit_code);

/// `cohabit run SCENARIO --out DIR`: plan a scenario and simulate it.
void register_run(CLI::App& app, int& exit_code);

/// `cohabit sweep SCENARIO --out DIR`: every controller on a grid of noise levels, agendas, duration
/// spreads and runs (experiments/sweep.h); `cohabit sweep-merge DIR... --out DIR` joins shards.
void register_sweep(CLI::App& app, int& exit_code);

/// `cohabit test PATH...`: run the scenarios under PATH against their expect: sections
/// (experiments/scenario_tests.h); exit 5 when an expectation fails.
void register_test(CLI::App& app, int& exit_code);

/// `cohabit recognize kasteren DIR`: measure the activity HMM on the van Kasteren House A data set
/// (leave one day out) and print its accuracies and confusion matrix.
void register_recognize(CLI::App& app, int& exit_code);

/// The result of `cohabit check` on `path`: prints to stdout/stderr and returns an exit code.
int run_check(const std::string& path);
/// The same, grounding within `budget` (exit 3 when it runs out).
int run_check(const std::string& path, const planner::Termination& budget);

}  // namespace cohabit::app
