// A scenario as the executor runs it: a grounded problem, a home and what the human really does.
//
// The loader (app/loader/) reads the files and checks them against each other, reporting every
// problem at its line; what reaches the executor is this plain data, so that a library user (a
// sweep, a test) can build or vary one without any file at all.
#pragma once

#include <optional>
#include <string>

#include "executor/scenario_setup.h"
#include "planner/problem.h"
#include "sim/floor_plan.h"

namespace cohabit::executor {

/// Everything one episode needs, read-only while episodes run (several may share one).
struct Scenario {
  std::string name;                     ///< shown in the summary, the frames and the timeline
  planner::Problem problem;             ///< grounded: what the robot believes and wants
  sim::FloorPlan plan;                  ///< the home
  ScenarioDef def;                      ///< the truth: agenda, durations, sensors, recognizer, seed
  std::optional<double> until_minutes;  ///< where the run stops (default: the horizon + 30)
  /// The time of day at minute 0, in minutes after midnight (the scenario's `clock`): the
  /// story of a run is then told in times of day ("12:34 branch b ...") instead of elapsed time.
  std::optional<int> clock_minutes;
};

}  // namespace cohabit::executor
