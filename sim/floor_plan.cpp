#include "sim/floor_plan.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cohabit::sim {

namespace {

/// How far (metres) a door centre may lie off a wall and still be on it.
constexpr double kOnWall = 1e-6;

/// Wall pieces shorter than this are dropped from walls().
constexpr double kMinWallPiece = 1e-6;

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

/// Distance from `p` to the infinite line through `origin` along unit `u`.
double line_distance(Vec2 p, Vec2 origin, Vec2 u) noexcept { return std::abs(cross(u, p - origin)); }

/// True if segment `s` lies on the line through `origin` along unit `u`.
bool on_line(const Segment& s, Vec2 origin, Vec2 u) noexcept {
  return line_distance(s.a, origin, u) <= kOnWall && line_distance(s.b, origin, u) <= kOnWall;
}

/// Parameter interval [lo, hi] that `s` covers on the line origin + t * u.
std::pair<double, double> project(const Segment& s, Vec2 origin, Vec2 u) noexcept {
  const double ta = dot(s.a - origin, u);
  const double tb = dot(s.b - origin, u);
  return {std::min(ta, tb), std::max(ta, tb)};
}

}  // namespace

bool within_limits(Vec2 p) noexcept {
  return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate;  // false for NaN too
}

std::string_view to_string(ItemKind kind) noexcept {
  switch (kind) {
    case ItemKind::bed: return "bed";
    case ItemKind::couch: return "couch";
    case ItemKind::chair: return "chair";
    case ItemKind::table: return "table";
    case ItemKind::fridge: return "fridge";
    case ItemKind::stove: return "stove";
    case ItemKind::tv: return "tv";
    case ItemKind::cupboard: return "cupboard";
    case ItemKind::other: return "other";
  }
  return "other";
}

std::optional<ItemKind> item_kind_from_string(std::string_view name) noexcept {
  for (ItemKind k : kItemKinds) {
    if (to_string(k) == name) return k;
  }
  return std::nullopt;
}

int room_index(const FloorPlan& plan, std::string_view name) noexcept {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    if (plan.rooms[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int room_at(const FloorPlan& plan, Vec2 p) noexcept {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    if (contains(plan.rooms[i].outline, p)) return static_cast<int>(i);
  }
  return -1;
}

std::optional<DoorFrame> door_frame(const FloorPlan& plan, std::size_t door, std::string* why) {
  const auto fail = [why](std::string message) -> std::optional<DoorFrame> {
    if (why != nullptr) *why = std::move(message);
    return std::nullopt;
  };
  if (door >= plan.doors.size()) return fail("no door number " + std::to_string(door));
  const Door& d = plan.doors[door];
  const std::string name = "door " + quoted(d.name);
  if (!is_finite(d.center)) return fail(name + " has a centre that is not a finite point");
  if (!std::isfinite(d.width) || d.width <= 0.0) {
    return fail(name + " has width " + format_number(d.width) + "; a door's width must be positive");
  }
  const int a = room_index(plan, d.rooms[0]);
  const int b = room_index(plan, d.rooms[1]);
  if (a < 0) return fail(name + " names unknown room " + quoted(d.rooms[0]));
  if (b < 0) return fail(name + " names unknown room " + quoted(d.rooms[1]));
  if (a == b) {
    return fail(name + " joins room " + quoted(d.rooms[0]) +
                " to itself; a door joins two different rooms");
  }
  const Polygon& pa = plan.rooms[static_cast<std::size_t>(a)].outline;
  const Polygon& pb = plan.rooms[static_cast<std::size_t>(b)].outline;
  const std::string at = " at " + to_string(d.center);
  if (pa.vertices.size() < 3 || distance_to_boundary(pa, d.center) > kOnWall) {
    return fail(name + at + " is not on a wall of room " + quoted(d.rooms[0]));
  }
  if (pb.vertices.size() < 3 || distance_to_boundary(pb, d.center) > kOnWall) {
    return fail(name + at + " is not on a wall of room " + quoted(d.rooms[1]));
  }
  bool shared = false;
  const double half = d.width / 2.0;
  for (const Segment& ea : edges(pa)) {
    const double len = length(ea);
    if (len <= kOnWall || distance_to_segment(d.center, ea) > kOnWall) continue;
    const Vec2 u = (ea.b - ea.a) / len;
    for (const Segment& eb : edges(pb)) {
      if (distance_to_segment(d.center, eb) > kOnWall || !on_line(eb, ea.a, u)) continue;
      const auto [b0, b1] = project(eb, ea.a, u);
      const double lo = std::max(0.0, b0);
      const double hi = std::min(len, b1);
      if (hi - lo <= kOnWall) continue;  // the rooms only meet at a corner
      shared = true;
      const double tc = dot(d.center - ea.a, u);
      if (tc - half < lo - kOnWall || tc + half > hi + kOnWall) continue;
      const Vec2 inward = signed_area(pa) >= 0.0 ? perp(u) : -perp(u);
      return DoorFrame{a, b, d.center, u, -inward, d.width};
    }
  }
  const std::string between = " rooms " + quoted(d.rooms[0]) + " and " + quoted(d.rooms[1]);
  if (!shared) return fail(name + at + " is not on a wall shared by" + between);
  return fail(name + " (width " + format_number(d.width) + " m)" + at +
              " does not fit on the wall shared by" + between);
}

DoorGraph door_graph(const FloorPlan& plan) {
  DoorGraph graph(plan.rooms.size());
  for (std::size_t i = 0; i < plan.doors.size(); ++i) {
    const std::optional<DoorFrame> f = door_frame(plan, i);
    if (!f) continue;
    const int door = static_cast<int>(i);
    graph[static_cast<std::size_t>(f->room_a)].push_back({door, f->room_b});
    graph[static_cast<std::size_t>(f->room_b)].push_back({door, f->room_a});
  }
  return graph;
}

std::vector<Segment> walls(const FloorPlan& plan) {
  std::vector<DoorFrame> frames;
  for (std::size_t i = 0; i < plan.doors.size(); ++i) {
    if (std::optional<DoorFrame> f = door_frame(plan, i)) frames.push_back(*f);
  }
  std::vector<Segment> out;
  std::vector<Segment> done;  // whole edges already turned into wall pieces
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const int room = static_cast<int>(r);
    for (const Segment& e : edges(plan.rooms[r].outline)) {
      const double len = length(e);
      if (!(len > kMinWallPiece)) continue;
      const Vec2 u = (e.b - e.a) / len;
      // Stretches of this edge that are already walls, or are door openings.
      std::vector<std::pair<double, double>> cut;
      for (const Segment& f : done) {
        if (on_line(f, e.a, u)) cut.push_back(project(f, e.a, u));
      }
      for (const DoorFrame& f : frames) {
        if (f.room_a != room && f.room_b != room) continue;
        if (std::abs(cross(u, f.along)) > kOnWall || line_distance(f.center, e.a, u) > kOnWall) {
          continue;
        }
        const double tc = dot(f.center - e.a, u);
        cut.emplace_back(tc - f.width / 2.0, tc + f.width / 2.0);
      }
      std::sort(cut.begin(), cut.end());
      const auto point_at = [&](double t) { return t <= 0.0 ? e.a : (t >= len ? e.b : e.a + u * t); };
      double cursor = 0.0;
      for (const auto& [lo, hi] : cut) {
        if (lo > cursor + kMinWallPiece && cursor < len) {
          out.push_back({point_at(cursor), point_at(std::min(lo, len))});
        }
        cursor = std::max(cursor, hi);
      }
      if (len > cursor + kMinWallPiece) out.push_back({point_at(cursor), e.b});
      done.push_back(e);
    }
  }
  return out;
}

}  // namespace cohabit::sim
