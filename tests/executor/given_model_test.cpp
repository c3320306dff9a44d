// Layer-2 parameters written in a scenario (executor/given_model.h): names checked, each part
// given replacing the learned one, nothing trained when all is given.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "executor/given_model.h"
#include "executor/home_recognizer.h"

namespace cohabit::executor {
namespace {

/// Two activities, two sensors, two rooms, one rule.
RecognizerLayout small_layout() {
  RecognizerLayout layout;
  layout.sensors = {"mat-bed", "pir-kitchen"};
  layout.rooms = {"bedroom", "kitchen"};
  layout.rules = {recognition::Rule{"lying", {{"mat-bed", true}}, "bedroom"}};
  layout.activities = {"sleep", "cook"};
  return layout;
}

GivenActivityModel whole_model() {
  GivenActivityModel g;
  g.initial = {{"sleep", 1.0}};
  g.stay_all = 0.9;
  g.otherwise = 0.1;
  g.emissions = {{"sleep", 0, 0, {{"on:mat-bed", 0.95}, {"action:lying", 0.9}}},
                 {"cook", 0, 0, {{"room:kitchen", 0.8}}}};
  return g;
}

TEST(GivenModel, FeatureNamesFollowTheLayoutsColumns) {
  const RecognizerLayout layout = small_layout();
  EXPECT_EQ(feature_names(layout, {"lying"}),
            (std::vector<std::string>{"on:mat-bed", "on:pir-kitchen", "changed:mat-bed", "changed:pir-kitchen",
                                      "room:bedroom", "room:kitchen", "action:lying"}));
  EXPECT_EQ(feature_names(layout, {"lying"}).size(), layout.features(1));
}

TEST(GivenModel, AWholeModelNeedsNoTrainingAndIsTakenAsWritten) {
  const RecognizerLayout layout = small_layout();
  const GivenActivityModel g = whole_model();
  EXPECT_TRUE(check_given_model(g, layout).empty());
  EXPECT_FALSE(needs_training(g, layout));
  const recognition::BernoulliHmm m = apply_given_model(g, layout, nullptr);
  EXPECT_DOUBLE_EQ(m.hmm.initial(0), 1.0);
  EXPECT_DOUBLE_EQ(m.hmm.initial(1), 0.0);
  EXPECT_DOUBLE_EQ(m.hmm.transition(0, 0), 0.9);
  EXPECT_DOUBLE_EQ(m.hmm.transition(0, 1), 0.1);
  EXPECT_DOUBLE_EQ(m.emission.on()(0, 0), 0.95);  // sleep, on:mat-bed
  EXPECT_DOUBLE_EQ(m.emission.on()(0, 6), 0.9);   // sleep, action:lying
  EXPECT_DOUBLE_EQ(m.emission.on()(0, 1), 0.1);   // sleep, on:pir-kitchen: otherwise
  EXPECT_DOUBLE_EQ(m.emission.on()(1, 5), 0.8);   // cook, room:kitchen
}

TEST(GivenModel, APartGivenReplacesOnlyThatPartOfTheLearnedModel) {
  const RecognizerLayout layout = small_layout();
  GivenActivityModel g;
  g.otherwise = 0.2;
  g.emissions = {{"cook", 0, 0, {{"on:pir-kitchen", 0.7}}}};
  EXPECT_TRUE(needs_training(g, layout));  // no stay, no sleep row
  Eigen::MatrixXd on = Eigen::MatrixXd::Constant(2, 7, 0.3);
  recognition::Hmm chain;
  chain.initial = Eigen::Vector2d(0.6, 0.4);
  chain.transition = (Eigen::Matrix2d() << 0.8, 0.2, 0.5, 0.5).finished();
  const recognition::BernoulliHmm learned{chain, recognition::BernoulliEmission(on)};
  const recognition::BernoulliHmm m = apply_given_model(g, layout, &learned);
  EXPECT_DOUBLE_EQ(m.hmm.initial(0), 0.6);
  EXPECT_DOUBLE_EQ(m.hmm.transition(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(m.emission.on()(0, 1), 0.3);  // sleep: learned
  EXPECT_DOUBLE_EQ(m.emission.on()(1, 1), 0.7);  // cook: given
  EXPECT_DOUBLE_EQ(m.emission.on()(1, 0), 0.2);  // cook, unlisted: otherwise, not learned
  EXPECT_THROW((void)apply_given_model(g, layout, nullptr), std::invalid_argument);
}

TEST(GivenModel, UnknownNamesAndBadNumbersAreReportedWhereWritten) {
  const RecognizerLayout layout = small_layout();
  GivenActivityModel g = whole_model();
  g.initial = {{"slep", 0.5, 3, 16}, {"cook", 0.2, 3, 27}};
  g.stay = {{"cook", 0.9, 4, 12}, {"cook", 0.8, 4, 23}};
  g.emissions.push_back({"sleep", 6, 7, {}});
  g.emissions[1].on = {{"room:kitchn", 0.8, 8, 14}, {"on:mat-bed", 1.0, 8, 32}};
  const std::vector<GivenModelError> errors = check_given_model(g, layout);
  const auto has = [&](const std::string& part, int line, int col) {
    for (const GivenModelError& e : errors)
      if (e.message.find(part) != std::string::npos && e.line == line && e.col == col) return true;
    return false;
  };
  EXPECT_TRUE(has("unknown activity 'slep' in initial (did you mean 'sleep'?)", 3, 16));
  EXPECT_TRUE(has("the initial probabilities sum to 0.7, expected 1", 3, 16));
  EXPECT_TRUE(has("'cook' is given twice in stay", 4, 23));
  EXPECT_TRUE(has("'sleep' is given twice in emissions", 6, 7));
  EXPECT_TRUE(has("unknown feature 'room:kitchn' in the emissions of 'cook' (did you mean 'room:kitchen'?)", 8, 14));
  EXPECT_TRUE(has("strictly between 0 and 1 for 'on:mat-bed'", 8, 32));
  EXPECT_EQ(errors.size(), 6u);
  EXPECT_THROW((void)apply_given_model(g, layout, nullptr), std::invalid_argument);
}

TEST(GivenModel, OneActivityCanOnlyStay) {
  RecognizerLayout layout = small_layout();
  layout.activities = {"sleep"};
  GivenActivityModel g;
  g.stay_all = 0.9;
  EXPECT_EQ(check_given_model(g, layout).size(), 1u);
  EXPECT_THROW((void)apply_given_model(g, layout, nullptr), std::invalid_argument);
  g.stay_all = 1.0;
  g.emissions = {{"sleep", 0, 0, {}}};
  EXPECT_TRUE(check_given_model(g, layout).empty());
  EXPECT_DOUBLE_EQ(apply_given_model(g, layout, nullptr).hmm.transition(0, 0), 1.0);
}

TEST(GivenModel, TheShippedExampleLoadsAndChecksClean) {
  planner::Diagnostics diags;
  const auto bundle = app::load_scenario_bundle(
      std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning-given-model.yaml", diags);
  ASSERT_TRUE(bundle.has_value()) << diags.format();
  EXPECT_TRUE(app::check_scenario_recognizer_model(bundle->scenario, bundle->plan, *bundle->problem, diags))
      << diags.format();
  std::vector<std::string> rooms;
  for (const sim::Room& r : bundle->plan.rooms) rooms.push_back(r.name);
  const RecognizerLayout layout =
      make_layout(*bundle->problem, bundle->scenario.def.sensors, rooms, bundle->scenario.def.recognizer.rules);
  EXPECT_FALSE(needs_training(bundle->scenario.def.recognizer.model, layout));
}

}  // namespace
}  // namespace cohabit::executor
