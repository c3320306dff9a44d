// Where the human stands at an item (sim::standing_spot, sim::clear_of_outline): in front of a
// sink on the wall, not in the wall; a corner pushes both ways; spots already clear, rooms too
// narrow and points outside stay as they are.
#include <gtest/gtest.h>

#include "sim/geometry.h"
#include "sim/human.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

const Polygon kRoom = polygon_from_rect({0, 0, 4, 3});

TEST(StandingSpot, APointNearAWallIsPushedOffIt) {
  const Vec2 p = clear_of_outline(kRoom, {2.0, 2.9}, 0.4);
  EXPECT_DOUBLE_EQ(p.x, 2.0);
  EXPECT_NEAR(p.y, 2.6, 1e-9);
  EXPECT_TRUE(contains_strictly(kRoom, p, 0.4 - 1e-9));
}

TEST(StandingSpot, ACornerPushesBothWays) {
  const Vec2 p = clear_of_outline(kRoom, {3.95, 0.1}, 0.4);
  EXPECT_NEAR(p.x, 3.6, 1e-9);
  EXPECT_NEAR(p.y, 0.4, 1e-9);
}

TEST(StandingSpot, ClearNarrowAndOutsidePointsStay) {
  EXPECT_EQ(clear_of_outline(kRoom, {2.0, 1.5}, 0.4), (Vec2{2.0, 1.5}));
  const Polygon corridor = polygon_from_rect({0, 0, 10, 0.6});
  EXPECT_EQ(clear_of_outline(corridor, {5.0, 0.1}, 0.4), (Vec2{5.0, 0.1})) << "0.6 m is too narrow for 0.4 m each side";
  EXPECT_EQ(clear_of_outline(kRoom, {5.0, 1.0}, 0.4), (Vec2{5.0, 1.0}));
}

TEST(StandingSpot, TheHumanStandsInFrontOfTheSinkAndAtTheCouch) {
  const FloorPlan home = test::peis_home();
  // The sink's centre is 0.3 m from the bathroom's north wall: less than her radius and the
  // wall's thickness; she stands 0.25 + kWallStandOff from it.
  const auto sink = standing_spot(home, "sink", 0.25);
  ASSERT_TRUE(sink.has_value());
  EXPECT_NEAR(sink->at.y, 8.0 - 0.25 - kWallStandOff, 1e-9);
  EXPECT_DOUBLE_EQ(sink->at.x, 5.9);
  EXPECT_EQ(home.rooms[static_cast<std::size_t>(sink->room)].name, "bathroom");
  // The couch is far enough from every wall: she sits on it, where it is.
  const auto couch = standing_spot(home, "couch", 0.25);
  ASSERT_TRUE(couch.has_value());
  EXPECT_EQ(couch->at, (Vec2{3.0, 0.6}));
  // A room is entered at its interior point, as resolve_place() gives it.
  EXPECT_EQ(standing_spot(home, "kitchen", 0.25)->at, resolve_place(home, "kitchen")->at);
  EXPECT_FALSE(standing_spot(home, "attic", 0.25).has_value());
}

}  // namespace
}  // namespace cohabit::sim
