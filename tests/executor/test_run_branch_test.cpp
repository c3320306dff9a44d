// What makes the test run's RELAX branch work (scenarios/peis-home/test-run.yaml): activities
// the home senses alike share their emission model, so the recognizer cannot tell A1's news from
// A2's film until one ends; and the monitor judges the recognizer against what the policy
// believes after branching (believed_agendas), so a branch on RELAX is followed, not replanned.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "executor/home_recognizer.h"
#include "executor/monitor.h"
#include "executor/recognizer_training.h"
#include "planner/policy.h"
#include "planner/search.h"

namespace cohabit::executor {
namespace {

app::ScenarioBundle load_test_run() {
  planner::Diagnostics diags;
  auto bundle = app::load_scenario_bundle(std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/test-run.yaml", diags);
  EXPECT_TRUE(bundle.has_value()) << diags.format();
  return bundle ? std::move(*bundle) : app::ScenarioBundle{};
}

RecognizerLayout layout_of(const app::ScenarioBundle& b) {
  std::vector<std::string> rooms;
  for (const sim::Room& r : b.plan.rooms) rooms.push_back(r.name);
  return make_layout(*b.problem, b.scenario.def.sensors, rooms, b.scenario.def.recognizer.rules);
}

std::size_t index_of(const RecognizerLayout& layout, const std::string& activity) {
  const auto it = std::find(layout.activities.begin(), layout.activities.end(), activity);
  EXPECT_NE(it, layout.activities.end()) << activity;
  return static_cast<std::size_t>(it - layout.activities.begin());
}

TEST(SensedAlike, ActivitiesAtTheSamePlaceWithTheSameApplianceAreGrouped) {
  const app::ScenarioBundle b = load_test_run();
  ASSERT_TRUE(b.problem);
  const RecognizerLayout layout = layout_of(b);
  std::vector<std::vector<std::string>> named;
  for (const auto& group : sensed_alike(layout, b.scenario.def)) {
    std::vector<std::string> names;
    for (const std::size_t i : group) names.push_back(layout.activities[i]);
    std::sort(names.begin(), names.end());
    named.push_back(names);
  }
  std::sort(named.begin(), named.end());
  // The couch with the TV; the bed; the kitchen table. Cooking (the stove on) stands alone.
  EXPECT_EQ(named, (std::vector<std::vector<std::string>>{{"breakfast", "lunch"}, {"read", "sleep"}, {"relax", "watch-film"}}));
}

TEST(SensedAlike, TrainingTiesTheirEmissionsAndOnlyTheirs) {
  const app::ScenarioBundle b = load_test_run();
  ASSERT_TRUE(b.problem);
  const RecognizerLayout layout = layout_of(b);
  const recognition::BernoulliHmm model = train_activity_hmm(*b.problem, b.plan, b.scenario.def, layout);
  const Eigen::MatrixXd& on = model.emission.on();
  const auto row = [&](const std::string& a) { return on.row(static_cast<Eigen::Index>(index_of(layout, a))); };
  EXPECT_EQ(row("relax"), row("watch-film"));
  EXPECT_EQ(row("sleep"), row("read"));
  EXPECT_NE(row("relax"), row("cook"));
  EXPECT_NE(row("breakfast"), row("cook"));
}

/// Figure 8's two agendas alone, as the monitor plans once the recognizer has narrowed them.
std::unique_ptr<planner::Problem> a1_and_a2(const planner::Problem& six) {
  auto p = std::make_unique<planner::Problem>(six);
  std::erase_if(p->agendas, [](const planner::Agenda& a) { return a.name != "A1" && a.name != "A2"; });
  for (planner::Agenda& a : p->agendas) a.probability = 0.5;
  return p;
}

TEST(BelievedAgendas, ABranchOnRelaxLeavesTheAgendaItImplies) {
  const app::ScenarioBundle b = load_test_run();
  ASSERT_TRUE(b.problem);
  const auto problem = a1_and_a2(*b.problem);
  planner::Search search(*problem, planner::SearchOptions{});
  search.solve();
  const planner::Policy policy = planner::extract_policy(search);
  const std::size_t a1 = 0;  // library order: A1, A2, A3, ...
  const std::size_t a2 = 1;
  const std::vector<double> root = believed_agendas(search, policy, 0, *b.problem);
  EXPECT_NEAR(root[a1], 0.5, 1e-9);
  EXPECT_NEAR(root[a2], 0.5, 1e-9);
  EXPECT_NEAR(root[2], 0.0, 1e-12);

  // The branch on the end of RELAX: seen complete, only A1 is left; not seen, only A2. Until
  // then (the two agendas alike but in when RELAX ends) the belief stays half and half.
  bool found = false;
  for (const planner::PolicyNode& n : policy.nodes) {
    if (n.edges.size() != 2) continue;
    for (const planner::PolicyEdge& e : n.edges) {
      const std::vector<double> after = believed_agendas(search, policy, e.target, *b.problem);
      const bool relax = !e.observed.empty() && e.observed.front() == "relax";
      if (relax) found = true;
      EXPECT_NEAR(after[relax ? a1 : a2], 1.0, 1e-9) << "edge to node " << e.target;
      EXPECT_NEAR(after[relax ? a2 : a1], 0.0, 1e-9) << "edge to node " << e.target;
    }
  }
  EXPECT_TRUE(found) << planner::format_plan(policy, search.space());
  EXPECT_EQ(believed_agendas(search, policy, -1, *b.problem), std::vector<double>(b.problem->agendas.size(), 0.0));
}

}  // namespace
}  // namespace cohabit::executor
