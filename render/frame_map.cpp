// The map part of a frame: the home seen from above with everything in it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "render/frame_layout.h"
#include "render/map_layout.h"

namespace cohabit::render {

namespace {

/// The plan's bounding box fitted into [x0, x1] x [y0, y1], centred.
MapTransform fit_plan(const sim::FloorPlan& plan, float x0, float y0, float x1, float y1) {
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  for (const sim::Room& r : plan.rooms)
    for (const sim::Vec2 v : r.outline.vertices) {
      min_x = std::min(min_x, v.x);
      max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y);
      max_y = std::max(max_y, v.y);
    }
  MapTransform t;
  if (min_x > max_x) return t;  // no rooms
  const double w = std::max(max_x - min_x, 1e-3), h = std::max(max_y - min_y, 1e-3);
  t.k = std::min((x1 - x0) / w, (y1 - y0) / h);
  t.min_x = min_x;
  t.max_y = max_y;
  // Centred, on whole pixels so that axis-aligned walls and rooms have crisp edges.
  t.ox = std::round(x0 + static_cast<float>(((x1 - x0) - w * t.k) / 2));
  t.oy = std::round(y0 + static_cast<float>(((y1 - y0) - h * t.k) / 2));
  return t;
}

Color item_color(sim::ItemKind kind) {
  switch (kind) {
    case sim::ItemKind::bed: return rgb(0xC7B8E0);
    case sim::ItemKind::couch: return rgb(0xB9A48E);
    case sim::ItemKind::chair: return rgb(0xCDB795);
    case sim::ItemKind::table: return rgb(0xC9A676);
    case sim::ItemKind::fridge: return rgb(0xF2F5F7);
    case sim::ItemKind::stove: return rgb(0x8D939A);
    case sim::ItemKind::tv: return rgb(0x454B52);
    case sim::ItemKind::cupboard: return rgb(0xB49470);
    case sim::ItemKind::other: return rgb(0xBFC6CE);
  }
  return rgb(0xBFC6CE);
}

/// A small deterministic generator for the dirt specks (the same room, the same specks).
struct Specks {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

void draw_room_floors(Canvas& c, const Scene& scene, const FrameLayout& l, const MapTransform& t) {
  const sim::FloorPlan& plan = *scene.plan;
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    const sim::Room& room = plan.rooms[i];
    std::vector<Point> outline;
    for (const sim::Vec2 v : room.outline.vertices) outline.push_back(t(v));
    c.fill_polygon(outline, kRoomFloors[i % kRoomFloors.size()]);
    // Dirt: specks scattered over the room, a few per unit, at places fixed by the room's name.
    const double dirt = scene.dirt.count(room.name) ? scene.dirt.at(room.name) : 0.0;
    if (dirt <= 0.0) continue;
    Specks rng{0x9E3779B97F4A7C15ull};
    for (const char ch : room.name) rng.s = (rng.s ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (const sim::Vec2 v : room.outline.vertices) {
      lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
    }
    const int specks = std::min(200, static_cast<int>(std::ceil(dirt * 8.0)));
    for (int n = 0, tries = 0; n < specks && tries < 2000; ++tries) {
      const sim::Vec2 p{lo_x + (hi_x - lo_x) * rng.next(), lo_y + (hi_y - lo_y) * rng.next()};
      const double r = 0.5 + rng.next();
      if (!sim::contains_strictly(room.outline, p, 0.25)) continue;
      c.disc(t(p), l.px(static_cast<float>(1.2 + r)), colors::kDirt);
      ++n;
    }
  }
}

void draw_walls_and_doors(Canvas& c, const Scene& scene, const FrameLayout& l, const MapLayout& map) {
  const MapTransform& t = map.transform;
  const float wall = map.wall_width;
  for (const sim::Segment& s : sim::walls(*scene.plan)) c.line(t(s.a), t(s.b), wall, colors::kWall, true);
  for (std::size_t i = 0; i < scene.plan->doors.size(); ++i) {
    const auto frame = sim::door_frame(*scene.plan, i);
    if (!frame) continue;
    const sim::Vec2 half = frame->along * (frame->width / 2);
    c.line(t(frame->center - half), t(frame->center + half), std::max(2.0F, wall * 0.45F), colors::kDoor);
    // Jambs: short ticks across the wall at both sides of the opening.
    const sim::Vec2 across = frame->normal * 0.09;
    for (const sim::Vec2 side : {frame->center - half, frame->center + half})
      c.line(t(side - across), t(side + across), l.px(2), colors::kDoor);
  }
}

void draw_items(Canvas& c, const Scene& scene, const FrameLayout& l, const MapLayout& map) {
  for (const MapBody& body : map.bodies) {
    if (body.kind != BodyKind::item) continue;
    const sim::Item* item = nullptr;
    for (const sim::Item& i : scene.plan->items)
      if (i.name == body.name) item = &i;
    if (item == nullptr) continue;
    const Box& a = body.box;
    const bool on = scene.appliances_on.count(item->name) > 0;
    const Color fill = on ? colors::kApplianceOn : item_color(item->kind);
    if (on) {  // a glow around a switched-on appliance
      c.fill_rounded_rect(a.x0 - l.px(7), a.y0 - l.px(7), a.x1 + l.px(7), a.y1 + l.px(7), l.px(9),
                          colors::kApplianceOn.with_alpha(90));
    }
    c.fill_rect(a.x0, a.y0, a.x1, a.y1, on ? rgb(0xC98A00) : fill.mix(rgb(0x000000), 0.35));
    const float border = on ? l.px(2.5F) : 1.0F;
    c.fill_rect(a.x0 + border, a.y0 + border, a.x1 - border, a.y1 - border, fill);
  }
}

void draw_sensors(Canvas& c, const Scene& scene, const MapSizes& sizes, const MapLayout& map) {
  const float r = sizes.sensor;
  for (const SensorView& s : scene.sensors) {
    const Point p = map.transform(s.position);
    const Color fill = s.lit ? colors::kSensorLit : colors::kSensorOff;
    const Color edge = s.lit ? rgb(0x8B0000) : rgb(0x4A525A);
    if (s.lit) c.disc(p, r * 2.4F, colors::kSensorLit.with_alpha(70));
    if (s.kind == "pressure") {  // a square mat
      c.fill_rect(p.x - r - 1, p.y - r - 1, p.x + r + 1, p.y + r + 1, edge);
      c.fill_rect(p.x - r, p.y - r, p.x + r, p.y + r, fill);
    } else if (s.kind == "contact") {  // a bar, like a reed switch
      c.fill_rect(p.x - r * 1.4F - 1, p.y - r * 0.6F - 1, p.x + r * 1.4F + 1, p.y + r * 0.6F + 1, edge);
      c.fill_rect(p.x - r * 1.4F, p.y - r * 0.6F, p.x + r * 1.4F, p.y + r * 0.6F, fill);
    } else if (s.kind == "appliance") {  // a diamond
      const float e = r * 1.3F + 1;
      c.triangle({p.x, p.y - e}, {p.x + e, p.y}, {p.x, p.y + e}, edge);
      c.triangle({p.x, p.y - e}, {p.x - e, p.y}, {p.x, p.y + e}, edge);
      const float f = r * 1.3F - 0.5F;
      c.triangle({p.x, p.y - f}, {p.x + f, p.y}, {p.x, p.y + f}, fill);
      c.triangle({p.x, p.y - f}, {p.x - f, p.y}, {p.x, p.y + f}, fill);
    } else {  // motion (and anything unknown): a disc
      c.disc(p, r + 1, edge);
      c.disc(p, r, fill);
    }
  }
}

void draw_dock(Canvas& c, const Scene& scene, const FrameLayout& l, const MapSizes& sizes, const MapLayout& map) {
  if (!scene.dock) return;
  const Point p = map.transform(*scene.dock);
  const float h = sizes.dock;
  c.fill_rounded_rect(p.x - h, p.y - h, p.x + h, p.y + h, l.px(3), colors::kDock);
  c.fill_rounded_rect(p.x - h + l.px(2), p.y - h + l.px(2), p.x + h - l.px(2), p.y + h - l.px(2), l.px(2),
                      colors::kDock.mix(colors::kWhite, 0.55));
}

/// One robot: disc, heading, battery gauge at its side (`rr`: its disc radius, robot_radius()).
void draw_robot(Canvas& c, const FrameLayout& l, const MapSizes& sizes, const MapLayout& map, const RobotView& robot,
                float rr) {
  const Point r = map.transform(robot.position);
  c.disc(r, rr + sizes.ring, rgb(0x5A2A0A));
  c.disc(r, rr, colors::kRobot);
  const float hx = static_cast<float>(std::cos(robot.heading)), hy = -static_cast<float>(std::sin(robot.heading));
  const Point tip{r.x + hx * rr * 0.95F, r.y + hy * rr * 0.95F};
  c.line(r, tip, std::max(2.0F, rr * 0.25F), colors::kWhite);
  c.triangle(tip, {r.x + hx * rr * 0.45F - hy * rr * 0.4F, r.y + hy * rr * 0.45F + hx * rr * 0.4F},
             {r.x + hx * rr * 0.45F + hy * rr * 0.4F, r.y + hy * rr * 0.45F - hx * rr * 0.4F}, colors::kWhite);
  const float battery = static_cast<float>(std::clamp(robot.battery, 0.0, 1.0));
  const float gx = r.x + rr + l.px(4), gw = l.px(5), gh = rr * 2;
  c.fill_rect(gx - 1, r.y - gh / 2 - 1, gx + gw + 1, r.y + gh / 2 + 1, rgb(0x30343A));
  c.fill_rect(gx, r.y - gh / 2, gx + gw, r.y + gh / 2, colors::kWhite);
  const Color level = battery > 0.5F ? rgb(0x3BA55C) : battery > 0.2F ? rgb(0xE0A800) : rgb(0xD93025);
  c.fill_rect(gx, r.y + gh / 2 - gh * battery, gx + gw, r.y + gh / 2, level);
}

void draw_agents(Canvas& c, const Scene& scene, const FrameLayout& l, const MapSizes& sizes, const MapLayout& map) {
  const Point h = map.transform(scene.human.position);
  c.disc(h, sizes.human + sizes.ring, colors::kWhite);
  c.disc(h, sizes.human, colors::kHuman);
  // Every robot alike, in the order of MapLayout::bodies; each of several has its own size.
  draw_robot(c, l, sizes, map, scene.robot, sizes.robot);
  for (const RobotView& robot : scene.more_robots)
    draw_robot(c, l, sizes, map, robot, robot_radius(robot, l, map.transform));
}

/// The point of `box` nearest to `p`.
Point nearest_on(const Box& box, Point p) { return {std::clamp(p.x, box.x0, box.x1), std::clamp(p.y, box.y0, box.y1)}; }

/// Leader lines first, so that no line is drawn over a label.
void draw_leaders(Canvas& c, const FrameLayout& l, const MapLayout& map) {
  for (const MapLabel& label : map.labels) {
    if (!label.where.placed || !label.where.leader) continue;
    if (label.kind == MapLabelKind::room || label.kind == MapLabelKind::dirt) continue;  // named by where it is
    const Point to = label.anchor.center();
    const Point from = nearest_on(label.where.box, to);
    const Point end = nearest_on(label.anchor, from);
    c.disc(end, l.px(1.8F), colors::kMuted);
    c.line(from, end, std::max(1.0F, l.px(1)), colors::kMuted);
  }
}

void draw_labels(Canvas& c, const Scene& scene, const FrameLayout& l, const MapSizes& sizes, const MapLayout& map) {
  for (const MapLabel& label : map.labels) {
    if (!label.where.placed) continue;
    const Box& b = label.where.box;
    const LineMetrics m = c.metrics(label.px);
    const float asc = static_cast<float>(m.ascender);
    const float mid_baseline = std::round(b.center().y + static_cast<float>(m.ascender - m.descender) / 2);
    switch (label.kind) {
      case MapLabelKind::activity:
      case MapLabelKind::action: {
        const bool human = label.kind == MapLabelKind::activity;
        const Color border = human ? colors::kHuman.mix(rgb(0x000000), 0.3) : colors::kRobot;
        c.fill_rounded_rect(b.x0, b.y0, b.x1, b.y1, sizes.pad + 1, border);
        c.fill_rounded_rect(b.x0 + 1, b.y0 + 1, b.x1 - 1, b.y1 - 1, sizes.pad, human ? colors::kHuman : rgb(0xFFE6D5));
        c.text(b.center().x, mid_baseline, label.text, label.px, human ? colors::kWhite : colors::kText, Align::center);
        break;
      }
      case MapLabelKind::room: {
        // A plate of the floor's colour keeps the name readable over dirt specks.
        const Color floor = kRoomFloors[static_cast<std::size_t>(std::max(0, label.room)) % kRoomFloors.size()];
        c.fill_rounded_rect(b.x0, b.y0, b.x1, b.y1, l.px(3), floor.with_alpha(210));
        c.text(b.x0 + l.px(3), mid_baseline, label.text, label.px, colors::kText);
        break;
      }
      case MapLabelKind::dirt:
        c.text(b.x0 + 1, b.y0 + 1 + asc, label.text, label.px, label.text == "clean" ? colors::kMuted : colors::kDirt);
        break;
      case MapLabelKind::sensor:
        c.fill_rounded_rect(b.x0, b.y0, b.x1, b.y1, l.px(2), colors::kWhite.with_alpha(170));
        c.text(b.x0 + 2, b.y0 + 1 + asc, label.text, label.px, rgb(0x8B0000));
        break;
      case MapLabelKind::dock:
        c.text(b.x0 + 1, b.y0 + 1 + asc, label.text, label.px, colors::kDock);
        break;
      case MapLabelKind::item: {
        const Box& item = map.bodies[static_cast<std::size_t>(label.owner)].box;
        const bool on_item = b.inside({item.x0 - 1, item.y0 - 1, item.x1 + 1, item.y1 + 1});
        // On its own item the name takes the item's ink (white on the dark stove and tv while
        // they are off); partly over it, dark; beside it, muted.
        const bool dark = std::any_of(scene.plan->items.begin(), scene.plan->items.end(), [&](const sim::Item& i) {
          return i.name == label.names && (i.kind == sim::ItemKind::tv || i.kind == sim::ItemKind::stove) &&
                 scene.appliances_on.count(i.name) == 0;
        });
        const Color ink = on_item && dark ? colors::kWhite : on_item || b.intersects(item) ? colors::kText : colors::kMuted;
        c.text(b.center().x, b.y0 + 1 + asc, label.text, label.px, ink, Align::center);
        break;
      }
    }
  }
}

}  // namespace

MapTransform map_transform(const sim::FloorPlan& plan, const FrameLayout& layout) {
  // Room for the labels that stick out: the human's box above the top wall, the robot's below.
  const float margin = layout.px(36);
  return fit_plan(plan, margin * 0.6F, layout.header + margin, layout.panel_x - margin * 0.6F,
                  static_cast<float>(layout.height) - margin);
}

void draw_map(Canvas& canvas, const Scene& scene, const FrameLayout& layout, const MapLayout& map) {
  if (!map.has_map) {
    canvas.text(layout.panel_x / 2, layout.header + (static_cast<float>(layout.height) - layout.header) / 2,
                "no floor plan", layout.text_large, colors::kMuted, Align::center);
    return;
  }
  const MapTransform& t = map.transform;
  const MapSizes sizes = map_sizes(scene, layout, t);
  draw_room_floors(canvas, scene, layout, t);
  draw_walls_and_doors(canvas, scene, layout, map);
  draw_items(canvas, scene, layout, map);
  draw_dock(canvas, scene, layout, sizes, map);
  draw_sensors(canvas, scene, sizes, map);
  draw_agents(canvas, scene, layout, sizes, map);
  draw_leaders(canvas, layout, map);
  draw_labels(canvas, scene, layout, sizes, map);
}

}  // namespace cohabit::render
