// Plane geometry for the simulated home.
//
// Everything the floor plan, the navigator and the physics world share about
// shapes lives here: points and vectors (Vec2, metres, x to the right and y
// up), line segments (walls, path legs), axis-aligned rectangles (how most
// rooms are written down) and simple polygons (how every room is stored).
// The functions are plain value computations in double precision; nothing
// here knows about rooms, doors or Box2D. Tolerances are explicit arguments
// where a caller has to choose one; the default kGeometryEps suits
// coordinates given with a few decimals, as in the home files.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace cohabit::sim {

/// Default tolerance, in metres, for "on the boundary" and "collinear" tests.
inline constexpr double kGeometryEps = 1e-6;

/// A point or a vector in the plane, in metres.
struct Vec2 {
  double x = 0.0;  ///< metres, to the right
  double y = 0.0;  ///< metres, up

  /// Component-wise sum.
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
  /// Component-wise difference.
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
  /// Negation.
  friend constexpr Vec2 operator-(Vec2 a) noexcept { return {-a.x, -a.y}; }
  /// Scaling by a factor.
  friend constexpr Vec2 operator*(Vec2 a, double k) noexcept { return {a.x * k, a.y * k}; }
  /// Scaling by a factor.
  friend constexpr Vec2 operator*(double k, Vec2 a) noexcept { return {a.x * k, a.y * k}; }
  /// Division by a (non-zero) factor.
  friend constexpr Vec2 operator/(Vec2 a, double k) noexcept { return {a.x / k, a.y / k}; }
  /// Exact (bitwise for finite values) equality.
  friend constexpr bool operator==(Vec2, Vec2) noexcept = default;
};

/// Dot product.
[[nodiscard]] constexpr double dot(Vec2 a, Vec2 b) noexcept { return a.x * b.x + a.y * b.y; }

/// z component of the 3-D cross product: > 0 when b is counter-clockwise of a.
[[nodiscard]] constexpr double cross(Vec2 a, Vec2 b) noexcept { return a.x * b.y - a.y * b.x; }

/// `a` turned a quarter turn counter-clockwise.
[[nodiscard]] constexpr Vec2 perp(Vec2 a) noexcept { return {-a.y, a.x}; }

/// Euclidean length.
[[nodiscard]] inline double length(Vec2 a) noexcept { return std::hypot(a.x, a.y); }

/// Euclidean distance between two points.
[[nodiscard]] inline double distance(Vec2 a, Vec2 b) noexcept { return length(a - b); }

/// `a` scaled to unit length; the zero vector stays zero.
[[nodiscard]] inline Vec2 normalized(Vec2 a) noexcept {
  const double n = length(a);
  return n > 0.0 ? a / n : Vec2{};
}

/// True if both coordinates are finite (neither NaN nor infinite).
[[nodiscard]] inline bool is_finite(Vec2 a) noexcept { return std::isfinite(a.x) && std::isfinite(a.y); }

/// The shortest decimal text that reads back as `v` ("0.9", "-2", "1e+20").
[[nodiscard]] std::string format_number(double v);

/// "(x, y)" with both coordinates as format_number() writes them.
[[nodiscard]] std::string to_string(Vec2 a);

/// A straight line segment from `a` to `b`.
struct Segment {
  Vec2 a;  ///< first end
  Vec2 b;  ///< second end
};

/// Length of a segment.
[[nodiscard]] inline double length(const Segment& s) noexcept { return distance(s.a, s.b); }

/// The point of segment `s` closest to `p` (`s.a` when the segment is a point).
[[nodiscard]] Vec2 closest_point_on_segment(Vec2 p, const Segment& s) noexcept;

/// Distance from `p` to the closest point of segment `s`.
[[nodiscard]] double distance_to_segment(Vec2 p, const Segment& s) noexcept;

/// True if the two segments share at least one point, counting points within
/// `tol` of each other as shared (touching ends, collinear overlap included).
[[nodiscard]] bool segments_intersect(const Segment& s, const Segment& t,
                                      double tol = kGeometryEps) noexcept;

/// True if the segments cross properly: their interiors meet in exactly one
/// point and neither touches the other's line only at an end.
[[nodiscard]] bool segments_cross(const Segment& s, const Segment& t) noexcept;

/// An axis-aligned rectangle [x0, x1] x [y0, y1]; well formed when x0 < x1
/// and y0 < y1.
struct Rect {
  double x0 = 0.0;  ///< left
  double y0 = 0.0;  ///< bottom
  double x1 = 0.0;  ///< right
  double y1 = 0.0;  ///< top
};

/// Area of a rectangle; 0 (never negative) for a malformed one.
[[nodiscard]] double area(const Rect& r) noexcept;

/// Area of the intersection of two rectangles (0 if they only touch).
[[nodiscard]] double intersection_area(const Rect& a, const Rect& b) noexcept;

/// A simple polygon given by its vertices in order (either orientation); the
/// closing edge from the last vertex back to the first is implicit.
struct Polygon {
  std::vector<Vec2> vertices;  ///< in order, not repeating the first at the end
};

/// The rectangle as a counter-clockwise polygon starting at (x0, y0).
[[nodiscard]] Polygon polygon_from_rect(const Rect& r);

/// The rectangle a polygon describes, if it has four vertices forming an
/// axis-aligned rectangle of positive area.
[[nodiscard]] std::optional<Rect> as_rect(const Polygon& p);

/// The edges of a polygon, edge i running from vertex i to vertex i+1.
[[nodiscard]] std::vector<Segment> edges(const Polygon& p);

/// Shoelace area: positive for counter-clockwise vertex order.
[[nodiscard]] double signed_area(const Polygon& p) noexcept;

/// Absolute area.
[[nodiscard]] double area(const Polygon& p) noexcept;

/// Centroid of the enclosed region (the vertex mean if the area is zero).
[[nodiscard]] Vec2 centroid(const Polygon& p) noexcept;

/// A point well inside the polygon: the centroid when that is inside,
/// otherwise the middle of the widest inside stretch of the horizontal line
/// through the centroid.
[[nodiscard]] Vec2 interior_point(const Polygon& p);

/// Distance from `q` to the nearest point of the polygon's outline.
[[nodiscard]] double distance_to_boundary(const Polygon& p, Vec2 q) noexcept;

/// `q` moved inside the polygon until it is at least `clearance` from its outline: pushed
/// straight away from the nearest point of the outline, at most kClearPasses times (a corner
/// needs two pushes, one per wall). `q` itself when it already is that far in, or when no such
/// point is found (a room narrower than twice the clearance, or `q` outside the polygon).
[[nodiscard]] Vec2 clear_of_outline(const Polygon& p, Vec2 q, double clearance);

/// The most pushes clear_of_outline() makes.
inline constexpr int kClearPasses = 8;

/// True if `q` is inside the polygon or within `tol` of its outline.
[[nodiscard]] bool contains(const Polygon& p, Vec2 q, double tol = kGeometryEps) noexcept;

/// True if `q` is inside the polygon and farther than `tol` from its outline.
[[nodiscard]] bool contains_strictly(const Polygon& p, Vec2 q, double tol = kGeometryEps) noexcept;

/// True if every turn goes the same way (collinear vertices allowed).
[[nodiscard]] bool is_convex(const Polygon& p) noexcept;

/// True if at least three vertices and no two non-adjacent edges meet (and
/// adjacent edges meet only at their shared vertex).
[[nodiscard]] bool is_simple(const Polygon& p) noexcept;

/// Area of the part of `subject` (any simple polygon) inside `clip`, which
/// must be convex (Sutherland-Hodgman clipping).
[[nodiscard]] double clipped_area(const Polygon& subject, const Polygon& clip);

}  // namespace cohabit::sim
