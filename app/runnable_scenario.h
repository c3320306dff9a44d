// A scenario file made ready to run: the file, its home and its grounded problem loaded, every
// sensor and fault checked against the home, the three checked against each other
// (executor/scenario_check.h: places, dirt, appliances, the dock, the robot's way out along every
// agenda; a contradictory bundle is bad input), and the executor's
// Scenario built from them. `cohabit run` and `cohabit sweep` load scenarios this one way, so a
// sweep's row and the `cohabit run` command printed beside it run the very same scenario.
#pragma once

#include <optional>
#include <string>

#include "executor/scenario.h"
#include "executor/scenario_check.h"
#include "planner/grounding.h"

namespace cohabit::app {

/// What a runnable scenario is, and where to blame problems found later.
struct RunnableScenario {
  executor::Scenario scenario;
  std::string problem_path;       ///< the problem file, for messages
  planner::SourceLoc loc;         ///< the scenario file's start
  planner::SourceLoc agenda_loc;  ///< its `human: agenda:` (or its start)
  std::string path;               ///< the scenario file
  std::string home_path;          ///< the home file
  executor::ScenarioCheck check;  ///< what the bundle's consistency check found (no errors)
};

/// Loads and checks the scenario at `path`, grounding its problem within `budget`; nullopt with
/// every error (or the budget that stopped it) in `diags`.
std::optional<RunnableScenario> load_runnable_scenario(const std::string& path, planner::Diagnostics& diags,
                                                       const planner::Termination& budget);

}  // namespace cohabit::app
