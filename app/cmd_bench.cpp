// `cohabit bench --setup NAME --out DIR`: run one of the paper's experiments (experiments/bench.h) and
// write DIR/results.csv, DIR/summary.md and the box plot DIR/<setup>.png.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/experiment_hooks.h"
#include "app/exit_codes.h"
#include "app/loader/yaml_loader.h"
#include "experiments/bench.h"

namespace cohabit::app {

namespace {

struct BenchArgs {
  std::string setup;
  std::vector<std::string> controls{"none", "domain"};
  int jobs = 1;
  std::string out;
  bool resume = false;
  std::string problems;
  std::size_t limit = 0;
  double max_seconds = 0;
  std::uint64_t seed = 1;
  int count_per_cell = 0;
  std::string domain;
};

int bench_command(const BenchArgs& args) {
  experiments::BenchOptions o;
  o.setup = experiments::find_setup(args.setup);
  if (o.setup == nullptr) {
    std::cerr << "cohabit bench: error: unknown setup '" << args.setup
              << "' (expected one of: " << experiments::setup_names() << ")\n";
    return kExitBadInput;
  }
  o.controls.clear();
  for (const std::string& c : args.controls)
    if (std::find(o.controls.begin(), o.controls.end(), c) == o.controls.end()) o.controls.push_back(c);
  o.jobs = args.jobs;
  o.out_dir = args.out;
  o.resume = args.resume;
  o.problems_dir = args.problems;
  o.limit = args.limit;
  o.max_seconds = args.max_seconds;
  o.seed = args.seed;
  o.count_per_cell = args.count_per_cell;
  o.domain_file = args.domain;
  // Every run at a time grounds and plans within its share of the default memory budget.
  const planner::Termination budget = command_budget(0, 0, 0);
  o.max_bytes = budget.max_bytes / static_cast<std::size_t>(std::max(1, args.jobs));
  o.load_problem = [grounding = budget](const std::string& path, planner::Diagnostics& diags) {
    return load_grounded_problem_within(path, diags, grounding);
  };
  o.run_tool = run_tool;
  const experiments::BenchResult r = experiments::run_bench(o);
  if (!r.error.empty()) std::cerr << "cohabit bench: error: " << r.error << '\n';
  return exit_code(r.outcome);
}

}  // namespace

void register_bench(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("bench", "Run one of the paper's experiments: generate, solve with and without "
                                              "search control, summarise and plot");
  auto args = std::make_shared<BenchArgs>();
  cmd->add_option("--setup", args->setup, "vacuum-1, vacuum-2, vacuum-3 or table")->required();
  cmd->add_option("--control", args->controls, "search-control modes to run, comma separated: none, domain")
      ->delimiter(',')
      ->check(CLI::IsMember({"none", "domain"}))
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "worker threads (each run is single-threaded)")
      ->check(whole_check(ranges::jobs()))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output folder: problems/, results.csv, summary.md, the plot")->required();
  cmd->add_flag("--resume", args->resume, "keep the runs already in results.csv and do only the others");
  cmd->add_option("--problems", args->problems, "take the problems of this folder (written by `cohabit generate`) "
                                                "instead of generating them");
  cmd->add_option("--limit", args->limit, "only the first K problems")
      ->check(whole_check(ranges::count(1'000'000, "problems")));
  cmd->add_option("--max-seconds", args->max_seconds, "budget of every run (wall clock); a run over it has status "
                                                      "budget and the bench exits 3")
      ->check(number_check(ranges::max_seconds()));
  cmd->add_option("--seed", args->seed, "generator seed")->check(whole_check(ranges::seed()))->capture_default_str();
  cmd->add_option("--count-per-cell", args->count_per_cell, "problems per cell (default: the paper's)")
      ->check(whole_check(ranges::count(10'000, "problems per cell")));
  cmd->add_option("--domain", args->domain, "the domain file the generated problems include");
  cmd->footer("Exit status: 0 done, 2 bad arguments or input, 3 some run hit its budget.");
  cmd->callback([args, &exit_code] { exit_code = bench_command(*args); });
}

}  // namespace cohabit::app
