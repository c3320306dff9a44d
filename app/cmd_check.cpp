// `cohabit check FILE`: load a problem file, ground it, and print what the planner made of it; a
// home file, and print its floor plan; or a scenario file, its home and its problem, check that
// they agree (app/runnable_scenario.h), and print the bundle.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/home_summary.h"
#include "app/loader/home_loader.h"
#include "app/loader/yaml_loader.h"
#include "app/runnable_scenario.h"
#include "app/scenario_summary.h"
#include "app/summary.h"
#include "planner/grounding.h"

namespace cohabit::app {

namespace {

/// Prints the sorted errors to stderr.
void print_errors(planner::Diagnostics& diags) {
  diags.sort();
  const std::string text = diags.format();
  std::cerr << text;
  if (!text.empty() && text.back() != '\n') std::cerr << '\n';
}

}  // namespace

int run_check(const std::string& path) { return run_check(path, command_budget(0, 0, 0)); }

int run_check(const std::string& path, const planner::Termination& budget) {
  planner::Diagnostics diags;
  const FileKind kind = sniff_file(path);
  if (kind == FileKind::Scenario) {
    const std::optional<RunnableScenario> loaded = load_runnable_scenario(path, diags, budget);
    if (!loaded) return report_load_failure("cohabit check", diags);
    std::cout << describe_scenario(*loaded);
    return kExitDone;
  }
  if (kind == FileKind::Home) {
    const std::optional<sim::FloorPlan> plan = load_home_file(path, diags);
    if (!plan) {
      print_errors(diags);
      return kExitBadInput;
    }
    std::cout << describe_home(*plan);
    return kExitDone;
  }
  // A domain is checked alone as far as it goes; what it leaves to the problems that include it
  // (objects such as a dock, human actions, agendas) shows up as unknown names, so say so.
  const auto domain_note = [&] {
    if (kind == FileKind::Domain)
      std::cerr << "note: " << path << " is a domain (`domain:` without `problem:`), a part of the problems that\n"
                << "  include it (`include: ...`); the names those problems declare are unknown here: check a\n"
                << "  problem file that includes it\n";
  };
  const std::optional<planner::ProblemSpec> spec = load_problem_file(path, diags);
  if (!spec) {
    print_errors(diags);
    domain_note();
    return kExitBadInput;
  }
  const std::unique_ptr<planner::Problem> problem = planner::ground(*spec, diags, budget);
  if (!problem || !diags.ok()) {
    const int code = report_load_failure("cohabit check", diags);
    domain_note();
    return code;
  }
  std::cout << describe(*problem);
  return kExitDone;
}

void register_check(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("check", "Load and check a problem file (print the grounded problem), a home file (print the floor plan) or a "
                                           "scenario (check it, its home and its problem against each other; print the bundle)");
  auto file = std::make_shared<std::string>();
  auto max_seconds = std::make_shared<double>(0);
  auto max_memory_mb = std::make_shared<double>(0);
  cmd->add_option("FILE", *file, "problem, home or scenario file (YAML), told apart by its keys")->required();
  cmd->add_option("--max-seconds", *max_seconds, "budget of grounding: wall-clock seconds")
      ->check(number_check(ranges::max_seconds()));
  cmd->add_option("--max-memory", *max_memory_mb,
                  "budget of grounding: memory in MiB (default: half the memory available, docs/planner.md)")
      ->check(number_check(ranges::max_memory_mib()));
  cmd->footer("A scenario is checked as `cohabit run` checks it before it starts: places, dirt, appliances, the dock\n"
              "and the robot's way out along every agenda (docs/simulator.md, \"Consistency of a scenario\").\n"
              "Exit status: 0 the file (or bundle) is valid, 2 it has errors (listed on stderr as file:line:col),\n"
              "3 a budget ran out while grounding it (named on stderr).");
  cmd->callback([file, max_seconds, max_memory_mb, &exit_code] {
    exit_code = run_check(*file, command_budget(0, *max_seconds, *max_memory_mb));
  });
}

}  // namespace cohabit::app
