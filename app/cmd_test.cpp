// `cohabit test PATH... [--jobs N] [--junit F]`: run the scenarios under PATH against their
// `expect:` sections (experiments/scenario_tests.h). This file reads the options, hands the
// experiments the scenario loader, prints the lines, writes the JUnit file and picks the exit code.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/loader/scenario_expect.h"
#include "app/loader/scenario_loader.h"
#include "app/runnable_scenario.h"
#include "experiments/file_io.h"
#include "experiments/scenario_tests.h"

namespace cohabit::app {

namespace {

struct TestArgs {
  std::vector<std::string> paths;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string junit;
  std::uint64_t max_nodes = 0;
  double max_seconds = 0;
  double max_memory_mb = 0;
};

using experiments::ScenarioUnderTest;

/// The experiments' ScenarioTestLoader: which kind of file, and the runnable scenario (checked
/// as `cohabit run` checks it) with its cases when it has expectations.
std::optional<ScenarioUnderTest> load_for_test(const std::string& path, planner::Diagnostics& diags,
                                               const planner::Termination& budget) {
  const std::optional<bool> scenario = is_scenario_file(path, diags);
  if (!scenario) return std::nullopt;
  ScenarioUnderTest out;
  if (!*scenario) return out;
  std::optional<ScenarioFile> file = load_scenario_file(path, diags);
  if (!file) return std::nullopt;
  out.kind = ScenarioUnderTest::Kind::no_expectations;
  if (file->expect.empty()) return out;
  std::optional<RunnableScenario> loaded = load_runnable_scenario(path, diags, budget);
  if (!loaded) return std::nullopt;
  out.kind = ScenarioUnderTest::Kind::with_expectations;
  out.scenario = std::make_unique<executor::Scenario>(std::move(loaded->scenario));
  out.expect = std::move(file->expect);
  return out;
}

std::string plural(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

int test_command(const TestArgs& args) {
  const planner::Termination budget = command_budget(args.max_nodes, args.max_seconds, args.max_memory_mb);
  experiments::ScenarioTestSpec spec;
  spec.paths = args.paths;
  spec.jobs = args.jobs;
  spec.budget = budget;
  // Each of the runs at a time plans within its share of the memory.
  spec.budget.max_bytes = budget.max_bytes / static_cast<std::size_t>(std::max(1, args.jobs));
  experiments::ScenarioTestReport report = experiments::run_scenario_tests(
      spec, [&](const std::string& path, planner::Diagnostics& diags) { return load_for_test(path, diags, budget); });
  if (!report.diags.ok()) return report_load_failure("cohabit test", report.diags);
  if (report.outcome == experiments::Outcome::BadInput) {
    std::cerr << report.message << '\n';
    return kExitBadInput;
  }

  std::size_t scenarios = 0;
  std::size_t without = 0;
  std::size_t others = 0;
  for (const experiments::ScenarioTestFile& f : report.files) {
    switch (f.kind) {
      case ScenarioUnderTest::Kind::not_a_scenario: ++others; break;
      case ScenarioUnderTest::Kind::no_expectations:
        ++without;
        std::cout << "---- " << f.path << ": no expectations\n";
        break;
      case ScenarioUnderTest::Kind::with_expectations:
        ++scenarios;
        for (const experiments::Check& c : f.checks) std::cout << experiments::check_line(f, c) << '\n';
        break;
    }
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", report.wall_seconds);
  std::cout << "cohabit test: " << plural(report.passed + report.failed, "check") << " in " << plural(scenarios, "scenario")
            << ": " << report.passed << " passed, " << report.failed << " failed";
  std::string also;
  if (without > 0) also = plural(without, "scenario") + " without expectations";
  if (others > 0) also += (also.empty() ? "" : ", ") + plural(others, "other file") + " skipped";
  if (!also.empty()) std::cout << " (" << also << ")";
  std::cout << ", " << seconds << " s\n" << std::flush;

  if (!args.junit.empty() && !experiments::write_file_atomically(args.junit, experiments::junit_xml(report))) {
    std::cerr << args.junit << ": error: cannot write the JUnit file\n";
    return kExitOutputError;
  }
  if (report.outcome == experiments::Outcome::BudgetExhausted) {
    std::cerr << "cohabit test: budget ran out: " << report.message << " (" << raise_option(report.stop)
              << " to raise it; the run followed the best policy found so far)\n";
    return kExitBudgetExhausted;
  }
  return report.failed > 0 ? kExitExpectationFailed : kExitDone;
}

}  // namespace

void register_test(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "test", "Run the scenarios under PATH against their expect: sections; a line per check, JUnit XML for CI");
  auto args = std::make_shared<TestArgs>();
  cmd->add_option("PATH", args->paths, "scenario files, or folders searched for *.yaml scenarios")->required();
  cmd->add_option("--jobs", args->jobs, "runs at a time (threads; each run is single-threaded)")
      ->check(whole_check(ranges::jobs()))
      ->capture_default_str();
  cmd->add_option("--junit", args->junit, "also write the checks as JUnit XML to this file");
  cmd->add_option("--max-nodes", args->max_nodes, "planning budget of each run: belief situations expanded")
      ->check(whole_check(ranges::max_nodes()));
  cmd->add_option("--max-seconds", args->max_seconds, "planning budget of each run: wall-clock seconds")
      ->check(number_check(ranges::max_seconds()));
  cmd->add_option("--max-memory", args->max_memory_mb,
                  "planning budget in MiB, shared by the runs at a time (default: half the memory available)")
      ->check(number_check(ranges::max_memory_mib()));
  cmd->footer(
      "Prints PASS or FAIL, the measured figure and the bound per check, in file and case order.\n"
      "Exit status: 0 every check passed, 2 bad input (a file that does not load, a bad expect: section),\n"
      "3 a planning budget ran out, 4 the JUnit file could not be written, 5 an expectation failed.");
  cmd->callback([args, &exit_code] { exit_code = test_command(*args); });
}

}  // namespace cohabit::app
