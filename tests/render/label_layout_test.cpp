// Placing labels (render/label_layout.h) on crafted crowded fields: no two labels meet, none
// covers a body but the one it names, all stay in the bounds, the soft rules choose among free
// spots, the smaller size and the scan are the fallbacks, and a full field leaves labels out
// rather than overlapping them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/label_layout.h"

namespace cohabit::render {
namespace {

LabelField open_field(float w = 400, float h = 300) {
  LabelField f;
  f.bounds = {0, 0, w, h};
  f.gap = 3;
  return f;
}

LabelRequest label_at(Point p, float w = 40, float h = 12, LabelSide side = LabelSide::below) {
  LabelRequest r;
  r.width = w;
  r.height = h;
  r.anchor = {p.x, p.y, p.x, p.y};
  r.side = side;
  return r;
}

/// Every placed label inside the bounds, off every body but its owner, and off every other.
void expect_clean(const std::vector<LabelRequest>& req, const std::vector<Placement>& got, const LabelField& f) {
  ASSERT_EQ(req.size(), got.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (!got[i].placed) continue;
    EXPECT_TRUE(got[i].box.inside(f.bounds)) << i;
    for (std::size_t j = i + 1; j < got.size(); ++j)
      if (got[j].placed) {
        EXPECT_FALSE(got[i].box.intersects(got[j].box)) << i << " and " << j;
      }
    for (std::size_t k = 0; k < f.bodies.size(); ++k)
      if (static_cast<int>(k) != req[i].owner) {
        EXPECT_FALSE(got[i].box.intersects(f.bodies[k])) << i << " on body " << k;
      }
  }
}

TEST(LabelLayout, BoxesMeetOnlyWhenTheirInteriorsDo) {
  const Box a{0, 0, 10, 10};
  EXPECT_TRUE(a.intersects({5, 5, 15, 15}));
  EXPECT_FALSE(a.intersects({10, 0, 20, 10})) << "touching edges";
  EXPECT_FALSE(a.intersects({11, 11, 20, 20}));
  EXPECT_FLOAT_EQ(box_gap(a, {13, 14, 20, 20}), 5.0F);
  EXPECT_FLOAT_EQ(box_gap(a, {5, 5, 6, 6}), 0.0F);
  EXPECT_TRUE(segment_hits_box({-5, 5}, {15, 5}, 1, a));
  EXPECT_FALSE(segment_hits_box({-5, 12}, {15, 12}, 1, a));
  EXPECT_TRUE(segment_hits_box({-5, 10.5F}, {15, 10.5F}, 1, a)) << "a wide wall reaches in";
  EXPECT_FALSE(segment_hits_box({-10, 5}, {-1, 30}, 0.5F, a)) << "a diagonal passing by";
}

TEST(LabelLayout, TheFirstSpotOnThePreferredSideWhenItIsFree) {
  const LabelField f = open_field();
  const auto got = place_labels({label_at({200, 100}, 40, 12, LabelSide::above)}, f);
  ASSERT_TRUE(got[0].placed);
  EXPECT_FLOAT_EQ(got[0].box.y1, 97.0F) << "just above the anchor, the gap between";
  EXPECT_FLOAT_EQ(got[0].box.center().x, 200.0F);
  EXPECT_FALSE(got[0].leader);
  EXPECT_FALSE(got[0].small);
  EXPECT_EQ(got[0].soft, 0);
}

TEST(LabelLayout, TwentyLabelsOnOnePointAllFitApart) {
  const LabelField f = open_field();
  std::vector<LabelRequest> req(20, label_at({200, 150}, 50, 12));
  const auto got = place_labels(req, f);
  expect_clean(req, got, f);
  for (const Placement& p : got) EXPECT_TRUE(p.placed);
  // The first ring holds twelve; the rest are farther out and point back to the anchor.
  EXPECT_FALSE(got[0].leader);
  EXPECT_TRUE(got[19].leader);
}

TEST(LabelLayout, BodiesAreAvoidedButTheOwnerMayBeCovered) {
  LabelField f = open_field();
  f.bodies = {{180, 100, 220, 140}, {170, 143, 230, 170}};  // an item, and a disc under it
  LabelRequest item = label_at({200, 120});
  item.anchor = f.bodies[0];
  item.owner = 0;
  item.preferred = {{180, 114, 220, 126}};  // inside the item
  LabelRequest other = label_at({200, 120});
  other.anchor = f.bodies[0];
  const std::vector<LabelRequest> req{item, other};
  const auto got = place_labels(req, f);
  expect_clean(req, got, f);
  EXPECT_FLOAT_EQ(got[0].box.y0, 114.0F) << "the item's name inside it";
  EXPECT_FALSE(got[1].box.intersects(f.bodies[0])) << "another label keeps off the item";
}

TEST(LabelLayout, ALabelAtTheEdgeIsPushedInside) {
  const LabelField f = open_field();
  const auto got = place_labels({label_at({2, 2}, 80, 12, LabelSide::above)}, f);
  ASSERT_TRUE(got[0].placed);
  EXPECT_TRUE(got[0].box.inside(f.bounds));
}

TEST(LabelLayout, StaysInItsRoomAndOffWallsWhenItCan) {
  LabelField f = open_field();
  // Two rooms side by side, the wall between them at x = 200.
  f.rooms = {{{0, 0}, {200, 0}, {200, 300}, {0, 300}}, {{200, 0}, {400, 0}, {400, 300}, {200, 300}}};
  f.walls = {{{200, 0}, {200, 300}}};
  f.wall_width = 4;
  // Anchored right at the wall, preferring the right side (the other room).
  LabelRequest r = label_at({196, 150}, 60, 12, LabelSide::right);
  r.room = 0;
  const auto got = place_labels({r}, f);
  ASSERT_TRUE(got[0].placed);
  EXPECT_EQ(got[0].soft, 0);
  EXPECT_LE(got[0].box.x1, 198.0F) << "on its own side of the wall";
}

TEST(LabelLayout, TheSmallerSizeWhenTheNormalOneFitsNowhereNear) {
  LabelField f = open_field(100, 40);
  LabelRequest r = label_at({50, 20}, 96, 30);
  r.small_width = 60;
  r.small_height = 10;
  f.bodies = {{40, 10, 60, 30}};
  const auto got = place_labels({r}, f);
  ASSERT_TRUE(got[0].placed);
  EXPECT_TRUE(got[0].small);
  EXPECT_FLOAT_EQ(got[0].box.width(), 60.0F);
  EXPECT_FALSE(got[0].box.intersects(f.bodies[0]));
}

TEST(LabelLayout, TheScanFindsTheLastFreeCornerFarAway) {
  LabelField f = open_field(400, 300);
  // Everything covered but a strip along the bottom right.
  f.bodies = {{0, 0, 400, 260}, {0, 260, 330, 300}};
  const auto got = place_labels({label_at({100, 100}, 60, 12)}, f);
  ASSERT_TRUE(got[0].placed);
  EXPECT_TRUE(got[0].leader);
  EXPECT_GE(got[0].box.x0, 330.0F);
  EXPECT_GE(got[0].box.y0, 260.0F);
}

TEST(LabelLayout, AFullFieldLeavesLabelsOutRatherThanOverlapping) {
  const LabelField f = open_field(120, 40);
  std::vector<LabelRequest> req(12, label_at({60, 20}, 50, 12));
  const auto got = place_labels(req, f);
  expect_clean(req, got, f);
  int placed = 0;
  for (const Placement& p : got) placed += p.placed ? 1 : 0;
  // The first two take the spots above and below the middle; what is left is too narrow a strip.
  EXPECT_GE(placed, 2);
  EXPECT_LT(placed, 12) << "twelve 50 x 12 labels cannot share 120 x 40";
  EXPECT_FALSE(got.back().placed);
}

TEST(LabelLayout, TheSameInputGivesTheSamePlaces) {
  LabelField f = open_field();
  f.bodies = {{150, 120, 250, 180}};
  std::vector<LabelRequest> req;
  for (int i = 0; i < 15; ++i)
    req.push_back(label_at({150.0F + 7.0F * static_cast<float>(i), 150}, 30.0F + static_cast<float>(i), 11,
                           static_cast<LabelSide>(i % 3)));
  const auto a = place_labels(req, f), b = place_labels(req, f);
  expect_clean(req, a, f);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].placed, b[i].placed);
    EXPECT_EQ(a[i].box.x0, b[i].box.x0);
    EXPECT_EQ(a[i].box.y0, b[i].box.y0);
  }
}

}  // namespace
}  // namespace cohabit::render
