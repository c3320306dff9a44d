// Path planning through the home: shortest routes from room to room via doors.
//
// A Navigator is built once from a validated FloorPlan. It turns the plan into
// a visibility graph whose nodes are
//   - two approach points per door, one on each side, `clearance` metres from
//     the door centre along the door normal, so an agent lines up with the
//     opening and passes it square-on, away from the door frame;
//   - for non-convex rooms, one point per reflex corner, set back so that it
//     is `clearance` metres from both walls meeting there;
// and whose edges join nodes of the same room that see each other (every
// pair, in a convex room) with straight-line cost, plus the short leg through
// each door. plan() adds the start and the goal, runs Dijkstra and returns
// the waypoints from start to goal. The physics world (sim/world.h) drives
// agents along those waypoints; travel_time_ms() turns a length and a speed
// into simulated time.
//
// Deterministic: ties in Dijkstra are broken by node order, which follows
// door and room order in the plan.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/event_queue.h"
#include "sim/floor_plan.h"
#include "sim/geometry.h"

namespace cohabit::sim {

/// Parameters of a Navigator.
struct NavigatorDef {
  /// Distance (metres) of door approach points from the door centre and of
  /// corner points from the walls; should exceed the largest agent radius.
  double clearance = 0.35;
};

/// A planned route.
struct Path {
  std::vector<Vec2> waypoints;  ///< from the start to the goal, both included
  double length = 0.0;          ///< metres along the waypoints
};

/// Total length of the polyline through `points`, in metres.
[[nodiscard]] double path_length(const std::vector<Vec2>& points) noexcept;

/// Time to cover `length` metres at `speed` m/s, rounded up to whole
/// milliseconds. Throws std::invalid_argument unless speed > 0 and length >= 0
/// (both finite).
[[nodiscard]] SimTime travel_time_ms(double length, double speed);

/// Shortest-path planner over the door graph of one floor plan.
class Navigator {
 public:
  /// Builds the graph of `plan` (which validate() should have accepted; doors
  /// without a frame are ignored). The plan's rooms are copied. Throws
  /// std::invalid_argument unless the clearance is positive and finite.
  explicit Navigator(const FloorPlan& plan, NavigatorDef def = {});

  /// Shortest route from `start` to `goal`, or nullopt if either is outside
  /// every room or no route joins them.
  [[nodiscard]] std::optional<Path> plan(Vec2 start, Vec2 goal) const;

  /// Number of graph nodes besides start and goal (door and corner points).
  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }

  /// The clearance the graph was built with.
  [[nodiscard]] double clearance() const noexcept { return def_.clearance; }

  /// Closes door `door` (an index into FloorPlan::doors) to routes, or reopens it: closings
  /// count, so two overlapping blocks of one door keep it shut until both are over. A door
  /// without a frame or out of range is ignored.
  void set_door_closed(std::size_t door, bool closed);
  /// True while some closing of a door is in force.
  [[nodiscard]] bool any_door_closed() const noexcept { return closed_count_ > 0; }

 private:
  struct Node {
    Vec2 p;
    int room;
  };
  struct Edge {
    std::size_t to;
    double cost;
    int door = -1;  // the door this leg passes through (-1: none)
  };

  /// Adds the door approach points and the leg between them.
  void add_doors(const FloorPlan& plan);

  /// Adds the set-back points at reflex corners of non-convex rooms.
  void add_corners();

  /// Joins every pair of nodes in the same room that see each other.
  void connect_rooms();

  /// True if the straight leg p-q stays inside room `room`; legs between
  /// graph nodes must also keep `clearance` from reflex corners when
  /// `keep_clear` is set.
  [[nodiscard]] bool visible(int room, Vec2 p, Vec2 q, bool keep_clear) const;

  /// Index of the room containing `p`, or -1.
  [[nodiscard]] int room_of(Vec2 p) const noexcept;

  NavigatorDef def_;
  std::vector<Polygon> rooms_;
  std::vector<bool> convex_;
  std::vector<std::vector<Vec2>> reflex_;  // reflex corners per room
  std::vector<Node> nodes_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<int> closed_;  // per door: closings in force
  int closed_count_ = 0;
};

}  // namespace cohabit::sim
