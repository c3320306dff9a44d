// The executor on a policy with uncertain robot durations (docs/planner.md D3): every robot
// action lasts, in the simulated world, a point drawn from its distribution on the run's
// "robot-durations" stream, and the controller follows the edge that ends when the action did.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app/loader/scenario_loader.h"
#include "executor/episode.h"
#include "executor/episode_report.h"

namespace cohabit::executor {
namespace {

const Scenario& robot_uncertain() {
  static const Scenario s = [] {
    planner::Diagnostics diags;
    auto bundle = app::load_scenario_bundle(
        std::string(COHABIT_SOURCE_DIR) + "/scenarios/three-rooms/afternoon-robot-uncertain.yaml", diags);
    EXPECT_TRUE(bundle.has_value()) << diags.format();
    if (!bundle) return Scenario{};
    return Scenario{bundle->scenario.name, *bundle->problem, bundle->plan, bundle->scenario.def,
                    bundle->scenario.until_minutes, bundle->scenario.clock_minutes};
  }();
  return s;
}

EpisodeOptions seeded(std::uint64_t seed) {
  EpisodeOptions o;
  o.controller = ControllerKind::human_aware;
  o.seed = seed;
  return o;
}

TEST(RobotDurations, EachActionLastsADrawnPointAndTheMatchingBranchIsTaken) {
  std::set<long long> clean_lengths;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Episode e(robot_uncertain(), seeded(seed));
    ASSERT_TRUE(planner::has_uncertain_robot_durations(e.planned_problem().robot_actions));
    e.start();
    while (!e.finished()) e.step();
    const EpisodeResult r = e.result();
    EXPECT_EQ(r.success_degree, 1.0) << "seed " << seed;
    EXPECT_EQ(r.shared_room_minutes, 0.0) << "seed " << seed;
    // Every node is entered at the minute its belief says: the drawn end is the branch taken,
    // and no command ran over the minutes drawn for it.
    long long clean_at = -1;
    for (const sim::Event& ev : e.sim().log().events()) {
      EXPECT_NE(ev.kind, "controller-late") << "seed " << seed;
      EXPECT_NE(ev.kind, "unexpected-observation") << "seed " << seed;
      if (ev.kind != "policy-node") continue;
      const long long rt = std::stoll(ev.detail("rt"));
      if (r.replans.empty()) {
        EXPECT_EQ(ev.time, rt * 60'000) << "seed " << seed;
      }
      if (clean_at >= 0) {
        clean_lengths.insert(rt - clean_at);
        clean_at = -1;
      }
      if (ev.detail("action") == "robot-clean(r1)") clean_at = rt;
    }
  }
  // The clean's points are 7, 10 and 13 minutes (a 3-point normal around 10, sigma 3): twelve
  // runs see more than one of them, and nothing else.
  EXPECT_GE(clean_lengths.size(), 2u);
  for (const long long m : clean_lengths) EXPECT_TRUE(m == 7 || m == 10 || m == 13) << m;
}

TEST(RobotDurations, TheSameSeedGivesTheSameRun) {
  auto log_of = [](std::uint64_t seed) {
    Episode e(robot_uncertain(), seeded(seed));
    e.start();
    while (!e.finished()) e.step();
    std::string out;
    for (const sim::Event& ev : e.sim().log().events()) out += ev.kind + "@" + std::to_string(ev.time) + ";";
    return out;
  };
  EXPECT_EQ(log_of(4), log_of(4));
  EXPECT_NE(log_of(4), log_of(1));  // seed 4 draws a 10-minute clean, seed 1 a 7-minute one
}

}  // namespace
}  // namespace cohabit::executor
