#include "recognition/rules.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace cohabit::recognition {
namespace {

// A small kitchen-and-living-room sensor set, in reading-vector order.
const std::vector<std::string> kSensors = {"motion-kitchen", "motion-livingroom", "fridge-door", "stove",
                                           "tv"};

std::vector<bool> readings(std::initializer_list<const char*> on) {
  std::vector<bool> r(kSensors.size(), false);
  for (const char* name : on)
    for (std::size_t i = 0; i < kSensors.size(); ++i)
      if (kSensors[i] == name) r[i] = true;
  return r;
}

std::vector<Rule> kitchen_rules() {
  return {
      {"use-fridge", {{"fridge-door", true}}, "kitchen"},
      {"cook", {{"stove", true}}, "kitchen"},
      {"watch-tv", {{"tv", true}, {"fridge-door", false}}, std::nullopt},
      {"cook", {{"stove", true}, {"motion-kitchen", true}}, std::nullopt},  // a second way to cook
  };
}

TEST(RuleLayer, ConjunctionOfSensorsAndPlace) {
  RuleLayer rules(kSensors, kitchen_rules());
  ASSERT_TRUE(rules.ok()) << rules.errors().front();
  ASSERT_EQ(rules.names(), (std::vector<std::string>{"use-fridge", "cook", "watch-tv"}));
  const std::size_t fridge = *rules.index_of("use-fridge");

  // The paper's example: in the kitchen and the fridge open -> using the fridge.
  EXPECT_TRUE(rules.evaluate(readings({"fridge-door"}), "kitchen")[fridge]);
  EXPECT_FALSE(rules.evaluate(readings({"fridge-door"}), "livingroom")[fridge]) << "wrong room";
  EXPECT_FALSE(rules.evaluate(readings({"fridge-door"}), "")[fridge]) << "unknown place";
  EXPECT_FALSE(rules.evaluate(readings({}), "kitchen")[fridge]) << "door closed";

  // A negative literal: the TV is on and the fridge closed.
  EXPECT_EQ(rules.evaluate(readings({"tv"}), "livingroom"), (std::vector<bool>{false, false, true}));
  EXPECT_EQ(rules.evaluate(readings({"tv", "fridge-door"}), "livingroom"), (std::vector<bool>{false, false, false}));

  // Two rules for one action: either suffices.
  EXPECT_TRUE(rules.evaluate(readings({"stove"}), "kitchen")[1]);
  EXPECT_TRUE(rules.evaluate(readings({"stove", "motion-kitchen"}), "")[1]);
  EXPECT_FALSE(rules.evaluate(readings({"stove"}), "hall")[1]);
  EXPECT_FALSE(rules.index_of("sleep").has_value());
}

TEST(RuleLayer, ReportsEveryBadRuleWithoutThrowing) {
  std::vector<Rule> rules = kitchen_rules();
  rules.push_back({"open-fridge", {{"fridge-dor", true}}, "kitchen"});    // misspelt sensor
  rules.push_back({"flicker", {{"tv", true}, {"tv", false}}, std::nullopt});  // can never hold
  rules.push_back({"always", {}, std::nullopt});                         // holds in every slice
  rules.push_back({"", {{"tv", true}}, std::nullopt});
  RuleLayer layer(kSensors, rules);
  ASSERT_EQ(layer.errors().size(), 4U);
  EXPECT_EQ(layer.errors()[0], "rule 5 (open-fridge): unknown sensor 'fridge-dor'");
  EXPECT_EQ(layer.errors()[1], "rule 6 (flicker): sensor 'tv' required both on and off (it can never hold)");
  EXPECT_EQ(layer.errors()[2], "rule 7 (always): no condition (it would hold in every slice)");
  EXPECT_EQ(layer.errors()[3], "rule 8: no action name");
  // Broken rules keep their action's index but never fire; the good rules still work.
  ASSERT_EQ(layer.names().size(), 6U);
  const std::vector<bool> all_on(kSensors.size(), true);
  const std::vector<bool> holds = layer.evaluate(all_on, "kitchen");
  EXPECT_EQ(holds, (std::vector<bool>{true, true, false, false, false, false}));
}

TEST(RuleLayer, RejectsDuplicateSensorsAndWrongReadingSize) {
  RuleLayer layer({"tv", "tv", ""}, {{"watch-tv", {{"tv", true}}, std::nullopt}});
  ASSERT_EQ(layer.errors().size(), 2U);
  EXPECT_EQ(layer.errors()[0], "sensor 1: duplicate sensor 'tv'");
  EXPECT_EQ(layer.errors()[1], "sensor 2: empty name");
  EXPECT_THROW((void)layer.evaluate({true}, ""), std::invalid_argument);
  EXPECT_TRUE(layer.evaluate({true, false, false}, "")[0]);
}

TEST(RulesPlaceTracker, FollowsTheMostRecentMotionFiring) {
  PlaceTracker tracker(kSensors, {{"motion-kitchen", "kitchen"}, {"motion-livingroom", "livingroom"}});
  ASSERT_TRUE(tracker.ok());
  EXPECT_EQ(tracker.place(), "");
  EXPECT_EQ(tracker.update(readings({})), "") << "nothing fired yet";
  EXPECT_EQ(tracker.update(readings({"motion-kitchen"})), "kitchen");
  EXPECT_EQ(tracker.update(readings({})), "kitchen") << "a still human keeps her place";
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"})), "livingroom");
  // The living-room sensor stays on (slow to clear) while the kitchen's fires: the new firing wins,
  // and a sensor that merely stays on moves nobody.
  EXPECT_EQ(tracker.update(readings({"motion-livingroom", "motion-kitchen"})), "kitchen");
  EXPECT_EQ(tracker.update(readings({"motion-livingroom", "motion-kitchen"})), "kitchen");
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"})), "kitchen");
  EXPECT_EQ(tracker.update(readings({})), "kitchen");
  // Both fire in the same slice: the room she is not in wins (she moved).
  EXPECT_EQ(tracker.update(readings({"motion-livingroom", "motion-kitchen"})), "livingroom");
  tracker.reset();
  EXPECT_EQ(tracker.place(), "");
  EXPECT_EQ(tracker.update(readings({"motion-kitchen"})), "kitchen") << "on at the first slice counts";
}

TEST(RulesPlaceTracker, FeedsTheRuleLayer) {
  PlaceTracker tracker(kSensors, {{"motion-kitchen", "kitchen"}, {"motion-livingroom", "livingroom"}});
  RuleLayer rules(kSensors, kitchen_rules());
  const std::vector<std::vector<bool>> slices = {readings({"motion-kitchen"}), readings({"fridge-door"}),
                                                 readings({"motion-livingroom"}), readings({"fridge-door"})};
  std::vector<bool> fridge;
  for (const auto& r : slices) fridge.push_back(rules.evaluate(r, tracker.update(r))[0]);
  EXPECT_EQ(fridge, (std::vector<bool>{false, true, false, false}));
}

TEST(RulesPlaceTracker, WithConfirmationAOnePulseFalseAlarmMovesNobody) {
  PlaceTracker tracker(kSensors, {{"motion-kitchen", "kitchen"}, {"motion-livingroom", "livingroom"}},
                       PlaceConfirmation{2, 30'000});
  ASSERT_TRUE(tracker.ok());
  EXPECT_EQ(tracker.update(readings({"motion-kitchen"}), 0), "kitchen") << "the first place needs no confirmation";
  EXPECT_EQ(tracker.update(readings({}), 1'000), "kitchen");
  // One pulse in the living room: a false alarm as far as anyone can tell.
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 10'000), "kitchen");
  EXPECT_EQ(tracker.update(readings({}), 11'000), "kitchen");
  // A second onset there, 35 s after the first: outside the window, so it starts a new count.
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 45'000), "kitchen");
  EXPECT_EQ(tracker.update(readings({}), 46'000), "kitchen");
  // A third, within 30 s of the second: she is there.
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 50'000), "livingroom");
  // Going back needs two onsets again; onsets counted before the move do not carry over.
  EXPECT_EQ(tracker.update(readings({"motion-kitchen"}), 51'000), "livingroom");
  EXPECT_EQ(tracker.update(readings({}), 52'000), "livingroom");
  EXPECT_EQ(tracker.update(readings({"motion-kitchen"}), 53'000), "kitchen");
  tracker.reset();
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 60'000), "livingroom") << "reset forgets the place";
}

TEST(RulesPlaceTracker, WithConfirmationASensorHeldOnMovesThePlace) {
  // Noiseless, a walking person keeps a PIR on: one onset, then nothing until she leaves.
  PlaceTracker tracker(kSensors, {{"motion-kitchen", "kitchen"}, {"motion-livingroom", "livingroom"}},
                       PlaceConfirmation{2, 30'000, 2'000});
  EXPECT_EQ(tracker.update(readings({"motion-kitchen"}), 0), "kitchen");
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 5'000), "kitchen");
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 6'999), "kitchen") << "on for 1.999 s";
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 7'000), "livingroom") << "on for 2 s";
  // A pulse of one second does not.
  EXPECT_EQ(tracker.update(readings({"motion-livingroom", "motion-kitchen"}), 8'000), "livingroom");
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 9'000), "livingroom");
  EXPECT_EQ(tracker.update(readings({"motion-livingroom"}), 20'000), "livingroom");
}

TEST(RulesPlaceTracker, RefusesAConfirmationOfNoOnsets) {
  PlaceTracker tracker(kSensors, {{"motion-kitchen", "kitchen"}}, PlaceConfirmation{0, -1});
  ASSERT_EQ(tracker.errors().size(), 2U);
  EXPECT_EQ(tracker.errors()[0], "place confirmation: at least one onset");
  EXPECT_EQ(tracker.errors()[1], "place confirmation: negative window");
}

TEST(RulesPlaceTracker, ReportsUnknownAndRepeatedSensors) {
  PlaceTracker tracker(kSensors, {{"motion-kitchn", "kitchen"}, {"tv", ""}, {"stove", "kitchen"},
                                  {"stove", "kitchen"}});
  ASSERT_EQ(tracker.errors().size(), 3U);
  EXPECT_EQ(tracker.errors()[0], "motion sensor 1 (motion-kitchn): unknown sensor 'motion-kitchn'");
  EXPECT_EQ(tracker.errors()[1], "motion sensor 2 (tv): no room");
  EXPECT_EQ(tracker.errors()[2], "motion sensor 4 (stove): sensor listed twice");
  EXPECT_THROW((void)tracker.update({true}), std::invalid_argument);
  EXPECT_EQ(tracker.update(readings({"stove"})), "kitchen");
}

}  // namespace
}  // namespace cohabit::recognition
