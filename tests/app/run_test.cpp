// End-to-end tests of `cohabit run` on the shipped three-room scenario.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;

std::string dir(const std::string& name) { return testing::fresh_dir("run", name); }
using testing::slurp;

/// A copy of the shipped scenario (in a temporary folder) with its true agenda replaced.
std::string scenario_with_agenda(const std::string& agenda) {
  std::string text = slurp(std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/afternoon.yaml");
  text.replace(text.find("agenda: A1"), 10, "agenda: " + agenda);
  const std::string src = std::string(COHABIT_SOURCE_DIR) + "/scenarios/";
  text.replace(text.find("../homes/"), 9, src + "homes/");
  text.replace(text.find("problem: problem.yaml"), 21, "problem: " + src + "three-rooms/problem.yaml");
  const std::string d = dir("scenario-" + agenda);
  std::filesystem::create_directories(d);
  const std::string path = d + "/afternoon.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(Run, NoiselessAfternoonAchievesEveryGoalWithoutSharingARoom) {
  const std::string out = dir("a1");
  const auto r = run_cohabit("run scenarios/three-rooms/afternoon.yaml --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["outcome"], "success");
  EXPECT_DOUBLE_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(summary["shared_room_minutes"].get<double>(), 0.0);
  EXPECT_EQ(summary["constraint_violation_seconds"], 0);
  EXPECT_EQ(summary["contacts"], 0);
  for (const auto& g : summary["goals"]) EXPECT_TRUE(g["achieved"].get<bool>()) << g;
  const std::string events = slurp(out + "/events.jsonl");
  EXPECT_NE(events.find("\"kind\":\"policy-edge\""), std::string::npos);
  EXPECT_NE(events.find("\"kind\":\"activity-end\""), std::string::npos);
}

TEST(Run, SameSeedSameEventLogByteForByte) {
  const std::string a = dir("same-a"), b = dir("same-b");
  ASSERT_EQ(run_cohabit("run scenarios/three-rooms/afternoon.yaml --out " + a).code, 0);
  ASSERT_EQ(run_cohabit("run scenarios/three-rooms/afternoon.yaml --out " + b).code, 0);
  EXPECT_EQ(slurp(a + "/events.jsonl"), slurp(b + "/events.jsonl"));
}

TEST(Run, TheOtherAgendaTakesTheOtherBranchAndSucceeds) {
  const std::string path = scenario_with_agenda("A2");
  const std::string out = dir("a2");
  const auto r = run_cohabit("run " + path + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["outcome"], "success");
  EXPECT_DOUBLE_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(summary["shared_room_minutes"].get<double>(), 0.0);
}

TEST(Run, UnknownAgendaIsBadInputAndWritesNothing) {
  const std::string path = scenario_with_agenda("A9");
  const std::string out = dir("bad");
  const auto r = run_cohabit("run " + path + " --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(":13:11: error: the problem has no agenda 'A9'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/events.jsonl"));
}

TEST(Run, AProblemWithSeveralHumansIsPlannedNotRun) {
  std::string text = slurp(scenario_with_agenda("A1"));
  const std::string problem = std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/two-residents.yaml";
  text.replace(text.find("problem: "), text.find('\n', text.find("problem: ")) - text.find("problem: "),
               "problem: " + problem);
  const std::string d = dir("two-residents");
  std::filesystem::create_directories(d);
  const std::string path = d + "/two.yaml";
  std::ofstream(path) << text;
  const std::string out = dir("two-residents-out");
  for (const std::string& command : std::vector<std::string>{"run " + path + " --out " + out, "test " + path}) {
    const auto r = run_cohabit(command);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(":9:10: error: the problem declares 2 humans (alice, bob), but a scenario runs one"),
              std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/events.jsonl"));
}

TEST(Run, ScenarioKeysAreChecked) {
  const std::string d = dir("scenario-keys");
  std::filesystem::create_directories(d);
  const std::string path = d + "/keys.yaml";
  std::ofstream(path) << "scenario: x\nhome: ../homes/three-rooms.yaml\nproblem: problem.yaml\nseeed: 3\n"
                         "human:\n  agenda: A1\n  activities:\n    tea: {plase: r3}\n";
  const auto r = run_cohabit("run " + path + " --out " + dir("keys"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(":4:1: error: unknown key 'seeed' in the scenario file (did you mean 'seed'?)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(":8:11: error: unknown key 'plase'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cohabit::app

namespace cohabit::app {
namespace {

// The paper's test run: a 5-hour morning in the PEIS-Home, noiseless, activity ends from the
// simulated human itself (the oracle).
TEST(Run, PeisMorningNoiselessAchievesEveryGoalWithZeroSharedMinutes) {
  const std::string out = dir("peis");
  const auto r = run_cohabit("run scenarios/peis-home/morning.yaml --recognizer oracle --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["outcome"], "success");
  // The policy ends at minute 300; the run goes on until the human's lunch is over too.
  EXPECT_GE(summary["simulated_minutes"].get<double>(), 300.0);
  EXPECT_LE(summary["simulated_minutes"].get<double>(), 302.0);
  EXPECT_DOUBLE_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(summary["shared_room_minutes"].get<double>(), 0.0);
  EXPECT_EQ(summary["constraint_violation_seconds"], 0);
  for (const auto& g : summary["goals"]) EXPECT_TRUE(g["achieved"].get<bool>()) << g;
  // The recognizer still runs alongside and is scored, but steers nothing.
  EXPECT_EQ(summary["recognizer"]["kind"], "oracle");
  EXPECT_GT(summary["recognizer"]["activity_accuracy"].get<double>(), 0.9);
  EXPECT_TRUE(summary["recognizer"]["replans"].empty());
}

// The same morning as shipped: the robot knows the human only through the noisy sensors.
TEST(Run, PeisMorningWithTheRecognizerAtNoiseAchievesEveryGoal) {
  const std::string out = dir("peis-hmm");
  const auto r = run_cohabit("run scenarios/peis-home/morning.yaml --noise 0.5 --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("recognizer hmm (noise 0.50): activity accuracy"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["outcome"], "success");
  EXPECT_DOUBLE_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(summary["noise"].get<double>(), 0.5);
  const auto& rec = summary["recognizer"];
  EXPECT_EQ(rec["kind"], "hmm");
  EXPECT_GT(rec["activity_accuracy"].get<double>(), 0.85);
  ASSERT_TRUE(rec["agenda_delay_minutes"].is_number()) << rec;
  EXPECT_LT(rec["agenda_delay_minutes"].get<double>(), 15.0);
  EXPECT_GE(rec["replans"].size(), 1u);
  const std::string csv = slurp(out + "/recognition.csv");
  EXPECT_EQ(csv.rfind("minute,true_activity,recognized_activity,hmm_activity,true_room,recognized_room,true_agenda,"
                      "recognized_agenda,p_activity:sleep,",
                      0),
            0u)
      << csv.substr(0, 300);
  // One row a minute.
  EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 300);
}

TEST(Run, RecognizerOptionsAreChecked) {
  const auto bad_kind = run_cohabit("run scenarios/peis-home/morning.yaml --recognizer psychic --out " + dir("rk"));
  EXPECT_EQ(bad_kind.code, 2) << bad_kind.output;
  EXPECT_NE(bad_kind.output.find("--recognizer"), std::string::npos) << bad_kind.output;
  const auto bad_noise = run_cohabit("run scenarios/peis-home/morning.yaml --noise -1 --out " + dir("rn"));
  EXPECT_EQ(bad_noise.code, 2) << bad_noise.output;
  EXPECT_FALSE(std::filesystem::exists(dir("rn") + "/summary.json"));
}

}  // namespace
}  // namespace cohabit::app

namespace cohabit::app {
namespace {

TEST(Run, ActivityInAnUnknownPlaceIsReportedWhereItIsWritten) {
  std::string text = slurp(std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/afternoon.yaml");
  const std::string src = std::string(COHABIT_SOURCE_DIR) + "/scenarios/";
  text.replace(text.find("../homes/"), 9, src + "homes/");
  text.replace(text.find("problem: problem.yaml"), 21, "problem: " + src + "three-rooms/problem.yaml");
  text.replace(text.find("read: {place: r2}"), 17, "read: {place: r7}");
  const std::string d = dir("scenario-place");
  std::filesystem::create_directories(d);
  std::ofstream(d + "/s.yaml") << text;
  const auto r = run_cohabit("run " + d + "/s.yaml --out " + d + "/out");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:18:19: error: the home has no room or item 'r7' (the place of 'read')"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(d + "/out/summary.json"));
}

}  // namespace
}  // namespace cohabit::app

namespace cohabit::app {
namespace {

TEST(Run, EveryControllerRunsAndIsNamedInTheSummary) {
  for (const std::string c : {"human-aware", "no-monitor", "conformant", "human-unaware", "reactive", "oracle"}) {
    const std::string out = testing::fresh_dir("run", "controller-" + c);
    const auto r = testing::run_cohabit("run scenarios/three-rooms/afternoon.yaml --no-frames --controller " + c +
                                        " --out " + out);
    ASSERT_EQ(r.code, 0) << c << "\n" << r.output;
    EXPECT_NE(r.output.find("(" + c + ")"), std::string::npos) << r.output;
    const auto summary = nlohmann::json::parse(testing::slurp(out + "/summary.json"));
    EXPECT_EQ(summary["controller"], c);
    EXPECT_EQ(summary["planning_status"].is_null(), c == "reactive") << c;
  }
  const auto bad = testing::run_cohabit("run scenarios/three-rooms/afternoon.yaml --controller smart --out /tmp/x");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("human-aware"), std::string::npos) << bad.output;
}

TEST(Run, AFolderThatCannotBeWrittenIsNotBadInput) {
  const auto r = testing::run_cohabit("run scenarios/three-rooms/afternoon.yaml --no-frames --out /proc/cohabit/out");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("/proc/cohabit/out: error: cannot write"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cohabit::app

namespace cohabit::app {
namespace {

TEST(Run, APlanningBudgetThatRunsOutExitsThreeNamingItAfterTheRun) {
  const std::string out = testing::fresh_dir("run", "budget");
  const auto r = testing::run_cohabit("run scenarios/three-rooms/afternoon.yaml --no-frames --max-nodes 3 --out " + out);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("the node budget (3 belief situations) ran out while planning"), std::string::npos) << r.output;
  // The run still happened, with the best policy found, and says so.
  const auto summary = nlohmann::json::parse(testing::slurp(out + "/summary.json"));
  EXPECT_EQ(summary["planning_status"], "budget");
  EXPECT_EQ(summary["planning_budget"], "the node budget (3 belief situations)");
}

}  // namespace
}  // namespace cohabit::app
