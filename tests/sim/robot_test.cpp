#include "sim/robot.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/home_sim.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr SimTime kMinute = 60000;

/// The outcome of one command.
struct Outcome {
  bool called = false;
  bool ok = false;
  std::string why;
  SimTime at = -1;
};

/// A command's callback recording into `out`.
CommandDone record(HomeSim& sim, Outcome& out) {
  return [&sim, &out](bool ok, std::string why) { out = {true, ok, std::move(why), sim.now()}; };
}

/// PEIS-Home with an idle human in the living room; the robot at the dock.
HomeSimDef idle_home() { return HomeSimDef{}; }

TEST(Robot, GoesToRoomsItemsAndTheDockDrainingTheBattery) {
  const FloorPlan home = test::peis_home();
  HomeSim sim(home, idle_home());
  Outcome o;
  sim.robot().go_to("kitchen", record(sim, o));
  EXPECT_TRUE(sim.robot().busy());
  sim.run_until(10 * kMinute);
  ASSERT_TRUE(o.called);
  EXPECT_TRUE(o.ok) << o.why;
  EXPECT_FALSE(sim.robot().busy());
  EXPECT_EQ(room_name_at(home, sim.world().position(Agent::robot)), "kitchen");
  const double path = sim.navigator().plan(home.dock->position, resolve_place(home, "kitchen")->at)->length;
  EXPECT_NEAR(sim.robot().driven_m(), path, 0.01);
  EXPECT_NEAR(sim.battery(), 1.0 - 0.005 * path, 1e-4);
  EXPECT_LE(o.at, travel_time_ms(path, 0.3) + 50 * 6);

  sim.robot().go_to("fridge", record(sim, o));
  sim.run_until(20 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_LT(distance(sim.world().position(Agent::robot), resolve_place(home, "fridge")->at), 1e-3);
  sim.robot().go_to("dock", record(sim, o));
  sim.run_until(30 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_LT(distance(sim.world().position(Agent::robot), home.dock->position), 1e-3);

  const std::vector<Event> starts = sim.log().of_kind("robot-command-start");
  const std::vector<Event> ends = sim.log().of_kind("robot-command-end");
  ASSERT_EQ(starts.size(), 3u);
  ASSERT_EQ(ends.size(), 3u);
  EXPECT_EQ(starts[1].detail("command"), "go-to");
  EXPECT_EQ(starts[1].detail("arg"), "fridge");
  EXPECT_EQ(ends[2].detail("ok"), "true");
  EXPECT_EQ(sim.robot().succeeded(), 3);

  sim.robot().go_to("attic", record(sim, o));
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "unknown place attic");
}

TEST(Robot, CleansOnlyTheRoomItIsIn) {
  const FloorPlan home = test::peis_home();
  HomeSimDef def;
  def.initial_state = HomeState::for_plan(home);
  def.initial_state->dirt["hall"] = 2.5;
  HomeSim sim(home, def);
  Outcome o;
  sim.robot().clean("kitchen", record(sim, o));
  EXPECT_TRUE(o.called);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "not in room kitchen");
  sim.robot().clean("garage", record(sim, o));
  EXPECT_EQ(o.why, "unknown room garage");

  sim.robot().clean("hall", record(sim, o));  // the dock is in the hall
  sim.run_until(10 * kMinute - 1);
  EXPECT_TRUE(sim.robot().busy());
  sim.run_until(10 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_EQ(o.at, 10 * kMinute);
  EXPECT_DOUBLE_EQ(sim.state().dirt_in("hall"), 1.5);
  EXPECT_NEAR(sim.battery(), 1.0 - 10 * 0.005, 1e-12);
  sim.robot().clean("hall", record(sim, o));
  sim.robot().clean("hall", record(sim, o));  // second one while busy
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "busy");
  sim.run_until(20 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_EQ(sim.state().dirt_in("hall"), 0.5);
  EXPECT_EQ(sim.log().of_kind("robot-command-rejected").size(), 1u);
}

TEST(Robot, FetchesAndDeliversTheDrink) {
  const FloorPlan home = test::peis_home();
  HomeSim sim(home, idle_home());
  sim.state().human_wants_drink = true;
  Outcome o;
  sim.robot().get_drink(record(sim, o));
  EXPECT_EQ(o.why, "not at the fridge");
  sim.robot().deliver(record(sim, o));
  EXPECT_EQ(o.why, "not carrying the drink");
  sim.robot().go_to("fridge");
  sim.run_until(10 * kMinute);
  sim.robot().get_drink(record(sim, o));
  sim.run_until(11 * kMinute);
  EXPECT_TRUE(o.ok) << o.why;
  EXPECT_EQ(sim.state().drink, DrinkAt::robot);
  sim.robot().get_drink(record(sim, o));
  EXPECT_EQ(o.why, "no drink in the fridge");
  sim.robot().deliver(record(sim, o));
  EXPECT_EQ(o.why, "not in the human's room") << "the human is in the living room";
  sim.robot().go_to("livingroom");
  sim.run_until(25 * kMinute);
  sim.robot().deliver(record(sim, o));
  sim.run_until(26 * kMinute);
  EXPECT_TRUE(o.ok) << o.why;
  EXPECT_EQ(sim.state().drink, DrinkAt::delivered);
  EXPECT_FALSE(sim.state().human_wants_drink);
}

TEST(Robot, WaitsAndCharges) {
  const FloorPlan home = test::peis_home();
  HomeSim sim(home, idle_home());
  sim.state().battery = 0.5;
  Outcome o;
  sim.robot().wait(-1, record(sim, o));
  EXPECT_EQ(o.why, "negative duration");
  o = {};
  sim.robot().wait(90000, record(sim, o));
  sim.run_until(kMinute);
  EXPECT_FALSE(o.called);
  sim.run_until(2 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_EQ(o.at, 90000);
  sim.robot().dock_and_charge(10 * kMinute, record(sim, o));  // already docked
  sim.run_until(20 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_NEAR(sim.battery(), 0.7, 1e-12);
  sim.robot().go_to("bedroom");
  sim.run_until(40 * kMinute);
  sim.robot().dock_and_charge(60 * kMinute, record(sim, o));
  sim.run_until(200 * kMinute);
  EXPECT_TRUE(o.ok);
  EXPECT_EQ(sim.battery(), 1.0) << "capped";
  EXPECT_LT(distance(sim.world().position(Agent::robot), home.dock->position), 1e-3);
}

TEST(Robot, AWaitCanBeInterruptedAndNothingElseCan) {
  // What a controller does to leave a room before its pause is over: the wait ends at once as
  // failed ("interrupted"), its scheduled end no longer fires, and the next command can start.
  const FloorPlan home = test::peis_home();
  HomeSim sim(home, idle_home());
  Outcome o;
  EXPECT_FALSE(sim.robot().interrupt_wait()) << "nothing runs";
  sim.robot().wait(90000, record(sim, o));
  sim.run_until(30000);
  EXPECT_TRUE(sim.robot().interrupt_wait());
  EXPECT_TRUE(o.called);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "interrupted");
  EXPECT_EQ(o.at, 30000);
  EXPECT_FALSE(sim.robot().busy());
  Outcome next;
  sim.robot().wait(120000, record(sim, next));
  sim.run_until(100000);  // past the interrupted wait's end: it does not end this one
  EXPECT_FALSE(next.called);
  sim.run_until(200000);
  EXPECT_TRUE(next.ok);
  EXPECT_EQ(next.at, 150000);
  Outcome drive;
  sim.robot().go_to("bedroom", record(sim, drive));
  EXPECT_FALSE(sim.robot().interrupt_wait()) << "a drive is not a wait";
  sim.run_until(40 * kMinute);
  EXPECT_TRUE(drive.ok);
}

TEST(Robot, ACleanCanBeInterruptedAndCleanedAgainForWhatWasLeft) {
  // What a controller does to leave a room she comes into while it cleans: the clean ends at
  // once as failed ("interrupted"), removes no dirt, drains the battery for the minutes it ran,
  // and its scheduled end no longer fires. Cleaning again for the time it had left removes the
  // unit. A wait is not a clean.
  const FloorPlan home = test::peis_home();
  HomeSimDef def;
  def.initial_state = HomeState::for_plan(home);
  def.initial_state->dirt["hall"] = 1.0;
  HomeSim sim(home, def);
  EXPECT_EQ(sim.robot().interrupt_clean(), -1) << "nothing runs";
  Outcome o;
  sim.robot().clean("hall", record(sim, o));  // the dock is in the hall
  sim.run_until(4 * kMinute);
  EXPECT_EQ(sim.robot().interrupt_clean(), 6 * kMinute);
  EXPECT_TRUE(o.called);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "interrupted");
  EXPECT_EQ(o.at, 4 * kMinute);
  EXPECT_FALSE(sim.robot().busy());
  EXPECT_DOUBLE_EQ(sim.state().dirt_in("hall"), 1.0);
  EXPECT_NEAR(sim.battery(), 1.0 - 4 * 0.005, 1e-12);
  Outcome again;
  sim.run_until(5 * kMinute);
  sim.robot().clean("hall", 6 * kMinute, record(sim, again));
  sim.run_until(10 * kMinute + 1);  // past the interrupted clean's end: it does not end this one
  EXPECT_FALSE(again.called);
  sim.run_until(20 * kMinute);
  EXPECT_TRUE(again.ok);
  EXPECT_EQ(again.at, 11 * kMinute);
  EXPECT_DOUBLE_EQ(sim.state().dirt_in("hall"), 0.0);
  EXPECT_NEAR(sim.battery(), 1.0 - 10 * 0.005, 1e-12);
  Outcome w;
  sim.robot().wait(60000, record(sim, w));
  EXPECT_EQ(sim.robot().interrupt_clean(), -1) << "a wait is not a clean";
  sim.run_until(30 * kMinute);
  EXPECT_TRUE(w.ok);
}

TEST(Robot, AnEmptyBatteryStopsDrivingAndCleaning) {
  const FloorPlan home = test::peis_home();
  HomeSimDef def;
  def.initial_state = HomeState::for_plan(home);
  def.initial_state->battery = 0.01;  // 2 m of driving
  def.initial_state->dirt["hall"] = 1.0;
  HomeSim sim(home, def);
  Outcome o;
  sim.robot().go_to("bedroom", record(sim, o));
  sim.run_until(10 * kMinute);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "battery empty");
  EXPECT_EQ(sim.battery(), 0.0);
  EXPECT_NEAR(sim.robot().driven_m(), 2.0, 0.02);
  EXPECT_FALSE(sim.world().moving());
  sim.robot().go_to("dock", record(sim, o));
  EXPECT_EQ(o.why, "battery empty") << "cannot start";

  sim.state().battery = 0.02;  // 4 minutes of cleaning
  sim.world().place(Agent::robot, home.dock->position);
  const SimTime t0 = sim.now();
  sim.robot().clean("hall", record(sim, o));
  sim.run_until(t0 + 10 * kMinute);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "battery empty");
  EXPECT_EQ(o.at - t0, 4 * kMinute);
  EXPECT_NEAR(sim.state().dirt_in("hall"), 0.6, 1e-9) << "four tenths of a clean";
}

TEST(Robot, IsBlockedWhenTheHumanPushesItBack) {
  const FloorPlan home = test::three_rooms();
  HomeSim sim(home, idle_home());
  sim.world().place(Agent::robot, {1, 2});
  sim.world().place(Agent::human, {3.5, 2});
  Outcome o;
  sim.robot().go_to("r2", record(sim, o));  // east through d12
  // The human walks west along the same line and pins the robot to the wall.
  // (Set directly on the World: the robot's move keeps the physics ticking.)
  sim.world().move_along(Agent::human, {{3.5, 2}, {0.3, 2}});
  sim.run_until(kMinute);
  ASSERT_TRUE(o.called);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.why, "blocked");
  EXPECT_GE(sim.contacts(), 1u);
}

}  // namespace
}  // namespace cohabit::sim
