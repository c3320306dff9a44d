// Scenario tests: whole `cohabit run`s of shipped scenarios, checked on what they write.
//
// The timing-drift case the executor's guard was made for (docs/executor.md, "Timing drift"):
// the PEIS morning with activity durations drawn with sigma 0.3, seed 14, sensor noise 2. The
// human's sleep runs long; without the guard the first policy sent the robot into the bedroom at
// minute 38 while she still slept, and the run shared 30 minutes with her while saying
// `success`. With it the robot holds, replans around her, and shares nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_cohabit.h"

namespace cohabit::scenarios {
namespace {

using app::testing::fresh_dir;
using app::testing::run_cohabit;
using app::testing::slurp;

TEST(TimingDrift, Seed14SharesNothingAndSaysSo) {
  const std::string out = fresh_dir("scenarios", "seed14");
  const auto r = run_cohabit("run scenarios/peis-home/morning.yaml --sigma 0.3 --seed 14 --noise 2 --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["shared_room_minutes"].get<double>(), 0.0);
  EXPECT_EQ(summary["constraint_violation_seconds"], 0);
  EXPECT_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_EQ(summary["verdict"], "goals achieved, nothing shared with the human");
  EXPECT_NE(r.output.find("goals achieved, nothing shared with the human"), std::string::npos) << r.output;
  // The guard acted: the human was found where the plan did not expect her, and it replanned.
  const std::string log = slurp(out + "/events.jsonl");
  EXPECT_NE(log.find("\"kind\":\"human-elsewhere\""), std::string::npos);
}

TEST(TimingDrift, WithoutTheGuardTheFirstPolicySharesTheBedroomAndTheVerdictSaysIt) {
  const std::string out = fresh_dir("scenarios", "seed14-no-monitor");
  const auto r = run_cohabit("run scenarios/peis-home/morning.yaml --sigma 0.3 --seed 14 --noise 2 --no-frames "
                             "--controller no-monitor --out " + out);
  ASSERT_NE(r.code, 2) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_GT(summary["shared_room_minutes"].get<double>(), 1.0);
  const std::string verdict = summary["verdict"];
  EXPECT_NE(verdict.find("minutes shared with the human"), std::string::npos) << verdict;
  EXPECT_EQ(verdict.find("success"), std::string::npos) << verdict;
}

}  // namespace
}  // namespace cohabit::scenarios

namespace cohabit::scenarios {
namespace {

// A robot that finds itself in the human's room leaves by the first safe move when no plan gets
// it out. It was found with seed 4655114410080590192 (noise 2), where one false alarm of the
// kitchen's PIR sent the robot into the living room and it waited there with her for 36 minutes
// (46.2 shared); since the live place needs two onsets or a held sensor (recognition_run.cpp),
// that false alarm moves nobody and the run shares nothing. This seed still escapes: three
// bedroom PIR onsets within 100 s, while she rests on the couch and the robot waits in the
// bedroom, make the robot believe her there; no plan gets it out, and it leaves (into the living
// room, where she really is: the run shares 10.3 minutes, which the escape cannot know).
TEST(TimingDrift, ARobotInTheHumansRoomLeavesWhenNoPlanGetsItOut) {
  const std::string out = app::testing::fresh_dir("scenarios", "escape");
  const auto r = app::testing::run_cohabit(
      "run scenarios/peis-home/test-run.yaml --noise 2 --seed 13689268320360927361 --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(app::testing::slurp(out + "/summary.json"));
  EXPECT_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_NE(app::testing::slurp(out + "/events.jsonl").find("\"controller-escape\""), std::string::npos);
}

TEST(TimingDrift, OneFalseAlarmSendsTheRobotNowhere) {
  // The seed the escape was found with: one kitchen false alarm no longer moves the live place.
  const std::string out = app::testing::fresh_dir("scenarios", "one-false-alarm");
  const auto r = app::testing::run_cohabit(
      "run scenarios/peis-home/test-run.yaml --noise 2 --seed 4655114410080590192 --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(app::testing::slurp(out + "/summary.json"));
  EXPECT_EQ(summary["success_degree"].get<double>(), 1.0);
  EXPECT_LT(summary["shared_room_minutes"].get<double>(), 1.0) << r.output;
}

}  // namespace
}  // namespace cohabit::scenarios
