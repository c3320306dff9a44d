// Hostile files for the loaders: empty documents, numbers beyond their documented ranges, and
// lists beyond the documented limits (docs/simulator.md). Every one is refused with
// `file:line:col: error: ...` (exit 2 from the command line), never accepted as an empty problem,
// turned into an internal error later, or left to run for an unbounded time. Large inputs are
// generated here, at test time.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "sim/floor_plan.h"
#include "sim/sensors.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using Errors = std::vector<std::string>;
using testing::run_cohabit;

const std::string kSource = COHABIT_SOURCE_DIR;

/// `text` written to a fresh file `name` in this suite's folder.
std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("cohabit-hostile-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return (dir / name).string();
}

/// `line:col: message` of every error.
Errors format(const planner::Diagnostics& diags) {
  Errors out;
  for (const planner::Diagnostic& d : diags.items())
    out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
  return out;
}

Errors home_errors(const std::string& path) {
  planner::Diagnostics d;
  EXPECT_FALSE(load_home_file(path, d).has_value()) << path;
  return format(d);
}

Errors scenario_errors(const std::string& path) {
  planner::Diagnostics d;
  EXPECT_FALSE(load_scenario_file(path, d).has_value()) << path;
  return format(d);
}

Errors problem_errors(const std::string& path) {
  planner::Diagnostics d;
  EXPECT_FALSE(load_problem_file(path, d).has_value()) << path;
  return format(d);
}

/// The shipped three-room scenario with its relative paths made absolute and `from` replaced by `to`.
std::string afternoon_with(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(kSource + "/scenarios/three-rooms/afternoon.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("../homes/"), 9, kSource + "/scenarios/homes/");
  text.replace(text.find("problem: problem.yaml"), 21, "problem: " + kSource + "/scenarios/three-rooms/problem.yaml");
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  return write(name, text);
}

TEST(HostileInputs, EmptyAndCommentOnlyDocumentsAreRefusedByEveryLoader) {
  for (const std::string& text : {std::string(""), std::string("# only a comment\n\n   \n"), std::string("---\n...\n"),
                                  std::string("~\n"), std::string("\n\n\n")}) {
    const std::string path = write("empty.yaml", text);
    EXPECT_EQ(problem_errors(path), (Errors{"1:1: the file is empty (expected a problem: a map of sections)"})) << text;
    EXPECT_EQ(home_errors(path), (Errors{"1:1: the file is empty (expected a home: rooms, doors, items, dock)"})) << text;
    EXPECT_EQ(scenario_errors(path), (Errors{"1:1: the file is empty (expected a scenario: home, problem, human)"}))
        << text;
  }
  // An empty included file is refused too, at its own start.
  const std::string empty = write("empty-domain.yaml", "# nothing yet\n");
  const std::string including = write("includes-empty.yaml", "problem: p\ninclude: [empty-domain.yaml]\n");
  EXPECT_EQ(problem_errors(including), (Errors{"1:1: the file is empty (expected a problem or domain: a map of sections)"}));
  // A second document would be silently ignored: refused where it starts.
  EXPECT_EQ(problem_errors(write("two.yaml", "problem: a\n---\nproblem: b\n")),
            (Errors{"3:1: a second YAML document ('---'): a file holds one a problem: a map of sections"}));
}

TEST(HostileInputs, EmptyFilesExitTwoFromTheCommandLine) {
  const std::string path = write("empty-cli.yaml", "# comment only\n");
  for (const std::string& command : {"check " + path, "plan " + path}) {
    const testing::CliResult r = run_cohabit(command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
    EXPECT_EQ(r.output, path + ":1:1: error: the file is empty (expected a problem: a map of sections)\n") << command;
  }
  const testing::CliResult r = run_cohabit("run " + path + " --out " + testing::fresh_dir("hostile", "empty-run"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":1:1: error: the file is empty (expected a scenario"), std::string::npos) << r.output;
}

TEST(HostileInputs, AnEmptyRoomListIsReportedWhereItIsWritten) {
  EXPECT_EQ(home_errors(write("no-rooms.yaml", "name: h\nrooms: []\n")),
            (Errors{"2:8: 'rooms' is empty: a home needs at least one room"}));
  EXPECT_EQ(home_errors(write("null-rooms.yaml", "name: h\nrooms:\n")),
            (Errors{"2:1: 'rooms' is empty: a home needs at least one room"}));
  const testing::CliResult r = run_cohabit("check " + write("no-rooms-cli.yaml", "rooms: []\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no-rooms-cli.yaml:1:8: error: 'rooms' is empty"), std::string::npos) << r.output;
}

TEST(HostileInputs, AScenarioFileThatCannotBeOpenedIsReportedWhereItIsNamed) {
  std::string path = afternoon_with("missing-home.yaml", kSource + "/scenarios/homes/three-rooms.yaml",
                                    "/nonexistent/home.yaml");
  const testing::CliResult r = run_cohabit("run " + path + " --out " + testing::fresh_dir("hostile", "missing-home"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output, path + ":8:7: error: cannot open the home file '/nonexistent/home.yaml'\n");
}

TEST(HostileInputs, HugeCoordinatesAreRefusedWhereTheyAreWritten) {
  const std::string path = write("huge-room.yaml",
                                 "rooms:\n"
                                 "  - {name: r1, rect: [0, 0, 1e300, 4]}\n"
                                 "dock: {at: [1, 1e5]}\n"
                                 "doors: [{name: d, rooms: [r1, r1], at: [0, 0], width: 1e300}]\n");
  EXPECT_EQ(home_errors(path), (Errors{"2:29: 'rect' must be a number from -10000 to 10000, got 1e300",
                                       "4:55: 'width' must be a number greater than 0 and at most 10000, got 1e300",
                                       "3:16: 'at' must be a number from -10000 to 10000, got 1e5"}));
  // The library refuses them too (a FloorPlan built in code): no internal error later in World.
  sim::FloorPlan plan;
  sim::Room room;
  room.name = "r1";
  room.outline.vertices = {{0, 0}, {1e300, 0}, {1e300, 4}, {0, 4}};
  plan.rooms.push_back(room);
  const std::vector<sim::PlanError> errors = sim::validate(plan);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().message.find("not a finite point within +-10000 m"), std::string::npos)
      << errors.front().message;
}

TEST(HostileInputs, AHundredThousandVertexRoomIsRefusedAtItsPolygon) {
  std::string polygon;
  for (int i = 0; i < 100'000; ++i) polygon += (i ? ", [" : "[") + std::to_string(i % 2) + ", " + std::to_string(i) + "]";
  const std::string path = write("many-vertices.yaml", "rooms:\n  - name: r1\n    polygon: [" + polygon + "]\n");
  EXPECT_EQ(home_errors(path), (Errors{"3:14: 'polygon' has 100000 vertices; at most 256 are allowed"}));
  std::string rooms = "rooms:\n";
  for (std::size_t i = 0; i <= sim::kMaxRooms; ++i)
    rooms += "  - {name: r" + std::to_string(i) + ", rect: [" + std::to_string(i) + ", 0, " + std::to_string(i + 1) +
             ", 1]}\n";
  EXPECT_EQ(home_errors(write("many-rooms.yaml", rooms)), (Errors{"2:3: 'rooms' has 101 rooms; at most 100 are allowed"}));
}

TEST(HostileInputs, ScenarioNumbersBeyondTheirRangesAreRefusedWhereTheyAreWritten) {
  EXPECT_EQ(scenario_errors(afternoon_with("sigma.yaml", "durations: exact", "durations: normal\n  sigma: 1e300")),
            (Errors{"15:10: 'sigma' must be a number greater than 0 and at most 10, got 1e300"}));
  EXPECT_EQ(scenario_errors(afternoon_with("noise.yaml", "noise: 0 ", "noise: 1e308")),
            (Errors{"25:10: 'noise' must be a number from 0 to 100, got 1e308"}));
  EXPECT_EQ(scenario_errors(afternoon_with("seed.yaml", "seed: 7", "seed: -1")),
            (Errors{"10:7: expected a whole number from 0 to 18446744073709551615 for 'seed' (decimal digits only), got '-1'"}));
  EXPECT_EQ(scenario_errors(afternoon_with("until.yaml", "seed: 7", "seed: 7\nuntil: 20000")),
            (Errors{"11:8: 'until' must be at most 10080 minutes, got 20000"}));
  EXPECT_EQ(scenario_errors(afternoon_with("dirt.yaml", "tea: {place: r3}", "tea: {place: r3, dirt: 1e300}")),
            (Errors{"16:28: 'dirt' must be a number from 0 to 1000, got 1e300"}));
  EXPECT_EQ(scenario_errors(afternoon_with("latency.yaml", "motion: [r1, r2, r3]",
                                           "motion: [r1, {at: r2, latency: 1e300s, period: 1ms}]")),
            (Errors{"26:34: 'latency' must be from 0 ms to 1h, got 1e300s", "26:50: 'period' must be from 50 ms to 1h, got 1ms"}));
  EXPECT_EQ(scenario_errors(afternoon_with("training.yaml", "sensors:", "recognizer: {training-days: 1000000000}\nsensors:")),
            (Errors{"24:29: expected a whole number from 1 to 100 for 'training-days' (decimal digits only), got "
                    "'1000000000'"}));
}

TEST(HostileInputs, ScenarioNumbersOnceInternalErrorsNowExitTwoAndWriteNothing) {
  for (const auto& [name, from, to] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"sigma-run.yaml", "durations: exact", "durations: normal\n  sigma: 1e300"},
           {"noise-run.yaml", "noise: 0 ", "noise: 1e308"}}) {
    const std::string out = testing::fresh_dir("hostile", name + ".out");
    const testing::CliResult r = run_cohabit("run " + afternoon_with(name, from, to) + " --no-frames --out " + out);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << name << ": no empty output folder is left";
  }
}

TEST(HostileInputs, TenThousandSensorsAreRefusedAtTheFirstOneTooMany) {
  std::string list;
  for (int i = 0; i < 10'000; ++i) list += (i ? ", " : "") + std::string("{name: s") + std::to_string(i) + ", at: r1}";
  const std::string path = afternoon_with("many-sensors.yaml", "motion: [r1, r2, r3]", "motion: [" + list + "]");
  const Errors e = scenario_errors(path);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("more than 1000 sensors: a home may have at most 1000"), std::string::npos) << e[0];
  EXPECT_EQ(e[0].rfind("26:", 0), 0u) << e[0];
}

}  // namespace
}  // namespace cohabit::app
