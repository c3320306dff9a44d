// Several robots in the simulated home (the bodies and processes the planner's D6 model acts
// through, docs/simulator.md "Several robots"): each robot a body of its own that the walls, the
// human and the other robots stop, with its own name in the log, its own figures and its own
// battery; contacts name the robot; shared-room time counts any robot in the human's room; and a
// one-robot home is exactly as it was (the determinism hashes of home_sim_test pin that).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/home_sim.h"
#include "sim/world.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr SimTime kMinute = 60000;
const Agent kSecond = Agent::robot_number(1);

/// The three-room home with a second robot body starting at `start`.
WorldDef two_robot_world(const FloorPlan& home, Vec2 start) {
  WorldDef def = default_world_def(home);
  AgentDef second = def.robot;
  second.start = start;
  def.more_robots.push_back(second);
  return def;
}

TEST(SeveralRobots, AgentsAreNumberedAndNamed) {
  EXPECT_EQ(Agent::robot_number(0), Agent::robot);
  EXPECT_NE(kSecond, Agent::robot);
  EXPECT_NE(Agent::robot, Agent::human);
  EXPECT_TRUE(kSecond.is_robot());
  EXPECT_FALSE(Agent::human.is_robot());
  EXPECT_EQ(to_string(Agent::robot), "robot");
  EXPECT_EQ(to_string(kSecond), "robot 2");
  EXPECT_EQ(to_string(Agent::human), "human");
}

TEST(SeveralRobots, EachRobotDrivesItsOwnBody) {
  const FloorPlan home = test::three_rooms();
  World world(home, two_robot_world(home, {6, 6}));
  ASSERT_EQ(world.robot_count(), 2u);
  EXPECT_EQ(world.agents(), (std::vector<Agent>{Agent::robot, kSecond, Agent::human}));
  EXPECT_EQ(world.position(kSecond), (Vec2{6, 6}));
  world.move_along(kSecond, {{6, 7}});
  world.move_along(Agent::robot, {{7.5, 1.5}});
  for (int i = 0; i < 400 && world.moving(); ++i) world.step(50);
  const std::vector<Arrival> arrivals = world.take_arrivals();
  ASSERT_EQ(arrivals.size(), 2u);
  // Both 1 m at 0.3 m/s: the same step; the robots in order within it.
  EXPECT_EQ(arrivals[0].agent, Agent::robot);
  EXPECT_EQ(arrivals[1].agent, kSecond);
  EXPECT_EQ(arrivals[0].time_ms, arrivals[1].time_ms);
  EXPECT_NEAR(world.position(kSecond).y, 7.0, 1e-3);
  EXPECT_NEAR(world.distance_travelled(kSecond), 1.0, 1e-3);
  EXPECT_NEAR(world.distance_travelled(Agent::robot), 1.0, 1e-3);
}

TEST(SeveralRobots, RobotsStopEachOtherEvenWhereTheHumanPassesThrough) {
  for (bool collide : {false, true}) {
    const FloorPlan home = test::three_rooms();
    WorldDef def = two_robot_world(home, {3, 2});
    def.agents_collide = collide;
    World world(home, def);
    world.place(Agent::robot, {1, 2});
    world.place(Agent::human, {6, 6});
    // Head on along the same line: neither gets through the other.
    world.move_along(Agent::robot, {{3, 2}});
    world.move_along(kSecond, {{1, 2}});
    double closest = 10;
    for (int i = 0; i < 400 && world.moving(); ++i) {
      world.step(50);
      closest = std::min(closest, distance(world.position(Agent::robot), world.position(kSecond)));
    }
    // Box2D lets discs overlap by its slop (a centimetre or two), never more.
    EXPECT_GE(closest, 2 * 0.17 - 0.03) << "collide=" << collide;
    EXPECT_LT(world.position(Agent::robot).x, world.position(kSecond).x) << "each on its own side";
    const std::vector<Arrival> arrivals = world.take_arrivals();
    ASSERT_EQ(arrivals.size(), 2u);
    EXPECT_FALSE(arrivals[0].reached) << "blocked by the other robot, it gives up";
    EXPECT_FALSE(arrivals[1].reached);
    EXPECT_EQ(world.contact_count(), 0u) << "robot-robot contacts are no robot-human contacts";
  }
}

TEST(SeveralRobots, ContactsNameTheRobot) {
  const FloorPlan home = test::three_rooms();
  WorldDef def = two_robot_world(home, {1, 2});
  def.agents_collide = false;
  World world(home, def);
  world.place(Agent::robot, {6, 6});
  world.place(Agent::human, {3, 2.1});
  world.move_along(kSecond, {{3, 2}});
  world.move_along(Agent::human, {{1, 2.1}});
  for (int i = 0; i < 400 && world.moving(); ++i) world.step(50);
  const std::vector<Contact> contacts = world.take_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].who, kSecond);
  EXPECT_LE(distance(contacts[0].robot, contacts[0].human), 0.17 + 0.25 + 0.05);
}

TEST(SeveralRobots, ADefinitionOutOfRangeIsRefused) {
  const FloorPlan home = test::three_rooms();
  WorldDef def = two_robot_world(home, {6, 6});
  def.more_robots[0].radius = 0;
  EXPECT_THROW(World(home, def), std::invalid_argument);
  def = default_world_def(home);
  def.more_robots.assign(kMaxRobots, def.robot);  // 65 in all
  EXPECT_THROW(World(home, def), std::invalid_argument);
  def.more_robots.pop_back();
  EXPECT_NO_THROW(World(home, def));
}

/// A home sim of the three-room home with a second robot "v2" at (6, 6) in r3, r3 dirty.
HomeSimDef two_robot_home(const FloorPlan& home) {
  HomeSimDef def;
  def.seed = 7;
  def.world = two_robot_world(home, {6, 6});
  def.robot_names = {"v1", "v2"};
  RobotDef slow;
  slow.clean_duration = 20 * kMinute;
  def.more_robots = {slow};
  def.initial_state = HomeState::for_plan(home);
  def.initial_state->dirt["r3"] = 1.0;
  def.agenda = {{"read", "r1", 60 * kMinute, 0.0, false, "", false}};
  return def;
}

TEST(SeveralRobots, EachRobotHasItsNameFiguresAndBattery) {
  const FloorPlan home = test::three_rooms();
  HomeSim sim(home, two_robot_home(home));
  ASSERT_EQ(sim.robot_count(), 2u);
  EXPECT_EQ(&sim.robot(0), &sim.robot());
  EXPECT_EQ(sim.robot(0).name(), "v1");
  EXPECT_EQ(sim.robot(1).name(), "v2");
  EXPECT_EQ(sim.robot(1).agent(), kSecond);
  EXPECT_EQ(sim.state().more_batteries.size(), 1u) << "filled up to the robots, full";
  EXPECT_THROW((void)sim.robot(2), std::out_of_range);
  sim.start();
  bool done = false, ok = false;
  sim.robot(1).clean("r3", [&](bool k, std::string) { done = true, ok = k; });
  sim.run_until(19 * kMinute);
  EXPECT_FALSE(done) << "v2's own clean_duration, 20 minutes";
  sim.run_until(21 * kMinute);
  ASSERT_TRUE(done);
  EXPECT_TRUE(ok);
  EXPECT_EQ(sim.state().dirt_in("r3"), 0.0);
  EXPECT_NEAR(sim.state().battery_of(1), 1.0 - 20 * 0.005, 1e-9) << "v2 drained its own battery";
  EXPECT_EQ(sim.state().battery, 1.0) << "v1 did nothing";
  EXPECT_EQ(sim.robot(1).succeeded(), 1);
  EXPECT_EQ(sim.robot(0).succeeded(), 0);
  int v2_events = 0;
  for (const Event& e : sim.log().events())
    if (e.who == "v2") ++v2_events;
  EXPECT_EQ(v2_events, 2) << "robot-command-start and -end, who = v2";
}

TEST(SeveralRobots, OnlyTheCarrierDeliversTheDrink) {
  const FloorPlan home = test::peis_home();
  HomeSimDef def;
  def.seed = 3;
  WorldDef world = default_world_def(home);
  world.more_robots.push_back(world.robot);
  def.world = world;
  def.agenda = {{"watch-tv", "couch", 60 * kMinute, 0.0, true, "tv", true}};
  HomeSim sim(home, def);
  EXPECT_EQ(sim.robot(1).name(), "robot 2");
  sim.start();
  std::string why0, why1;
  bool ok1 = false;
  sim.robot(1).go_to("fridge", [&](bool, std::string) {
    sim.robot(1).get_drink([&](bool, std::string) {
      EXPECT_EQ(sim.state().drink, DrinkAt::robot);
      EXPECT_EQ(sim.state().drink_carrier, 1u);
      sim.robot(0).go_to("livingroom", [&](bool, std::string) {
        sim.robot(0).deliver([&](bool, std::string w) { why0 = w; });
      });
      sim.robot(1).go_to("livingroom", [&](bool, std::string) {
        sim.robot(1).deliver([&](bool k, std::string w) { ok1 = k, why1 = w; });
      });
    });
  });
  sim.run_until(30 * kMinute);
  EXPECT_EQ(why0, "not carrying the drink");
  EXPECT_TRUE(ok1) << why1;
  EXPECT_EQ(sim.state().drink, DrinkAt::delivered);
}

TEST(SeveralRobots, SharedRoomTimeCountsAnyRobot) {
  const FloorPlan home = test::three_rooms();
  HomeSimDef def = two_robot_home(home);
  HomeSim sim(home, def);
  sim.start();
  // v2 drives from r3 into r1, where she reads; v1 stays docked in r2.
  sim.robot(1).go_to("r1");
  sim.run_until(40 * kMinute);
  EXPECT_GT(sim.shared_room_ms(), 20 * kMinute);
}

TEST(SeveralRobots, BadFiguresOrNamesAreRefused) {
  const FloorPlan home = test::three_rooms();
  HomeSimDef def = two_robot_home(home);
  def.robot_names = {"v", "v"};
  EXPECT_THROW(HomeSim(home, def), std::invalid_argument);
  def = two_robot_home(home);
  def.robot_names = {"a", "b", "c"};
  EXPECT_THROW(HomeSim(home, def), std::invalid_argument);
  def = two_robot_home(home);
  def.more_robots.push_back(RobotDef{});
  EXPECT_THROW(HomeSim(home, def), std::invalid_argument);
}

std::uint64_t two_robot_run(std::uint64_t seed) {
  const FloorPlan home = test::three_rooms();
  HomeSimDef def = two_robot_home(home);
  def.seed = seed;
  HomeSim sim(home, def);
  sim.start();
  sim.robot(1).clean("r3", [&](bool, std::string) { sim.robot(1).go_to("r2"); });
  sim.robot(0).go_to("r1", [&](bool, std::string) { sim.robot(0).go_to("dock"); });
  sim.run_until(60 * kMinute);
  return sim.log().hash();
}

TEST(SeveralRobots, RunsAreDeterministic) {
  EXPECT_EQ(two_robot_run(11), two_robot_run(11));
}

}  // namespace
}  // namespace cohabit::sim
