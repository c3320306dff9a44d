// Several robots after a failed command (executor/joint_controller.h, "A failed command";
// docs/executor.md): a plan from where the robots stand, a guarded drive tried afresh a minute
// later, and, with no plan, the robots keeping away from her to the horizon. On the two test
// scenarios tests/data/executor/two-robots-blocked-run.yaml (the door d12 blocked from minute 25
// for 20 minutes) and two-robots-stalled-run.yaml (v1's wheels stalled in r2 at minute 28 for 10
// minutes, as she comes to watch tv there). Before, every one of these runs ended `command-failed`
// at the first failure, where the robots stood.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "executor/episode.h"
#include "executor/episode_report.h"
#include "tests/executor/scenario_file.h"

namespace cohabit::executor {
namespace {

Scenario load(const std::string& path) { return load_scenario_file(path); }

const Scenario& blocked() {
  static const Scenario s = load("tests/data/executor/two-robots-blocked-run.yaml");
  return s;
}

const Scenario& stalled() {
  static const Scenario s = load("tests/data/executor/two-robots-stalled-run.yaml");
  return s;
}

struct Lived {
  EpisodeResult result;
  std::vector<sim::Event> events;
};

/// A sweep row (`cohabit sweep SCENARIO --agendas A --noise N --sigma S --controllers C`).
Lived run(const Scenario& scenario, const std::string& agenda, ControllerKind kind, double sigma = 0, double noise = 0,
          std::uint64_t seed = 0) {
  EpisodeOptions o;
  o.controller = kind;
  o.true_agenda = agenda;
  o.sigma = sigma;
  o.noise = noise;
  if (seed != 0) o.seed = seed;
  Episode e(scenario, o);
  e.start();
  while (!e.finished()) e.step();
  return {e.result(), e.sim().log().events()};
}

std::vector<const sim::Event*> all_of(const Lived& r, const std::string& kind) {
  std::vector<const sim::Event*> out;
  for (const sim::Event& e : r.events)
    if (e.kind == kind) out.push_back(&e);
  return out;
}

TEST(JointFailedCommand, AFailedDriveIsReplannedFromWhereTheRobotStands) {
  // A2: v1 has cleaned r1 and cannot drive back through the blocked door (no route). The
  // monitor plans from there, v1 idle in r1: it waits, and docks once the door is open.
  const Lived r = run(blocked(), "A2", ControllerKind::human_aware);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_DOUBLE_EQ(r.result.success_degree, 1.0);
  EXPECT_EQ(r.result.constraint_violation_seconds, 0);
  const auto failed = all_of(r, "controller-command-failed");
  ASSERT_FALSE(failed.empty());
  EXPECT_EQ(failed[0]->detail("robot"), "v1");
  EXPECT_EQ(failed[0]->detail("why"), "no route");
  bool replanned = false;
  for (const sim::Event& e : r.events)
    replanned = replanned || (e.kind == "replan" && e.time == failed[0]->time && e.detail("reason") == "command-failed");
  EXPECT_TRUE(replanned) << "the monitor is asked at the failure";
  EXPECT_FALSE(r.result.retreat.has_value());
}

TEST(JointFailedCommand, AGuardedDriveNoPlanRescuesIsTriedAfreshThenGivenUp) {
  // A2, sigma 0.4, noise 2 (sweep row): the plans from r1 all send v1 through the blocked door.
  // With no plan, the drive is tried afresh a minute later, five times, before the plan is given
  // up; she is in none of the robots' rooms, so none retreats and the run ends command-failed.
  const Lived r = run(blocked(), "A2", ControllerKind::human_aware, 0.4, 2, 10744402153056668191ULL);
  EXPECT_EQ(r.result.outcome, RunOutcome::command_failed);
  const auto waits = all_of(r, "controller-stuck-wait");
  ASSERT_GE(waits.size(), 5u);
  const auto given_up = all_of(r, "controller-plan-given-up");
  ASSERT_EQ(given_up.size(), 1u);
  EXPECT_GT(given_up[0]->time, waits.back()->time);
  EXPECT_EQ(given_up[0]->time - waits.back()->time, 60'000) << "the last wait, then its drive failing";
  EXPECT_NE(given_up[0]->detail("reason").find("robot-move(v1,r1) failed (no route)"), std::string::npos);
  for (std::size_t i = 0; i + 1 < waits.size(); ++i) {
    if (waits[i]->detail("attempt") == "1" && waits[i + 1]->detail("attempt") == "2") {
      EXPECT_EQ(waits[i + 1]->time - waits[i]->time, 60'000);
    }
  }
  EXPECT_FALSE(r.result.retreat.has_value());
  ASSERT_EQ(all_of(r, "controller-end").size(), 1u);
  EXPECT_GE(all_of(r, "controller-end")[0]->time, 55 * 60'000) << "kept watch to the horizon, not ended at the failure";
}

TEST(JointFailedCommand, WithNoPlanTheRobotsKeepAwayFromHerToTheHorizon) {
  // The oracle (no replanner), sigma 0.1 (sweep row): v1's drive to the dock fails as its wheels
  // stall in r2, and she comes in to watch tv. Before, the run ended command-failed there and v1
  // stood beside her for 1226 s (degree 0.8). Now the plan is given up and the robots keep away:
  // v1 tries for the dock every 10 s and gets there as its wheels turn again.
  const Lived r = run(stalled(), "A1", ControllerKind::oracle, 0.1, 0, 16493262956529017531ULL);
  EXPECT_EQ(r.result.outcome, RunOutcome::retreated);
  EXPECT_DOUBLE_EQ(r.result.success_degree, 1.0);
  EXPECT_LT(r.result.constraint_violation_seconds, 200);
  ASSERT_TRUE(r.result.retreat.has_value());
  EXPECT_EQ(r.result.retreat->robot, "v1");
  EXPECT_EQ(r.result.retreat->from, "r2");
  EXPECT_EQ(r.result.retreat->to, "dock");
  EXPECT_TRUE(r.result.retreat->reached);
  EXPECT_NE(r.result.retreat->reason.find("robot-move(v1,dock) failed (wheels stalled)"), std::string::npos);
  EXPECT_NE(r.result.retreat->reason.find("no replanner"), std::string::npos);
  EXPECT_NE(r.result.retreat->reason.find("believed in the r2"), std::string::npos);
  EXPECT_EQ(verdict(r.result).rfind("retreated (v1) from the r2 to the dock (", 0), 0u) << verdict(r.result);
  const std::string summary = summary_json(r.result);
  EXPECT_NE(summary.find("\"robot\": \"v1\""), std::string::npos) << summary;
  // Given up once, the retreat logged once; nothing of the plan runs after it.
  ASSERT_EQ(all_of(r, "controller-plan-given-up").size(), 1u);
  ASSERT_EQ(all_of(r, "controller-retreat").size(), 1u);
  EXPECT_TRUE(all_of(r, "controller-keep-away").empty()) << "a drive failing again is not logged every 10 s";
  const sim::SimTime given_up = all_of(r, "controller-plan-given-up")[0]->time;
  for (const sim::Event& e : r.events) {
    if (e.time > given_up) {
      EXPECT_NE(e.kind, "policy-node");
    }
  }
}

TEST(JointFailedCommand, TheMonitorRescuesTheStalledRobotToo) {
  // The same stall under human-aware with the HMM (the scenario's seed): each failure asks for a
  // plan from r2, and the robot docks once its wheels turn; before, command-failed at minute 30.
  const Lived r = run(stalled(), "A1", ControllerKind::human_aware);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_DOUBLE_EQ(r.result.success_degree, 1.0);
  EXPECT_GE(all_of(r, "controller-command-failed").size(), 2u);
  EXPECT_TRUE(all_of(r, "controller-plan-given-up").empty());
}

TEST(JointFailedCommand, UnguardedRunsStillEndWhereTheCommandFailed) {
  // no-monitor: no guard and no replanner, the run ends at the failure, as planned.
  const Lived r = run(blocked(), "A2", ControllerKind::no_monitor);
  EXPECT_EQ(r.result.outcome, RunOutcome::command_failed);
  const auto failed = all_of(r, "controller-command-failed");
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_TRUE(all_of(r, "controller-stuck-wait").empty());
  EXPECT_TRUE(all_of(r, "controller-plan-given-up").empty());
  ASSERT_EQ(all_of(r, "controller-end").size(), 1u);
  EXPECT_EQ(all_of(r, "controller-end")[0]->time, failed[0]->time);
}

}  // namespace
}  // namespace cohabit::executor
