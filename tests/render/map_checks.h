// The rules a frame's map keeps, checked on the layout the renderer draws (render/map_layout.h):
// every label inside the map, no two labels intersecting, no label over a body but the one it
// names, no label left off the map, and the agents' discs and the furniture inside the rooms,
// clear of every wall as drawn. Shared by tests/render (crafted scenes) and tests/app (the frames
// of every shipped scenario).
//
// The geometry here is written independently of render/label_layout.cpp (its own segment and
// point tests), so that a mistake there is not repeated in the check.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "render/map_layout.h"
#include "sim/floor_plan.h"

namespace cohabit::render::test {

/// "[x0, y0 .. x1, y1]".
inline std::string describe(const Box& b) {
  std::ostringstream s;
  s << "[" << b.x0 << ", " << b.y0 << " .. " << b.x1 << ", " << b.y1 << "]";
  return s.str();
}

/// Distance from `p` to the segment a-b, pixels.
inline float distance_to(Point p, Point a, Point b) {
  const float dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const float t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0F, 1.0F) : 0.0F;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// True if segment a-b passes through the interior of `box` (Liang-Barsky clipping).
inline bool segment_enters(Point a, Point b, const Box& box) {
  float t0 = 0, t1 = 1;
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float p[4] = {-dx, dx, -dy, dy};
  const float q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;
      continue;
    }
    const float t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

/// Even-odd point-in-polygon.
inline bool inside_polygon(const std::vector<Point>& poly, Point p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

/// Checks every rule of `map` (a layout of a scene of `plan`); `where` names the frame. With
/// `allow_hidden`, labels left off the map (listed in the panel) are no failure.
inline ::testing::AssertionResult keeps_the_rules(const MapLayout& map, const sim::FloorPlan& plan,
                                                  const std::string& where, bool allow_hidden = false) {
  std::ostringstream bad;
  const auto& labels = map.labels;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const MapLabel& a = labels[i];
    if (!a.where.placed) {
      if (!allow_hidden) bad << where << ": '" << a.text << "' (" << a.names << ") found no spot on the map\n";
      continue;
    }
    if (!a.where.box.inside(map.bounds))
      bad << where << ": '" << a.text << "' " << describe(a.where.box) << " leaves the map " << describe(map.bounds) << "\n";
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      if (labels[j].where.placed && a.where.box.intersects(labels[j].where.box))
        bad << where << ": '" << a.text << "' " << describe(a.where.box) << " overlaps '" << labels[j].text << "' "
            << describe(labels[j].where.box) << "\n";
    for (std::size_t k = 0; k < map.bodies.size(); ++k)
      if (static_cast<int>(k) != a.owner && a.where.box.intersects(map.bodies[k].box))
        bad << where << ": '" << a.text << "' " << describe(a.where.box) << " covers " << map.bodies[k].name << " "
            << describe(map.bodies[k].box) << "\n";
  }
  // Walls as drawn: segments `wall_width` wide.
  std::vector<std::pair<Point, Point>> walls;
  for (const sim::Segment& s : sim::walls(plan)) walls.emplace_back(map.transform(s.a), map.transform(s.b));
  std::vector<std::vector<Point>> rooms;
  for (const sim::Room& r : plan.rooms) {
    rooms.emplace_back();
    for (const sim::Vec2 v : r.outline.vertices) rooms.back().push_back(map.transform(v));
  }
  const float half = map.wall_width / 2;
  for (const MapBody& b : map.bodies) {
    if (b.kind == BodyKind::sensor || b.kind == BodyKind::dock) continue;  // mounted where they are
    if (std::none_of(rooms.begin(), rooms.end(), [&](const auto& r) { return inside_polygon(r, b.center); }))
      bad << where << ": " << b.name << " at (" << b.center.x << ", " << b.center.y << ") is in no room\n";
    for (const auto& [p, q] : walls) {
      const bool hits = b.radius > 0 ? distance_to(b.center, p, q) < b.radius + half
                                     : segment_enters(p, q, {b.box.x0 - half, b.box.y0 - half, b.box.x1 + half,
                                                             b.box.y1 + half});
      if (hits) {
        bad << where << ": " << b.name << " " << describe(b.box) << " is on the wall (" << p.x << ", " << p.y << ") - ("
            << q.x << ", " << q.y << ")\n";
        break;
      }
    }
  }
  const std::string text = bad.str();
  if (text.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << text;
}

}  // namespace cohabit::render::test
