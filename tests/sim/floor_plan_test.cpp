#include "sim/floor_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

using test::door;
using test::rect_room;

/// Two 4 m rooms side by side with a door, a chair and a dock; every element
/// has a distinct source position so tests can check it is passed through.
FloorPlan two_rooms() {
  FloorPlan p;
  p.rooms = {rect_room("a", 0, 0, 4, 4), rect_room("b", 4, 0, 8, 4)};
  p.rooms[0].line = 2, p.rooms[0].col = 5;
  p.rooms[1].line = 3, p.rooms[1].col = 5;
  p.doors = {door("ab", "a", "b", {4, 2}, 0.9)};
  p.doors[0].line = 5, p.doors[0].col = 5;
  p.items = {Item{"chair", ItemKind::chair, {1, 1}, Vec2{0.5, 0.5}, 7, 5}};
  p.dock = Dock{{7, 1}, "b", 9, 7};
  return p;
}

/// The errors whose message contains `needle`.
std::vector<PlanError> matching(const std::vector<PlanError>& errors, const std::string& needle) {
  std::vector<PlanError> out;
  for (const PlanError& e : errors) {
    if (e.message.find(needle) != std::string::npos) out.push_back(e);
  }
  return out;
}

std::string dump(const std::vector<PlanError>& errors) {
  std::string s;
  for (const PlanError& e : errors) {
    s += std::to_string(e.line) + ":" + std::to_string(e.col) + ": " + e.message + "\n";
  }
  return s;
}

/// Expects exactly one error containing `needle`, at line:col.
void expect_error(const FloorPlan& plan, const std::string& needle, int line, int col) {
  const std::vector<PlanError> errors = validate(plan);
  const std::vector<PlanError> hits = matching(errors, needle);
  ASSERT_EQ(hits.size(), 1u) << "looking for \"" << needle << "\" in:\n" << dump(errors);
  EXPECT_EQ(hits[0].line, line) << hits[0].message;
  EXPECT_EQ(hits[0].col, col) << hits[0].message;
}

TEST(FloorPlanValidate, ShippedHomesAndTheFixtureAreValid) {
  for (const test::ShippedHome& home : test::shipped_homes()) {
    EXPECT_EQ(dump(validate(home.plan)), "") << home.file;
  }
  EXPECT_EQ(dump(validate(two_rooms())), "");
}

TEST(FloorPlanValidate, NoRooms) {
  const std::vector<PlanError> errors = validate(FloorPlan{});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "the floor plan has no rooms");
}

TEST(FloorPlanValidate, OverlappingRectangles) {
  FloorPlan p = two_rooms();
  p.rooms[1].outline = polygon_from_rect(Rect{3, 0, 8, 4});
  expect_error(p, "room 'b' overlaps room 'a' (by 4 square metres)", 3, 5);
}

TEST(FloorPlanValidate, OverlappingPolygons) {
  FloorPlan p = two_rooms();
  // Convex against concave: exact area by clipping.
  p.rooms[1].outline = Polygon{{{3, 1}, {8, 1}, {8, 4}, {6, 4}, {6, 2}, {3, 2}}};
  expect_error(p, "room 'b' overlaps room 'a' (by 1 square metres)", 3, 5);
  // Two concave rooms: vertex and edge tests, no area.
  p.rooms[0].outline = Polygon{{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}};
  p.rooms[1].outline = Polygon{{{3, 1}, {8, 1}, {8, 4}, {6, 4}, {6, 3}, {3, 3}}};
  expect_error(p, "room 'b' overlaps room 'a'", 3, 5);
  // Rooms that only share a wall do not overlap.
  EXPECT_TRUE(matching(validate(two_rooms()), "overlaps").empty());
}

TEST(FloorPlanValidate, DegenerateRooms) {
  FloorPlan p = two_rooms();
  p.rooms.push_back(rect_room("flat", 0, 5, 4, 5));
  p.rooms.back().line = 4, p.rooms.back().col = 3;
  expect_error(p, "room 'flat' is degenerate: its area is 0", 4, 3);

  p.rooms.back().outline = Polygon{{{0, 5}, {1, 5}}};
  expect_error(p, "room 'flat' has 2 vertices; a room needs at least 3", 4, 3);

  p.rooms.back().outline = Polygon{{{0, 5}, {3, 7}, {3, 5}, {0, 8}}};
  expect_error(p, "room 'flat' has an outline that crosses itself", 4, 3);

  p.rooms.back().outline = Polygon{{{0, 5}, {std::numeric_limits<double>::quiet_NaN(), 5}, {0, 7}}};
  expect_error(p, "room 'flat' has a vertex that is not a finite point", 4, 3);
}

TEST(FloorPlanValidate, DoorNamingUnknownOrSameRoom) {
  FloorPlan p = two_rooms();
  p.doors[0].rooms[1] = "cellar";
  expect_error(p, "door 'ab' names unknown room 'cellar'", 5, 5);
  p.doors[0].rooms = {"a", "a"};
  expect_error(p, "door 'ab' joins room 'a' to itself", 5, 5);
}

TEST(FloorPlanValidate, DoorOffTheSharedWall) {
  FloorPlan p = two_rooms();
  p.doors[0].center = {3, 2};
  expect_error(p, "door 'ab' at (3, 2) is not on a wall of room 'a'", 5, 5);
  p.doors[0].center = {2, 0};  // on a's outer wall, not b's
  expect_error(p, "door 'ab' at (2, 0) is not on a wall of room 'b'", 5, 5);
  // On a wall of each, but not one they share: rooms meeting only at a corner.
  FloorPlan q = two_rooms();
  q.rooms[1].outline = polygon_from_rect(Rect{4, 4, 8, 8});
  q.doors[0].center = {4, 4};
  expect_error(q, "door 'ab' at (4, 4) is not on a wall shared by rooms 'a' and 'b'", 5, 5);
}

TEST(FloorPlanValidate, DoorThatDoesNotFitOrHasNoWidth) {
  FloorPlan p = two_rooms();
  p.doors[0].center = {4, 3.8};
  expect_error(p, "door 'ab' (width 0.9 m) at (4, 3.8) does not fit on the wall shared by", 5, 5);
  p.doors[0].center = {4, 2};
  p.doors[0].width = 0;
  expect_error(p, "door 'ab' has width 0; a door's width must be positive", 5, 5);
}

TEST(FloorPlanValidate, ItemsOutsideRoomsOrBadlySized) {
  FloorPlan p = two_rooms();
  p.items[0].position = {-1, 1};
  expect_error(p, "item 'chair' at (-1, 1) is outside every room", 7, 5);
  p.items[0].position = {1, 1};
  p.items[0].size = Vec2{0, 0.5};
  expect_error(p, "item 'chair' has size (0, 0.5); width and depth must be positive", 7, 5);
  p.items[0].size = Vec2{3, 0.5};
  expect_error(p, "item 'chair' (3 x 0.5 m) at (1, 1) sticks out of room 'a'", 7, 5);
  p.items[0].size.reset();
  EXPECT_EQ(dump(validate(p)), "") << "size is optional";
}

TEST(FloorPlanValidate, DockOutsideOrInAnotherRoom) {
  FloorPlan p = two_rooms();
  p.dock->position = {9, 1};
  expect_error(p, "the dock at (9, 1) is outside every room", 9, 7);
  p.dock->position = {1, 3};
  expect_error(p, "the dock at (1, 3) is not in room 'b' but in room 'a'", 9, 7);
  p.dock->room = "garage";
  expect_error(p, "the dock names unknown room 'garage'", 9, 7);
  p.dock->room = "";
  EXPECT_EQ(dump(validate(p)), "") << "the dock's room is optional";
}

TEST(FloorPlanValidate, UnreachableRoom) {
  FloorPlan p = two_rooms();
  p.rooms.push_back(rect_room("attic", 0, 4, 4, 8));
  p.rooms.back().line = 4, p.rooms.back().col = 5;
  expect_error(p, "room 'attic' cannot be reached from room 'a' through doors", 4, 5);
  p.doors.push_back(door("hatch", "a", "attic", {2, 4}, 0.8));
  EXPECT_EQ(dump(validate(p)), "");
}

TEST(FloorPlanValidate, DuplicateAndMissingNames) {
  FloorPlan p = two_rooms();
  p.rooms[1].name = "a";
  expect_error(p, "room 'a' has the same name as the room at line 2, column 5", 3, 5);
  FloorPlan q = two_rooms();
  q.items[0].name = "ab";
  expect_error(q, "item 'ab' has the same name as the door at line 5, column 5", 7, 5);
  q.items[0].name = "";
  expect_error(q, "item number 1 has no name", 7, 5);
}

TEST(FloorPlanValidate, ReportsEveryErrorAtOnce) {
  FloorPlan p = two_rooms();
  p.doors[0].rooms[1] = "cellar";                   // unknown room (and b unreachable)
  p.items[0].position = {20, 20};                   // outside
  p.dock->room = "garage";                          // unknown room
  p.rooms.push_back(rect_room("a", 10, 10, 10, 12));  // duplicate, degenerate, unreachable
  p.rooms.back().line = 4, p.rooms.back().col = 5;
  const std::vector<PlanError> errors = validate(p);
  EXPECT_EQ(errors.size(), 7u) << dump(errors);
  for (const PlanError& e : errors) EXPECT_GT(e.line, 0) << e.message;
}

TEST(FloorPlanQueries, RoomAt) {
  const FloorPlan home = test::peis_home();
  EXPECT_EQ(room_at(home, {1, 1}), room_index(home, "livingroom"));
  EXPECT_EQ(room_at(home, {7.5, 7}), room_index(home, "hall"));
  EXPECT_EQ(room_at(home, {11, 4}), room_index(home, "kitchen"));
  EXPECT_EQ(room_at(home, {11, 1}), -1) << "below the kitchen, outside the flat";
  EXPECT_EQ(room_at(home, {-0.5, 2}), -1);
  EXPECT_EQ(room_at(home, {2, 4}), room_index(home, "livingroom")) << "shared wall: first room";
  EXPECT_EQ(room_index(home, "garage"), -1);
}

TEST(FloorPlanQueries, DoorFrameFacesFromFirstRoomToSecond) {
  const FloorPlan home = test::three_rooms();
  const std::optional<DoorFrame> d12 = door_frame(home, 0);
  ASSERT_TRUE(d12.has_value());
  EXPECT_EQ(d12->room_a, 0);
  EXPECT_EQ(d12->room_b, 1);
  EXPECT_NEAR(d12->normal.x, 1.0, 1e-12);
  EXPECT_NEAR(d12->normal.y, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(d12->along.y), 1.0, 1e-12);
  const std::optional<DoorFrame> d23 = door_frame(home, 1);
  ASSERT_TRUE(d23.has_value());
  EXPECT_NEAR(d23->normal.y, 1.0, 1e-12) << "r2 is below r3";
  std::string why;
  EXPECT_FALSE(door_frame(home, 7, &why).has_value());
  EXPECT_EQ(why, "no door number 7");
}

TEST(FloorPlanQueries, DoorGraph) {
  const FloorPlan home = test::five_rooms();
  const DoorGraph g = door_graph(home);
  ASSERT_EQ(g.size(), 5u);
  const auto neighbours = [&](int room) {
    std::vector<int> out;
    for (const DoorLink& l : g[static_cast<std::size_t>(room)]) out.push_back(l.room);
    return out;
  };
  EXPECT_EQ(neighbours(0), (std::vector<int>{1, 3}));     // r1: r2, r4
  EXPECT_EQ(neighbours(3), (std::vector<int>{0, 4}));     // r4: r1, r5
  EXPECT_EQ(neighbours(4), (std::vector<int>{2, 3}));     // r5: r3, r4
  EXPECT_EQ(g[4][1].door, 4) << "r5 reaches r4 through d45";
}

/// Total length of the segments.
double total_length(const std::vector<Segment>& segments) {
  double sum = 0;
  for (const Segment& s : segments) sum += length(s);
  return sum;
}

TEST(FloorPlanWalls, SharedWallsOnceAndDoorsLeftOpen) {
  const FloorPlan home = test::three_rooms();
  const std::vector<Segment> w = walls(home);
  // Three 16 m outlines, minus two shared 4 m walls, minus two 0.9 m doors.
  EXPECT_NEAR(total_length(w), 48.0 - 8.0 - 1.8, 1e-9);
  for (std::size_t i = 0; i < w.size(); ++i) {
    for (std::size_t j = i + 1; j < w.size(); ++j) {
      const Segment& a = w[i];
      const Segment& b = w[j];
      const Vec2 u = normalized(a.b - a.a);
      const bool collinear = std::abs(cross(u, b.a - a.a)) < 1e-9 && std::abs(cross(u, b.b - a.a)) < 1e-9;
      if (!collinear) continue;
      const double lo = std::max(std::min(dot(b.a - a.a, u), dot(b.b - a.a, u)), 0.0);
      const double hi = std::min(std::max(dot(b.a - a.a, u), dot(b.b - a.a, u)), length(a));
      EXPECT_LE(hi - lo, 1e-9) << "wall pieces " << i << " and " << j << " overlap";
    }
  }
}

TEST(FloorPlanWalls, OpeningsAtEveryDoorAndOutlinesOtherwiseClosed) {
  for (const test::ShippedHome& home : test::shipped_homes()) {
    const std::vector<Segment> w = walls(home.plan);
    const auto on_wall = [&](Vec2 p) {
      for (const Segment& s : w) {
        if (distance_to_segment(p, s) < 1e-9) return true;
      }
      return false;
    };
    std::vector<DoorFrame> frames;
    for (std::size_t i = 0; i < home.plan.doors.size(); ++i) {
      const std::optional<DoorFrame> f = door_frame(home.plan, i);
      ASSERT_TRUE(f.has_value()) << home.file << " door " << i;
      frames.push_back(*f);
      // Open across the whole width, closed just beyond it.
      const double half = f->width / 2;
      for (int k = -20; k <= 20; ++k) {
        const double t = (half - 0.01) * k / 20.0;
        EXPECT_FALSE(on_wall(f->center + f->along * t)) << home.file << " door " << i << " t=" << t;
      }
      EXPECT_TRUE(on_wall(f->center + f->along * (half + 0.01))) << home.file << " door " << i;
      EXPECT_TRUE(on_wall(f->center - f->along * (half + 0.01))) << home.file << " door " << i;
    }
    // Every other point of every outline is on a wall.
    for (const Room& r : home.plan.rooms) {
      for (const Segment& e : edges(r.outline)) {
        for (double t = 0.0; t <= 1.0; t += 1.0 / 64) {
          const Vec2 p = e.a + (e.b - e.a) * t;
          bool in_door = false;
          for (const DoorFrame& f : frames) {
            in_door = in_door || (distance(p, f.center) < f.width / 2 + 1e-9 &&
                                  std::abs(dot(p - f.center, f.normal)) < 1e-9);
          }
          if (!in_door) {
            EXPECT_TRUE(on_wall(p)) << home.file << " " << r.name << " " << to_string(p);
          }
        }
      }
    }
  }
}

TEST(FloorPlan, ItemKindNames) {
  for (ItemKind k : kItemKinds) EXPECT_EQ(item_kind_from_string(to_string(k)), k);
  EXPECT_EQ(to_string(ItemKind::tv), "tv");
  EXPECT_FALSE(item_kind_from_string("sofa").has_value());
}

}  // namespace
}  // namespace cohabit::sim
