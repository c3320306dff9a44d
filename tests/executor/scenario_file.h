// A scenario file of the source tree loaded as the executor runs it (home, problem and all), for
// the several-robot controller's tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "app/loader/scenario_loader.h"
#include "executor/episode.h"

namespace cohabit::executor {

/// The scenario at `path` (from the source tree's root), loaded with its home and problem; a
/// load error fails the test and gives an empty scenario.
inline Scenario load_scenario_file(const std::string& path) {
  planner::Diagnostics diags;
  auto bundle = app::load_scenario_bundle(std::string(COHABIT_SOURCE_DIR) + "/" + path, diags);
  EXPECT_TRUE(bundle.has_value()) << diags.format();
  if (!bundle) return Scenario{};
  return Scenario{bundle->scenario.name, *bundle->problem, bundle->plan, bundle->scenario.def,
                  bundle->scenario.until_minutes, bundle->scenario.clock_minutes};
}

}  // namespace cohabit::executor
