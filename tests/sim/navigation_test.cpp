#include "sim/navigation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/floor_plan.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

void expect_near(Vec2 a, Vec2 b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol) << to_string(a) << " vs " << to_string(b);
  EXPECT_NEAR(a.y, b.y, tol) << to_string(a) << " vs " << to_string(b);
}

bool in_some_room(const FloorPlan& plan, Vec2 p) { return room_at(plan, p) >= 0; }

TEST(Navigation, PathLengthAndTravelTime) {
  EXPECT_DOUBLE_EQ(path_length({}), 0.0);
  EXPECT_DOUBLE_EQ(path_length({{0, 0}}), 0.0);
  EXPECT_DOUBLE_EQ(path_length({{0, 0}, {3, 4}, {3, 0}}), 9.0);
  EXPECT_EQ(travel_time_ms(3.0, 0.3), 10000);
  EXPECT_EQ(travel_time_ms(1.0, 1.0), 1000);
  EXPECT_EQ(travel_time_ms(0.0101, 1.0), 11) << "rounded up";
  EXPECT_EQ(travel_time_ms(0.0, 0.3), 0);
  EXPECT_THROW((void)travel_time_ms(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)travel_time_ms(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)travel_time_ms(std::nan(""), 1.0), std::invalid_argument);
}

TEST(Navigation, StraightLineWithinAConvexRoom) {
  const Navigator nav(test::three_rooms());
  const std::optional<Path> p = nav.plan({1, 1}, {3, 3});
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(p->length, std::sqrt(8.0));
  const std::optional<Path> same = nav.plan({1, 1}, {1, 1});
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->waypoints.size(), 1u);
  EXPECT_EQ(same->length, 0.0);
}

TEST(Navigation, PassesDoorsSquareOnAtClearance) {
  const Navigator nav(test::three_rooms(), NavigatorDef{0.4});
  EXPECT_EQ(nav.clearance(), 0.4);
  EXPECT_THROW((void)Navigator(test::three_rooms(), NavigatorDef{0.0}), std::invalid_argument);
  EXPECT_EQ(nav.node_count(), 4u) << "two approach points per door, no corners";
  const std::optional<Path> p = nav.plan({1, 1}, {6, 6});  // r1 -> r2 -> r3
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->waypoints.size(), 6u);
  expect_near(p->waypoints[0], {1, 1});
  expect_near(p->waypoints[1], {3.6, 2});  // d12, r1 side
  expect_near(p->waypoints[2], {4.4, 2});  // d12, r2 side
  expect_near(p->waypoints[3], {6, 3.6});  // d23, r2 side
  expect_near(p->waypoints[4], {6, 4.4});  // d23, r3 side
  expect_near(p->waypoints[5], {6, 6});
  EXPECT_NEAR(p->length, path_length(p->waypoints), 1e-12);
}

TEST(Navigation, NoRouteFromOutsideOrBetweenUnconnectedRooms) {
  const Navigator nav(test::three_rooms());
  EXPECT_FALSE(nav.plan({-1, 1}, {6, 6}).has_value());
  EXPECT_FALSE(nav.plan({1, 1}, {10, 10}).has_value());
  EXPECT_FALSE(nav.plan({std::nan(""), 1}, {1, 1}).has_value());
  FloorPlan split = test::three_rooms();
  split.doors.pop_back();  // r3 is cut off
  const Navigator cut(split);
  EXPECT_FALSE(cut.plan({1, 1}, {6, 6}).has_value());
  EXPECT_TRUE(cut.plan({1, 1}, {6, 1}).has_value());
}

TEST(Navigation, TakesTheShorterWayRoundALoop) {
  // five-rooms: r1 -> r5 either via r4 (d14, d45) or via r2, r3 (d12, d23, d35).
  const FloorPlan home = test::five_rooms();
  const Navigator nav(home);
  const std::optional<Path> up = nav.plan({3, 3.5}, {9, 5});
  ASSERT_TRUE(up.has_value());
  EXPECT_LE(up->waypoints.size(), 6u) << "through r4: two doors";
  const std::optional<Path> along = nav.plan({3.5, 0.5}, {11.5, 4.5});
  ASSERT_TRUE(along.has_value());
  for (const Vec2& w : along->waypoints) EXPECT_LT(w.y, 4.5 + 1e-9) << "stays low, via r2 and r3";
}

TEST(Navigation, TurnsAroundTheInnerCornerOfAnLShapedRoom) {
  const FloorPlan home = test::five_rooms();
  const Navigator nav(home);
  EXPECT_EQ(nav.node_count(), 11u) << "ten door points and one corner point";
  const std::optional<Path> p = nav.plan({1.5, 7.5}, {7, 5});  // top of r4's arm -> its far end
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->waypoints.size(), 3u);
  expect_near(p->waypoints[1], {3 - 0.35, 6 - 0.35});
  const std::vector<Segment> w = walls(home);
  for (std::size_t i = 1; i < p->waypoints.size(); ++i) {
    const Segment leg{p->waypoints[i - 1], p->waypoints[i]};
    for (const Segment& s : w) EXPECT_FALSE(segments_intersect(leg, s, 0.0));
    EXPECT_GE(distance_to_segment({3, 6}, leg), 0.9 * 0.35);
  }
}

TEST(Navigation, EveryLegOfEveryRouteStaysIndoorsAndOffTheWalls) {
  for (const test::ShippedHome& home : test::shipped_homes()) {
    const Navigator nav(home.plan);
    const std::vector<Segment> w = walls(home.plan);
    const std::vector<test::Place> places = test::places(home.plan);
    for (const test::Place& from : places) {
      for (const test::Place& to : places) {
        const std::string route = home.file + ": " + from.name + " -> " + to.name;
        const std::optional<Path> p = nav.plan(from.at, to.at);
        ASSERT_TRUE(p.has_value()) << route;
        expect_near(p->waypoints.front(), from.at);
        expect_near(p->waypoints.back(), to.at);
        EXPECT_GE(p->length, distance(from.at, to.at) - 1e-9) << route;
        for (std::size_t i = 1; i < p->waypoints.size(); ++i) {
          const Segment leg{p->waypoints[i - 1], p->waypoints[i]};
          for (const Segment& s : w) {
            EXPECT_FALSE(segments_intersect(leg, s, 0.0)) << route << " leg " << i;
          }
          for (int k = 0; k <= 20; ++k) {
            EXPECT_TRUE(in_some_room(home.plan, leg.a + (leg.b - leg.a) * (k / 20.0)))
                << route << " leg " << i;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace cohabit::sim
