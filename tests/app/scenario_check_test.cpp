// `cohabit check SCENARIO`: the scenario, its home and its problem checked against each other
// (executor/scenario_check.h), each contradiction at the scenario line at fault; and every shipped
// scenario passing the check.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::CliResult;
using testing::run_cohabit;

const std::string kSource = COHABIT_SOURCE_DIR;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// `line:col` of the first `needle` in `text`, both 1-based.
std::string loc_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

class ScenarioCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::fresh_dir("scenario-check", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  /// `cohabit check` on scenario `text`; expects exit 2 and `message` at the line:col of `needle`.
  void expect_refused(const std::string& text, const std::string& needle, const std::string& message) {
    const std::string path = write("scenario.yaml", text);
    const CliResult r = run_cohabit("check " + path);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(path + ":" + loc_of(text, needle) + ": error: " + message), std::string::npos)
        << "expected at " << loc_of(text, needle) << ": " << message << "\ngot:\n" << r.output;
  }
  std::string dir_;
};

/// The three-room afternoon, naming its home and problem by absolute paths.
std::string afternoon() {
  return "scenario: t\n"
         "home: " + kSource + "/scenarios/homes/three-rooms.yaml\n"
         "problem: " + kSource + "/scenarios/three-rooms/problem.yaml\n"
         "seed: 7\n"
         "human:\n"
         "  agenda: A1\n"
         "  activities:\n"
         "    tea: {place: r3}\n"
         "    go(r2): {place: r2}\n"
         "    read: {place: r2}\n"
         "    read-long: {place: r2}\n"
         "    go(r3): {place: r3}\n"
         "    nap: {place: r3}\n"
         "    long-nap: {place: r3}\n";
}

/// The PEIS-Home morning as shipped, its home and problem by absolute paths.
std::string morning() {
  std::string text = testing::slurp(kSource + "/scenarios/peis-home/morning.yaml");
  text = replaced(text, "home: ../homes/", "home: " + kSource + "/scenarios/homes/");
  return replaced(text, "problem: problem.yaml", "problem: " + kSource + "/scenarios/peis-home/problem.yaml");
}

TEST_F(ScenarioCheck, TheAfternoonAsWrittenIsConsistent) {
  const CliResult r = run_cohabit("check " + write("scenario.yaml", afternoon()));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("consistent: the scenario, its home and its problem agree"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("A1 safe, A2 safe, A3 safe"), std::string::npos) << r.output;
}

TEST_F(ScenarioCheck, AnActivityInAnotherRoomThanThePlannersIsRefusedAtItsPlace) {
  const std::string text = replaced(afternoon(), "read: {place: r2}", "read: {place: r1}");
  expect_refused(text, "r1}", "'read' happens at 'r1', but the planner's 'read' has the human in 'r2' (human-in = r2)");
}

TEST_F(ScenarioCheck, DirtThePlannerDoesNotAddIsRefusedAtTheDirt) {
  const std::string text = replaced(afternoon(), "tea: {place: r3}", "tea: {place: r3, dirt: 2}");
  expect_refused(text, "2}", "'tea' leaves 2 dirt in 'r3' (at 'r3'), but the planner's 'tea' adds none to dirt(r3)");
}

TEST_F(ScenarioCheck, DirtThePlannerAddsButTheHumanDoesNotLeaveIsRefused) {
  const std::string text = replaced(morning(), "bathe: {place: sink, dirt: 1}", "bathe: {place: sink}");
  expect_refused(text, "sink}", "'bathe' leaves no dirt in 'bathroom' (at 'sink'), but the planner's 'bathe' adds 1 to dirt(bathroom)");
}

TEST_F(ScenarioCheck, DirtInAnotherRoomThanThePlannersIsRefused) {
  const std::string text = replaced(morning(), "bathe: {place: sink, dirt: 1}", "bathe: {place: bed, dirt: 1}");
  expect_refused(text, "bed, dirt", "'bathe' happens at 'bed' (in 'bedroom'), but the planner's 'bathe' has the human in 'bathroom'");
  const CliResult r = run_cohabit("check " + dir_ + "/scenario.yaml");
  EXPECT_NE(r.output.find(loc_of(text, "1}\n    breakfast") + ": error: 'bathe' leaves 1 dirt in 'bedroom' (at 'bed'), but "
                          "the planner's 'bathe' adds none to dirt(bedroom)"),
            std::string::npos)
      << r.output;
}

TEST_F(ScenarioCheck, AnApplianceThatIsNoneIsRefusedAtTheAppliance) {
  expect_refused(replaced(morning(), "appliance: tv}", "appliance: couch}"), "couch}",
                 "'couch' is a couch, not an appliance (the appliance of 'relax' must be an item of kind tv, stove, "
                 "fridge or other)");
  expect_refused(replaced(morning(), "appliance: tv}", "appliance: livingroom}"), "livingroom}\n    read",
                 "'livingroom' is a room, not an appliance");
  expect_refused(replaced(morning(), "read: {place: bed}", "read: {place: bed, appliance: tv}"), "tv}\n    cook",
                 "the 'tv' is in 'livingroom', but 'read' happens in 'bedroom' (at 'bed')");
}

TEST_F(ScenarioCheck, ADockOnAWallIsRefusedAtTheHomeLine) {
  const std::string home = write(
      "home.yaml", replaced(testing::slurp(kSource + "/scenarios/homes/three-rooms.yaml"), "dock: {at: [7.5, 0.5]",
                            "dock: {at: [8, 0.5]"));
  const std::string text = replaced(afternoon(), kSource + "/scenarios/homes/three-rooms.yaml", home);
  expect_refused(text, home, "the home's dock (" + home + ":25:7) is 0 m from a wall: the robot (a disc of radius 0.17 m) "
                             "cannot stand on it; move the dock into the room");
}

TEST_F(ScenarioCheck, ADockBehindADoorTooNarrowForTheRobotIsRefused) {
  const std::string home = write(
      "home.yaml", replaced(testing::slurp(kSource + "/scenarios/homes/three-rooms.yaml"),
                            "{name: d12, rooms: [r1, r2], at: [4, 2], width: 0.9}", "{name: d12, rooms: [r1, r2], at: [4, 2], width: 0.3}"));
  const std::string text = replaced(afternoon(), kSource + "/scenarios/homes/three-rooms.yaml", home);
  expect_refused(text, home, "the robot cannot get from the dock (" + home + ":25:7) to room 'r1': no way through doors "
                             "wider than the robot (0.34 m); door d12 is 0.3 m wide");
}

/// A problem in the three-room home whose robot starts in r1, the dead end, while the human walks
/// from r3 through r2 into r1: the robot cannot get past her.
std::string cornering_problem(const std::string& human_starts_in) {
  return "problem: cornered\n"
         "types:\n  room: {}\n  location: {includes: [room]}\n"
         "objects:\n  room: [r1, r2, r3]\n  location: [dock]\n"
         "functions:\n  robot-in: location\n  human-in: location\n"
         "robot-actions:\n"
         "  - action: \"robot-move(to: location)\"\n"
         "    precondition: \"not (robot-in = to) and not (robot-in = r1 and to = r3) and not (robot-in = r3 and to = r1)"
         " and not (robot-in = r1 and to = dock) and not (robot-in = dock and to = r1)\"\n"
         "    duration: 2\n    cost: 1\n    effects: [\"robot-in := to\"]\n"
         "  - {action: robot-wait, duration: 2, cost: 0}\n"
         "human-actions:\n"
         "  - {action: \"go(to: room)\", duration: 1, effects: [\"human-in := to\"]}\n"
         "  - {action: read, duration: 20}\n"
         "agendas:\n  - {name: A1, probability: 1, actions: [go(r2), go(r1), read]}\n"
         "initial-state:\n  robot-in: r1\n  human-in: " + human_starts_in + "\n"
         "constraints:\n  - {name: never-in-the-same-room, formula: \"forall r: (not((robot-in=r)and(human-in=r)))\"}\n"
         "goals:\n  - {name: docked, formula: \"robot-in = dock\", weight: 1}\n";
}

std::string cornering_scenario(const std::string& problem) {
  return "scenario: cornered\n"
         "home: " + kSource + "/scenarios/homes/three-rooms.yaml\n"
         "problem: " + problem + "\n"
         "human:\n"
         "  agenda: A1\n"
         "  activities:\n"
         "    go(r2): {place: r2}\n"
         "    go(r1): {place: r1}\n"
         "    read: {place: r1}\n";
}

TEST_F(ScenarioCheck, AnAgendaThatCornersTheRobotIsRefusedAtTheActionItCannotGetThrough) {
  const std::string text = cornering_scenario(write("problem.yaml", cornering_problem("r3")));
  expect_refused(text, "r1}\n    read", "agenda 'A1' corners the robot: whatever it does, an interaction constraint fails "
                                     "by the end of 'go(r1)' (action 2 of 3; the planner's semantics,");
  // `cohabit run` refuses it too, before writing anything.
  const std::string out = dir_ + "/out";
  const CliResult r = run_cohabit("run " + dir_ + "/scenario.yaml --no-frames --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("corners the robot"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(ScenarioCheck, AHumanWhoStartsWithTheRobotIsRefusedAtTheProblemLine) {
  const std::string problem = write("problem.yaml", cornering_problem("r1"));
  expect_refused(cornering_scenario(problem), problem,
                 "the problem " + problem + " starts in a state the robot may not be in: the initial state violates "
                                            "an interaction constraint");
}

TEST_F(ScenarioCheck, ActivitiesAndAgendasMustNameThePlannersActions) {
  expect_refused(replaced(afternoon(), "    nap: {place: r3}\n", "    nap: {place: r3}\n    napp: {place: r3}\n"), "napp",
                 "the problem has no human action 'napp' (did you mean 'nap'?)");
  expect_refused(replaced(afternoon(), "    nap: {place: r3}\n", ""), "activities",
                 "no place for the human action 'nap' of agenda 'A1' (add it under human: activities:)");
  expect_refused(replaced(afternoon(), "agenda: A1", "agenda: A4"), "A4",
                 "the problem has no agenda 'A4' (it has A1, A2, A3)");
}

TEST_F(ScenarioCheck, EveryShippedScenarioPasses) {
  std::vector<std::string> scenarios;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kSource + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string text = testing::slurp(e.path().string());
    if (text.find("\nhuman:") != std::string::npos) scenarios.push_back(e.path().string());
  }
  EXPECT_GE(scenarios.size(), 3u);
  for (const std::string& path : scenarios) {
    const CliResult r = run_cohabit("check " + path);
    EXPECT_EQ(r.code, 0) << path << "\n" << r.output;
    EXPECT_NE(r.output.find("consistent: the scenario, its home and its problem agree"), std::string::npos) << r.output;
  }
}

TEST_F(ScenarioCheck, AMisspeltKeyIsReportedOnceNotAlsoAsMissing) {
  const std::string text = replaced(afternoon(), "  agenda: A1", "  agneda: A1");
  const std::string path = write("scenario.yaml", text);
  const CliResult r = run_cohabit("check " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, path + ":" + loc_of(text, "agneda") + ": error: unknown key 'agneda' in human (did you mean 'agenda'?)\n");
}

// A newcomer checking a shipped domain gets its first unknown name and is told what a domain is and
// which file to check instead.
TEST_F(ScenarioCheck, ADomainAloneIsExplainedAsAPartOfTheProblemsThatIncludeIt) {
  const CliResult r = run_cohabit("check " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/domain.yaml");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("error: unknown name 'dock'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is a domain (`domain:` without `problem:`)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check a\n  problem file that includes it"), std::string::npos) << r.output;
  const CliResult problem = run_cohabit("check " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/example.yaml");
  EXPECT_EQ(problem.code, 0) << problem.output;
  EXPECT_EQ(problem.output.find("is a domain"), std::string::npos) << problem.output;
}

TEST_F(ScenarioCheck, HelpSaysWhatFilesCheckReads) {
  const CliResult r = run_cohabit("check --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("problem, home or scenario file"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cohabit::app
