// `cohabit generate --setup NAME --seed S --out DIR`: write the problems of one of the paper's
// experimental setups as YAML problem files, plus DIR/index.csv (experiments/generate.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/experiment_hooks.h"
#include "app/exit_codes.h"
#include "app/output_folder.h"
#include "app/loader/yaml_loader.h"
#include "experiments/generate.h"

namespace cohabit::app {

namespace {

struct GenerateArgs {
  std::string setup;
  std::uint64_t seed = 1;
  std::string out;
  std::string domain;
  int count_per_cell = 0;
  std::size_t limit = 0;
  int jobs = 1;
  double max_seconds = 10;
  std::uint64_t max_nodes = 1'000'000;
  int max_attempts = 10'000;
  bool quiet = false;
};

int run_generate(const GenerateArgs& args) {
  experiments::GenerateOptions o;
  o.setup = experiments::find_setup(args.setup);
  if (o.setup == nullptr) {
    std::cerr << "cohabit generate: error: unknown setup '" << args.setup
              << "' (expected one of: " << experiments::setup_names() << ")\n";
    return kExitBadInput;
  }
  // Written into a staging folder beside --out and put in place when every problem is there
  // (app/output_folder.h); a sibling, so the problems' relative include paths stay right.
  OutputProblem problem;
  std::optional<StagedFolder> staged = StagedFolder::open(args.out, "generate", problem);
  if (!staged) {
    std::cerr << "cohabit generate: error: " << (problem.bad_input ? "--out " : "") << problem.message << '\n';
    return problem.bad_input ? kExitBadInput : kExitOutputError;
  }
  o.seed = args.seed;
  o.out_dir = staged->path().string();
  o.domain_file = args.domain;
  o.count_per_cell = args.count_per_cell;
  o.limit = args.limit;
  o.jobs = args.jobs;
  o.max_seconds = args.max_seconds;
  o.max_nodes = args.max_nodes;
  o.max_attempts = args.max_attempts;
  o.progress = !args.quiet;
  // A candidate is rejected on a search over 2 GiB (deterministic, so the same seed makes the
  // same problems); on a machine with less, its share of the default memory budget.
  const planner::Termination budget = command_budget(0, 0, 0);
  o.max_memory_mb = std::min(o.max_memory_mb, static_cast<double>(budget.max_bytes / static_cast<std::size_t>(std::max(1, args.jobs))) /
                                                  (1024.0 * 1024.0));
  o.load_problem = [grounding = budget](const std::string& path, planner::Diagnostics& diags) {
    return load_grounded_problem_within(path, diags, grounding);
  };
  const experiments::GenerateResult r = experiments::generate_problems(o);
  if (r.outcome != experiments::Outcome::Done) {
    std::cerr << "cohabit generate: error: " << renamed_in(r.error, o.out_dir, args.out) << '\n';
    return exit_code(r.outcome);
  }
  const bool replaced = staged->replaces();
  if (std::string error; !staged->commit(error)) {
    std::cerr << error << '\n';
    return kExitOutputError;
  }
  if (replaced) std::cerr << "cohabit generate: replaced the previous problems in " << args.out << '\n';
  int attempts = 0;
  for (const experiments::GeneratedProblem& p : r.problems) attempts += p.attempts;
  std::printf("generated %zu problems in %s in %.1f s: %d candidates, %d rejected on their optimum, %d on the "
              "search budget; slowest candidate search %.3f s\n",
              r.problems.size(), args.out.c_str(), r.seconds, attempts, r.value_rejections, r.budget_rejections,
              r.max_search_seconds);
  if (r.time_rejections > 0)
    std::cerr << "cohabit generate: warning: " << r.time_rejections
              << " candidates were rejected on the wall-clock budget (--max-seconds); the output may depend on"
                 " the machine's speed\n";
  return kExitDone;
}

}  // namespace

void register_generate(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("generate", "Generate the problems of one of the paper's experimental setups");
  auto args = std::make_shared<GenerateArgs>();
  cmd->add_option("--setup", args->setup, "vacuum-1, vacuum-2, vacuum-3 or table")->required();
  cmd->add_option("--seed", args->seed, "seed of the generator")->check(whole_check(ranges::seed()))->capture_default_str();
  cmd->add_option("--out", args->out, "output folder (created if missing)")->required();
  cmd->add_option("--count-per-cell", args->count_per_cell,
                  "problems per (agendas x events) cell (default: the paper's: 9, 9, 50, 50)")
      ->check(whole_check(ranges::count(10'000, "problems per cell")));
  cmd->add_option("--domain", args->domain, "the domain file to include (default: the shipped scenarios/<domain>/domain.yaml)");
  cmd->add_option("--limit", args->limit, "only the first K problems (cells in order)")
      ->check(whole_check(ranges::count(1'000'000, "problems")));
  cmd->add_option("--jobs", args->jobs, "worker threads (the output does not depend on it)")
      ->check(whole_check(ranges::jobs()))
      ->capture_default_str();
  cmd->add_option("--max-seconds", args->max_seconds, "per candidate: reject it when its search takes longer")
      ->check(number_check(ranges::max_seconds()))
      ->capture_default_str();
  cmd->add_option("--max-nodes", args->max_nodes, "per candidate: reject it when its search expands more")
      ->check(whole_check(ranges::max_nodes()))
      ->capture_default_str();
  cmd->add_option("--max-attempts", args->max_attempts, "per problem: give up after this many candidates")
      ->check(whole_check(ranges::count(1'000'000'000, "candidates")))
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->footer("Writes DIR/<setup>-a<A>-e<E>-<k>.yaml and DIR/index.csv. Exit status: 0 done, 2 bad arguments,"
              " 3 a problem found no acceptable candidate.");
  cmd->callback([args, &exit_code] { exit_code = run_generate(*args); });
}

}  // namespace cohabit::app
