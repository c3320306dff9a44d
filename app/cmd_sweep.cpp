// `cohabit sweep SCENARIO --out DIR`: every controller on a grid of noise levels, agendas, duration
// spreads and runs (experiments/sweep.h), and `cohabit sweep-merge DIR... --out DIR` for shards.
// This file only reads the options and the scenario and maps the outcome to an exit code.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <thread>
#include <vector>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/experiment_hooks.h"
#include "app/runnable_scenario.h"
#include "experiments/sweep.h"

namespace cohabit::app {

namespace {

/// Every controller, the sweep's default.
constexpr const char* kAllControllers = "human-aware,conformant,no-monitor,reactive,human-unaware,oracle";

struct SweepArgs {
  std::string scenario;
  std::string out;
  std::string noise = "0,0.5,1,2,4";
  std::string controllers = kAllControllers;
  int runs = 20;
  std::string agendas;
  std::string sigma = "0";
  std::string seed = "1";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string shard = "1/1";
  bool resume = false;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::string cell;
  for (const char c : text + ",") {
    if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else if (c != ' ') {
      cell += c;
    }
  }
  return out;
}

/// `I/N` of --shard: two whole numbers with 1 <= I <= N <= 1000000, or nullopt with `why`.
std::optional<std::pair<int, int>> parse_shard(const std::string& text, std::string* why) {
  const auto slash = text.find('/');
  const WholeRange range = ranges::count(1'000'000, "a shard");
  const auto i = slash == std::string::npos ? std::nullopt : parse_whole(text.substr(0, slash), range, nullptr);
  const auto n = slash == std::string::npos ? std::nullopt : parse_whole(text.substr(slash + 1), range, nullptr);
  if (i && n && *i <= *n) return std::pair{static_cast<int>(*i), static_cast<int>(*n)};
  if (why != nullptr) *why = "expected I/N with whole numbers 1 <= I <= N <= 1000000 (e.g. 2/8), got '" + text + "'";
  return std::nullopt;
}

void report(const experiments::SweepReport& r, const char* who) {
  if (r.outcome != experiments::Outcome::Done) {
    std::cerr << who << ": error: " << r.message << '\n';
    return;
  }
  if (!r.message.empty()) std::cerr << who << ": warning: " << r.message << '\n';
  std::printf("%zu runs (%zu done now, %zu already there) in %.1f s", r.total, r.ran, r.skipped, r.wall_seconds);
  if (r.ran > 0 && r.wall_seconds > 0) std::printf(", %.2f runs/s", static_cast<double>(r.ran) / r.wall_seconds);
  std::printf("\n");
  for (const std::string& f : r.written)
    if (f.ends_with(".csv") || f.ends_with(".md") || f.ends_with(".png")) std::printf("wrote %s\n", f.c_str());
}

int sweep_command(const SweepArgs& args) {
  experiments::SweepSpec spec;
  spec.scenario_path = args.scenario;
  // The lists were checked by the parser (number_list_check); read them again for their values.
  spec.noise = *parse_number_list(args.noise, ranges::noise(), nullptr);
  spec.sigma = *parse_number_list(args.sigma, ranges::sigma(), nullptr);
  spec.controllers.clear();
  for (const std::string& name : split(args.controllers)) {
    const auto c = executor::controller_from_string(name);
    if (!c) {
      std::string all;
      for (const auto k : executor::all_controllers()) all += (all.empty() ? "" : ", ") + std::string(executor::to_string(k));
      std::cerr << "cohabit sweep: error: --controllers: unknown controller '" << name << "' (expected " << all << ")\n";
      return kExitBadInput;
    }
    spec.controllers.push_back(*c);
  }
  if (!args.agendas.empty()) spec.agendas = split(args.agendas);
  spec.runs = args.runs;
  spec.seed = *parse_whole(args.seed, ranges::seed(), nullptr);  // checked by the parser
  spec.jobs = args.jobs;
  spec.resume = args.resume;
  const auto [shard, shards] = *parse_shard(args.shard, nullptr);  // checked by the parser
  spec.shard = shard;
  spec.shards = shards;
  if (const std::string why = experiments::check_spec(spec); !why.empty()) {
    std::cerr << "cohabit sweep: error: " << why << '\n';
    return kExitBadInput;
  }
  planner::Diagnostics diags;
  const planner::Termination budget = command_budget(0, 0, 0);
  const auto loaded = load_runnable_scenario(args.scenario, diags, budget);
  if (!loaded) return report_load_failure("cohabit sweep", diags);
  // The reactive controller drives one robot: by default a sweep of several robots leaves it out;
  // asked for by name, it is refused before any run.
  if (const planner::Problem& p = loaded->scenario.problem; p.several_robots()) {
    const auto reactive = std::find(spec.controllers.begin(), spec.controllers.end(), executor::ControllerKind::reactive);
    if (reactive != spec.controllers.end()) {
      if (args.controllers != kAllControllers) {
        std::cerr << "cohabit sweep: error: --controllers: the reactive controller drives one robot, and the scenario's "
                     "problem has "
                  << p.robots.size() << '\n';
        return kExitBadInput;
      }
      spec.controllers.erase(reactive);
      std::cerr << "cohabit sweep: note: the reactive controller drives one robot: left out for the " << p.robots.size()
                << " robots of this scenario\n";
    }
  }
  // Each of the runs at a time plans within its share of the memory.
  spec.max_bytes = budget.max_bytes / static_cast<std::size_t>(std::max(1, spec.jobs));
  const experiments::SweepReport r = experiments::run_sweep(spec, loaded->scenario, args.out, run_tool);
  report(r, "cohabit sweep");
  return exit_code(r.outcome);
}

}  // namespace

void register_sweep(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run every controller on a grid of recognizer noise levels, agendas, duration spreads and runs; "
               "write results.csv, summary.md (means, 95 % intervals, paired differences) and plots");
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("SCENARIO", args->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "output folder: sweep.json, results.csv, summary.md, sweep-*.png")->required();
  cmd->add_option("--noise", args->noise, "noise levels, comma separated")
      ->check(number_list_check(ranges::noise()))
      ->capture_default_str();
  cmd->add_option("--controllers", args->controllers, "controllers, comma separated")->capture_default_str();
  cmd->add_option("--runs", args->runs, "runs per cell (noise x agenda x sigma)")
      ->check(whole_check(ranges::count(1'000'000, "runs per cell")))
      ->capture_default_str();
  cmd->add_option("--agendas", args->agendas, "true agendas, comma separated (default: the scenario's)");
  cmd->add_option("--sigma", args->sigma, "relative spreads of activity durations, comma separated (0: exact)")
      ->check(number_list_check(ranges::sigma()))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed: each run's seed is derived from it and the cell")
      ->check(whole_check(ranges::seed()))
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "runs at a time (threads; each run is single-threaded)")
      ->check(whole_check(ranges::jobs()))
      ->capture_default_str();
  cmd->add_option("--shard", args->shard, "run only the I-th of N slices of the grid (merge with sweep-merge)")
      ->check(CLI::Validator(
          [](std::string& text) {
            std::string why;
            return parse_shard(text, &why) ? std::string() : why;
          },
          "I/N"))
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "keep the runs already in DIR/results.csv and do the others");
  cmd->footer(
      "Exit status: 0 done, 2 bad input (also: DIR holds another sweep), 4 a file could not be written.\n"
      "Every row of results.csv ends with the `cohabit run` command that reproduces it alone.");
  cmd->callback([args, &exit_code] { exit_code = sweep_command(*args); });

  CLI::App* merge = app.add_subcommand("sweep-merge", "Merge the folders of a sweep's shards (--shard I/N) into one");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  merge->add_option("DIRS", *dirs, "the shards' folders")->required();
  merge->add_option("--out", *out, "output folder")->required();
  merge->footer("Exit status: 0 done, 2 the folders are not the complete shards of one sweep, 4 cannot write.");
  merge->callback([dirs, out, &exit_code] {
    const experiments::SweepReport r = experiments::merge_sweeps(*dirs, *out, run_tool);
    report(r, "cohabit sweep-merge");
    exit_code = app::exit_code(r.outcome);
  });
}

}  // namespace cohabit::app
