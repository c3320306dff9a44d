#include "sim/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

namespace cohabit::sim {
namespace {

const Polygon kSquare = polygon_from_rect(Rect{0, 0, 2, 2});
// An L: 4 x 2 bar with a 2 x 2 arm on top of its left half (area 12).
const Polygon kEll{{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}};

TEST(Geometry, VectorArithmetic) {
  const Vec2 a{1, 2};
  const Vec2 b{3, -1};
  EXPECT_EQ(a + b, (Vec2{4, 1}));
  EXPECT_EQ(a - b, (Vec2{-2, 3}));
  EXPECT_EQ(a * 2.0, (Vec2{2, 4}));
  EXPECT_EQ(2.0 * a, (Vec2{2, 4}));
  EXPECT_EQ(a / 2.0, (Vec2{0.5, 1}));
  EXPECT_EQ(-a, (Vec2{-1, -2}));
  EXPECT_DOUBLE_EQ(dot(a, b), 1.0);
  EXPECT_DOUBLE_EQ(cross(a, b), -7.0);
  EXPECT_EQ(perp(Vec2{1, 0}), (Vec2{0, 1}));
  EXPECT_DOUBLE_EQ(length(Vec2{3, 4}), 5.0);
  EXPECT_DOUBLE_EQ(distance(Vec2{1, 1}, Vec2{4, 5}), 5.0);
  EXPECT_EQ(normalized(Vec2{0, 0}), (Vec2{0, 0}));
  EXPECT_DOUBLE_EQ(length(normalized(Vec2{3, -7})), 1.0);
  EXPECT_TRUE(is_finite(a));
  EXPECT_FALSE(is_finite(Vec2{std::numeric_limits<double>::quiet_NaN(), 0}));
  EXPECT_FALSE(is_finite(Vec2{0, std::numeric_limits<double>::infinity()}));
}

TEST(Geometry, FormatsNumbersShortestAndExact) {
  EXPECT_EQ(format_number(0.9), "0.9");
  EXPECT_EQ(format_number(4.0), "4");
  EXPECT_EQ(format_number(-6.5), "-6.5");
  EXPECT_EQ(to_string(Vec2{2, 0.45}), "(2, 0.45)");
}

TEST(Geometry, SegmentDistanceAndIntersection) {
  const Segment s{{0, 0}, {4, 0}};
  EXPECT_DOUBLE_EQ(distance_to_segment({2, 3}, s), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({-3, 4}, s), 5.0);  // beyond the end
  EXPECT_DOUBLE_EQ(distance_to_segment({1, 1}, Segment{{1, 0}, {1, 0}}), 1.0);

  const Segment crossing{{2, -1}, {2, 1}};
  const Segment touching{{2, 0}, {2, 1}};
  const Segment apart{{5, -1}, {5, 1}};
  const Segment overlap{{3, 0}, {6, 0}};
  EXPECT_TRUE(segments_cross(s, crossing));
  EXPECT_TRUE(segments_intersect(s, crossing));
  EXPECT_FALSE(segments_cross(s, touching)) << "an end on the other segment is not a proper crossing";
  EXPECT_TRUE(segments_intersect(s, touching));
  EXPECT_FALSE(segments_cross(s, apart));
  EXPECT_FALSE(segments_intersect(s, apart));
  EXPECT_FALSE(segments_cross(s, overlap));
  EXPECT_TRUE(segments_intersect(s, overlap));
}

TEST(Geometry, RectangleAreasAndIntersections) {
  EXPECT_DOUBLE_EQ(area(Rect{0, 0, 3, 2}), 6.0);
  EXPECT_DOUBLE_EQ(area(Rect{3, 0, 0, 2}), 0.0) << "malformed rectangles have no area";
  EXPECT_DOUBLE_EQ(intersection_area(Rect{0, 0, 2, 2}, Rect{1, 1, 3, 3}), 1.0);
  EXPECT_DOUBLE_EQ(intersection_area(Rect{0, 0, 2, 2}, Rect{2, 0, 4, 2}), 0.0) << "sharing a wall";
  EXPECT_DOUBLE_EQ(intersection_area(Rect{0, 0, 2, 2}, Rect{5, 5, 6, 6}), 0.0);
}

TEST(Geometry, RectanglePolygonRoundTrip) {
  const Rect r{1, 2, 4, 6};
  const Polygon p = polygon_from_rect(r);
  ASSERT_EQ(p.vertices.size(), 4u);
  EXPECT_GT(signed_area(p), 0.0) << "counter-clockwise";
  const std::optional<Rect> back = as_rect(p);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->x0, 1.0);
  EXPECT_EQ(back->y0, 2.0);
  EXPECT_EQ(back->x1, 4.0);
  EXPECT_EQ(back->y1, 6.0);
  EXPECT_FALSE(as_rect(kEll).has_value());
  EXPECT_FALSE(as_rect(Polygon{{{0, 0}, {2, 0}, {3, 2}, {0, 2}}}).has_value()) << "not axis-aligned";
  EXPECT_FALSE(as_rect(Polygon{{{0, 0}, {2, 0}, {0, 0}, {2, 0}}}).has_value());
}

TEST(Geometry, PolygonAreaCentroidAndOrientation) {
  EXPECT_DOUBLE_EQ(area(kSquare), 4.0);
  EXPECT_DOUBLE_EQ(area(kEll), 12.0);
  Polygon cw = kEll;
  std::reverse(cw.vertices.begin(), cw.vertices.end());
  EXPECT_DOUBLE_EQ(signed_area(cw), -12.0);
  EXPECT_DOUBLE_EQ(area(cw), 12.0);

  const Vec2 c = centroid(kSquare);
  EXPECT_DOUBLE_EQ(c.x, 1.0);
  EXPECT_DOUBLE_EQ(c.y, 1.0);
  // L = bar (8 m², centre (2, 1)) + arm (4 m², centre (1, 3)).
  const Vec2 l = centroid(kEll);
  EXPECT_NEAR(l.x, (8 * 2.0 + 4 * 1.0) / 12, 1e-12);
  EXPECT_NEAR(l.y, (8 * 1.0 + 4 * 3.0) / 12, 1e-12);
  const Vec2 lcw = centroid(cw);
  EXPECT_NEAR(lcw.x, l.x, 1e-12);
  EXPECT_NEAR(lcw.y, l.y, 1e-12);
}

TEST(Geometry, PointInPolygon) {
  EXPECT_TRUE(contains(kEll, {1, 1}));
  EXPECT_TRUE(contains(kEll, {1, 3.5}));
  EXPECT_FALSE(contains(kEll, {3, 3})) << "the missing corner of the L";
  EXPECT_FALSE(contains(kEll, {-0.1, 1}));
  EXPECT_TRUE(contains(kEll, {4, 1})) << "the outline counts as inside";
  EXPECT_FALSE(contains_strictly(kEll, {4, 1}));
  EXPECT_TRUE(contains_strictly(kEll, {3.9, 1}));
  EXPECT_TRUE(contains(kEll, {4.05, 1}, 0.1)) << "within tolerance of the outline";
  EXPECT_FALSE(contains(Polygon{{{0, 0}, {1, 0}}}, {0.5, 0})) << "fewer than 3 vertices";
  EXPECT_DOUBLE_EQ(distance_to_boundary(kSquare, {1, 0.5}), 0.5);
}

TEST(Geometry, InteriorPointFallsBackWhenCentroidIsOutside) {
  EXPECT_EQ(interior_point(kSquare), (Vec2{1, 1}));
  // A U whose centroid lies in the gap between its arms.
  const Polygon u{{{0, 0}, {6, 0}, {6, 4}, {5, 4}, {5, 1}, {1, 1}, {1, 4}, {0, 4}}};
  ASSERT_FALSE(contains(u, centroid(u)));
  EXPECT_TRUE(contains_strictly(u, interior_point(u), 0.2));
}

TEST(Geometry, ConvexityAndSimplicity) {
  EXPECT_TRUE(is_convex(kSquare));
  EXPECT_FALSE(is_convex(kEll));
  EXPECT_TRUE(is_convex(Polygon{{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}})) << "collinear vertex";
  EXPECT_TRUE(is_simple(kSquare));
  EXPECT_TRUE(is_simple(kEll));
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}})) << "bow tie";
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {2, 0}, {1, 0}, {1, 1}}})) << "folds back on itself";
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 1}}}));
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {2, 0}, {2, 0}, {0, 2}}})) << "repeated vertex";
}

TEST(Geometry, ClippedArea) {
  const Polygon shifted = polygon_from_rect(Rect{1, 1, 3, 3});
  EXPECT_NEAR(clipped_area(kSquare, shifted), 1.0, 1e-12);
  EXPECT_NEAR(clipped_area(kEll, polygon_from_rect(Rect{1, 1, 3, 3})), 3.0, 1e-12)
      << "concave subject against a convex clip";
  EXPECT_NEAR(clipped_area(kEll, polygon_from_rect(Rect{2, 2, 4, 4})), 0.0, 1e-12)
      << "only touching the L's inner corner";
  EXPECT_NEAR(clipped_area(kSquare, polygon_from_rect(Rect{2, 0, 4, 2})), 0.0, 1e-12);
  Polygon cw = shifted;
  std::reverse(cw.vertices.begin(), cw.vertices.end());
  EXPECT_NEAR(clipped_area(kSquare, cw), 1.0, 1e-12) << "either orientation";
}

TEST(Geometry, EdgesCloseThePolygon) {
  const std::vector<Segment> e = edges(kSquare);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e.back().a, (Vec2{0, 2}));
  EXPECT_EQ(e.back().b, (Vec2{0, 0}));
  double perimeter = 0;
  for (const Segment& s : e) perimeter += length(s);
  EXPECT_DOUBLE_EQ(perimeter, 8.0);
}

}  // namespace
}  // namespace cohabit::sim
