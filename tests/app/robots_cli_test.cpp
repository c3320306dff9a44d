// Several robots in problem files (docs/planner.md D6): the objects of type `robot`, each robot
// action naming the acting robot as its first parameter. Every mistake is refused by `cohabit
// plan` with its file, line, column and what was expected, exit 2, and nothing else reported;
// `cohabit check` lists the robots and each robot action's robot; a scenario refuses a problem
// with several robots at its `problem:` line (the simulated home has one robot body). (What a
// good file grounds to is tested in-process, tests/planner/robots_grounding_test.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/refused_cli.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;
using refused_testing::Errors;

/// Lines 1-12 of every file: robots `robots` (of type `robot`, or of `type` when another type is
/// asked for) in three rooms; the robot actions follow from line 13 (`robot-actions:`, then the
/// actions from line 14), then `tail()`.
std::string head(const std::vector<std::string>& robots = {"vac", "table"}, const std::string& type = "robot") {
  std::string objects;
  std::string places;  // every robot starts in room c
  for (const std::string& r : robots) {
    objects += (objects.empty() ? "" : ", ") + r;
    places += ", robot-in(" + r + "): c";
  }
  return "problem: robots\n"
         "types:\n"
         "  room: {}\n"
         "  " + type + ": {}\n"
         "objects:\n"
         "  room: [a, b, c]\n"
         "  " + type + ": [" + objects + "]\n"
         "functions:\n"
         "  robot-in(" + type + "): room\n"
         "  human-in: room\n"
         "initial-state: {human-in: a" + places + "}\n"
         "goals: [{name: g, formula: \"human-in = a\", weight: 1}]\n"
         "robot-actions:\n";
}

/// What follows the robot actions: one human action and an agenda.
const char* const kTail =
    "human-actions:\n"
    "  - {action: stay, duration: 5}\n"
    "agendas:\n"
    "  - {name: A1, probability: 1, actions: [stay]}\n";

/// Good robot actions, for files whose mistake is elsewhere.
const char* const kMove = "  - {action: \"move(r: robot, to: room)\", duration: 2, effects: [\"robot-in(r) := to\"]}\n";

/// The shared refusal check (tests/app/refused_cli.h), in this suite's directory.
void expect_refused(const std::vector<refused_testing::Case>& cases) { refused_testing::expect_refused("robots", cases); }

TEST(RobotsCli, EveryRobotActionNamesTheActingRobotFirst) {
  expect_refused({
      // No parameter at all: at the signature.
      {head() + kMove + "  - {action: wait, duration: 1}\n" + kTail,
       {"15:14: robot action 'wait' needs the acting robot as its first parameter, of type 'robot' (2 robots are "
        "declared): 'wait(r: robot)'"}},
      // A first parameter of another type: at that parameter.
      {head() + "  - {action: \"move(to: room)\", duration: 2, effects: [\"robot-in(vac) := to\"]}\n" + kTail,
       {"14:20: robot action 'move' needs the acting robot as its first parameter, of type 'robot' (2 robots are "
        "declared), not 'to: room': 'move(r: robot, ...)'"}},
      // The robot, but not first.
      {head() + "  - {action: \"move(to: room, r: robot)\", duration: 2, effects: [\"robot-in(r) := to\"]}\n" + kTail,
       {"14:20: robot action 'move' needs the acting robot as its first parameter, of type 'robot' (2 robots are "
        "declared), not 'to: room': 'move(r: robot, ...)'"}},
      // Every schema's mistake is reported, each once (not per instance), and the good one is not.
      {head() + "  - {action: wait, duration: 1}\n" + kMove +
           "  - {action: \"clean(x: room)\", duration: 10}\n" + kTail,
       {"14:14: robot action 'wait' needs the acting robot as its first parameter, of type 'robot' (2 robots are "
        "declared): 'wait(r: robot)'",
        "16:21: robot action 'clean' needs the acting robot as its first parameter, of type 'robot' (2 robots are "
        "declared), not 'x: room': 'clean(r: robot, ...)'"}},
      // One declared robot: the same rule, in the singular.
      {head({"vac"}) + "  - {action: wait, duration: 1}\n" + kTail,
       {"14:14: robot action 'wait' needs the acting robot as its first parameter, of type 'robot' (1 robot is "
        "declared): 'wait(r: robot)'"}},
  });
}

TEST(RobotsCli, TheFirstParametersTypeHoldsOnlyRobots) {
  // A type that includes the robots and rooms too is not a robot's.
  std::string text = head();
  text.replace(text.find("  robot: {}\n"), 12, "  robot: {}\n  thing: {includes: [robot, room]}\n");
  expect_refused({
      {text + "  - {action: \"poke(x: thing)\", duration: 1}\n" + kMove + kTail,
       {"15:20: robot action 'poke' needs the acting robot as its first parameter, of type 'robot' (2 robots are "
        "declared), not 'x: thing': 'poke(r: robot, ...)'"}},
  });
}

/// `n` robots r1, r2, ... (in room c) with `actions` for the robot actions.
std::string many_robots(int n, const std::string& actions) {
  std::vector<std::string> robots;
  for (int i = 1; i <= n; ++i) robots.push_back("r" + std::to_string(i));
  return head(robots) + actions + kTail;
}

TEST(RobotsCli, AtMostSixtyFourRobotsAndAMillionJointChoices) {
  // The search enumerates every idle robot's options at a node (planner/schemas.cpp): too many
  // robots are reported at the 65th robot's name, too many joint choices at the first robot action.
  expect_refused({
      {many_robots(65, "  - {action: \"wait(r: robot)\", duration: 1}\n"),
       {"7:322: 65 robots are declared; at most 64 can act together"}},
      // 10 robots with 5 options each (stop, a wait, a move to each of the 3 rooms): 5^10 > 10^6.
      {many_robots(10, kMove + std::string("  - {action: \"wait(r: robot)\", duration: 1}\n")),
       {"14:15: the robots' grounded actions make more than 1000000 joint choices at one node (each robot's "
        "actions plus stop, multiplied)"}},
  });
}

TEST(RobotsCli, ASignaturesOwnMistakeIsReportedAlone) {
  // The first parameter's type misspelt or missing: the signature's error, not the robot rule's too.
  expect_refused({
      {head() + "  - {action: \"wait(r: robto)\", duration: 1}\n" + kTail,
       {"14:20: unknown type 'robto' (did you mean 'robot'?)"}},
      {head() + "  - {action: \"wait(robot)\", duration: 1}\n" + kTail,
       {"14:20: action parameters need a name and a type: 'x: robot'"}},
      {head() + kMove + "  - {action: \"move(r: robot)\", duration: 1}\n" + kTail,
       {"15:15: robot action 'move' is declared twice"}},
  });
}

TEST(RobotsCli, WithoutRobotsDeclaredActionsNameNoRobot) {
  // No type `robot`, or a type `robot` without objects: the one implicit robot, whose actions
  // need no robot parameter. The file plans (the human stays in a, as the goal asks).
  const std::string dir = testing::fresh_dir("robots", "implicit");
  std::filesystem::create_directories(dir);
  std::string none = head({"vac"}, "machine");
  std::string empty = head({"vac"}, "machine");
  empty.replace(empty.find("  machine: {}\n"), 14, "  machine: {}\n  robot: {}\n");
  for (const std::string& text : {none, empty}) {
    const std::string file = dir + "/p.yaml";
    std::ofstream(file) << text + "  - {action: wait, duration: 1}\n" + kTail;
    const auto r = run_cohabit("plan " + file);
    EXPECT_EQ(r.code, 0) << text << r.output;
    EXPECT_NE(r.output.find("status: optimal"), std::string::npos) << r.output;
  }
}

TEST(RobotsCli, CheckListsTheRobotsAndEachActionsRobot) {
  const std::string dir = testing::fresh_dir("robots", "check");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/p.yaml";
  std::ofstream(file) << head() + kMove + "  - {action: \"wait(r: robot)\", duration: 1}\n" + kTail;
  const auto r = run_cohabit("check " + file);
  ASSERT_EQ(r.code, 0) << r.output;
  // The robots in declaration order, with how many grounded actions each has.
  EXPECT_NE(r.output.find("\nrobots (2)\n  vac    4 grounded actions\n  table  4 grounded actions\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("  move(vac,a)\n    robot      vac\n    duration   2\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  wait(table)\n    robot      table\n    duration   1\n"), std::string::npos) << r.output;
  // Human actions name no robot.
  EXPECT_NE(r.output.find("  stay\n    duration   5\n"), std::string::npos) << r.output;

  // Without declared robots, neither the section nor the rows.
  std::ofstream(file) << head({"vac"}, "machine") + "  - {action: wait, duration: 1}\n" + kTail;
  const auto implicit = run_cohabit("check " + file);
  ASSERT_EQ(implicit.code, 0) << implicit.output;
  EXPECT_EQ(implicit.output.find("\nrobots ("), std::string::npos) << implicit.output;
  EXPECT_EQ(implicit.output.find("    robot "), std::string::npos) << implicit.output;
}

TEST(RobotsCli, TheShippedExamplesCheck) {
  for (const std::string file :
       {"scenarios/three-rooms/two-robots.yaml", "scenarios/peis-home/two-residents-two-robots.yaml"}) {
    const auto r = run_cohabit("check " + file);
    EXPECT_EQ(r.code, 0) << file << "\n" << r.output;
    EXPECT_NE(r.output.find("\nrobots (2)\n"), std::string::npos) << r.output;
  }
}

/// A copy of the shipped three-room afternoon scenario whose `problem:` (line 9) names `problem`.
std::string scenario_with_problem(const std::string& name, const std::string& problem) {
  std::string text = testing::slurp(std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/afternoon.yaml");
  const std::string src = std::string(COHABIT_SOURCE_DIR) + "/scenarios/";
  text.replace(text.find("../homes/"), 9, src + "homes/");
  text.replace(text.find("problem: problem.yaml"), 21, "problem: " + problem);
  const std::string d = testing::fresh_dir("robots", name);
  std::filesystem::create_directories(d);
  const std::string path = d + "/scenario.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(RobotsCli, AScenarioWithSeveralRobotsRuns) {
  // The shipped one: two vacuums, a body each (docs/executor.md, "Several robots").
  const std::string path = std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/two-robots-run.yaml";
  const std::string out = testing::fresh_dir("robots", "two-robots-run");
  const auto r = run_cohabit("run " + path + " --out " + out + " --no-frames");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("three-rooms-two-robots (human-aware): goals achieved"), std::string::npos) << r.output;
  const std::string events = testing::slurp(out + "/events.jsonl");
  EXPECT_NE(events.find("\"kind\":\"robot-command-start\",\"who\":\"v2\""), std::string::npos);
  EXPECT_NE(events.find("\"action\":\"robot-clean(v1,r1) + robot-clean(v2,r2)\""), std::string::npos);
  const auto t = run_cohabit("test " + path);
  EXPECT_EQ(t.code, 0) << t.output;
  const auto c = run_cohabit("check " + path);
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("note: the robots' way out along each agenda is not checked with several robots"),
            std::string::npos)
      << c.output;
  // The one controller that drives a single robot says so.
  const auto reactive = run_cohabit("run " + path + " --out " + out + " --controller reactive");
  EXPECT_EQ(reactive.code, 2) << reactive.output;
  EXPECT_NE(reactive.output.find("the reactive controller drives one robot, and the problem has 2 (use human-aware, "
                                 "no-monitor, conformant, human-unaware or oracle)"),
            std::string::npos)
      << reactive.output;
}

TEST(RobotsCli, ASweepOfSeveralRobotsLeavesTheReactiveControllerOut) {
  const std::string path = std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/two-robots-run.yaml";
  const std::string out = testing::fresh_dir("robots", "sweep");
  const auto r = run_cohabit("sweep " + path + " --out " + out + " --runs 1 --noise 0");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cohabit sweep: note: the reactive controller drives one robot: left out for the 2 robots"),
            std::string::npos)
      << r.output;
  const std::string rows = testing::slurp(out + "/results.csv");
  EXPECT_NE(rows.find(",oracle,"), std::string::npos) << rows;
  EXPECT_EQ(rows.find(",reactive,"), std::string::npos) << rows;
  const std::string refused = testing::fresh_dir("robots", "sweep-reactive");
  const auto named = run_cohabit("sweep " + path + " --out " + refused + " --controllers reactive,oracle");
  EXPECT_EQ(named.code, 2) << named.output;
  EXPECT_NE(named.output.find("cohabit sweep: error: --controllers: the reactive controller drives one robot, and "
                              "the scenario's problem has 2"),
            std::string::npos)
      << named.output;
  EXPECT_FALSE(std::filesystem::exists(refused + "/results.csv"));
}

TEST(RobotsCli, RobotsThatCannotStartApartAreRefusedAtTheProblemLine) {
  const std::string dir = testing::fresh_dir("robots", "same-room-problem");
  std::filesystem::create_directories(dir);
  std::string text = testing::slurp(std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/two-robots-indoors.yaml");
  text.replace(text.find("  robot-in(v2): dock"), 20, "  robot-in(v2): r1  ");
  text.replace(text.find("  robot-in(v1): dock"), 20, "  robot-in(v1): r1  ");
  std::ofstream(dir + "/problem.yaml") << text;
  const std::string path = scenario_with_problem("same-room", dir + "/problem.yaml");
  const std::string out = testing::fresh_dir("robots", "same-room-out");
  for (const std::string& command :
       std::vector<std::string>{"run " + path + " --out " + out, "test " + path, "check " + path}) {
    const auto r = run_cohabit(command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("scenario.yaml:9:10: error: robots v1 and v2 start at the same place: a room holds one "
                            "robot at the start, the dock one per bay"),
              std::string::npos)
        << command << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/events.jsonl"));
}

TEST(RobotsCli, SeveralHumansAreRefusedBesideSeveralRobots) {
  const std::string dir = testing::fresh_dir("robots", "both-problem");
  std::filesystem::create_directories(dir);
  const std::string problem = dir + "/both.yaml";
  std::string text = head();
  text.replace(text.find("  room: {}\n"), 11, "  room: {}\n  human: {}\n");
  text.replace(text.find("  room: [a, b, c]\n"), 18, "  room: [a, b, c]\n  human: [alice, bob]\n");
  std::ofstream(problem) << text + kMove +
                                "human-actions:\n"
                                "  - {action: stay, duration: 5}\n";
  const auto r = run_cohabit("run " + scenario_with_problem("both", problem) + " --out " +
                             testing::fresh_dir("robots", "both-out"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(":9:10: error: the problem declares 2 humans (alice, bob), but a scenario runs one"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("robots (vac, table)"), std::string::npos) << "several robots run: " << r.output;
}

}  // namespace
}  // namespace cohabit::app
