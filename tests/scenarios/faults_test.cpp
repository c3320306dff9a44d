// Scenario tests: one injected fault of each kind (tests/scenarios/faults/*.yaml, the PEIS morning
// with a `faults:` section), lived out by `cohabit run` and checked on what it writes: the fault's
// start and end in the log, the consequence the robot met, the replan that went around it, and
// the outcome and the fault's line in the summary.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::scenarios {
namespace {

using app::testing::fresh_dir;
using app::testing::run_cohabit;
using app::testing::slurp;

/// One fault scenario's run.
struct FaultRun {
  app::testing::CliResult cli;
  nlohmann::json summary;
  std::vector<nlohmann::json> events;

  /// The events of `kind`, in order.
  [[nodiscard]] std::vector<nlohmann::json> of(const std::string& kind) const {
    std::vector<nlohmann::json> out;
    for (const nlohmann::json& e : events)
      if (e["kind"] == kind) out.push_back(e);
    return out;
  }
  /// The first event of `kind` at or after `t` ms (null when none).
  [[nodiscard]] nlohmann::json first(const std::string& kind, long long t = 0) const {
    for (const nlohmann::json& e : events)
      if (e["kind"] == kind && e["t"].get<long long>() >= t) return e;
    return nullptr;
  }
};

FaultRun run_fault(const std::string& name) {
  FaultRun r;
  const std::string out = fresh_dir("scenarios", "fault-" + name);
  r.cli = run_cohabit("run tests/scenarios/faults/" + name + ".yaml --no-frames --out " + out);
  r.summary = nlohmann::json::parse(slurp(out + "/summary.json"), nullptr, false);
  std::istringstream log(slurp(out + "/events.jsonl"));
  for (std::string line; std::getline(log, line);) r.events.push_back(nlohmann::json::parse(line));
  return r;
}

/// The fault's start and end, each logged once, with the kind and the minutes.
void expect_logged(const FaultRun& r, const std::string& kind, long long start_ms, long long end_ms) {
  const auto starts = r.of("fault-start");
  const auto ends = r.of("fault-end");
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_EQ(starts[0]["fault"], kind);
  EXPECT_EQ(starts[0]["t"].get<long long>(), start_ms);
  if (end_ms < 0) {
    EXPECT_TRUE(ends.empty());
    return;
  }
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(ends[0]["fault"], kind);
  EXPECT_EQ(ends[0]["t"].get<long long>(), end_ms);
}

TEST(Faults, ABlockedDoorFailsTheDriveThroughItAndTheMonitorReplansAroundIt) {
  const FaultRun r = run_fault("block-door");
  ASSERT_EQ(r.cli.code, 0) << r.cli.output;
  expect_logged(r, "block-door", 33 * 60'000, 43 * 60'000);
  EXPECT_EQ(r.of("fault-start")[0]["door"], "living-door");
  // The robot's drive from the hall into the living room finds no route while the door is shut,
  // and the monitor plans again from where it is, each time.
  const auto failed = r.first("controller-command-failed", 33 * 60'000);
  ASSERT_FALSE(failed.is_null());
  EXPECT_EQ(failed["why"], "no route");
  EXPECT_EQ(failed["action"], "robot-move(livingroom)");
  const auto replan = r.first("replan", failed["t"].get<long long>());
  ASSERT_FALSE(replan.is_null());
  EXPECT_EQ(replan["reason"], "command-failed");
  EXPECT_EQ(replan["t"], failed["t"]);
  // No drive failed for want of a route once the door was open again; every goal was met.
  for (const auto& e : r.of("controller-command-failed")) EXPECT_LT(e["t"].get<long long>(), 43 * 60'000);
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_EQ(r.summary["success_degree"].get<double>(), 1.0);
  EXPECT_EQ(r.summary["shared_room_minutes"].get<double>(), 0.0);
  ASSERT_EQ(r.summary["faults"].size(), 1u);
  const auto& f = r.summary["faults"][0];
  EXPECT_EQ(f["kind"], "block-door");
  EXPECT_EQ(f["start_minute"].get<double>(), 33.0);
  EXPECT_EQ(f["end_minute"].get<double>(), 43.0);
  EXPECT_GE(f["failed_commands"].get<int>(), 1);
  EXPECT_EQ(f["failed_why"], "no route");
  EXPECT_GE(f["replans"].get<int>(), 1);
  EXPECT_NE(r.cli.output.find("fault: block-door living-door at minute 33 for 10 min: in force 0:33-0:43; "),
            std::string::npos)
      << r.cli.output;
}

TEST(Faults, StalledWheelsStopTheDriveUnderWayAndTheRobotCarriesOnAfterwards) {
  const FaultRun r = run_fault("stall-wheels");
  ASSERT_EQ(r.cli.code, 0) << r.cli.output;
  expect_logged(r, "stall-wheels", 35 * 60'000, 39 * 60'000);
  const auto failed = r.first("controller-command-failed", 35 * 60'000);
  ASSERT_FALSE(failed.is_null());
  EXPECT_EQ(failed["why"], "wheels stalled");
  EXPECT_LT(failed["t"].get<long long>(), 39 * 60'000);
  const auto replan = r.first("replan", failed["t"].get<long long>());
  ASSERT_FALSE(replan.is_null());
  EXPECT_EQ(replan["reason"], "command-failed");
  // No drive moved the robot while its wheels were stalled: every drive under way then failed.
  for (const auto& e : r.of("robot-command-end")) {
    if (e["command"] == "go-to" && e["t"].get<long long>() > 35 * 60'000 && e["t"].get<long long>() < 39 * 60'000) {
      EXPECT_EQ(e["ok"], "false") << e.dump();
    }
  }
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_EQ(r.summary["success_degree"].get<double>(), 1.0);
  EXPECT_EQ(r.summary["faults"][0]["failed_why"], "wheels stalled");
}

TEST(Faults, ADeadSensorReportsNothingAndTheHumanIsFoundOffThePlan) {
  const FaultRun r = run_fault("kill-sensor");
  ASSERT_EQ(r.cli.code, 0) << r.cli.output;
  expect_logged(r, "kill-sensor", 0, 120 * 60'000);
  EXPECT_EQ(r.of("fault-start")[0]["sensor"], "pir-hall");
  // Dead: not one report of the hall's PIR until minute 120, though she crosses the hall at 32,
  // 58 and 90; alive again, it reports her next crossing.
  std::size_t after = 0;
  for (const auto& e : r.of("sensor")) {
    if (e["name"] != "pir-hall") continue;
    EXPECT_GE(e["t"].get<long long>(), 120 * 60'000) << e.dump();
    ++after;
  }
  EXPECT_GE(after, 1u);
  // Unseen in the hall, she is still placed in the living room she came through when the plan
  // has her in the hall or the bathroom: the guard notices and the monitor replans.
  const auto elsewhere = r.first("human-elsewhere");
  ASSERT_FALSE(elsewhere.is_null());
  EXPECT_LT(elsewhere["t"].get<long long>(), 120 * 60'000);
  const auto replan = r.first("replan", elsewhere["t"].get<long long>());
  ASSERT_FALSE(replan.is_null());
  EXPECT_EQ(replan["reason"], "human-elsewhere");
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_EQ(r.summary["shared_room_minutes"].get<double>(), 0.0);
  EXPECT_GE(r.summary["faults"][0]["human_elsewhere"].get<int>(), 1);
}

TEST(Faults, AHumanWhoLingersIsWaitedForAndTheMorningRunsLonger) {
  const FaultRun r = run_fault("human-lingers");
  ASSERT_EQ(r.cli.code, 0) << r.cli.output;
  // She sets out to relax at minute 92 and relaxes 30 minutes longer than the agenda's 100
  // (walking there included): the fault ends when she gets up.
  const auto starts = r.of("fault-start");
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_EQ(starts[0]["activity"], "relax");
  const auto relax = [&] {
    for (const auto& e : r.of("activity-end"))
      if (e["name"] == "relax") return e;
    return nlohmann::json(nullptr);
  }();
  ASSERT_FALSE(relax.is_null());
  const auto ends = r.of("fault-end");
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(ends[0]["t"], relax["t"]);
  const long long relaxed_ms = std::stoll(relax["duration"].get<std::string>());
  EXPECT_GT(relaxed_ms, 125 * 60'000LL);
  EXPECT_EQ(starts[0]["t"].get<long long>(), 92 * 60'000);
  // The policy expected the end of RELAX long before: an unexpected observation, and a replan.
  const auto unexpected = r.first("unexpected-observation", starts[0]["t"].get<long long>());
  ASSERT_FALSE(unexpected.is_null());
  const auto replan = r.first("replan", unexpected["t"].get<long long>());
  ASSERT_FALSE(replan.is_null());
  EXPECT_EQ(replan["reason"], "unexpected-observation");
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_EQ(r.summary["success_degree"].get<double>(), 1.0);
  EXPECT_EQ(r.summary["shared_room_minutes"].get<double>(), 0.0);
  EXPECT_GT(r.summary["simulated_minutes"].get<double>(), 330.0);
}

TEST(Faults, AScenarioWithoutFaultsSaysNothingOfThem) {
  const std::string out = fresh_dir("scenarios", "no-faults");
  const auto cli = run_cohabit("run scenarios/three-rooms/afternoon.yaml --no-frames --out " + out);
  ASSERT_EQ(cli.code, 0) << cli.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_FALSE(summary.contains("faults"));
  EXPECT_FALSE(summary.contains("retreat"));
  EXPECT_EQ(slurp(out + "/events.jsonl").find("\"fault-"), std::string::npos);
  EXPECT_EQ(cli.output.find("fault:"), std::string::npos) << cli.output;
  EXPECT_EQ(cli.output.find(" fault "), std::string::npos) << cli.output;
}

}  // namespace
}  // namespace cohabit::scenarios
