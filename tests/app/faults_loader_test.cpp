// The `faults:` section of scenario files: what it reads into, every class of mistake at its
// line:col (unknown kinds and keys, keys of another kind, missing keys, times out of range, an
// unknown sensor), doors and activities checked against the home and the problem, and `cohabit
// run` refusing a bad one with exit 2.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using Errors = std::vector<std::string>;

/// A scenario with two sensors; the faults: section starts at line 11.
std::string head(const std::string& until = "") {
  return "scenario: s\n"
         "home: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/peis-home.yaml\n"
         "problem: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/problem.yaml\n" +
         (until.empty() ? "seed: 1\n" : "until: " + until + "\n") +
         "human:\n"
         "  agenda: A1\n"
         "  activities:\n"
         "    sleep: {place: bed}\n"
         "sensors:\n"
         "  motion: [hall, kitchen]\n";
}

class FaultsLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() / ("cohabit-faults-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& faults, const std::string& until = "") {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << head(until) << faults;
    return p.string();
  }

  static Errors format(const planner::Diagnostics& diags) {
    Errors out;
    for (const planner::Diagnostic& d : diags.items())
      out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
    return out;
  }

  Errors errors_of(const std::string& faults, const std::string& until = "") {
    planner::Diagnostics diags;
    EXPECT_FALSE(load_scenario_file(write(faults, until), diags).has_value());
    return format(diags);
  }

  ScenarioFile load_ok(const std::string& faults) {
    planner::Diagnostics diags;
    std::optional<ScenarioFile> f = load_scenario_file(write(faults), diags);
    for (const std::string& e : format(diags)) ADD_FAILURE() << e;
    return f ? *f : ScenarioFile{};
  }

  fs::path dir_;
};

TEST_F(FaultsLoader, ReadsEachKindWithItsDefaults) {
  const ScenarioFile f = load_ok(
      "faults:\n"
      "  - {kind: block-door, door: kitchen-door, at: 20, minutes: 15}\n"
      "  - {kind: kill-sensor, sensor: pir-hall, at: 30}\n"
      "  - {kind: kill-sensor, sensor: pir-kitchen, at: 30, until: 90}\n"
      "  - {kind: stall-wheels, at: 45, minutes: 5}\n"
      "  - {kind: human-lingers, activity: relax, minutes: 30}\n"
      "  - {kind: human-lingers, activity: current, at: 100, minutes: 10}\n");
  const std::vector<sim::FaultDef>& faults = f.def.faults;
  ASSERT_EQ(faults.size(), 6u);
  EXPECT_EQ(faults[0].kind, sim::FaultKind::block_door);
  EXPECT_EQ(faults[0].target, "kitchen-door");
  EXPECT_EQ(faults[0].at_ms, 20 * 60'000);
  EXPECT_EQ(faults[0].duration_ms, 15 * 60'000);
  EXPECT_EQ(faults[1].duration_ms, 0);  // dead for good
  EXPECT_EQ(faults[2].duration_ms, 60 * 60'000);
  EXPECT_EQ(faults[3].kind, sim::FaultKind::stall_wheels);
  EXPECT_EQ(faults[3].target, "");
  EXPECT_EQ(faults[4].target, "relax");
  EXPECT_EQ(faults[4].at_ms, 0);
  EXPECT_EQ(faults[5].target, "");  // current
  EXPECT_EQ(faults[5].at_ms, 100 * 60'000);
  EXPECT_EQ(sim::describe(faults[0]), "block-door kitchen-door at minute 20 for 15 min");
  EXPECT_EQ(sim::describe(faults[1]), "kill-sensor pir-hall at minute 30 for good");
  EXPECT_EQ(sim::describe(faults[5]), "human-lingers in the current activity at minute 100 for 10 min more");
}

TEST_F(FaultsLoader, UnknownKindsKeysAndKeysOfAnotherKind) {
  EXPECT_EQ(errors_of("faults:\n"
                      "  - {kind: block-dor, door: kitchen-door, at: 1, minutes: 1}\n"
                      "  - {kind: stall-wheels, at: 1, minutes: 1, door: kitchen-door}\n"
                      "  - {kind: block-door, door: kitchen-door, at: 1, minutes: 1, untill: 3}\n"
                      "  - {kind: block-door, door: kitchen-door, at: 1, until: 3, minutes: 1}\n"
                      "  - {kind: kill-sensor, sensor: pir-hall, at: 1, minutes: 3}\n"
                      "  - [block-door]\n"),
            (Errors{"12:12: unknown fault kind 'block-dor' (did you mean 'block-door'?) (expected block-door, kill-sensor, "
                    "stall-wheels or human-lingers)",
                    "13:45: 'door' is not a key of a stall-wheels fault",
                    "14:63: unknown key 'untill' in a fault (did you mean 'until'?)",
                    "15:51: 'until' is not a key of a block-door fault (it lasts 'minutes')",
                    "16:50: 'minutes' is not a key of a kill-sensor fault (a sensor dies at 'at' and, with 'until', comes back then)",
                    "17:5: expected a map for 'a fault', got a sequence"}));
}

TEST_F(FaultsLoader, MissingKeysTimesOutOfRangeAndUnknownSensors) {
  EXPECT_EQ(errors_of("faults:\n"
                      "  - {kind: block-door, at: 1, minutes: 1}\n"
                      "  - {kind: stall-wheels, minutes: 1}\n"
                      "  - {kind: stall-wheels, at: -5, minutes: 0}\n"
                      "  - {kind: stall-wheels, at: 1.5, minutes: 20000}\n"
                      "  - {kind: kill-sensor, sensor: pir-hal, at: 10, until: 10}\n"
                      "  - {kind: human-lingers, minutes: 5}\n"),
            (Errors{"12:5: missing key 'door' in a fault",
                    "13:5: missing key 'at' in a fault",
                    "14:30: 'at' must not be negative, got -5",
                    "14:43: 'minutes' must be positive, got 0",
                    "15:30: expected a whole number of minutes for 'at', got 1.5",
                    "15:44: 'minutes' must be at most 10080 minutes, got 20000",
                    "16:57: 'until' must come after 'at' (minute 10), got 10",
                    "16:33: kill-sensor: the scenario has no sensor 'pir-hal' (did you mean 'pir-hall'?)",
                    "17:5: a human-lingers fault in the current activity needs 'at' (when she lingers)"}));
}

TEST_F(FaultsLoader, AFaultAfterTheRunsEndIsRefused) {
  EXPECT_EQ(errors_of("faults:\n"
                      "  - {kind: stall-wheels, at: 300, minutes: 5}\n",
                      "300"),
            (Errors{"12:30: 'at' is minute 300, but the run ends at minute 300 ('until')"}));
}

TEST_F(FaultsLoader, DoorsAndActivitiesAreCheckedAgainstTheHomeAndTheProblem) {
  const ScenarioFile f = load_ok(
      "faults:\n"
      "  - {kind: block-door, door: garage-door, at: 1, minutes: 1}\n"
      "  - {kind: human-lingers, activity: relaks, minutes: 30}\n"
      "  - {kind: block-door, door: kitchen-door, at: 1, minutes: 1}\n");
  planner::Diagnostics diags;
  const auto home = load_home_file(f.home, diags);
  ASSERT_TRUE(home.has_value());
  const auto problem = load_grounded_problem(f.problem, diags);
  ASSERT_TRUE(problem);
  EXPECT_FALSE(check_scenario_faults(f, *home, *problem, diags));
  EXPECT_EQ(format(diags), (Errors{"12:30: block-door: the home has no door 'garage-door'",
                                   "13:37: human-lingers: the problem has no human action 'relaks' (did you mean "
                                   "'relax'?) (or write 'current')"}));
}

TEST_F(FaultsLoader, CohabitRunRefusesABadFaultWithExitTwoAndItsPlace) {
  const std::string path = write("faults:\n  - {kind: block-door, door: attic-door, at: 1, minutes: 1}\n");
  const auto r = testing::run_cohabit("run " + path + " --no-frames --out " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":12:30: error: block-door: the home has no door 'attic-door'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace cohabit::app
