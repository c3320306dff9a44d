// `cohabit test PATH...`: the scenarios under PATH run and judged against their `expect:`
// sections (executor/expectation.h; docs/simulator.md "Expectations"), for users' CI.
//
// Data flow:
//   PATHs -> scenario_test_files(): files as given, folders searched for *.yaml / *.yml (sorted)
//         -> the app's ScenarioTestLoader per file: not a scenario (skipped), a scenario without
//            expectations, or a loaded scenario with its cases
//         -> the runs: every combination of a case's agendas, seeds, noise levels, spreads and
//            controllers; cases naming the same run share it; run N at a time (job_pool.h) over
//            executor's Episode, the branches taken read from its log
//         -> a Check per bound, in file, case and bound order whatever the schedule
//         -> check_line() per check, junit_xml() for CI.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "executor/expectation.h"
#include "executor/scenario.h"
#include "experiments/hooks.h"
#include "planner/spec.h"
#include "planner/termination.h"

namespace cohabit::experiments {

/// What the app's loader made of one file.
struct ScenarioUnderTest {
  enum class Kind { not_a_scenario, no_expectations, with_expectations };
  Kind kind = Kind::not_a_scenario;
  std::unique_ptr<executor::Scenario> scenario;  ///< with_expectations only
  std::vector<executor::ExpectCase> expect;      ///< with_expectations only
};

/// Loads the file at `path` (the scenario, its home and grounded problem when it has
/// expectations); nullopt with the errors (or the budget that stopped it) in `diags`.
using ScenarioTestLoader =
    std::function<std::optional<ScenarioUnderTest>(const std::string& path, planner::Diagnostics& diags)>;

/// What to test and how.
struct ScenarioTestSpec {
  std::vector<std::string> paths;  ///< files and folders
  int jobs = 1;                    ///< runs at a time
  planner::Termination budget;     ///< each run's first plan (0 fields: the planner's defaults)
};

/// One run of a scenario: what it varied and how its planning ended.
struct TestRun {
  std::string label;            ///< "agenda A1 seed 1" (+ "noise 0.5", "sigma 0.2", "controller reactive" when set)
  std::string budget;           ///< which budget cut the first plan short ("": none)
  planner::StopReason stop = planner::StopReason::none;
  double seconds = 0;           ///< wall clock of the run
};

/// One bound judged on one run.
struct Check {
  std::size_t run = 0;  ///< index into ScenarioTestFile::runs
  executor::Bound bound;
  executor::Verdict verdict;
};

/// One file's outcome.
struct ScenarioTestFile {
  std::string path;
  ScenarioUnderTest::Kind kind = ScenarioUnderTest::Kind::not_a_scenario;
  std::string name;             ///< the scenario's name (its file name when it has none)
  std::vector<TestRun> runs;
  std::vector<Check> checks;
  double seconds = 0;           ///< its runs' wall clock, summed
};

/// What run_scenario_tests() did.
struct ScenarioTestReport {
  Outcome outcome = Outcome::Done;  ///< BadInput / BudgetExhausted: `message` (and `diags`) say why
  std::string message;
  planner::Diagnostics diags;       ///< a file's load errors, when one could not be loaded
  planner::StopReason stop = planner::StopReason::none;  ///< the budget of a BudgetExhausted run
  std::vector<ScenarioTestFile> files;  ///< every file looked at, scenarios or not, in order
  std::size_t passed = 0;
  std::size_t failed = 0;
  double wall_seconds = 0;
};

/// The files PATHs name: each file as given; each folder's *.yaml and *.yml files, recursively,
/// sorted; each file once. nullopt with `error` for a path that does not exist.
[[nodiscard]] std::optional<std::vector<std::string>> scenario_test_files(const std::vector<std::string>& paths,
                                                                          std::string& error);

/// Loads every file, runs every selected run and judges every bound. BadInput for a path that
/// does not exist, a file given by name that is not a scenario, a file that fails to load, or a
/// case naming an agenda the problem lacks (at the case's line:col); BudgetExhausted when a
/// load or a run's first plan ran out of its budget (after judging all runs). Failed bounds are
/// no error: `failed` counts them.
[[nodiscard]] ScenarioTestReport run_scenario_tests(const ScenarioTestSpec& spec, const ScenarioTestLoader& load);

/// "PASS scenarios/x.yaml [agenda A1 seed 1] success-degree 1.000 >= 0.999" (or FAIL).
[[nodiscard]] std::string check_line(const ScenarioTestFile& file, const Check& check);

/// The JUnit XML of a report: a <testsuite> per scenario with expectations (named by its path),
/// a <testcase> per check ("[agenda A1 seed 1] success-degree >= 0.999") with a <failure>
/// saying the measured figure against the bound; text escaped.
[[nodiscard]] std::string junit_xml(const ScenarioTestReport& report);

}  // namespace cohabit::experiments
