// The sweep's statistics and rows (experiments/sweep_report.h, experiments/sweep.h): the Student-t
// interval against values computed by hand, the grid's seeds (the controller plays no part),
// shards that partition the grid, and results.csv lines that read back as written.
#include <gtest/gtest.h>

#include <set>

#include "experiments/sweep.h"
#include "experiments/sweep_report.h"

namespace cohabit::experiments {
namespace {

TEST(SweepStats, StudentTIntervalMatchesTheTable) {
  // 1..10: mean 5.5, s = 3.0276504, t(0.975, 9) = 2.2621572 (tables): half-width 2.1658506.
  const Interval i = summarize({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_EQ(i.n, 10u);
  EXPECT_DOUBLE_EQ(i.mean, 5.5);
  EXPECT_NEAR(i.high - i.mean, 2.1658506, 1e-6);
  EXPECT_NEAR(i.mean - i.low, 2.1658506, 1e-6);
  // Two values: t(0.975, 1) = 12.706205, s = |a - b| / sqrt(2).
  const Interval two = summarize({0, 1});
  EXPECT_NEAR(two.high - two.mean, 12.706205 * (1 / std::sqrt(2.0)) / std::sqrt(2.0), 1e-5);
  const Interval one = summarize({3});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.low, 3);
  EXPECT_EQ(one.high, 3);
  EXPECT_EQ(summarize({}).n, 0u);
}

SweepSpec spec() {
  SweepSpec s;
  s.scenario_path = "scenarios/x.yaml";
  s.noise = {0, 0.5, 2};
  s.sigma = {0, 0.2};
  s.agendas = {"A1", "A2"};
  s.runs = 4;
  s.seed = 9;
  return s;
}

TEST(SweepGrid, SeedsComeFromTheCellAndShardsPartitionIt) {
  const SweepSpec s = spec();
  const std::vector<SweepCell> all = cells(s);
  ASSERT_EQ(all.size(), 3u * 2u * 2u * 4u);
  std::set<std::uint64_t> seeds;
  for (const SweepCell& c : all) {
    EXPECT_EQ(c.seed, cell_seed(9, c.noise, c.agenda, c.sigma, c.run));
    seeds.insert(c.seed);
  }
  EXPECT_EQ(seeds.size(), all.size());  // no two cells share a human
  EXPECT_NE(cell_seed(9, 0, "A1", 0, 1), cell_seed(10, 0, "A1", 0, 1));
  std::multiset<std::uint64_t> in_shards;
  for (int i = 1; i <= 5; ++i) {
    SweepSpec part = s;
    part.shard = i;
    part.shards = 5;
    for (const SweepCell& c : shard_cells(part)) in_shards.insert(c.seed);
  }
  EXPECT_EQ(in_shards, std::multiset<std::uint64_t>(seeds.begin(), seeds.end()));
  // The options of a cell: every controller faces the same seed, noise, agenda and spread.
  const executor::EpisodeOptions a = episode_options(all[5], executor::ControllerKind::reactive);
  const executor::EpisodeOptions b = episode_options(all[5], executor::ControllerKind::oracle);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.noise, b.noise);
  EXPECT_EQ(a.true_agenda, b.true_agenda);
  EXPECT_EQ(a.sigma, b.sigma);
}

TEST(SweepRows, ALineReadsBackAsWritten) {
  SweepRow r;
  r.cell = {0.2, 0.5, "A \"quoted\", agenda", 3, 18446744073709551615ull};
  r.controller = "human-aware";
  r.outcome = "success";
  r.success_degree = 0.8;
  r.goals_achieved = 4;
  r.goals = 5;
  r.shared_minutes = 1.0 / 3.0;
  r.violation_seconds = 20;
  r.contacts = 1;
  r.replans = 7;
  r.planning_seconds = 0.125;
  r.replan_seconds = 2.5;
  r.cpu_seconds = 3.0625;
  r.activity_accuracy = 0.9;
  r.robot_cost = 21.5;
  r.command = "cohabit run 'my home.yaml' --seed 1";
  const std::string line = format_row(r);
  ASSERT_EQ(line.back(), '\n');
  const auto back = parse_row(line.substr(0, line.size() - 1));
  ASSERT_TRUE(back.has_value()) << line;
  EXPECT_EQ(format_row(*back), line);
  EXPECT_EQ(back->cell.agenda, r.cell.agenda);
  EXPECT_FALSE(back->agenda_delay.has_value());
  EXPECT_DOUBLE_EQ(back->shared_minutes, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(back->replan_seconds, 2.5);
  EXPECT_DOUBLE_EQ(back->cpu_seconds, 3.0625);
  EXPECT_FALSE(parse_row("0,0,A1,1").has_value());
  EXPECT_FALSE(parse_row(line.substr(0, line.size() / 2)).has_value());
}

TEST(SweepSpecJson, RoundTripsAndNamesTheFirstDifference) {
  const SweepSpec s = spec();
  std::string error;
  const auto back = parse_spec_json(spec_json(s), error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(spec_difference(s, *back, true), "");
  SweepSpec other = s;
  other.noise = {0, 1};
  EXPECT_EQ(spec_difference(other, s, true), "noise: 0,1 here, 0,0.5,2 in the folder");
  other = s;
  other.shard = 2;
  other.shards = 3;
  EXPECT_EQ(spec_difference(other, s, false), "shards: 3 here, 1 in the folder");
  EXPECT_FALSE(parse_spec_json("{\"noise\": 1}", error).has_value());
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(check_spec(other), "");
  other.shard = 4;
  EXPECT_NE(check_spec(other), "");
}

}  // namespace
}  // namespace cohabit::experiments
