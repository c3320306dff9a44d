#include "sim/navigation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace cohabit::sim {

namespace {

/// Legs between graph nodes may pass a reflex corner this fraction of the
/// clearance away (the corner points themselves sit exactly at clearance).
constexpr double kCornerSlack = 0.9;

/// A vertex closer than this (metres) to a leg counts as lying on it.
constexpr double kThroughVertex = 1e-9;

}  // namespace

double path_length(const std::vector<Vec2>& points) noexcept {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += distance(points[i - 1], points[i]);
  return total;
}

SimTime travel_time_ms(double length, double speed) {
  if (!std::isfinite(length) || !std::isfinite(speed) || length < 0.0 || speed <= 0.0) {
    throw std::invalid_argument("travel_time_ms: need a finite length >= 0 and a speed > 0, got " +
                                format_number(length) + " m at " + format_number(speed) + " m/s");
  }
  // The small allowance keeps 3 m at 0.3 m/s at 10000 ms despite rounding.
  return static_cast<SimTime>(std::ceil(length / speed * 1000.0 - 1e-6));
}

Navigator::Navigator(const FloorPlan& plan, NavigatorDef def) : def_(def) {
  if (!std::isfinite(def_.clearance) || def_.clearance <= 0.0) {
    throw std::invalid_argument("Navigator: clearance must be positive, got " +
                                format_number(def_.clearance));
  }
  for (const Room& r : plan.rooms) {
    rooms_.push_back(r.outline);
    convex_.push_back(is_convex(r.outline));
  }
  closed_.assign(plan.doors.size(), 0);
  add_doors(plan);
  add_corners();
  connect_rooms();
}

int Navigator::room_of(Vec2 p) const noexcept {
  for (std::size_t i = 0; i < rooms_.size(); ++i) {
    if (contains(rooms_[i], p)) return static_cast<int>(i);
  }
  return -1;
}

void Navigator::add_doors(const FloorPlan& plan) {
  // An approach point must lie well inside its room; in a room shallower than
  // the clearance it moves closer to the door.
  const auto approach = [this](int room, Vec2 center, Vec2 out) {
    double k = def_.clearance;
    Vec2 p = center + out * k;
    for (int tries = 0; tries < 20 && !contains_strictly(rooms_[static_cast<std::size_t>(room)], p);
         ++tries) {
      k /= 2.0;
      p = center + out * k;
    }
    return p;
  };
  for (std::size_t i = 0; i < plan.doors.size(); ++i) {
    const std::optional<DoorFrame> f = door_frame(plan, i);
    if (!f) continue;
    const Vec2 pa = approach(f->room_a, f->center, -f->normal);
    const Vec2 pb = approach(f->room_b, f->center, f->normal);
    const std::size_t ia = nodes_.size();
    nodes_.push_back({pa, f->room_a});
    nodes_.push_back({pb, f->room_b});
    edges_.resize(nodes_.size());
    edges_[ia].push_back({ia + 1, distance(pa, pb), static_cast<int>(i)});
    edges_[ia + 1].push_back({ia, distance(pa, pb), static_cast<int>(i)});
  }
}

void Navigator::add_corners() {
  reflex_.assign(rooms_.size(), {});
  for (std::size_t r = 0; r < rooms_.size(); ++r) {
    if (convex_[r]) continue;
    const std::vector<Vec2>& v = rooms_[r].vertices;
    const std::size_t n = v.size();
    if (n < 3) continue;
    const double orient = signed_area(rooms_[r]) >= 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 prev = v[(i + n - 1) % n];
      const Vec2 cur = v[i];
      const Vec2 next = v[(i + 1) % n];
      const Vec2 e1 = normalized(cur - prev);
      const Vec2 e2 = normalized(next - cur);
      if (orient * cross(e1, e2) >= -1e-12) continue;  // convex or straight corner
      reflex_[r].push_back(cur);
      // Inward normals of the two walls; the point at distance `clearance`
      // from both lines lies along their sum.
      const Vec2 n1 = perp(e1) * orient;
      const Vec2 n2 = perp(e2) * orient;
      const double k = def_.clearance / std::max(1.0 + dot(n1, n2), 0.2);
      const Vec2 p = cur + (n1 + n2) * k;
      if (contains_strictly(rooms_[r], p)) nodes_.push_back({p, static_cast<int>(r)});
    }
  }
  edges_.resize(nodes_.size());
}

void Navigator::connect_rooms() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
      if (nodes_[i].room != nodes_[j].room) continue;
      if (!visible(nodes_[i].room, nodes_[i].p, nodes_[j].p, true)) continue;
      const double d = distance(nodes_[i].p, nodes_[j].p);
      edges_[i].push_back({j, d, -1});
      edges_[j].push_back({i, d, -1});
    }
  }
}

bool Navigator::visible(int room, Vec2 p, Vec2 q, bool keep_clear) const {
  const auto r = static_cast<std::size_t>(room);
  if (convex_[r]) return true;
  const Segment leg{p, q};
  for (const Segment& e : edges(rooms_[r])) {
    if (segments_cross(leg, e)) return false;
  }
  for (const Vec2& v : rooms_[r].vertices) {
    if (distance_to_segment(v, leg) <= kThroughVertex) return false;
  }
  if (!contains(rooms_[r], (p + q) / 2.0)) return false;
  if (keep_clear) {
    for (const Vec2& v : reflex_[r]) {
      if (distance_to_segment(v, leg) < kCornerSlack * def_.clearance) return false;
    }
  }
  return true;
}

void Navigator::set_door_closed(std::size_t door, bool closed) {
  if (door >= closed_.size()) return;
  int& n = closed_[door];
  if (!closed && n == 0) return;
  n += closed ? 1 : -1;
  closed_count_ += closed ? 1 : -1;
}

std::optional<Path> Navigator::plan(Vec2 start, Vec2 goal) const {
  if (!is_finite(start) || !is_finite(goal)) return std::nullopt;
  // Rooms holding each end (a point on a door line is in both rooms).
  std::vector<int> start_rooms;
  std::vector<int> goal_rooms;
  for (std::size_t i = 0; i < rooms_.size(); ++i) {
    if (contains(rooms_[i], start)) start_rooms.push_back(static_cast<int>(i));
    if (contains(rooms_[i], goal)) goal_rooms.push_back(static_cast<int>(i));
  }
  if (start_rooms.empty() || goal_rooms.empty()) return std::nullopt;

  const std::size_t n = nodes_.size();
  const std::size_t s = n;
  const std::size_t g = n + 1;
  const auto sees = [this](const std::vector<int>& rooms, int node_room, Vec2 a, Vec2 b) {
    return std::any_of(rooms.begin(), rooms.end(), [&](int r) {
      return (node_room < 0 || node_room == r) && visible(r, a, b, false);
    });
  };
  std::vector<std::vector<Edge>> extra(n + 2);
  for (std::size_t i = 0; i < n; ++i) {
    if (sees(start_rooms, nodes_[i].room, start, nodes_[i].p)) {
      extra[s].push_back({i, distance(start, nodes_[i].p), -1});
    }
    if (sees(goal_rooms, nodes_[i].room, nodes_[i].p, goal)) {
      extra[i].push_back({g, distance(nodes_[i].p, goal), -1});
    }
  }
  for (int r : start_rooms) {
    if (std::find(goal_rooms.begin(), goal_rooms.end(), r) != goal_rooms.end() &&
        visible(r, start, goal, false)) {
      extra[s].push_back({g, distance(start, goal), -1});
      break;
    }
  }

  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> dist(n + 2, kInf);
  std::vector<std::size_t> prev(n + 2, kNone);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[s] = 0.0;
  open.push({0.0, s});
  while (!open.empty()) {
    const double d = open.top().first;
    const std::size_t u = open.top().second;
    open.pop();
    if (d > dist[u]) continue;
    if (u == g) break;
    const auto relax = [&](const Edge& e) {
      if (e.door >= 0 && closed_[static_cast<std::size_t>(e.door)] > 0) return;
      const double nd = d + e.cost;
      if (nd < dist[e.to]) {
        dist[e.to] = nd;
        prev[e.to] = u;
        open.push({nd, e.to});
      }
    };
    if (u < n) std::for_each(edges_[u].begin(), edges_[u].end(), relax);
    std::for_each(extra[u].begin(), extra[u].end(), relax);
  }
  if (dist[g] == kInf) return std::nullopt;

  std::vector<Vec2> points;
  for (std::size_t v = g; v != kNone; v = prev[v]) {
    points.push_back(v == g ? goal : (v == s ? start : nodes_[v].p));
  }
  std::reverse(points.begin(), points.end());
  Path path;
  for (const Vec2& p : points) {
    if (path.waypoints.empty() || !(distance(path.waypoints.back(), p) <= 1e-12)) {
      path.waypoints.push_back(p);
    }
  }
  path.length = path_length(path.waypoints);
  return path;
}

}  // namespace cohabit::sim
