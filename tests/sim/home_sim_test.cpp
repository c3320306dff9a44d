#include "sim/home_sim.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr SimTime kMinute = 60000;

/// A morning in PEIS-Home: the human watches TV (asking for a drink), cooks
/// and reads; the robot cleans the hall, fetches and delivers the drink,
/// cleans the kitchen and docks. Returns the finished simulation's log hash
/// and fills `summary`.
struct Summary {
  std::uint64_t hash = 0;
  std::size_t events = 0;
  int robot_ok = 0;
  double battery = 0;
  double robot_m = 0;
  SimTime shared_ms = 0;
  std::size_t contacts = 0;
};

Summary run(std::uint64_t seed, DurationModel durations) {
  HomeSimDef def;
  def.seed = seed;
  def.durations = durations;
  def.agenda = {
      {"watch-tv", "couch", 30 * kMinute, 0.0, true, "tv", true},
      {"cook", "stove", 20 * kMinute, 1.5, false, "stove", true},
      {"eat", "chair-1", 15 * kMinute, 0.5, false, "", true},
      {"read", "livingroom", 25 * kMinute, 0.0, false, "", false},
  };
  def.initial_state = HomeState::for_plan(test::peis_home());
  def.initial_state->dirt["hall"] = 1.0;
  HomeSim sim(test::peis_home(), def);
  Robot& robot = sim.robot();
  std::vector<std::function<void(CommandDone)>> plan = {
      [&](CommandDone d) { robot.clean("hall", std::move(d)); },
      [&](CommandDone d) { robot.go_to("fridge", std::move(d)); },
      [&](CommandDone d) { robot.get_drink(std::move(d)); },
      [&](CommandDone d) { robot.go_to("livingroom", std::move(d)); },
      [&](CommandDone d) { robot.deliver(std::move(d)); },
      [&](CommandDone d) { robot.wait(20 * kMinute, std::move(d)); },
      [&](CommandDone d) { robot.go_to("kitchen", std::move(d)); },
      [&](CommandDone d) { robot.clean("kitchen", std::move(d)); },
      [&](CommandDone d) { robot.dock_and_charge(30 * kMinute, std::move(d)); },
  };
  std::size_t next = 0;
  std::function<void(bool, std::string)> go = [&](bool, std::string) {
    if (next < plan.size()) plan[next++](go);
  };
  sim.start();
  go(true, {});
  sim.run_until(4 * 60 * kMinute);
  EXPECT_TRUE(sim.human().done());
  EXPECT_EQ(next, plan.size());
  return {sim.log().hash(), sim.log().size(), robot.succeeded(), sim.battery(),
          sim.distance_travelled(Agent::robot), sim.shared_room_ms(), sim.contacts()};
}

TEST(HomeSim, SameSeedSameLog) {
  const Summary a = run(5, {});
  const Summary b = run(5, {});
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.events, b.events);
  EXPECT_GE(a.robot_ok, 8) << "the morning plan mostly succeeds";
  EXPECT_GT(a.robot_m, 10.0);
  EXPECT_GT(a.shared_ms, 0) << "the robot delivered in the living room";
  const DurationModel noisy{DurationModel::Kind::normal, 0.2};
  const Summary n1 = run(5, noisy);
  EXPECT_EQ(run(5, noisy).hash, n1.hash);
  EXPECT_NE(run(6, noisy).hash, n1.hash) << "another seed, other durations";
  EXPECT_NE(n1.hash, a.hash);
}

TEST(HomeSim, SchedulesPhysicsOnlyWhileSomethingMoves) {
  HomeSimDef def;
  def.agenda = {{"sleep", "bed", 60 * kMinute, 0, false, "", false}};
  HomeSim sim(test::peis_home(), def);
  sim.start();
  sim.run_until(5 * kMinute);
  EXPECT_FALSE(sim.world().moving());
  EXPECT_EQ(sim.queue().pending(), 1u) << "only the end of the sleep";
  EXPECT_EQ(sim.human().current(), 0u);
  EXPECT_EQ(sim.state().human_activity, "sleep");
}

TEST(HomeSim, CountsSharedRoomTime) {
  HomeSimDef def;  // human in the living room, robot at the dock in the hall
  HomeSim sim(test::peis_home(), def);
  sim.run_until(kMinute);
  EXPECT_EQ(sim.shared_room_ms(), 0);
  sim.robot().go_to("livingroom");
  sim.run_until(10 * kMinute);
  const SimTime arrived = sim.log().of_kind("robot-command-end").at(0).time;
  const SimTime shared = sim.shared_room_ms();
  EXPECT_GT(shared, 10 * kMinute - arrived - 1) << "at least since arriving";
  EXPECT_LE(shared, 10 * kMinute - arrived + 60000) << "entered the room shortly before";
  sim.run_until(20 * kMinute);
  EXPECT_EQ(sim.shared_room_ms() - shared, 10 * kMinute);
  EXPECT_NEAR(sim.shared_room_minutes(), static_cast<double>(shared + 10 * kMinute) / 60000.0, 1e-12);
}

}  // namespace
}  // namespace cohabit::sim
