// Going around her where she stands in the robot's way (sim/sidestep.h), and the robot's drive
// doing so once before it fails "blocked".
#include "sim/sidestep.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/home_sim.h"
#include "sim/navigation.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr double kRobotRadius = 0.17;
constexpr double kTouch = kRobotRadius + 0.25;

/// The least distance from `p` to the polyline through `route`.
double closest(const std::vector<Vec2>& route, Vec2 p) {
  double best = distance(route.front(), p);
  for (std::size_t i = 1; i < route.size(); ++i) best = std::min(best, distance_to_segment(p, Segment{route[i - 1], route[i]}));
  return best;
}

TEST(Sidestep, GoesAroundHerInsideTheRoomAndOnToTheGoal) {
  const FloorPlan home = test::three_rooms();
  const Navigator nav(home);
  const Vec2 from{2, 2}, goal{6, 2};  // r1 to r2, straight east through d12 at (4, 2)
  const Obstacle her{{2.4, 2.05}, 0.25};
  const auto route = sidestep_route(home, nav, from, kRobotRadius, goal, her);
  ASSERT_TRUE(route.has_value());
  EXPECT_EQ(route->front(), from);
  EXPECT_EQ(route->back(), goal);
  // It backs off (she is closer than the clearance), passes her with the gap kept, and goes to
  // the side she leaves more room on: she stands a little left of its line, so it goes right.
  // It starts in touch with her: the first leg takes it no closer, the rest keeps the two radii.
  EXPECT_GE(distance_to_segment(her.at, Segment{(*route)[0], (*route)[1]}), distance(from, her.at) - 1e-9);
  EXPECT_GE(closest(std::vector<Vec2>(route->begin() + 1, route->end()), her.at), kTouch - 1e-9);
  EXPECT_LT((*route)[1].x, from.x);
  EXPECT_LT((*route)[2].y, 2.0 - 0.5);
  for (std::size_t i = 1; i + 1 < route->size(); ++i)
    if ((*route)[i].x < 4 - 0.36) {
      EXPECT_EQ(room_name_at(home, (*route)[i]), "r1");
    }
  // Deterministic: the same arguments, the same route.
  EXPECT_EQ(sidestep_route(home, nav, from, kRobotRadius, goal, her), route);
}

TEST(Sidestep, NoWayRoundWhenSheIsNotAheadOrFillsTheDoorOrStandsOnTheGoal) {
  const FloorPlan home = test::three_rooms();
  const Navigator nav(home);
  const Vec2 goal{6, 2};
  EXPECT_FALSE(sidestep_route(home, nav, {2, 2}, kRobotRadius, goal, {{1.6, 2}, 0.25})) << "behind it";
  EXPECT_FALSE(sidestep_route(home, nav, {2, 2}, kRobotRadius, goal, {{3.2, 2}, 0.25})) << "well ahead, not in touch";
  // At the door: passing her would take it through the wall beside the door.
  EXPECT_FALSE(sidestep_route(home, nav, {3.2, 2}, kRobotRadius, goal, {{3.62, 2}, 0.25})) << "in the doorway";
  EXPECT_FALSE(sidestep_route(home, nav, {5.6, 2}, kRobotRadius, goal, {{5.95, 2}, 0.25})) << "on its goal";
  // Against a wall on one side, it takes the other.
  const auto side = sidestep_route(home, nav, {0.45, 1}, kRobotRadius, {0.45, 3.5}, {{0.45, 1.42}, 0.25});
  ASSERT_TRUE(side.has_value());
  EXPECT_GT((*side)[2].x, 0.45) << "the west wall is on its left";
  EXPECT_GE(closest(std::vector<Vec2>(side->begin() + 1, side->end()), {0.45, 1.42}), kTouch - 1e-9);
}

TEST(Sidestep, ARobotGoesAroundHerStandingInItsWayOnce) {
  const FloorPlan home = test::three_rooms();
  HomeSim sim(home, HomeSimDef{});
  sim.world().place(Agent::robot, {2, 2});
  sim.world().place(Agent::human, {2.45, 2.02});  // standing still, right ahead of it
  bool ok = false;
  std::string why = "not called";
  sim.robot().go_to("r2", [&](bool o, std::string w) { ok = o, why = std::move(w); });
  sim.run_until(60'000);
  EXPECT_TRUE(ok) << why;
  EXPECT_EQ(room_name_at(home, sim.world().position(Agent::robot)), "r2");
  ASSERT_EQ(sim.log().of_kind("robot-sidestep").size(), 1u);
  EXPECT_EQ(sim.log().of_kind("robot-sidestep")[0].detail("command"), "go-to");
  EXPECT_NEAR(distance(sim.world().position(Agent::human), {2.45, 2.02}), 0, 0.05) << "she was not pushed away";
}

TEST(Sidestep, ARobotSheStopsInTheDoorwayIsBlocked) {
  const FloorPlan home = test::three_rooms();
  HomeSim sim(home, HomeSimDef{});
  sim.world().place(Agent::robot, {3.0, 2});
  sim.world().place(Agent::human, {3.9, 2});  // in d12
  bool ok = true;
  std::string why;
  sim.robot().go_to("r2", [&](bool o, std::string w) { ok = o, why = std::move(w); });
  sim.run_until(60'000);
  EXPECT_FALSE(ok);
  EXPECT_EQ(why, "blocked");
  EXPECT_TRUE(sim.log().of_kind("robot-sidestep").empty());
}

}  // namespace
}  // namespace cohabit::sim
