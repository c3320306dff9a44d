// The home as data: rooms, doors, furniture and the robot's docking station.
//
// A FloorPlan is a plain aggregate, filled in by the YAML loader in app/ (the
// format is in docs/simulator.md, "Floor plans") or built directly in C++ by
// tests. Each element carries the line/column of its source text (0 when it
// has none) so that validate() can point at the offending item. Data flows one
// way: FloorPlan -> validate() (every error, never a crash) -> the queries
// below, which the navigator (sim/navigation.h) and the physics world
// (sim/world.h) are built from: room_at() maps a position to a room,
// door_frame() locates a door on the wall two rooms share, door_graph() is the
// room adjacency through doors, and walls() is every room outline as line
// segments with the door openings cut out, each shared wall listed once.
//
// The queries assume a plan that validate() accepted; on other plans they
// still return something (skipping what they cannot make sense of) but never
// crash.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/geometry.h"

namespace cohabit::sim {

/// What a piece of furniture is; the planner and the human model refer to
/// items by kind ("the fridge") as well as by name.
enum class ItemKind { bed, couch, chair, table, fridge, stove, tv, cupboard, other };

/// Every ItemKind, in declaration order.
inline constexpr std::array<ItemKind, 9> kItemKinds = {
    ItemKind::bed,   ItemKind::couch, ItemKind::chair,    ItemKind::table, ItemKind::fridge,
    ItemKind::stove, ItemKind::tv,    ItemKind::cupboard, ItemKind::other};

/// The kind's name as written in home files ("bed", "tv", ...).
[[nodiscard]] std::string_view to_string(ItemKind kind) noexcept;

/// The kind with that name, or nullopt for an unknown name.
[[nodiscard]] std::optional<ItemKind> item_kind_from_string(std::string_view name) noexcept;

/// A room: a named simple polygon (rectangles are written as four vertices).
struct Room {
  std::string name;  ///< unique among rooms, doors and items
  Polygon outline;   ///< the floor area, either vertex order
  int line = 0;      ///< source line of the room's entry (0: none)
  int col = 0;       ///< source column of the room's entry (0: none)
};

/// A door: an opening of `width` metres centred at `center`, cut into the wall
/// shared by the two rooms it names.
struct Door {
  std::string name;                  ///< unique among rooms, doors and items
  std::array<std::string, 2> rooms;  ///< the two rooms it joins
  Vec2 center;                       ///< a point on the shared wall
  double width = 0.9;                ///< opening width, metres
  int line = 0;                      ///< source line (0: none)
  int col = 0;                       ///< source column (0: none)
};

/// A piece of furniture. Items are not obstacles in the physics world; they
/// are places the human uses and the planner talks about.
struct Item {
  std::string name;                ///< unique among rooms, doors and items
  ItemKind kind = ItemKind::other;  ///< what it is
  Vec2 position;                    ///< centre of the item, inside a room
  std::optional<Vec2> size;         ///< footprint width (x) and depth (y), metres
  int line = 0;                     ///< source line (0: none)
  int col = 0;                      ///< source column (0: none)
};

/// The robot's docking (charging) station.
struct Dock {
  Vec2 position;     ///< where the robot parks, inside a room
  std::string room;  ///< the room it is in ("" : whichever contains it)
  int line = 0;      ///< source line (0: none)
  int col = 0;       ///< source column (0: none)
};

/// The documented limits of a home (docs/simulator.md, "What is validated"): every coordinate
/// within ±kMaxCoordinate metres (10 km: Box2D and the clock stay exact well beyond any home), at
/// most kMaxRooms rooms of at most kMaxRoomVertices vertices each, kMaxDoors doors and kMaxItems
/// items. validate() checks the counts first and nothing else when one is exceeded, since its
/// other checks grow with the square of the sizes.
inline constexpr double kMaxCoordinate = 10'000.0;
inline constexpr std::size_t kMaxRooms = 100;
inline constexpr std::size_t kMaxRoomVertices = 256;
inline constexpr std::size_t kMaxDoors = 400;
inline constexpr std::size_t kMaxItems = 1000;

/// True when both coordinates of `p` are finite and within ±kMaxCoordinate.
[[nodiscard]] bool within_limits(Vec2 p) noexcept;

/// A whole home.
struct FloorPlan {
  std::string name;          ///< e.g. "peis-home"; informational
  std::vector<Room> rooms;   ///< at least one
  std::vector<Door> doors;   ///< each joins two rooms
  std::vector<Item> items;   ///< furniture
  std::optional<Dock> dock;  ///< the robot's station, if the home has one
};

/// One problem found by validate(), with the source position of the item it
/// names (0/0 when the item has none or the problem is the plan's as a whole).
struct PlanError {
  std::string message;  ///< names the offending item, e.g. "door 'd1' names unknown room 'r9'"
  int line = 0;         ///< copied from the offending item
  int col = 0;          ///< copied from the offending item
};

/// Every problem with the plan, in a fixed order (rooms, doors, items, dock,
/// connectivity); empty when the plan is usable. Checks: names present and
/// unique (across rooms, doors and items), the limits above, rooms simple
/// with positive area and not overlapping each other, doors naming two known
/// distinct rooms and fitting on a wall the two share, positive door widths
/// and item sizes, items and the dock inside a room (the dock inside the room
/// it names), and every room reachable from the first through doors.
[[nodiscard]] std::vector<PlanError> validate(const FloorPlan& plan);

/// Index of the room with that name, or -1.
[[nodiscard]] int room_index(const FloorPlan& plan, std::string_view name) noexcept;

/// Index of the first room containing `p` (its outline counts as inside,
/// within kGeometryEps), or -1 if `p` is in no room.
[[nodiscard]] int room_at(const FloorPlan& plan, Vec2 p) noexcept;

/// Where a door sits on the wall between its two rooms.
struct DoorFrame {
  int room_a = -1;     ///< index of the door's first room
  int room_b = -1;     ///< index of the door's second room
  Vec2 center;         ///< the door's centre, on the shared wall
  Vec2 along;          ///< unit vector along the wall
  Vec2 normal;         ///< unit vector across the wall, from room_a into room_b
  double width = 0.0;  ///< opening width, metres
};

/// Locates door `door` (an index into plan.doors). Returns nullopt if it
/// names an unknown room, the same room twice, has a width that is not
/// positive, or does not fit on a wall its two rooms share; `why`, if given,
/// then receives a message naming the door.
[[nodiscard]] std::optional<DoorFrame> door_frame(const FloorPlan& plan, std::size_t door,
                                                  std::string* why = nullptr);

/// One way out of a room: through `door` into `room`.
struct DoorLink {
  int door = -1;  ///< index into FloorPlan::doors
  int room = -1;  ///< index of the room on the other side
};

/// Adjacency of rooms through doors: entry i lists the links out of room i,
/// in door order. Doors without a frame (see door_frame) are left out.
using DoorGraph = std::vector<std::vector<DoorLink>>;

/// The door graph of the plan.
[[nodiscard]] DoorGraph door_graph(const FloorPlan& plan);

/// Every room outline as segments, with the door openings removed and each
/// stretch of wall shared by two rooms listed once; in room and edge order.
[[nodiscard]] std::vector<Segment> walls(const FloorPlan& plan);

}  // namespace cohabit::sim
