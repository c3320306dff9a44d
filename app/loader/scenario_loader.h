// The YAML loader for scenarios: which home, which planning problem, and what the human really
// does (docs/simulator.md, "Scenarios"), and the home's sensors (docs/simulator.md, "Sensors").
// Paths are relative to the scenario file. The loader does not read the home: check the sensors'
// targets against it with check_scenario_sensors() once it is loaded.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "executor/expectation.h"
#include "executor/scenario_check.h"
#include "executor/scenario_setup.h"
#include "planner/problem.h"
#include "planner/spec.h"

namespace cohabit::app {

/// A scenario file, with every path resolved.
struct ScenarioFile {
  std::string name;
  std::string home;     ///< home file path
  std::string problem;  ///< problem file path
  std::optional<double> until_minutes;
  std::optional<int> clock_minutes;  ///< `clock: "08:00"`: the time of day at minute 0, in minutes
  executor::ScenarioDef def;
  planner::SourceLoc agenda_loc;  ///< for errors about the true agenda
  /// Per activity: where its name, place, dirt and appliance are written (for the bundle's
  /// consistency checks, executor/scenario_check.h).
  std::map<std::string, executor::ActivitySources> activity_locs;
  planner::SourceLoc activities_loc;  ///< where `human: activities:` is written
  planner::SourceLoc loc;         ///< the file's start
  planner::SourceLoc home_loc;    ///< where `home:` names the home file
  planner::SourceLoc problem_loc; ///< where `problem:` names the problem file
  std::vector<executor::ExpectCase> expect;  ///< the `expect:` section (app/loader/scenario_expect.h)
};

/// Reports, at the `home:` and `problem:` entries that name them, the files of `scenario` that
/// cannot be opened (a loader would only know the missing file's own name). True when both can.
bool check_scenario_paths(const ScenarioFile& scenario, planner::Diagnostics& diags);
/// Whether `problem` has at most one human (the simulated home has one resident); otherwise an
/// error at the scenario's `problem:` saying that several humans are planned, not run (D5).
bool check_scenario_humans(const ScenarioFile& scenario, const planner::Problem& problem, planner::Diagnostics& diags);
/// Whether the robots of `problem` fit the home `plan` at the start (several robots, D6: a robot
/// body each, executor::robot_starts): each one on the dock has a bay there, no two start in one
/// room, and none is under way at the start (`robots-under-way`: a run starts every robot idle);
/// otherwise an error at the scenario's `problem:`. True with one robot.
bool check_scenario_robots(const ScenarioFile& scenario, const planner::Problem& problem, const sim::FloorPlan& plan,
                           planner::Diagnostics& diags);

/// Loads a scenario file (not the files it names). nullopt after errors, all in `diags`.
std::optional<ScenarioFile> load_scenario_file(const std::string& path, planner::Diagnostics& diags);

/// load_scenario_file() on `source` as the contents of `path` (which is not read; the paths the
/// scenario names are resolved relative to it). For callers that hold the text already (fuzz/).
std::optional<ScenarioFile> load_scenario_text(const std::string& path, const std::string& source,
                                               planner::Diagnostics& diags);

/// Checks the scenario's sensors against the home (sim::validate_sensors()), each problem reported
/// at the line:col where its sensor's target is written. True when there is none.
bool check_scenario_sensors(const ScenarioFile& scenario, const sim::FloorPlan& home, planner::Diagnostics& diags);

/// Checks the recognizer's written layer-2 model (`recognizer: model:`) against the activities of
/// the problem's agendas and the feature names of the home's sensors, rooms and rules
/// (executor::check_given_model), each problem at the line:col where it is written. True when
/// there is none.
bool check_scenario_recognizer_model(const ScenarioFile& scenario, const sim::FloorPlan& home,
                                     const planner::Problem& problem, planner::Diagnostics& diags);
/// Checks the scenario's faults against the home and the problem (sim::validate_faults(): the
/// doors; a human-lingers activity must be one of the problem's human actions), each problem at
/// the line:col where its fault names the door or activity. True when there is none.
bool check_scenario_faults(const ScenarioFile& scenario, const sim::FloorPlan& home, const planner::Problem& problem,
                           planner::Diagnostics& diags);

/// Where the parts of `scenario` are written, as executor::check_scenario() reports at them.
[[nodiscard]] executor::ScenarioSources scenario_sources(const ScenarioFile& scenario);

/// A scenario with the home and the grounded problem it names.
struct ScenarioBundle {
  ScenarioFile scenario;
  sim::FloorPlan plan;
  std::unique_ptr<planner::Problem> problem;
};

/// Loads a scenario file, its home and its problem (grounded), for tools and tests that need all
/// three; nullopt after errors, all in `diags`. (`cohabit run` checks more: places, sensors.)
std::optional<ScenarioBundle> load_scenario_bundle(const std::string& path, planner::Diagnostics& diags);

}  // namespace cohabit::app
