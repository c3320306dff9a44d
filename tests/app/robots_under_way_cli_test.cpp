// `robots-under-way` in problem files (docs/planner.md D6, "Robots under way at the start"): the
// robots busy when the plan starts. `cohabit check` lists them, `cohabit plan` plans from them
// and, where they leave the start a dead end, says there is no policy (text, JSON, DOT, the
// explanation) and exits 0; every mistake in an entry is refused at its line and column with
// exit 2; a scenario refuses such a problem at its `problem:` line, since a run starts every
// robot idle. (The planner's side is tests/planner/robots_examples_test.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/app/refused_cli.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;

std::string shipped(const std::string& name) { return std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/" + name; }

/// A file including the shipped two-vacuum problem, at `robot_time`, with `entries` (lines 4 on)
/// under `robots-under-way:` (line 3).
std::string under_way(const std::string& entries, int robot_time = 11) {
  return "include: [" + shipped("two-robots.yaml") + "]\nrobot-time: " + std::to_string(robot_time) +
         "\nrobots-under-way:\n" + entries;
}

TEST(RobotsUnderWayCli, CheckListsThemAndPlanStartsFromThem) {
  const auto c = run_cohabit("check " + shipped("two-robots-under-way.yaml"));
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("v1  10 grounded actions, under way with robot-move(v1,r2) from minute 10 to 12"),
            std::string::npos)
      << c.output;
  EXPECT_NE(c.output.find("v2  10 grounded actions\n"), std::string::npos) << c.output;
  const auto p = run_cohabit("plan " + shipped("two-robots-under-way.yaml"));
  EXPECT_EQ(p.code, 0) << p.output;
  EXPECT_EQ(p.output.rfind("0: robot-wait(v2)  (t=11, value 1.0000, cost 8.5000)\n", 0), 0u) << p.output;
  EXPECT_NE(p.output.find("value: 1.000000\ncost: 8.500000\n"), std::string::npos) << p.output;
}

TEST(RobotsUnderWayCli, ADeadEndStartHasNoPolicyInEveryOutput) {
  const std::string dir = testing::fresh_dir("under-way", "dead-end");
  std::filesystem::create_directories(dir);
  const auto r = run_cohabit("plan " + shipped("two-robots-under-way-early.yaml") + " --explain --json " + dir +
                             "/p.json --dot " + dir + "/p.dot");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("no policy: at t=10 every joint choice breaks a constraint or leads to a dead end before "
                           "the actions under way end: robot-move(v1,r2) (until t=11)\nvalue: none\ncost: none\n",
                           0),
            0u)
      << r.output;
  EXPECT_NE(r.output.find("why:   in agendas A1, A2 (tea under way): robot-move(v1,r2) would end at minute 11 with "
                          "robot-in(v1)=r2 robot-in(v2)=dock human-in=r2, which never-in-the-residents-room forbids"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("no stopping there while a robot is busy"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("explanation: no policy (the start is a dead end); the best conceivable is 1.00"),
            std::string::npos)
      << r.output;
  const nlohmann::json doc = nlohmann::json::parse(testing::slurp(dir + "/p.json"));
  EXPECT_EQ(doc["root"], -1);
  EXPECT_TRUE(doc["value"].is_null());
  EXPECT_TRUE(doc["cost"].is_null());
  EXPECT_TRUE(doc["nodes"].empty());
  EXPECT_TRUE(doc["explanation"]["value"].is_null());
  EXPECT_EQ(doc["explanation"]["dead_end"]["can_stop"], false);
  EXPECT_NE(testing::slurp(dir + "/p.dot").find("nopolicy [shape=octagon"), std::string::npos);
}

TEST(RobotsUnderWayCli, ABudgetSpentBeforeAnyChoiceIsNoDeadEnd) {
  // A busy robot at the start leaves the root no terminal stop: stopped after one node, the
  // search has no policy, which is not the dead end of the case above.
  const auto r = run_cohabit("plan " + shipped("two-robots-under-way.yaml") + " --max-nodes 1");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_EQ(r.output.rfind("no policy found: the budget ran out before any choice at the start was evaluated\n"
                           "value: none\ncost: none\n",
                           0),
            0u)
      << r.output;
  EXPECT_EQ(r.output.find("why:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("while searching: no policy was found before it"), std::string::npos) << r.output;
}

TEST(RobotsUnderWayCli, EveryMistakeIsRefusedAtItsPlace) {
  refused_testing::expect_refused(
      "under-way",
      {
          {under_way("  - {action: \"robot-mvoe(v1, r2)\", start: 10}\n"),
           {"4:15: no robot action 'robot-mvoe(v1, r2)' in this problem (did you mean 'robot-move(v1,r2)'?)"}},
          {under_way("  - {action: \"fly(v1)\", start: 10}\n"),
           {"4:15: no robot action 'fly(v1)' in this problem (a grounded action: the schema's name and its objects, "
            "such as 'robot-move(v1,r1)')"}},
          {under_way("  - {action: \"robot-move(v1, r2)\", start: 12}\n"),
           {"4:5: robot v1 under way with robot-move(v1,r2) from minute 12: it must have begun by robot-time (11)"}},
          {under_way("  - {action: \"robot-move(v1, r2)\", start: 10, end: 11}\n"),
           {"4:5: robot v1 under way with robot-move(v1,r2) until minute 11: it must end after robot-time (11)"}},
          {under_way("  - {action: \"robot-move(v1, r2)\", start: 10, end: 15}\n"),
           {"4:5: robot v1 under way with robot-move(v1,r2) from minute 10 to 15: 5 minutes is not one of its "
            "durations"}},
          {under_way("  - {action: \"robot-move(v1, r2)\", start: -1}\n"), {"4:43: 'start' must not be negative, got -1"}},
          {under_way("  - {action: \"robot-move(v1, r2)\", start: 1.5}\n"),
           {"4:43: expected a whole number of minutes for 'start', got 1.5"}},
          {under_way("  - {action: \"robot-move(v1, r2)\", start: 10}\n  - {action: \"robot-wait(v1)\", start: 10}\n"),
           {"5:5: robot v1 is under way twice"}},
          {under_way("  - {action: \"robot-move(v1, r2)\"}\n"), {"4:5: missing key 'start' in robot under way"}},
          {under_way("  - {act: \"robot-move(v1, r2)\", start: 10}\n"),
           {"4:6: unknown key 'act' in robot under way (did you mean 'action'?)"}},
          {under_way("  - 5\n"), {"4:5: expected a map in 'robots-under-way', got '5'"}},
          {under_way("  foo: 1\n"), {"4:3: expected a list for 'robots-under-way', got a map"}},
          // One entry per robot, at most 64: a longer list is refused before it is read.
          {under_way([] {
             std::string many;
             for (int i = 0; i < 65; ++i) many += "  - {action: \"robot-wait(v1)\", start: 10}\n";
             return many;
           }()),
           {"4:3: 'robots-under-way' has 65 entries; at most 64 are allowed"}},
          // One robot: nothing can be under way, since its plans start it idle.
          {"include: [" + shipped("problem.yaml") + "]\nrobots-under-way:\n  - {action: robot-wait, start: 0}\n",
           {"3:5: 'robots-under-way' needs two or more robots (objects of type 'robot'); this problem has 0 declared"}},
      });
}

TEST(RobotsUnderWayCli, AnUncertainActionUnderWayNeedsItsEnd) {
  const std::string dir = testing::fresh_dir("under-way", "uncertain");
  std::filesystem::create_directories(dir);
  std::string text = testing::slurp(shipped("two-robots.yaml"));
  const std::string fixed = "    duration: 10\n    cost: clean-cost(v)";
  ASSERT_NE(text.find(fixed), std::string::npos);
  text.replace(text.find(fixed), fixed.size(), "    duration: {9: 0.5, 11: 0.5}\n    cost: clean-cost(v)");
  std::ofstream(dir + "/two-robots.yaml") << text;
  const std::string base = "include: [two-robots.yaml]\nrobot-time: 3\nrobots-under-way:\n";
  for (const auto& [entry, expected] : std::vector<std::pair<std::string, std::string>>{
           {"  - {action: \"robot-clean(v2, r2)\", start: 2}\n",
            "p.yaml:4:5: error: robot action 'robot-clean(v2,r2)' lasts 9, 11 minutes: give the 'end' of the one "
            "under way (the robot knows what it drew)"},
           {"  - {action: \"robot-clean(v2, r2)\", start: 2, end: 12}\n",
            "p.yaml:4:5: error: robot v2 under way with robot-clean(v2,r2) from minute 2 to 12: 10 minutes is not one "
            "of its durations"}}) {
    std::ofstream(dir + "/p.yaml") << base << entry;
    const auto r = run_cohabit("plan " + dir + "/p.yaml");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  }
  // With its drawn end the plan starts (the precondition is not judged again: the clean began before).
  std::ofstream(dir + "/p.yaml") << base << "  - {action: \"robot-clean(v2, r2)\", start: 2, end: 13}\n";
  const auto r = run_cohabit("plan " + dir + "/p.yaml");
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(RobotsUnderWayCli, AScenarioRefusesThemAtItsProblemLine) {
  const std::string dir = testing::fresh_dir("under-way", "scenario");
  std::filesystem::create_directories(dir);
  std::string text = testing::slurp(shipped("two-robots-run.yaml"));
  const std::string src = std::string(COHABIT_SOURCE_DIR) + "/scenarios/";
  text.replace(text.find("../homes/"), 9, src + "homes/");
  const std::string problem_key = "problem: two-robots-indoors.yaml";
  ASSERT_NE(text.find(problem_key), std::string::npos);
  text.replace(text.find(problem_key), problem_key.size(), "problem: problem.yaml");
  std::ofstream(dir + "/scenario.yaml") << text;
  std::ofstream(dir + "/problem.yaml") << "include: [" << shipped("two-robots-indoors.yaml")
                                       << "]\nrobot-time: 1\nrobots-under-way:\n  - {action: \"robot-wait(v1)\", start: 0}\n";
  const std::string out = testing::fresh_dir("under-way", "scenario-out");
  for (const std::string& command : std::vector<std::string>{"run " + dir + "/scenario.yaml --out " + out,
                                                             "test " + dir + "/scenario.yaml",
                                                             "check " + dir + "/scenario.yaml"}) {
    const auto r = run_cohabit(command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("error: the problem has 1 robot(s) under way at its start ('robots-under-way'), but a "
                            "run starts every robot idle"),
              std::string::npos)
        << command << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/events.jsonl"));
}

}  // namespace
}  // namespace cohabit::app
