// The YAML loader for homes: a floor-plan file (docs/simulator.md, "Floor plans") into a
// sim::FloorPlan, checked by sim::validate, every error reported as file:line:col.
#pragma once

#include <optional>
#include <string>

#include "planner/spec.h"
#include "sim/floor_plan.h"

namespace cohabit::app {

/// Loads and validates a home file. Returns the plan when neither the file nor the plan has an
/// error; otherwise nullopt, with every error in `diags`. Never throws on bad input.
std::optional<sim::FloorPlan> load_home_file(const std::string& path, planner::Diagnostics& diags);

/// load_home_file() on `source` as the contents of `path` (which is not read; it names the file in
/// errors). For callers that hold the text already (the fuzz harnesses, fuzz/).
std::optional<sim::FloorPlan> load_home_text(const std::string& path, const std::string& source,
                                             planner::Diagnostics& diags);

/// What a YAML file holds, judged by its top-level keys: a home (`rooms`), a scenario (`home` or
/// `human`), a domain (`domain` without `problem`: a fragment problems include), else a problem.
enum class FileKind { Problem, Home, Scenario, Domain, Unreadable };
FileKind sniff_file(const std::string& path);

}  // namespace cohabit::app
