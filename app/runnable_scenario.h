// A scenario file made ready to run: the file, its home and its grounded problem loaded, every
// activity's place and appliance and every sensor checked against the home, and the executor's
// Scenario built from them. `cohabit run` and `cohabit sweep` load scenarios this one way, so a
// sweep's row and the `cohabit run` command printed beside it run the very same scenario.
#pragma once

#include <optional>
#include <string>

#include "executor/scenario.h"
#include "planner/grounding.h"

namespace cohabit::app {

/// What a runnable scenario is, and where to blame problems found later.
struct RunnableScenario {
  executor::Scenario scenario;
  std::string problem_path;       ///< the problem file, for messages
  planner::SourceLoc loc;         ///< the scenario file's start
  planner::SourceLoc agenda_loc;  ///< its `human: agenda:` (or its start)
};

/// Loads and checks the scenario at `path`; nullopt with every error in `diags`.
std::optional<RunnableScenario> load_runnable_scenario(const std::string& path, planner::Diagnostics& diags);

}  // namespace cohabit::app
