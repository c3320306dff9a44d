// The layered recognizer in a whole simulated morning: trained on labelled simulated days, fed
// only the sensors, scored against the truth, and steering the policy with its completions.
#include "executor/recognition_run.h"

#include "executor/episode.h"
#include "executor/episode_report.h"
#include "executor/monitor.h"
#include "executor/state_mapping.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "planner/evaluator.h"
#include "planner/grounding.h"
#include "planner/policy.h"
#include "planner/search.h"

namespace cohabit::executor {
namespace {

using Morning = app::ScenarioBundle;

Morning load_morning() {
  planner::Diagnostics diags;
  auto bundle = app::load_scenario_bundle(std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning.yaml", diags);
  EXPECT_TRUE(bundle.has_value()) << diags.format();
  return bundle ? std::move(*bundle) : Morning{};
}

struct Outcome {
  RunOutcome outcome = RunOutcome::running;
  RecognitionScore score;
  std::string csv;
  std::size_t replans = 0;
  double degree = 0;  ///< goals achieved in the final world state (weights summed)
  std::size_t retries = 0;  ///< drives retried after being blocked
  std::size_t holds = 0;    ///< guarded moves held: the human was believed where they go
  std::size_t elsewhere = 0;  ///< decisions where the human was believed where the plan did not allow
  double shared_minutes = 0;
  std::optional<Retreat> retreat = std::nullopt;  ///< how the robot left her room, when the run ended so
  std::string verdict = {};
  std::vector<ReplanRecord> replan_records = {};
};

/// The executor's scenario of the loaded morning (the problem copied: episodes read it).
Scenario scenario_of(const Morning& m) {
  return {m.scenario.name, *m.problem, m.plan, m.scenario.def, std::nullopt, std::nullopt};
}

Outcome live(Morning& m, RecognizerConfig::Kind kind, double noise, std::uint64_t seed, const std::string& agenda,
             bool monitor = false, bool normal_durations = false,
             ControllerKind controller = ControllerKind::human_aware) {
  const Scenario scenario = scenario_of(m);
  EpisodeOptions options;
  options.controller = controller;
  if (normal_durations) options.sigma = 0.2;
  options.recognizer = kind;
  options.noise = noise;
  options.seed = seed;
  options.true_agenda = agenda;
  options.monitor = monitor;
  options.until_minutes = static_cast<double>(m.problem->horizon + 60);
  Episode episode(scenario, options);
  episode.start();
  while (!episode.finished()) episode.step();
  const EpisodeResult r = episode.result();
  EXPECT_EQ(r.planning_status, planner::SearchStatus::Optimal);
  Outcome out{r.outcome, *r.recognition, episode.recognition()->csv(), r.replan_count, r.success_degree};
  if (const char* dump = std::getenv("COHABIT_DUMP_LOG")) {
    FILE* f = std::fopen((std::string(dump) + "-" + agenda + "-" + std::to_string(seed) + (monitor ? "-m" : "") + ".jsonl").c_str(), "w");
    std::fputs(episode.sim().log().to_jsonl().c_str(), f);
    for (const ReplanRecord& rec : r.replans) {
      std::fprintf(f, "REPLAN t=%.0f %s value %.2f adopted %d:", rec.minute, std::string(to_string(rec.reason)).c_str(), rec.value, rec.adopted);
      for (const auto& a : rec.agendas) std::fprintf(f, " %s=%.3f", a.name.c_str(), a.probability);
      std::fprintf(f, "\n");
    }
    std::fclose(f);
  }
  for (const sim::Event& e : episode.sim().log().events()) {
    out.retries += e.kind == "controller-retry";
    out.holds += e.kind == "controller-hold";
    out.elsewhere += e.kind == "human-elsewhere";
  }
  out.shared_minutes = r.shared_room_minutes;
  out.retreat = r.retreat;
  out.verdict = verdict(r);
  out.replan_records = r.replans;
  return out;
}

TEST(RecognitionRun, NoiselessMorningIsRecognizedAndTheRecognizerSteersThePolicy) {
  Morning m = load_morning();
  ASSERT_TRUE(m.problem);
  for (const std::string agenda : {"A1", "A2"}) {
    const Outcome o = live(m, RecognizerConfig::Kind::hmm, 0.0, 1, agenda);
    std::printf("%s: outcome %s, activity accuracy %.3f (layer 2 alone %.3f), divergence %.0f, identified %.0f, %zu completions, "
                "trained on %zu days / %zu slices\n",
                agenda.c_str(), std::string(to_string(o.outcome)).c_str(), o.score.activity_accuracy(),
                o.score.hmm_activity_accuracy(), o.score.divergence_minute.value_or(-1), o.score.identified_minute.value_or(-1), o.score.completions,
                o.score.training.days, o.score.training.slices);
    EXPECT_EQ(o.outcome, RunOutcome::success) << agenda;
    EXPECT_GT(o.score.activity_accuracy(), 0.8) << agenda;
    ASSERT_TRUE(o.score.delay_minutes().has_value()) << agenda;
    EXPECT_LT(*o.score.delay_minutes(), 15.0) << agenda;
    EXPECT_GT(o.score.completions, 10u) << agenda;
    EXPECT_EQ(o.csv.rfind("minute,true_activity,recognized_activity", 0), 0u);
    if (const char* dump = std::getenv("COHABIT_DUMP_CSV")) {
      FILE* f = std::fopen((std::string(dump) + "-" + agenda + ".csv").c_str(), "w");
      std::fputs(o.csv.c_str(), f);
      std::fclose(f);
    }
  }
}

TEST(RecognitionRun, NoiseDegradesActivityAccuracyGracefully) {
  Morning m = load_morning();
  ASSERT_TRUE(m.problem);
  double previous = 1.0;
  for (const double noise : {0.0, 0.5, 1.0}) {
    const Outcome o = live(m, RecognizerConfig::Kind::oracle, noise, 3, "A1");
    std::printf("noise %.1f: activity accuracy %.3f (layer 2 %.3f), delay %.1f\n", noise, o.score.activity_accuracy(),
                o.score.hmm_activity_accuracy(),
                o.score.delay_minutes().value_or(-1));
    EXPECT_GT(o.score.activity_accuracy(), 0.5) << noise;
    EXPECT_LE(o.score.activity_accuracy(), previous + 0.05) << noise;
    previous = o.score.activity_accuracy();
    EXPECT_EQ(o.outcome, RunOutcome::success) << "the oracle does not depend on the sensors";
  }
}

TEST(RecognitionRun, TheMonitorRescuesRunsWhoseObservationsThePolicyDidNotForesee) {
  Morning m = load_morning();
  ASSERT_TRUE(m.problem);
  // Activities last N(d, (0.2 d)^2). On these two seeds (found by sweeping seeds 1..30: 16 of 30, see
  // docs/recognition.md) the policy alone meets an observation it has no branch for and stops;
  // with the monitor the robot replans from the recognizer's forecast and achieves every goal.
  for (const std::uint64_t seed : {1u, 8u}) {
    const Outcome plain = live(m, RecognizerConfig::Kind::hmm, 0.2, seed, "A1", false, true);
    const Outcome monitored = live(m, RecognizerConfig::Kind::hmm, 0.2, seed, "A1", true, true);
    std::printf("seed %llu: without monitor %s (degree %.1f), with monitor %s (degree %.1f, %zu replans)\n",
                static_cast<unsigned long long>(seed), std::string(to_string(plain.outcome)).c_str(), plain.degree,
                std::string(to_string(monitored.outcome)).c_str(), monitored.degree, monitored.replans);
    EXPECT_EQ(plain.outcome, RunOutcome::unexpected_observation) << seed;
    EXPECT_EQ(monitored.outcome, RunOutcome::success) << seed;
    EXPECT_DOUBLE_EQ(monitored.degree, 1.0) << seed;
    EXPECT_GE(monitored.replans, 1u) << seed;
    // Each replan planned with the recognizer's forecast of the activity under way: up to three
    // equally likely durations from its start, every one longer than it has lasted (D2).
    std::size_t uncertain = 0;
    for (const ReplanRecord& rec : monitored.replan_records) {
      ASSERT_EQ(rec.under_way.size(), rec.agendas.size());
      for (const auto& [start, points] : rec.under_way) {
        if (points.empty()) continue;
        EXPECT_LE(points.size(), 3u);
        double sum = 0;
        for (const planner::DurationPoint& dp : points) {
          sum += dp.probability;
          EXPECT_GT(start + dp.minutes, static_cast<planner::Time>(rec.minute)) << "ends after now";
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
        uncertain += points.size() > 1;
      }
    }
    EXPECT_GT(uncertain, 0u) << seed << ": the forecast is a distribution, not a point";
  }
}

TEST(RecognitionRun, ABlockedDriveIsRetriedThenTheRobotRetreatsFromTheHumansRoom) {
  Morning m = load_morning();
  ASSERT_TRUE(m.problem);
  // Seed 6: the human oversleeps and stands in the living room the robot is driving into. The
  // first policy alone (no monitor, no guard) drives, is blocked, retries three times, 10 s apart,
  // and with no replanner has no way on, in her room. It used to end there, command-failed; now
  // it retreats to the nearest room that keeps the constraints (the hall first: she comes out
  // into it, so it waits and goes on to the kitchen) and keeps away from her until the horizon.
  const Outcome o = live(m, RecognizerConfig::Kind::hmm, 0.2, 6, "A1", false, true, ControllerKind::no_monitor);
  EXPECT_EQ(o.retries, 3u);
  EXPECT_EQ(o.outcome, RunOutcome::retreated);
  ASSERT_TRUE(o.retreat.has_value());
  EXPECT_EQ(o.retreat->from, "livingroom");
  EXPECT_NE(o.retreat->to, "livingroom");
  EXPECT_TRUE(o.retreat->reached);
  EXPECT_EQ(o.retreat->reason.rfind("robot-move(livingroom) failed (blocked) and the policy has no other way on", 0), 0u)
      << o.retreat->reason;
  EXPECT_EQ(o.verdict.rfind("retreated from the livingroom to the ", 0), 0u) << o.verdict;
  // Ending in her room shared 4.2 minutes with her; the retreat and keeping away share less.
  EXPECT_LT(o.shared_minutes, 4.2);
}

TEST(RecognitionRun, TheGuardHoldsInsteadOfDrivingIntoTheHumansRoom) {
  Morning m = load_morning();
  ASSERT_TRUE(m.problem);
  // The same morning with the human-aware controller: the recognizer places her in the living
  // room, so the robot holds and replans instead of driving in, and never shares a room.
  const Outcome o = live(m, RecognizerConfig::Kind::hmm, 0.2, 6, "A1", true, true);
  EXPECT_EQ(o.retries, 0u);
  EXPECT_EQ(o.outcome, RunOutcome::success);
  EXPECT_DOUBLE_EQ(o.degree, 1.0);
  EXPECT_EQ(o.shared_minutes, 0.0);
  EXPECT_GE(o.holds + o.elsewhere, 1u);
}

}  // namespace
}  // namespace cohabit::executor
