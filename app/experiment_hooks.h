// The app's side of experiments/hooks.h: how `cohabit generate` and `cohabit bench` hand the
// experiments what they may not include themselves, and turn what comes back into an exit code.
//
//   ProblemLoader  <- load_grounded_problem() (app/loader/yaml_loader.h), passed as it is
//   ToolRunner     <- run_tool() below: app/process.h (looked up on $PATH, run without a shell)
//   Outcome        -> exit_code() below: an app/exit_codes.h code
//
// The process runner stays in app/ (dot and ffmpeg use it too) and the experiments get it as a
// callback, so experiments/ starts no processes of its own and its tests can pass a fake gnuplot.
#pragma once

#include <string>
#include <vector>

#include "experiments/hooks.h"

namespace cohabit::app {

/// Runs argv[0] from $PATH in folder `cwd` (app/process.h); `found` is false when it is not
/// installed. An experiments::ToolRunner.
[[nodiscard]] experiments::ToolRun run_tool(const std::vector<std::string>& argv, const std::string& cwd);

/// The exit code of an experiment's outcome: kExitDone, kExitBadInput or kExitBudgetExhausted.
[[nodiscard]] int exit_code(experiments::Outcome outcome);

}  // namespace cohabit::app
