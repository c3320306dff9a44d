// `cohabit check FILE`: load the problem file, ground it, and print what the planner made of it.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/home_summary.h"
#include "app/loader/home_loader.h"
#include "app/loader/yaml_loader.h"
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

int run_check(const std::string& path) {
  planner::Diagnostics diags;
  if (sniff_file(path) == FileKind::Home) {
    const std::optional<sim::FloorPlan> plan = load_home_file(path, diags);
    if (!plan) {
      print_errors(diags);
      return kExitBadInput;
    }
    std::cout << describe_home(*plan);
    return kExitDone;
  }
  const std::optional<planner::ProblemSpec> spec = load_problem_file(path, diags);
  if (!spec) {
    print_errors(diags);
    return kExitBadInput;
  }
  const std::unique_ptr<planner::Problem> problem = planner::ground(*spec, diags);
  if (!problem || !diags.ok()) {
    print_errors(diags);
    return kExitBadInput;
  }
  std::cout << describe(*problem);
  return kExitDone;
}

void register_check(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("check", "Load and check a problem file (print the grounded problem) or a home file (print the floor plan)");
  auto file = std::make_shared<std::string>();
  cmd->add_option("FILE", *file, "problem file (YAML)")->required();
  cmd->footer("Exit status: 0 the problem is valid, 2 it has errors (listed on stderr as file:line:col).");
  cmd->callback([file, &exit_code] { exit_code = run_check(*file); });
}

}  // namespace cohabit::app
