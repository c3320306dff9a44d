// The shipped homes of scenarios/homes/, built in C++ for the simulator tests.
//
// Each function mirrors one YAML file number for number, in the same order
// (homes_test.cpp checks that the files and these agree line by line), so the
// YAML loader in app/ can later be tested against them. Source positions
// (line/col) are left at 0: they are the loader's business.
//
// Also here: small helpers the tests share (the path of a home file, a point
// inside each room).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/floor_plan.h"
#include "sim/geometry.h"

namespace cohabit::sim::test {

/// Path of a home file under scenarios/homes/.
inline std::string home_file(const std::string& file) {
  return std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/" + file;
}

/// A room given as rect: [x0, y0, x1, y1].
inline Room rect_room(std::string name, double x0, double y0, double x1, double y1) {
  return Room{std::move(name), polygon_from_rect(Rect{x0, y0, x1, y1})};
}

/// A door given as {name, rooms: [a, b], at: [x, y], width}.
inline Door door(std::string name, std::string a, std::string b, Vec2 at, double width) {
  return Door{std::move(name), {std::move(a), std::move(b)}, at, width};
}

/// An item given as {name, kind, at: [x, y], size: [w, d]}.
inline Item item(std::string name, ItemKind kind, Vec2 at, Vec2 size) {
  return Item{std::move(name), kind, at, size};
}

/// scenarios/homes/peis-home.yaml
inline FloorPlan peis_home() {
  FloorPlan p;
  p.name = "peis-home";
  p.rooms = {
      rect_room("livingroom", 0, 0, 6.5, 4),
      rect_room("bedroom", 0, 4, 4, 8),
      rect_room("bathroom", 4, 4, 6.5, 8),
      rect_room("hall", 6.5, 0, 8.5, 8),
      rect_room("kitchen", 8.5, 3, 12, 8),
  };
  p.doors = {
      door("bedroom-door", "livingroom", "bedroom", {2, 4}, 0.9),
      door("living-door", "hall", "livingroom", {6.5, 2}, 0.9),
      door("bathroom-door", "hall", "bathroom", {6.5, 6.5}, 0.8),
      door("kitchen-door", "hall", "kitchen", {8.5, 5}, 0.9),
  };
  p.items = {
      item("bed", ItemKind::bed, {2, 6.8}, {1.6, 2}),
      item("wardrobe", ItemKind::cupboard, {3.6, 5}, {0.6, 1.2}),
      item("couch", ItemKind::couch, {3, 0.6}, {2, 0.9}),
      item("tv", ItemKind::tv, {3, 3.7}, {1.2, 0.4}),
      item("sink", ItemKind::other, {5.9, 7.7}, {0.6, 0.4}),
      item("kitchen-table", ItemKind::table, {10, 5.5}, {1.2, 0.8}),
      item("chair-1", ItemKind::chair, {10, 4.8}, {0.45, 0.45}),
      item("chair-2", ItemKind::chair, {10, 6.2}, {0.45, 0.45}),
      item("fridge", ItemKind::fridge, {11.6, 7.6}, {0.7, 0.7}),
      item("stove", ItemKind::stove, {10.4, 7.65}, {0.6, 0.6}),
  };
  p.dock = Dock{{7.5, 0.5}, "hall"};
  return p;
}

/// scenarios/homes/three-rooms.yaml
inline FloorPlan three_rooms() {
  FloorPlan p;
  p.name = "three-rooms";
  p.rooms = {
      rect_room("r1", 0, 0, 4, 4),
      rect_room("r2", 4, 0, 8, 4),
      rect_room("r3", 4, 4, 8, 8),
  };
  p.doors = {
      door("d12", "r1", "r2", {4, 2}, 0.9),
      door("d23", "r2", "r3", {6, 4}, 0.9),
  };
  p.dock = Dock{{7.5, 0.5}, "r2"};
  return p;
}

/// scenarios/homes/five-rooms.yaml
inline FloorPlan five_rooms() {
  FloorPlan p;
  p.name = "five-rooms";
  p.rooms = {
      rect_room("r1", 0, 0, 4, 4),
      rect_room("r2", 4, 0, 8, 4),
      rect_room("r3", 8, 0, 12, 4),
      Room{"r4", Polygon{{{0, 4}, {8, 4}, {8, 6}, {3, 6}, {3, 8}, {0, 8}}}},
      rect_room("r5", 8, 4, 12, 8),
  };
  p.doors = {
      door("d12", "r1", "r2", {4, 2}, 0.9),
      door("d23", "r2", "r3", {8, 2}, 0.9),
      door("d14", "r1", "r4", {2, 4}, 0.9),
      door("d35", "r3", "r5", {10, 4}, 0.9),
      door("d45", "r4", "r5", {8, 5}, 0.9),
  };
  p.dock = Dock{{6, 0.5}, "r2"};
  return p;
}

/// A shipped home with the file it mirrors.
struct ShippedHome {
  std::string file;  ///< file name under scenarios/homes/
  FloorPlan plan;    ///< the same home in C++
};

/// All shipped homes.
inline std::vector<ShippedHome> shipped_homes() {
  return {{"peis-home.yaml", peis_home()},
          {"three-rooms.yaml", three_rooms()},
          {"five-rooms.yaml", five_rooms()}};
}

/// A named place to start from or go to: a point inside each room, and the dock.
struct Place {
  std::string name;  ///< room name, or "dock"
  Vec2 at;           ///< the point
};

/// interior_point() of every room, then the dock if there is one.
inline std::vector<Place> places(const FloorPlan& plan) {
  std::vector<Place> out;
  for (const Room& r : plan.rooms) out.push_back({r.name, interior_point(r.outline)});
  if (plan.dock) out.push_back({"dock", plan.dock->position});
  return out;
}

}  // namespace cohabit::sim::test
