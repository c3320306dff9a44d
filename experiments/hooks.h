// What the experiments need from the program that runs them, and what they report back.
//
// The experiments sit above executor/ and below app/: they may not include the YAML loader
// (app/loader/, the only yaml-cpp user) nor app/process.h. So the caller passes two callbacks in:
//
//   ProblemLoader  path -> grounded planner::Problem   (the app: app/loader's load_grounded_problem)
//   ToolRunner     argv, folder -> ToolRun             (the app: app/process.h; bench runs gnuplot)
//
// and gets an Outcome back, which the command line maps to its exit code (app/exit_codes.h).
// The experiments write their own text (problem files, CSV, Markdown, gnuplot scripts) through
// experiments/file_io.h; only reading YAML and starting processes come from outside.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/spec.h"
#include "planner/problem.h"

namespace cohabit::experiments {

/// How an experiment ended.
enum class Outcome {
  Done,             ///< it did its job
  BadInput,         ///< bad options or input (unreadable or invalid problems)
  BudgetExhausted,  ///< a search ran out of its budget (a bench run, or no acceptable candidate)
  OutputError,      ///< a file could not be written (the environment's fault, not the input's)
};

/// Loads and grounds the problem file at `path`; nullptr (or errors in `diags`) when it cannot.
using ProblemLoader =
    std::function<std::unique_ptr<planner::Problem>(const std::string& path, planner::Diagnostics& diags)>;

/// How a run of an external tool went.
struct ToolRun {
  bool found = false;      ///< the tool is installed (when false, nothing was run)
  int exit_code = -1;      ///< its exit status; -1 when it could not be started or was killed
  std::string error_text;  ///< what it wrote on stderr
};

/// Runs argv[0] with the given arguments in folder `cwd` and waits for it (stdin empty, stdout
/// discarded).
using ToolRunner = std::function<ToolRun(const std::vector<std::string>& argv, const std::string& cwd)>;

}  // namespace cohabit::experiments
