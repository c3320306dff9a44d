#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/event_queue.h"
#include "sim/floor_plan.h"
#include "sim/navigation.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr Agent kAgents[] = {Agent::robot, Agent::human};

TEST(World, DefaultsFollowTheBrief) {
  const FloorPlan home = test::three_rooms();
  const WorldDef def = default_world_def(home);
  EXPECT_EQ(def.robot.radius, 0.17);
  EXPECT_EQ(def.human.radius, 0.25);
  EXPECT_EQ(def.robot.speed, 0.3);
  EXPECT_EQ(def.human.speed, 1.0);
  EXPECT_EQ(def.step_ms, 50);
  EXPECT_EQ(def.robot.start, home.dock->position);
  EXPECT_EQ(def.human.start, (Vec2{2, 2})) << "centre of r1";

  World world(home, def);
  EXPECT_FALSE(world.moving());
  EXPECT_EQ(world.position(Agent::robot), home.dock->position);
  EXPECT_EQ(world.walls().size(), walls(home).size());
  EXPECT_EQ(world.radius(Agent::human), 0.25);
  EXPECT_THROW(world.step(0), std::invalid_argument);
  EXPECT_THROW(world.move_along(Agent::robot, {{1, 1}}, -1.0), std::invalid_argument);
  EXPECT_THROW(world.move_along(Agent::robot, {{std::nan(""), 1}}), std::invalid_argument);
}

/// True if `p` is inside some room (outlines included).
bool indoors(const FloorPlan& plan, Vec2 p) { return room_at(plan, p) >= 0; }

TEST(World, DrivesEveryRouteOfEveryShippedHome) {
  for (const test::ShippedHome& home : test::shipped_homes()) {
    const Navigator nav(home.plan);
    const std::vector<test::Place> places = test::places(home.plan);
    for (Agent agent : kAgents) {
      WorldDef def = default_world_def(home.plan);
      def.agents_collide = false;  // the parked agent must not get in the way
      World world(home.plan, def);
      const double speed = agent == Agent::robot ? def.robot.speed : def.human.speed;
      const double r = world.radius(agent);
      for (const test::Place& from : places) {
        for (const test::Place& to : places) {
          if (from.name == to.name) continue;
          const std::string route =
              home.file + " " + std::string(to_string(agent)) + ": " + from.name + " -> " + to.name;
          const std::optional<Path> path = nav.plan(from.at, to.at);
          ASSERT_TRUE(path.has_value()) << route;
          world.place(agent, from.at);
          const double travelled_before = world.distance_travelled(agent);
          const SimTime start = world.elapsed_ms();
          world.move_along(agent, path->waypoints);
          const SimTime bound = travel_time_ms(path->length, speed) +
                                world.step_ms() * static_cast<SimTime>(path->waypoints.size() + 1);
          Vec2 prev = world.position(agent);
          while (world.moving(agent) && world.elapsed_ms() - start <= bound) {
            world.step(world.step_ms());
            const Vec2 p = world.position(agent);
            ASSERT_TRUE(indoors(home.plan, p)) << route << " at " << to_string(p);
            for (const Segment& w : world.walls()) {
              ASSERT_FALSE(segments_intersect({prev, p}, w, 0.0))
                  << route << " crossed a wall between " << to_string(prev) << " and " << to_string(p);
              ASSERT_GT(distance_to_segment(p, w), r - 0.01) << route << " in a wall at " << to_string(p);
            }
            prev = p;
          }
          const std::vector<Arrival> arrivals = world.take_arrivals();
          ASSERT_EQ(arrivals.size(), 1u) << route << " did not arrive within " << bound << " ms";
          EXPECT_EQ(arrivals[0].agent, agent);
          EXPECT_TRUE(arrivals[0].reached) << route;
          EXPECT_LE(arrivals[0].time_ms - start, bound) << route;
          EXPECT_GE(arrivals[0].time_ms - start, travel_time_ms(path->length, speed) - 50) << route;
          EXPECT_LT(distance(world.position(agent), to.at), 1e-3) << route;
          EXPECT_NEAR(world.distance_travelled(agent) - travelled_before, path->length, 0.01) << route;
        }
      }
    }
  }
}

TEST(World, HeadingFollowsTheDirectionOfMotion) {
  World world(test::three_rooms(), default_world_def(test::three_rooms()));
  world.place(Agent::human, {1, 1});
  world.move_along(Agent::human, {{3, 1}, {3, 3}});
  world.step(500);
  EXPECT_NEAR(world.heading(Agent::human), 0.0, 1e-5);
  world.step(3500);
  EXPECT_NEAR(world.heading(Agent::human), std::numbers::pi / 2, 1e-5);
  EXPECT_FALSE(world.moving(Agent::human));
  EXPECT_NEAR(world.distance_travelled(Agent::human), 4.0, 1e-3);
}

TEST(World, ContactsAreCountedWhenTheAgentsCross) {
  for (bool collide : {false, true}) {
    const FloorPlan home = test::three_rooms();
    WorldDef def = default_world_def(home);
    def.agents_collide = collide;
    World world(home, def);
    world.place(Agent::robot, {1, 2});
    world.place(Agent::human, {3, 2.1});
    world.move_along(Agent::robot, {{3, 2}});
    world.move_along(Agent::human, {{1, 2.1}});
    for (int i = 0; i < 400 && world.moving(); ++i) world.step(50);
    EXPECT_GE(world.contact_count(), 1u) << "collide=" << collide;
    const std::vector<Contact> contacts = world.take_contacts();
    EXPECT_EQ(contacts.size(), world.contact_count());
    EXPECT_TRUE(world.take_contacts().empty()) << "taken once";
    for (const Contact& c : contacts) {
      EXPECT_LE(distance(c.robot, c.human), 0.17 + 0.25 + 0.05);
      EXPECT_GT(c.time_ms, 0);
    }
    if (!collide) {
      EXPECT_EQ(contacts.size(), 1u) << "one overlap, reported once";
      // Passing through each other, both keep to their timetable exactly.
      const std::vector<Arrival> arrivals = world.take_arrivals();
      ASSERT_EQ(arrivals.size(), 2u);
      EXPECT_EQ(arrivals[0].agent, Agent::human);
      EXPECT_EQ(arrivals[0].time_ms, 2000);
      EXPECT_EQ(arrivals[1].agent, Agent::robot);
      EXPECT_EQ(arrivals[1].time_ms, 6700) << "2 m at 0.3 m/s, in whole 50 ms steps";
    }
  }
}

TEST(World, AnAgentPushedIntoAWallGivesUp) {
  const FloorPlan home = test::three_rooms();
  WorldDef def = default_world_def(home);
  World world(home, def);
  world.place(Agent::robot, {1, 2});
  world.move_along(Agent::robot, {{-1, 2}});  // through the outer wall
  int steps = 0;
  while (world.moving() && steps < 1000) {
    world.step(50);
    ++steps;
  }
  const std::vector<Arrival> arrivals = world.take_arrivals();
  ASSERT_EQ(arrivals.size(), 1u);
  EXPECT_FALSE(arrivals[0].reached);
  EXPECT_NEAR(arrivals[0].position.x, 0.17, 0.02) << "stopped against the wall";
  EXPECT_LE(arrivals[0].time_ms, 3000 + 3000 + 100) << "about 2.8 s to the wall, 3 s stalled";
}

/// Runs a fixed scenario with both agents moving and colliding; returns the
/// positions after every step.
std::vector<Vec2> run_scenario(const FloorPlan& home, int steps) {
  const Navigator nav(home);
  World world(home, default_world_def(home));
  std::vector<Vec2> trace;
  world.move_along(Agent::robot, nav.plan(world.position(Agent::robot), {2, 2})->waypoints);
  world.move_along(Agent::human, nav.plan(world.position(Agent::human), {7, 1})->waypoints);
  for (int i = 0; i < steps; ++i) {
    if (i == steps / 2) {
      world.move_along(Agent::human, nav.plan(world.position(Agent::human), {6, 7})->waypoints);
    }
    world.step(50);
    trace.push_back(world.position(Agent::robot));
    trace.push_back(world.position(Agent::human));
  }
  trace.push_back({static_cast<double>(world.contact_count()), world.distance_travelled(Agent::robot)});
  return trace;
}

TEST(World, IdenticalRunsGiveBitwiseIdenticalPositions) {
  const FloorPlan home = test::three_rooms();
  const std::vector<Vec2> a = run_scenario(home, 600);
  const std::vector<Vec2> b = run_scenario(home, 600);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)), 0);
  EXPECT_GE(a.back().x, 1.0) << "the scenario makes the agents meet";
}

TEST(World, StepsScheduledOnTheEventQueueWhileMoving) {
  const FloorPlan home = test::peis_home();
  const Navigator nav(home);
  World world(home, default_world_def(home));
  EventQueue queue;
  const std::optional<Path> path = nav.plan(home.dock->position, {2, 6});  // dock -> bedroom
  ASSERT_TRUE(path.has_value());
  world.move_along(Agent::robot, path->waypoints);
  std::vector<SimTime> arrived_at;
  std::function<void()> tick = [&] {
    world.step(world.step_ms());
    for (const Arrival& a : world.take_arrivals()) {
      if (a.reached) arrived_at.push_back(queue.now());
    }
    if (world.moving()) queue.schedule(world.step_ms(), tick);
  };
  queue.schedule(world.step_ms(), tick);
  while (queue.step()) {
  }
  ASSERT_EQ(arrived_at.size(), 1u);
  EXPECT_EQ(arrived_at[0], world.elapsed_ms()) << "world time and queue time agree";
  EXPECT_EQ(queue.pending(), 0u) << "nothing scheduled once nothing moves";
  EXPECT_LE(arrived_at[0], travel_time_ms(path->length, 0.3) +
                               50 * static_cast<SimTime>(path->waypoints.size() + 1));
  EXPECT_EQ(room_at(home, world.position(Agent::robot)), room_index(home, "bedroom"));
}

}  // namespace
}  // namespace cohabit::sim
