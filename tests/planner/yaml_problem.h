// Test helper: ground a problem written inline as YAML text (through the real loader), so golden
// tests read like the problem files users write.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include "app/loader/yaml_loader.h"
#include "planner/grounding.h"

namespace cohabit::planner::testing {

/// Writes `yaml` to a fresh temporary file and returns its path.
inline std::string write_temp_yaml(const std::string& yaml) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() / ("cohabit-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / ("problem" + std::to_string(counter++) + ".yaml");
  std::ofstream(path) << yaml;
  return path.string();
}

/// Loads and grounds the problem file at `path` where it is, so that its `include:` entries
/// resolve beside it; fails the test (and returns nullptr) on any error.
inline std::unique_ptr<Problem> problem_from_file(const std::string& path) {
  Diagnostics diags;
  auto spec = app::load_problem_file(path, diags);
  std::unique_ptr<Problem> p;
  if (spec) p = ground(*spec, diags);
  diags.sort();
  EXPECT_TRUE(p != nullptr) << diags.format();
  return p;
}

/// Loads and grounds `yaml`; fails the test (and returns nullptr) on any error.
inline std::unique_ptr<Problem> problem_from_yaml(const std::string& yaml) { return problem_from_file(write_temp_yaml(yaml)); }

/// The absolute path of a file in the source tree.
inline std::string source_path(const std::string& rel) { return std::string(COHABIT_SOURCE_DIR) + "/" + rel; }

}  // namespace cohabit::planner::testing
