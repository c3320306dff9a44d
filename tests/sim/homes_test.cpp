// The shipped home files and their C++ mirrors in tests/sim/homes.h must say
// the same thing. Without a YAML parser in sim/, the check is textual: the
// home files write one room, door or item per line in flow style, and each
// such line must be exactly what the C++ value prints as, in the same order.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "sim/floor_plan.h"
#include "sim/geometry.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

std::string num(double v) { return format_number(v); }

std::string pair_text(Vec2 v) { return "[" + num(v.x) + ", " + num(v.y) + "]"; }

std::string room_line(const Room& r) {
  const std::optional<Rect> rect = as_rect(r.outline);
  if (rect && polygon_from_rect(*rect).vertices == r.outline.vertices) {
    return "  - {name: " + r.name + ", rect: [" + num(rect->x0) + ", " + num(rect->y0) + ", " +
           num(rect->x1) + ", " + num(rect->y1) + "]}";
  }
  std::string s = "  - {name: " + r.name + ", polygon: [";
  for (std::size_t i = 0; i < r.outline.vertices.size(); ++i) {
    s += (i ? ", " : "") + pair_text(r.outline.vertices[i]);
  }
  return s + "]}";
}

std::string door_line(const Door& d) {
  return "  - {name: " + d.name + ", rooms: [" + d.rooms[0] + ", " + d.rooms[1] +
         "], at: " + pair_text(d.center) + ", width: " + num(d.width) + "}";
}

std::string item_line(const Item& it) {
  std::string s = "  - {name: " + it.name + ", kind: " + std::string(to_string(it.kind)) +
                  ", at: " + pair_text(it.position);
  if (it.size) s += ", size: " + pair_text(*it.size);
  return s + "}";
}

/// The data lines a home file should contain, in order.
std::vector<std::string> expected_lines(const FloorPlan& p) {
  std::vector<std::string> out{"name: " + p.name};
  for (const Room& r : p.rooms) out.push_back(room_line(r));
  for (const Door& d : p.doors) out.push_back(door_line(d));
  for (const Item& it : p.items) out.push_back(item_line(it));
  if (p.dock) {
    std::string s = "dock: {at: " + pair_text(p.dock->position);
    if (!p.dock->room.empty()) s += ", room: " + p.dock->room;
    out.push_back(s + "}");
  }
  return out;
}

/// The data lines of a home file: its name and every one-line entry.
std::vector<std::string> file_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("name:", 0) == 0 || line.rfind("  - {", 0) == 0 || line.rfind("dock:", 0) == 0) {
      out.push_back(line);
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::ostringstream s;
  for (const std::string& l : lines) s << l << "\n";
  return s.str();
}

TEST(ShippedHomes, FilesMirrorTheCppHomes) {
  for (const test::ShippedHome& home : test::shipped_homes()) {
    const std::string path = test::home_file(home.file);
    ASSERT_TRUE(std::ifstream(path).good()) << path;
    EXPECT_EQ(joined(file_lines(path)), joined(expected_lines(home.plan))) << path;
  }
}

TEST(ShippedHomes, HaveThePapersRooms) {
  const FloorPlan peis = test::peis_home();
  for (const char* room : {"bedroom", "livingroom", "kitchen", "bathroom", "hall"}) {
    EXPECT_GE(room_index(peis, room), 0) << room;
  }
  for (ItemKind kind : {ItemKind::bed, ItemKind::couch, ItemKind::table, ItemKind::chair,
                        ItemKind::fridge, ItemKind::stove, ItemKind::tv}) {
    bool found = false;
    for (const Item& it : peis.items) found = found || it.kind == kind;
    EXPECT_TRUE(found) << to_string(kind);
  }
  EXPECT_TRUE(peis.dock.has_value());
  EXPECT_EQ(test::three_rooms().rooms.size(), 3u);
  EXPECT_EQ(test::five_rooms().rooms.size(), 5u);
  EXPECT_TRUE(test::three_rooms().dock.has_value());
  EXPECT_TRUE(test::five_rooms().dock.has_value());
}

}  // namespace
}  // namespace cohabit::sim
