// One episode as a library call, and the six controllers on the three-room afternoon.
//
// The afternoon (scenarios/three-rooms/afternoon.yaml): r1 - r2 - r3 in a row, the dock in r2,
// r1 dirty; the human (agenda A1) has tea in r3 for 10 minutes, walks to r2 (minute 11), reads
// there 20 minutes, walks back to r3 (minute 32) and naps 10 minutes. The planner's constraints:
// never in the same room, and the dock (in r2) only while the human is not in r2. Hand-checked:
//   - a planner's robot moves to r1 (cost 1), cleans it (2) and moves back to the dock (1):
//     cost 4; the human-aware policy waits in r1 until the human is seen back in r3.
//   - the human-unaware plan docks at minute 14 and stays while she reads in r2 until minute 32:
//     about 17-18 minutes shared, goals met all the same.
//   - the conformant policy cannot see her leave r2, so it waits for the latest she might
//     (A3's longer read): it ends later than the human-aware one, still sharing nothing.
//   - the reactive vacuum goes to r1 at once (r1's sensor is quiet), cleans it, docks, and
//     leaves the dock's room for a quiet one while r2's motion sensor reports the human.
#include "executor/episode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "executor/episode_report.h"

namespace cohabit::executor {
namespace {

Scenario load(const std::string& relative) {
  planner::Diagnostics diags;
  auto bundle = app::load_scenario_bundle(std::string(COHABIT_SOURCE_DIR) + "/" + relative, diags);
  EXPECT_TRUE(bundle.has_value()) << diags.format();
  if (!bundle) return {};
  return {bundle->scenario.name, *bundle->problem, bundle->plan, bundle->scenario.def, bundle->scenario.until_minutes,
          bundle->scenario.clock_minutes};
}

const Scenario& afternoon() {
  static const Scenario s = load("scenarios/three-rooms/afternoon.yaml");
  return s;
}

EpisodeOptions with(ControllerKind kind) {
  EpisodeOptions o;
  o.controller = kind;
  return o;
}

EpisodeResult run(ControllerKind kind, EpisodeOptions options = {}) {
  options.controller = kind;
  return run_episode(afternoon(), options);
}

/// summary.json without its wall-clock fields.
std::string timeless(const EpisodeResult& r) {
  EpisodeResult copy = r;
  copy.planning_seconds = 0;
  for (ReplanRecord& rec : copy.replans) rec.seconds = 0;
  return summary_json(copy);
}

/// The commands the log says the robot started, in order, waits left out.
std::vector<std::string> commands(Episode& e) {
  std::vector<std::string> out;
  for (const sim::Event& ev : e.sim().log().events())
    if (ev.kind == "robot-command-start" && ev.detail("command") != "wait")
      out.push_back(ev.detail("command") + " " + ev.detail("arg"));
  return out;
}

TEST(Episode, HumanAwareCleansWithoutSharingARoom) {
  const EpisodeResult r = run(ControllerKind::human_aware);
  EXPECT_EQ(r.outcome, RunOutcome::success);
  EXPECT_EQ(r.success_degree, 1.0);
  EXPECT_EQ(r.planned_value, 1.0);
  EXPECT_EQ(r.robot_cost, 4.0);
  EXPECT_EQ(r.shared_room_minutes, 0.0);
  EXPECT_EQ(r.constraint_violation_seconds, 0);
  EXPECT_EQ(r.planning_status, planner::SearchStatus::Optimal);
  EXPECT_EQ(r.controller, ControllerKind::human_aware);
  EXPECT_EQ(r.true_agenda, "A1");
}

// With the robot declared (type robot, robot-in(robot)) the problem is the one-robot model, and
// its runs must be the implicit robot's. The one-robot controller's guards used to judge a move
// by the 0-ary robot-in only, so with a declared robot no move ever looked unsafe: on the
// afternoon sweep (160 runs) 17 runs differed, up to 1 868 s in her room against 0.
TEST(Episode, OneDeclaredRobotRunsAsTheImplicitOne) {
  static const Scenario declared = load("tests/data/executor/afternoon-declared-robot.yaml");
  struct Case {
    ControllerKind controller;
    std::uint64_t seed;
    double noise;
    double sigma;
  };
  for (const Case& c : {Case{ControllerKind::human_aware, 15887075902813844228ULL, 0.0, 0.2},
                        Case{ControllerKind::human_aware, 11818421563954709215ULL, 0.0, 0.4},
                        Case{ControllerKind::oracle, 18420076662479282004ULL, 1.0, 0.2}}) {
    EpisodeOptions o;
    o.controller = c.controller;
    o.seed = c.seed;
    o.noise = c.noise;
    o.sigma = c.sigma;
    o.true_agenda = "A1";
    const EpisodeResult a = run_episode(afternoon(), o);
    const EpisodeResult b = run_episode(declared, o);
    EXPECT_EQ(b.outcome, a.outcome) << c.seed;
    EXPECT_EQ(b.constraint_violation_seconds, a.constraint_violation_seconds) << c.seed;
    EXPECT_DOUBLE_EQ(b.success_degree, a.success_degree) << c.seed;
    EXPECT_DOUBLE_EQ(b.robot_cost, a.robot_cost) << c.seed;
    EXPECT_EQ(b.replans.size(), a.replans.size()) << c.seed;
  }
}

TEST(Episode, NoMonitorFollowsTheFirstPolicyOnly) {
  EpisodeOptions options;
  options.recognizer = RecognizerConfig::Kind::hmm;
  const EpisodeResult r = run(ControllerKind::no_monitor, options);
  EXPECT_FALSE(r.monitor);
  EXPECT_EQ(r.replan_count, 0u);
  EXPECT_TRUE(r.replans.empty());
  const EpisodeResult monitored = run(ControllerKind::human_aware, options);
  EXPECT_TRUE(monitored.monitor);
}

TEST(Episode, ConformantNeverBranchesAndWaitsLonger) {
  Episode e(afternoon(), with(ControllerKind::conformant));
  for (const planner::PolicyNode& n : e.policy().nodes) EXPECT_LE(n.edges.size(), 1u);
  e.start();
  while (!e.finished()) e.step();
  const EpisodeResult r = e.result();
  const EpisodeResult aware = run(ControllerKind::human_aware);
  EXPECT_EQ(r.success_degree, 1.0);
  EXPECT_EQ(r.constraint_violation_seconds, 0);
  EXPECT_EQ(r.robot_cost, 4.0);
  // The human-aware policy branches where the conformant one must wait for the worst case.
  std::size_t branching = 0;
  Episode a(afternoon(), with(ControllerKind::human_aware));
  for (const planner::PolicyNode& n : a.policy().nodes) branching += n.edges.size() > 1;
  EXPECT_GT(branching, 0u);
  EXPECT_GT(r.simulated_minutes, aware.simulated_minutes);
}

TEST(Episode, HumanUnawareDocksInTheHumansRoom) {
  Episode e(afternoon(), with(ControllerKind::human_unaware));
  EXPECT_TRUE(e.planned_problem().constraints.empty());
  e.start();
  while (!e.finished()) e.step();
  const EpisodeResult r = e.result();
  EXPECT_EQ(commands(e), (std::vector<std::string>{"go-to r1", "clean r1", "go-to dock"}));
  EXPECT_EQ(r.success_degree, 1.0);  // the goals are met ...
  EXPECT_EQ(r.robot_cost, 4.0);
  EXPECT_GT(r.shared_room_minutes, 16.0);  // ... on the dock in r2 from minute 14 while she reads to 32
  EXPECT_LT(r.shared_room_minutes, 19.0);
  EXPECT_GT(r.constraint_violation_seconds, 16 * 60);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.front().human_room, "r2");
}

TEST(Episode, ReactiveCleansInOrderAndLeavesTheHumansRoom) {
  Episode e(afternoon(), with(ControllerKind::reactive));
  e.start();
  while (!e.finished()) e.step();
  const EpisodeResult r = e.result();
  const std::vector<std::string> cmds = commands(e);
  ASSERT_GE(cmds.size(), 3u);
  EXPECT_EQ(cmds[0], "go-to r1");
  EXPECT_EQ(cmds[1], "clean r1");
  EXPECT_EQ(r.outcome, RunOutcome::success);
  EXPECT_FALSE(r.planning_status.has_value());
  EXPECT_EQ(r.success_degree, 1.0);
  EXPECT_EQ(r.robot_cost, 4.0);  // into r1, the clean, back to the dock
  EXPECT_EQ(r.shared_room_minutes, 0.0);
  EXPECT_EQ(e.policy_controller(), nullptr);
}

// With the oracle recognizer there is no monitor: an observation the policy has no edge for
// leaves the robot nothing to follow. On this seed (A1, durations N(d, (0.4 d)^2)) she walks into
// r2 at 14.6 minutes, earlier than any agenda has her, while the robot waits at the dock there.
// Ending where it stood left it docked beside her until she went back to r3 at 41 minutes (1603 s
// of violation). Guarded, it keeps away from her instead: it leaves for r1 at the first look and
// drives back to the dock, the plan's last place, once she has gone, so every goal still holds.
TEST(Episode, StrandedByAnUnexpectedObservationTheRobotKeepsAwayFromHer) {
  EpisodeOptions options;
  options.recognizer = RecognizerConfig::Kind::oracle;
  options.sigma = 0.4;
  options.seed = 7218128897164089489ULL;
  options.true_agenda = "A1";
  Episode e(afternoon(), options);
  e.start();
  while (!e.finished()) e.step();
  const EpisodeResult r = e.result();
  EXPECT_EQ(r.outcome, RunOutcome::unexpected_observation);  // the plan did end there
  EXPECT_FALSE(r.monitor);
  sim::SimTime stranded = -1;
  sim::SimTime left = -1;
  sim::SimTime back = -1;
  std::string back_to;
  for (const sim::Event& ev : e.sim().log().events()) {
    if (ev.kind == "controller-keep-away-start" && stranded < 0) {
      stranded = ev.time;
      EXPECT_EQ(ev.detail("place"), "dock");
    }
    if (ev.kind == "controller-keep-away" && left < 0) left = ev.time;
    if (ev.kind == "controller-keep-away-back" && back < 0) back = ev.time;
    if (back >= 0 && back_to.empty() && ev.kind == "robot-command-start") back_to = ev.detail("arg");
  }
  ASSERT_GE(stranded, 0) << "no keep-away after the unexpected observation";
  ASSERT_GE(left, 0) << "the stranded robot never left her room";
  EXPECT_LE(left - stranded, 10'000);  // at the first look, not at the horizon
  ASSERT_GT(back, left) << "it never went back once she had gone";
  EXPECT_EQ(back_to, "dock");
  EXPECT_LT(r.constraint_violation_seconds, 200);
  EXPECT_EQ(r.success_degree, 1.0);
  // The story tells it: stranded, away, back.
  const std::vector<std::string> lines = story(r, e.sim().log());
  std::string told;
  for (const std::string& l : lines) told += l + "\n";
  EXPECT_NE(told.find("0:16 stranded (no edge for what it saw, no replanner): keeps away from her until the horizon, "
                      "back to dock once she has gone\n0:16 keep away: robot-move(r1) (she is in r2)"),
            std::string::npos)
      << told;
  EXPECT_NE(told.find("0:41 back: robot-move(dock) (she is in r3)"), std::string::npos) << told;
}

TEST(Episode, OracleIsToldTheTrueAgendaAndDurations) {
  EpisodeOptions options;
  options.sigma = 0.3;
  options.seed = 4;
  Episode e(afternoon(), options);
  EpisodeOptions told = options;
  told.controller = ControllerKind::oracle;
  Episode oracle(afternoon(), told);
  const planner::Problem& p = oracle.planned_problem();
  ASSERT_EQ(p.agendas.size(), 1u);
  EXPECT_EQ(p.agendas.front().name, "A1");
  EXPECT_EQ(p.agendas.front().probability, 1.0);
  // Each step lasts what the simulated human will really take, to the minute.
  const std::vector<sim::SimTime>& truth = oracle.sim().human().true_durations();
  ASSERT_EQ(truth.size(), p.agendas.front().actions.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const planner::Action& a = p.human_actions[static_cast<std::size_t>(p.agendas.front().actions[i])];
    EXPECT_NEAR(static_cast<double>(a.duration), static_cast<double>(truth[i]) / 60'000.0, 0.5 + 1e-9) << a.name;
  }
  oracle.start();
  while (!oracle.finished()) oracle.step();
  const EpisodeResult r = oracle.result();
  EXPECT_EQ(r.success_degree, 1.0);
  EXPECT_EQ(r.constraint_violation_seconds, 0);
}

TEST(Episode, TwoThreadsGiveWhatOneAfterTheOtherGives) {
  std::vector<EpisodeOptions> runs;
  for (const ControllerKind k : {ControllerKind::human_aware, ControllerKind::reactive, ControllerKind::oracle}) {
    EpisodeOptions o;
    o.controller = k;
    o.sigma = 0.2;
    o.seed = 11;
    runs.push_back(o);
  }
  std::vector<std::string> sequential;
  for (const EpisodeOptions& o : runs) sequential.push_back(timeless(run_episode(afternoon(), o)));
  std::vector<std::string> parallel(runs.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < runs.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = timeless(run_episode(afternoon(), runs[i])); });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(parallel, sequential);
}

TEST(Episode, SharedFirstPlansAndTrainingGiveWhatEachRunAloneGives) {
  FirstPlanCache plans;
  TrainingCache trainings;
  for (const double noise : {0.0, 1.0})
    for (const std::uint64_t seed : {11u, 12u})
      for (const ControllerKind k : {ControllerKind::human_aware, ControllerKind::reactive}) {
        EpisodeOptions o;
        o.controller = k;
        o.noise = noise;
        o.seed = seed;
        o.sigma = 0.2;
        const std::string alone = timeless(run_episode(afternoon(), o));
        o.plan_cache = &plans;
        o.training_cache = &trainings;
        EXPECT_EQ(timeless(run_episode(afternoon(), o)), alone) << "noise " << noise << " seed " << seed;
      }
}

TEST(Episode, TheRecognizerIsTrainedOnTheScenariosSeedWhateverTheRunsSeed) {
  // Training days come from the scenario's seed: --seed varies the run, not the recognizer.
  Episode a(afternoon(), [] { EpisodeOptions o; o.seed = 11; o.noise = 1.0; return o; }());
  Episode b(afternoon(), [] { EpisodeOptions o; o.seed = 12; o.noise = 1.0; return o; }());
  ASSERT_NE(a.recognition(), nullptr);
  ASSERT_NE(b.recognition(), nullptr);
  const auto& ma = a.recognition()->recognizer();
  const auto& mb = b.recognition()->recognizer();
  EXPECT_EQ(training_key(a.def()), training_key(b.def()));
  EXPECT_TRUE(ma.model().emission.on() == mb.model().emission.on());
}

/// An observer that stops the run after a number of steps.
struct StopAfter : EpisodeObserver {
  int left;
  int seen = 0;
  explicit StopAfter(int n) : left(n) {}
  bool on_step(Episode&) override {
    ++seen;
    return --left > 0;
  }
};

TEST(Episode, AnObserverSeesEveryStepAndMayStopTheRun) {
  StopAfter stop(61);
  const EpisodeResult r = run_episode(afternoon(), {}, &stop);
  EXPECT_EQ(stop.seen, 61);  // after start and after 60 one-second steps
  EXPECT_EQ(r.simulated_minutes, 1.0);
  EXPECT_EQ(r.outcome, RunOutcome::running);
}

TEST(Episode, OptionsOverrideTheScenarioAndBadOnesAreNamed) {
  EpisodeOptions options;
  options.true_agenda = "A2";
  options.noise = 0.5;
  options.seed = 99;
  const EpisodeResult r = run(ControllerKind::human_aware, options);
  EXPECT_EQ(r.true_agenda, "A2");
  EXPECT_EQ(r.noise, 0.5);
  EXPECT_EQ(r.seed, 99u);
  options.true_agenda = "A9";
  try {
    Episode e(afternoon(), options);
    FAIL() << "no error";
  } catch (const EpisodeError& e) {
    EXPECT_EQ(e.where(), EpisodeError::Where::agenda);
    EXPECT_NE(std::string(e.what()).find("A9"), std::string::npos) << e.what();
  }
}

TEST(Episode, NonsenseOptionsAreRefusedBeforeAnythingRuns) {
  for (const double sigma : {-0.1, std::nan(""), 1e300}) {
    EpisodeOptions o;
    o.sigma = sigma;
    EXPECT_THROW(Episode(afternoon(), o), EpisodeError) << sigma;
  }
  for (const double until : {0.0, -5.0, std::nan(""), 1e12}) {
    EpisodeOptions o;
    o.until_minutes = until;
    EXPECT_THROW(Episode(afternoon(), o), EpisodeError) << until;
  }
}

TEST(Episode, ControllerNamesRoundTrip) {
  ASSERT_EQ(all_controllers().size(), 6u);
  for (const ControllerKind k : all_controllers()) EXPECT_EQ(controller_from_string(to_string(k)), k);
  EXPECT_FALSE(controller_from_string("smart").has_value());
}

}  // namespace
}  // namespace cohabit::executor

namespace cohabit::executor {
namespace {

/// The event log's hash of one fixed run, pinned as Box2D's determinism test pins its own: a
/// change to any draw, any event or its order changes it. The run uses normal durations and
/// noisy sensors, so std::log and std::cos (the normal draws) and the physics are on its path:
/// the value holds for this toolchain and libm (Debian 12, GCC 12, x86-64); docs/executor.md,
/// "Determinism".
TEST(Episode, PinnedDeterminismHash) {
  EpisodeOptions options;
  options.seed = 7;
  options.sigma = 0.2;
  options.noise = 1.0;
  Episode e(afternoon(), options);
  e.start();
  while (!e.finished()) e.step();
  const std::uint64_t hash = e.sim().log().hash();
  std::printf("event log: %zu events, hash 0x%016llx\n", e.sim().log().events().size(),
              static_cast<unsigned long long>(hash));
  EXPECT_EQ(hash, 0x8c10860f67863dcaull) << "the log changed: if on purpose (or on another toolchain), pin the new hash";
}

}  // namespace
}  // namespace cohabit::executor

namespace cohabit::executor {
namespace {

TEST(Episode, TheVerdictNamesWhatWasSharedNeverABareSuccess) {
  const EpisodeResult aware = run(ControllerKind::human_aware);
  EXPECT_EQ(verdict(aware), "goals achieved, nothing shared with the human");
  const EpisodeResult unaware = run(ControllerKind::human_unaware);
  const std::string v = verdict(unaware);
  EXPECT_EQ(v.rfind("goals achieved, ", 0), 0u) << v;
  EXPECT_NE(v.find(" minutes shared with the human, constraints violated for "), std::string::npos) << v;
  EpisodeResult partial = aware;
  partial.goals[0].achieved = false;
  partial.success_degree = 0.5;
  partial.outcome = RunOutcome::command_failed;
  EXPECT_EQ(verdict(partial), "command-failed: 1 of 2 goals achieved (degree 0.50), nothing shared with the human");
  // A success short of a goal is partial, in degrees of the best conceivable (issue 15).
  partial.outcome = RunOutcome::success;
  EXPECT_EQ(verdict(partial), "partial (0.5 of 1): 1 of 2 goals achieved (degree 0.50), nothing shared with the human");
  EXPECT_EQ(summary_json(partial).find("planning_why"), std::string::npos);
  partial.planning_why = {"the initial situation violates c in agenda A (x=1 at minute 0)"};
  EXPECT_NE(summary_json(partial).find("\"planning_why\": [\n    \"the initial situation violates c"), std::string::npos)
      << summary_json(partial);
}

TEST(Episode, TheStoryNamesReplansAndBranches) {
  Episode e(afternoon(), with(ControllerKind::human_aware));
  e.start();
  while (!e.finished()) e.step();
  const std::vector<std::string> lines = story(e.result(), e.sim().log());
  // The afternoon's policy branches once, on seeing the human walk to r2 or not.
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find(" branch "), std::string::npos) << lines.front();
  EXPECT_NE(lines.front().find("go(r2) observed complete ([human-in = r2][])"), std::string::npos) << lines.front();
}

}  // namespace
}  // namespace cohabit::executor
