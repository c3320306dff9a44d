// The summary `cohabit check` prints for a scenario whose bundle is consistent: what the scenario,
// its home and its problem are, and what the consistency check (executor/scenario_check.h) found.
#pragma once

#include <string>

#include "app/runnable_scenario.h"

namespace cohabit::app {

/// A readable description of a scenario that load_runnable_scenario() accepted.
[[nodiscard]] std::string describe_scenario(const RunnableScenario& scenario);

}  // namespace cohabit::app
