// The `faults:` section of a scenario file (docs/simulator.md, "Faults"), read into the scenario's
// list of injected faults. Internal to app/loader: scenario_loader.cpp calls it.
#pragma once

#include "app/loader/yaml_reader.h"
#include "executor/scenario_setup.h"

namespace cohabit::app {

/// The most faults one scenario may inject.
inline constexpr std::size_t kMaxFaults = 1000;

/// Reads `faults: [{kind, at, minutes, door | sensor | activity, until}, ...]` into `def.faults`,
/// every mistake reported with its line:col: unknown kinds and keys (with a suggestion), a key
/// another kind takes, missing keys, times that are not whole minutes or out of range (a start
/// from 0 to a week and before `until_minutes` when the scenario ends there, a duration of 1 min
/// to a week, `until` after `at`), a sensor the scenario's `sensors:` do not list. Doors and
/// activities are checked later, against the home and the problem (check_scenario_faults).
void read_scenario_faults(yaml::FileReader& reader, const yaml::Entry& entry, executor::ScenarioDef& def,
                          std::optional<double> until_minutes);

}  // namespace cohabit::app
