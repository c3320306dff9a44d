// `duration: {...}` in problem files (docs/planner.md D1): the shipped example with every activity
// uncertain plans and writes the drawn duration per situation; each malformed distribution is
// refused with its file, line, column and what was expected, exit 2, no policy written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// A small problem whose human action `stay` has the duration `duration` (line 17 of the file).
std::string problem_with(const std::string& duration) {
  return "problem: d\n"
         "types:\n"
         "  room: {}\n"
         "objects:\n"
         "  room: [a, b, c]\n"
         "functions:\n"
         "  robot-in: room\n"
         "  human-in: room\n"
         "robot-actions:\n"
         "  - action: \"move(to: room)\"\n"
         "    duration: 2\n"
         "    effects: [\"robot-in := to\"]\n"
         "  - {action: wait, duration: 1}\n"
         "human-actions:\n"
         "  - action: stay\n"
         "    observe: [\"human-in = a\"]\n"
         "    duration: " + duration + "\n"
         "  - {action: \"go(to: room)\", duration: 1, effects: [\"human-in := to\"], observe: [\"human-in = to\"]}\n"
         "agendas:\n"
         "  - {name: leaves, probability: 1, actions: [stay, go(b)]}\n"
         "initial-state: {robot-in: c, human-in: a}\n"
         "constraints:\n"
         "  - {name: apart, formula: \"not (robot-in = human-in)\"}\n"
         "goals:\n"
         "  - {name: in-a, formula: \"robot-in = a\", weight: 1}\n";
}

TEST(DurationsCli, ShippedExampleWithEveryActivityUncertainPlans) {
  const std::string dir = testing::fresh_dir("durations", "example");
  std::filesystem::create_directories(dir);
  const std::string json = dir + "/policy.json";
  const auto r = run_cohabit("plan scenarios/three-rooms/uncertain.yaml --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "value: 1.000000")) << r.output;
  EXPECT_TRUE(contains(r.output, "status: optimal")) << r.output;
  const auto doc = nlohmann::json::parse(testing::slurp(json));
  // The root holds every agenda with every point of tea: 3 agendas x 5 points.
  const auto& root = doc["nodes"][0]["belief"];
  ASSERT_EQ(root.size(), 15u);
  std::vector<int> drawn;
  for (const auto& s : root) drawn.push_back(s.at("d").get<int>());
  EXPECT_EQ(std::count(drawn.begin(), drawn.end(), 7), 3);
  EXPECT_EQ(std::count(drawn.begin(), drawn.end(), 13), 3);
}

TEST(DurationsCli, FixedProblemsWriteNoDrawnDuration) {
  const std::string dir = testing::fresh_dir("durations", "fixed");
  std::filesystem::create_directories(dir);
  const std::string json = dir + "/policy.json";
  const auto r = run_cohabit("plan scenarios/three-rooms/problem.yaml --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(contains(testing::slurp(json), "\"d\"")) << "today's JSON must stay as it was";
}

TEST(DurationsCli, TheCheckCommandPrintsTheDistribution) {
  const auto r = run_cohabit("check scenarios/three-rooms/uncertain.yaml");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "{7: 0.2, 9: 0.2, 10: 0.2, 11: 0.2, 13: 0.2} (at most 13)")) << r.output;
}

TEST(DurationsCli, AWellFormedDistributionPlansAndBranchesOnTheEnd) {
  const std::string dir = testing::fresh_dir("durations", "good");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/p.yaml";
  std::ofstream(file) << problem_with("{4: 0.5, 8: 0.5}");
  const auto r = run_cohabit("plan " + file + " --json " + dir + "/policy.json");
  ASSERT_EQ(r.code, 0) << r.output;
  // She leaves a at minute 5 or 9; the robot waits in c until it sees her in b, then goes to a.
  EXPECT_TRUE(contains(r.output, "value: 1.000000")) << r.output;
  EXPECT_TRUE(contains(r.output, "(p=0.5000; stay ended")) << r.output;
}

TEST(DurationsCli, MalformedDistributionsAreRefusedWithTheirPlace) {
  // Line 17 is `    duration: ...`: the value starts at column 15.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{4: 0.5, 8: 0.6}", ":17:15: error: the probabilities of a duration must sum to 1, got 1.1"},
      {"{4.5: 0.5, 8: 0.5}", ":17:16: error: expected a whole number of minutes for 'duration point', got 4.5"},
      {"{0: 0.5, 8: 0.5}", ":17:16: error: 'duration point' must be positive, got 0"},
      {"{4: 0, 8: 1}", ":17:19: error: 'probability of a duration point' must be a number greater than 0 and at most 1, got 0"},
      {"{4: 0.5, 04: 0.5}", ":17:24: error: duration point 4 is given twice"},
      {"{x: 1}", ":17:16: error: expected a number for 'duration point', got 'x'"},
      {"{}", ":17:15: error: a duration distribution needs at least one point"},
      {"{normal: 6, points: 3}", ":17:15: error: missing key 'sigma' in a normal duration"},
      {"{normal: 6, sigma: -1, points: 3}", ":17:34: error: 'sigma' must be a number from 0 to 1000000000, got -1"},
      {"{normal: 6, sigma: 1, points: 100}", ":17:45: error: expected a whole number from 1 to 99 for 'points'"},
      {"{normal: 6, sigma: 1, points: 3, mean: 1}", "unknown key 'mean' in a normal duration (expected one of: normal, sigma, points)"},
      {"{normal: 2000000000, sigma: 1, points: 3}", ":17:15: error: a normal duration's point 1999999999 exceeds 1000000000 minutes"},
  };
  const std::string dir = testing::fresh_dir("durations", "bad");
  std::filesystem::create_directories(dir);
  for (const auto& [duration, message] : cases) {
    const std::string file = dir + "/p.yaml";
    const std::string json = dir + "/policy.json";
    std::filesystem::remove(json);
    std::ofstream(file) << problem_with(duration);
    const auto r = run_cohabit("plan " + file + " --json " + json);
    EXPECT_EQ(r.code, 2) << duration << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "p.yaml" + message) || (message[0] != ':' && contains(r.output, message)))
        << duration << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "p.yaml:17:")) << duration << "\n" << r.output;
    std::size_t errors = 0;
    for (std::size_t at = r.output.find("error:"); at != std::string::npos; at = r.output.find("error:", at + 1)) ++errors;
    EXPECT_EQ(errors, 1u) << "only the distribution is wrong: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(json)) << duration;
  }
}

TEST(DurationsCli, RobotDistributionsBranchOnWhenTheActionEnded) {
  // D3: a move of 2 or 4 minutes. The plan's branches say when the robot's action ended, the
  // JSON's targets are at those times, and a malformed robot distribution is refused at its line
  // and column as a human one is.
  const std::string dir = testing::fresh_dir("durations", "robot");
  std::filesystem::create_directories(dir);
  std::string text = problem_with("3");
  text.replace(text.find("    duration: 2\n"), 16, "    duration: {2: 0.5, 4: 0.5}\n");
  std::ofstream(dir + "/p.yaml") << text;
  const std::string json = dir + "/policy.json";
  const auto r = run_cohabit("plan " + dir + "/p.yaml --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, ", ended at t=4  (p=0.5000")) << r.output;
  EXPECT_TRUE(contains(r.output, ", ended at t=6  (p=0.5000")) << r.output;
  EXPECT_TRUE(contains(r.output, "value: 1.000000")) << r.output;
  const auto doc = nlohmann::json::parse(testing::slurp(json));
  bool split = false;  // some node's edges lead to the two ends of the move
  for (const auto& node : doc["nodes"]) {
    std::set<int> ends;
    for (const auto& e : node["edges"]) ends.insert(doc["nodes"][e["target"].get<std::size_t>()]["time"].get<int>());
    split = split || ends == std::set<int>{node["time"].get<int>() + 2, node["time"].get<int>() + 4};
  }
  EXPECT_TRUE(split) << doc.dump();

  text.replace(text.find("{2: 0.5, 4: 0.5}"), 16, "{2: 0.5, 4: 0.6}");
  std::ofstream(dir + "/p.yaml") << text;
  const auto bad = run_cohabit("plan " + dir + "/p.yaml");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "p.yaml:11:15: error: the probabilities of a duration must sum to 1, got 1.1"))
      << bad.output;

  // One point is the fixed model: the same plan, printed without end times.
  text.replace(text.find("{2: 0.5, 4: 0.6}"), 16, "{2: 1}");
  std::ofstream(dir + "/p.yaml") << text;
  const auto one = run_cohabit("plan " + dir + "/p.yaml");
  EXPECT_EQ(one.code, 0) << one.output;
  EXPECT_FALSE(contains(one.output, "ended at t=")) << one.output;
  text.replace(text.find("{2: 1}"), 6, "2");
  std::ofstream(dir + "/p.yaml") << text;
  const auto fixed = run_cohabit("plan " + dir + "/p.yaml");
  auto without_seconds = [](std::string out) { return out.substr(0, out.find("seconds:")); };
  EXPECT_EQ(without_seconds(one.output), without_seconds(fixed.output));
}

}  // namespace
}  // namespace cohabit::app
