#include "sim/sidestep.h"

#include <algorithm>
#include <cmath>

namespace cohabit::sim {

namespace {

constexpr double kWallMargin = 0.05;  // metres between the robot's disc and a wall
constexpr double kNearM = 0.3;        // how far beyond touching the obstacle still counts as in the way
constexpr double kSampleM = 0.05;     // legs are checked every this many metres

/// Distance from `p` to the segment a-b.
double to_segment(Vec2 p, Vec2 a, Vec2 b) { return distance_to_segment(p, Segment{a, b}); }

/// Does the leg a-b stay in room `room`, `wall_gap` from every wall and (when `keep` > 0)
/// `keep` from `avoid`?
bool leg_clear(const FloorPlan& plan, const std::vector<Segment>& walls, int room, Vec2 a, Vec2 b, double wall_gap,
               Vec2 avoid, double keep) {
  if (keep > 0 && to_segment(avoid, a, b) < keep) return false;
  const double len = distance(a, b);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / kSampleM)));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / steps);
    if (room_at(plan, p) != room) return false;
    for (const Segment& w : walls)
      if (distance_to_segment(p, w) < wall_gap) return false;
  }
  return true;
}

}  // namespace

std::optional<std::vector<Vec2>> sidestep_route(const FloorPlan& plan, const Navigator& nav, Vec2 from, double radius,
                                                Vec2 goal, const Obstacle& obstacle) {
  const std::optional<Path> direct = nav.plan(from, goal);
  if (!direct || direct->waypoints.size() < 2) return std::nullopt;
  const Vec2 dir = normalized(direct->waypoints[1] - from);
  if (dir == Vec2{}) return std::nullopt;
  const double touch = radius + obstacle.radius;
  const double clearance = touch + kSidestepGap;
  const Vec2 rel = obstacle.at - from;
  const double ahead = dot(rel, dir);
  if (ahead <= 0 || length(rel) > touch + kNearM) return std::nullopt;
  if (distance(goal, obstacle.at) < touch) return std::nullopt;  // she stands on the goal itself
  const int room = room_at(plan, from);
  if (room < 0) return std::nullopt;
  const std::vector<Segment> wall_list = walls(plan);
  const double wall_gap = radius + kWallMargin;
  const Vec2 side = perp(dir);
  const double beside = dot(rel, side);  // her offset to the left of the robot's line

  std::optional<std::vector<Vec2>> best;
  double best_length = 0;
  for (const double s : {1.0, -1.0}) {
    // The robot's lane, `clearance` to this side of her; it backs off first when closer to her
    // along its way than that.
    const double lane = beside + s * clearance;
    const double back = std::min(0.0, ahead - clearance);
    std::vector<Vec2> route{from};
    if (back < 0) route.push_back(from + dir * back);
    route.push_back(from + dir * back + side * lane);
    route.push_back(from + dir * (ahead + clearance) + side * lane);
    bool ok = true;
    for (std::size_t i = 1; ok && i < route.size(); ++i)
      // The first leg (backing off, or stepping aside from a standstill next to her) starts in
      // touch: it must not get closer to her than where it starts.
      ok = leg_clear(plan, wall_list, room, route[i - 1], route[i], wall_gap, obstacle.at,
                     i == 1 ? std::min(touch, length(rel)) - 1e-9 : touch);
    if (!ok) continue;
    const std::optional<Path> on = nav.plan(route.back(), goal);
    if (!on || on->waypoints.empty()) continue;
    // The route on must not lead back through her.
    if (on->waypoints.size() >= 2 && to_segment(obstacle.at, on->waypoints[0], on->waypoints[1]) < touch) continue;
    route.insert(route.end(), on->waypoints.begin() + 1, on->waypoints.end());
    const double total = path_length(route);
    if (!best || total < best_length) {
      best = std::move(route);
      best_length = total;
    }
  }
  return best;
}

}  // namespace cohabit::sim
