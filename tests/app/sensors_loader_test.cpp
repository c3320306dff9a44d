// The `sensors:` section of scenario files: what it reads into (kinds, names, the model, overrides,
// durations, the knob), every class of mistake with its line:col, targets checked against the home
// (check_scenario_sensors, independent of cohabit run), and the shipped scenarios.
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
#include "planner/grounding.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using Errors = std::vector<std::string>;

/// Everything a scenario needs besides its sensors (the loader does not open home or problem).
const std::string kHead =
    "scenario: s\n"
    "home: ../homes/peis-home.yaml\n"
    "problem: problem.yaml\n"
    "human:\n"
    "  agenda: A1\n"
    "  activities:\n"
    "    tea: {place: kitchen}\n";  // the sensors: section starts at line 8

class SensorsLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("cohabit-sensors-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& sensors) {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << kHead << sensors;
    return p.string();
  }

  /// `line:col: message` of every error.
  static Errors format(const planner::Diagnostics& diags) {
    Errors out;
    for (const planner::Diagnostic& d : diags.items())
      out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
    return out;
  }

  Errors errors_of(const std::string& sensors) {
    planner::Diagnostics diags;
    EXPECT_FALSE(load_scenario_file(write(sensors), diags).has_value());
    return format(diags);
  }

  ScenarioFile load_ok(const std::string& sensors) {
    planner::Diagnostics diags;
    std::optional<ScenarioFile> f = load_scenario_file(write(sensors), diags);
    for (const std::string& e : format(diags)) ADD_FAILURE() << e;
    return f ? *f : ScenarioFile{};
  }

  static sim::FloorPlan peis_home() {
    planner::Diagnostics diags;
    const auto home = load_home_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/peis-home.yaml", diags);
    EXPECT_TRUE(home.has_value());
    return home ? *home : sim::FloorPlan{};
  }

  fs::path dir_;
};

TEST_F(SensorsLoader, ReadsKindsNamesTheModelAndOverrides) {
  const ScenarioFile f = load_ok(
      "sensors:\n"
      "  noise: 0.25\n"
      "  model:\n"
      "    motion: {miss: 0.3, false-alarms-per-hour: 4, latency: 2s, period: 500ms, still-fraction: 0.1}\n"
      "    contact: {open: 0.5min}\n"
      "  motion: [kitchen, {name: pir-2, at: hall, miss: 0.5}]\n"
      "  pressure: [bed]\n"
      "  contact: [fridge, kitchen-door]\n"
      "  appliance: [{at: tv, latency: 1.5}]\n");
  EXPECT_DOUBLE_EQ(f.def.noise, 0.25);
  ASSERT_EQ(f.def.sensors.size(), 6u);
  const sim::SensorDef& pir = f.def.sensors[0];
  EXPECT_EQ(pir.name, "pir-kitchen");
  EXPECT_EQ(pir.kind, sim::SensorKind::motion);
  EXPECT_EQ(pir.target, "kitchen");
  EXPECT_DOUBLE_EQ(pir.noise.miss, 0.3);
  EXPECT_DOUBLE_EQ(pir.noise.false_alarms_per_hour, 4);
  EXPECT_EQ(pir.noise.latency_ms, 2000);
  EXPECT_EQ(pir.noise.period_ms, 500);
  EXPECT_DOUBLE_EQ(pir.still_fraction, 0.1);
  EXPECT_EQ(pir.line, 13);
  EXPECT_EQ(pir.col, 12);
  const sim::SensorDef& named = f.def.sensors[1];
  EXPECT_EQ(named.name, "pir-2");
  EXPECT_EQ(named.target, "hall");
  EXPECT_DOUBLE_EQ(named.noise.miss, 0.5) << "its own";
  EXPECT_EQ(named.noise.latency_ms, 2000) << "the rest from the model";
  const sim::SensorNoise mat = sim::default_noise(sim::SensorKind::pressure);
  EXPECT_EQ(f.def.sensors[2].name, "mat-bed");
  EXPECT_DOUBLE_EQ(f.def.sensors[2].noise.miss, mat.miss) << "the kind's default";
  EXPECT_EQ(f.def.sensors[3].name, "contact-fridge");
  EXPECT_EQ(f.def.sensors[3].open_ms, 30'000);
  EXPECT_EQ(f.def.sensors[4].name, "contact-kitchen-door");
  EXPECT_EQ(f.def.sensors[5].name, "appliance-tv");
  EXPECT_EQ(f.def.sensors[5].noise.latency_ms, 1500) << "a bare number is seconds";
  planner::Diagnostics diags;
  EXPECT_TRUE(check_scenario_sensors(f, peis_home(), diags));
  EXPECT_TRUE(diags.ok());
}

TEST_F(SensorsLoader, NoSensorsSectionMeansNoSensors) {
  const ScenarioFile f = load_ok("");
  EXPECT_TRUE(f.def.sensors.empty());
  EXPECT_EQ(f.def.noise, 0.0);
}

TEST_F(SensorsLoader, UnknownKeysAndKindsWithSuggestions) {
  EXPECT_EQ(errors_of("sensors:\n"
                      "  noize: 0.1\n"
                      "  motoin: [kitchen]\n"
                      "  model:\n"
                      "    presure: {miss: 0.1}\n"
                      "    contact: {mis: 0.1, still-fraction: 0.2}\n"
                      "  pressure: [{at: bed, colour: red}]\n"),
            (Errors{"9:3: unknown key 'noize' in sensors (did you mean 'noise'?)",
                    "10:3: unknown key 'motoin' in sensors (did you mean 'motion'?)",
                    "12:5: unknown key 'presure' in sensors: model (did you mean 'pressure'?)",
                    "13:15: unknown key 'mis' in sensors: model: contact (did you mean 'miss'?)",
                    "13:25: unknown key 'still-fraction' in sensors: model: contact (expected one of: miss, "
                    "false-alarms-per-hour, latency, period, open)",
                    "14:24: unknown key 'colour' in a pressure sensor (expected one of: name, at, miss, "
                    "false-alarms-per-hour, latency, period)"}));
}

TEST_F(SensorsLoader, BadNumbersDurationsAndShapes) {
  EXPECT_EQ(errors_of("sensors:\n"
                      "  noise: lots\n"
                      "  model:\n"
                      "    motion: {miss: 1.5, false-alarms-per-hour: -1, latency: 2 parsecs, period: 0s}\n"
                      "    pressure: {latency: 0.0001s}\n"
                      "  contact: [[fridge]]\n"
                      "  appliance: tv\n"),
            (Errors{"9:10: expected a number for 'noise', got 'lots'",
                    "11:20: 'miss' must be a number from 0 to 1, got 1.5",
                    "11:48: 'false-alarms-per-hour' must be a number from 0 to 3600, got -1",
                    "11:61: expected a duration for 'latency' (like 2s, 500ms or 1min), got '2 parsecs'",
                    "11:80: 'period' must be from 50 ms to 1h, got 0s",
                    "12:25: expected a whole number of milliseconds for 'latency', got 0.0001s",
                    "13:13: expected a target name or a map {name, at} for a contact sensor, got a sequence",
                    "14:14: expected a list for 'appliance', got 'tv'"}));
}

TEST_F(SensorsLoader, DuplicateNamesAndMissingTargets) {
  EXPECT_EQ(errors_of("sensors:\n"
                      "  motion: [kitchen, {name: pir-kitchen, at: hall}, {name: x}]\n"),
            (Errors{"9:28: duplicate sensor name 'pir-kitchen' (first at line 9, column 12; give one a name: "
                    "{name: x, at: hall})",
                    "9:52: missing key 'at' in a motion sensor"}));
}

TEST_F(SensorsLoader, TargetsAreCheckedAgainstTheHomeWhereTheyAreWritten) {
  const ScenarioFile f = load_ok(
      "sensors:\n"
      "  motion: [kitchen, attic]\n"
      "  pressure: [bed, hall]\n"
      "  contact: [kitchen-door, {name: garage, at: garage-door}]\n");
  planner::Diagnostics diags;
  EXPECT_FALSE(check_scenario_sensors(f, peis_home(), diags));
  EXPECT_EQ(format(diags),
            (Errors{"9:21: the home has no room 'attic' (the target of motion sensor 'pir-attic')",
                    "10:19: a pressure sensor sits on an item, but 'hall' is a room (sensor 'mat-hall')",
                    "11:46: the home has no item or door 'garage-door' (the target of contact sensor 'garage')"}));
  for (const planner::Diagnostic& d : diags.items()) EXPECT_EQ(d.loc.file, f.loc.file);
}

TEST_F(SensorsLoader, TheShippedScenariosHaveSensorsTheirHomesHave) {
  struct Shipped {
    const char* scenario;
    std::size_t sensors;
  };
  for (const Shipped s : {Shipped{"peis-home/morning.yaml", 16}, Shipped{"three-rooms/afternoon.yaml", 5}}) {
    planner::Diagnostics diags;
    const auto f = load_scenario_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/" + s.scenario, diags);
    ASSERT_TRUE(f.has_value()) << s.scenario;
    EXPECT_EQ(f->def.noise, 0.0) << s.scenario << ": noiseless, so the shipped results stay";
    EXPECT_EQ(f->def.sensors.size(), s.sensors) << s.scenario;
    const auto home = load_home_file(f->home, diags);
    ASSERT_TRUE(home.has_value()) << s.scenario;
    EXPECT_TRUE(check_scenario_sensors(*f, *home, diags)) << s.scenario;
    EXPECT_TRUE(diags.ok()) << diags.format();
  }
}

TEST_F(SensorsLoader, TheSensorsAndTheKnobReachTheHomeSim) {
  planner::Diagnostics diags;
  auto f = load_scenario_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning.yaml", diags);
  ASSERT_TRUE(f.has_value());
  const auto home = load_home_file(f->home, diags);
  const auto spec = load_problem_file(f->problem, diags);
  ASSERT_TRUE(home && spec) << diags.format();
  const auto problem = planner::ground(*spec, diags);
  ASSERT_TRUE(problem) << diags.format();
  f->def.noise = 0.2;  // what cohabit run --noise 0.2 does
  const sim::HomeSimDef def = executor::make_home_sim_def(*problem, *home, f->def);
  EXPECT_EQ(def.noise, 0.2);
  ASSERT_EQ(def.sensors.size(), f->def.sensors.size());
  EXPECT_EQ(def.sensors.front().name, "pir-livingroom");
  sim::HomeSim sim(*home, def);
  EXPECT_EQ(sim.sensors().size(), 16u);
  EXPECT_DOUBLE_EQ(sim.sensors().effective_noise(0).miss, 0.15 * 0.2);

  f->def.noise = -1;
  EXPECT_THROW((void)executor::make_home_sim_def(*problem, *home, f->def), executor::ScenarioError);
  f->def.noise = 0;
  f->def.sensors.push_back(sim::make_sensor(sim::SensorKind::motion, "attic"));
  EXPECT_THROW((void)executor::make_home_sim_def(*problem, *home, f->def), executor::ScenarioError);
}

}  // namespace
}  // namespace cohabit::app
