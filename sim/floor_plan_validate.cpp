// validate(): every problem with a FloorPlan, each naming the offending item
// and carrying its source position. Declared in sim/floor_plan.h.
#include "sim/floor_plan.h"

#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cohabit::sim {

namespace {

/// Intersection areas at or below this (square metres) are touching, not overlap.
constexpr double kOverlapArea = 1e-9;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// The coordinate limit as messages say it.
constexpr const char* kRange = "+-10000 m (docs/simulator.md)";

/// Collects errors and remembers which names are taken.
class Checker {
 public:
  explicit Checker(const FloorPlan& plan) : plan_(plan) {}

  std::vector<PlanError> run() {
    if (plan_.rooms.empty()) add(0, 0, "the floor plan has no rooms");
    if (!check_counts()) return std::move(errors_);
    check_rooms();
    check_overlaps();
    check_doors();
    check_items();
    check_dock();
    check_reachability();
    return std::move(errors_);
  }

 private:
  struct Taken {
    std::string what;  // "room", "door" or "item"
    int line;
    int col;
  };

  void add(int line, int col, std::string message) {
    errors_.push_back(PlanError{std::move(message), line, col});
  }

  /// Records `name` for an element; reports a missing or duplicate name.
  void check_name(const std::string& what, std::size_t index, const std::string& name, int line,
                  int col) {
    if (name.empty()) {
      add(line, col, what + " number " + std::to_string(index + 1) + " has no name");
      return;
    }
    const auto [it, fresh] = names_.emplace(name, Taken{what, line, col});
    if (fresh) return;
    std::string where = it->second.line > 0 ? " at line " + std::to_string(it->second.line) +
                                                  ", column " + std::to_string(it->second.col)
                                            : "";
    add(line, col,
        what + " " + quoted(name) + " has the same name as the " + it->second.what + where +
            "; names must be unique among rooms, doors and items");
  }

  /// The counts against the limits; false (after reporting the first excess) when one is over.
  bool check_counts() {
    const auto over = [&](std::size_t count, std::size_t max, const char* what, int line, int col) {
      add(line, col, "the floor plan has " + std::to_string(count) + " " + what + "; at most " + std::to_string(max) +
                         " are allowed");
    };
    if (plan_.rooms.size() > kMaxRooms) {
      over(plan_.rooms.size(), kMaxRooms, "rooms", plan_.rooms[kMaxRooms].line, plan_.rooms[kMaxRooms].col);
      return false;
    }
    for (const Room& r : plan_.rooms)
      if (r.outline.vertices.size() > kMaxRoomVertices) {
        add(r.line, r.col, "room " + quoted(r.name) + " has " + std::to_string(r.outline.vertices.size()) +
                               " vertices; at most " + std::to_string(kMaxRoomVertices) + " are allowed");
        return false;
      }
    if (plan_.doors.size() > kMaxDoors) {
      over(plan_.doors.size(), kMaxDoors, "doors", plan_.doors[kMaxDoors].line, plan_.doors[kMaxDoors].col);
      return false;
    }
    if (plan_.items.size() > kMaxItems) {
      over(plan_.items.size(), kMaxItems, "items", plan_.items[kMaxItems].line, plan_.items[kMaxItems].col);
      return false;
    }
    return true;
  }

  void check_rooms() {
    usable_.assign(plan_.rooms.size(), false);
    for (std::size_t i = 0; i < plan_.rooms.size(); ++i) {
      const Room& r = plan_.rooms[i];
      check_name("room", i, r.name, r.line, r.col);
      const std::string name = "room " + quoted(r.name);
      const std::size_t n = r.outline.vertices.size();
      if (n < 3) {
        add(r.line, r.col,
            name + " has " + std::to_string(n) + " vertices; a room needs at least 3");
        continue;
      }
      bool finite = true;
      for (const Vec2& v : r.outline.vertices) finite = finite && within_limits(v);
      if (!finite) {
        add(r.line, r.col, name + " has a vertex that is not a finite point within " + kRange);
        continue;
      }
      const double a = area(r.outline);
      if (!(a > kOverlapArea)) {
        add(r.line, r.col,
            name + " is degenerate: its area is " + format_number(a) + "; a room needs a positive area");
        continue;
      }
      if (!is_simple(r.outline)) {
        add(r.line, r.col, name + " has an outline that crosses itself");
        continue;
      }
      usable_[i] = true;
    }
  }

  /// Area of overlap of two usable rooms, or nullopt if it cannot be computed
  /// exactly (both non-convex) and only whether they overlap is known.
  static std::optional<double> overlap_area(const Polygon& a, const Polygon& b, bool& overlaps) {
    const std::optional<Rect> ra = as_rect(a);
    const std::optional<Rect> rb = as_rect(b);
    std::optional<double> area_ab;
    if (ra && rb) {
      area_ab = intersection_area(*ra, *rb);
    } else if (is_convex(b)) {
      area_ab = clipped_area(a, b);
    } else if (is_convex(a)) {
      area_ab = clipped_area(b, a);
    }
    if (area_ab) {
      overlaps = *area_ab > kOverlapArea;
      return area_ab;
    }
    overlaps = false;
    for (const Vec2& v : a.vertices) overlaps = overlaps || contains_strictly(b, v);
    for (const Vec2& v : b.vertices) overlaps = overlaps || contains_strictly(a, v);
    for (const Segment& s : edges(a)) {
      for (const Segment& t : edges(b)) overlaps = overlaps || segments_cross(s, t);
    }
    overlaps = overlaps || contains_strictly(b, centroid(a)) || contains_strictly(a, centroid(b));
    return std::nullopt;
  }

  void check_overlaps() {
    for (std::size_t j = 0; j < plan_.rooms.size(); ++j) {
      for (std::size_t i = 0; i < j; ++i) {
        if (!usable_[i] || !usable_[j]) continue;
        const Room& a = plan_.rooms[i];
        const Room& b = plan_.rooms[j];
        bool overlaps = false;
        const std::optional<double> amount = overlap_area(a.outline, b.outline, overlaps);
        if (!overlaps) continue;
        std::string message = "room " + quoted(b.name) + " overlaps room " + quoted(a.name);
        if (amount) message += " (by " + format_number(*amount) + " square metres)";
        add(b.line, b.col, message);
      }
    }
  }

  void check_doors() {
    for (std::size_t i = 0; i < plan_.doors.size(); ++i) {
      const Door& d = plan_.doors[i];
      check_name("door", i, d.name, d.line, d.col);
      std::string why;
      if (!door_frame(plan_, i, &why)) add(d.line, d.col, why);
    }
  }

  void check_items() {
    for (std::size_t i = 0; i < plan_.items.size(); ++i) {
      const Item& it = plan_.items[i];
      check_name("item", i, it.name, it.line, it.col);
      const std::string name = "item " + quoted(it.name);
      if (!within_limits(it.position)) {
        add(it.line, it.col, name + " has a position that is not a finite point within " + kRange);
        continue;
      }
      const int room = room_at(plan_, it.position);
      if (room < 0) {
        add(it.line, it.col, name + " at " + to_string(it.position) + " is outside every room");
      }
      if (!it.size) continue;
      const Vec2 s = *it.size;
      if (!within_limits(s) || s.x <= 0.0 || s.y <= 0.0) {
        add(it.line, it.col,
            name + " has size " + to_string(s) + "; width and depth must be positive and at most " +
                format_number(kMaxCoordinate) + " m");
        continue;
      }
      if (room < 0) continue;
      const Room& r = plan_.rooms[static_cast<std::size_t>(room)];
      const Vec2 h = s / 2.0;
      const Vec2 p = it.position;
      bool fits = true;
      for (Vec2 corner : {Vec2{p.x - h.x, p.y - h.y}, Vec2{p.x + h.x, p.y - h.y},
                          Vec2{p.x + h.x, p.y + h.y}, Vec2{p.x - h.x, p.y + h.y}}) {
        fits = fits && contains(r.outline, corner);
      }
      if (!fits) {
        add(it.line, it.col,
            name + " (" + format_number(s.x) + " x " + format_number(s.y) + " m) at " +
                to_string(p) + " sticks out of room " + quoted(r.name));
      }
    }
  }

  void check_dock() {
    if (!plan_.dock) return;
    const Dock& d = *plan_.dock;
    if (!within_limits(d.position)) {
      add(d.line, d.col, std::string("the dock has a position that is not a finite point within ") + kRange);
      return;
    }
    const std::string at = "the dock at " + to_string(d.position);
    const int room = room_at(plan_, d.position);
    if (room < 0) add(d.line, d.col, at + " is outside every room");
    if (d.room.empty()) return;
    const int named = room_index(plan_, d.room);
    if (named < 0) {
      add(d.line, d.col, "the dock names unknown room " + quoted(d.room));
    } else if (!contains(plan_.rooms[static_cast<std::size_t>(named)].outline, d.position)) {
      std::string message = at + " is not in room " + quoted(d.room);
      if (room >= 0) {
        message += " but in room " + quoted(plan_.rooms[static_cast<std::size_t>(room)].name);
      }
      add(d.line, d.col, message);
    }
  }

  void check_reachability() {
    if (plan_.rooms.empty()) return;
    const DoorGraph graph = door_graph(plan_);
    std::vector<bool> seen(plan_.rooms.size(), false);
    std::vector<int> todo{0};
    seen[0] = true;
    while (!todo.empty()) {
      const int r = todo.back();
      todo.pop_back();
      for (const DoorLink& link : graph[static_cast<std::size_t>(r)]) {
        const auto next = static_cast<std::size_t>(link.room);
        if (!seen[next]) {
          seen[next] = true;
          todo.push_back(link.room);
        }
      }
    }
    for (std::size_t i = 0; i < plan_.rooms.size(); ++i) {
      if (seen[i]) continue;
      const Room& r = plan_.rooms[i];
      add(r.line, r.col,
          "room " + quoted(r.name) + " cannot be reached from room " +
              quoted(plan_.rooms[0].name) + " through doors");
    }
  }

  const FloorPlan& plan_;
  std::vector<PlanError> errors_;
  std::map<std::string, Taken> names_;
  std::vector<bool> usable_;
};

}  // namespace

std::vector<PlanError> validate(const FloorPlan& plan) { return Checker(plan).run(); }

}  // namespace cohabit::sim
