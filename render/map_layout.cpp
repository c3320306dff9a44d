#include "render/map_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace cohabit::render {

namespace {

/// Index of the room containing world point `p`, or -1.
int room_of(const sim::FloorPlan& plan, sim::Vec2 p) {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i)
    if (sim::contains(plan.rooms[i].outline, p)) return static_cast<int>(i);
  return -1;
}

Box square(Point c, float half) { return {c.x - half, c.y - half, c.x + half, c.y + half}; }

/// Builds the labels of one frame: measures, collects requests, places them in order.
class MapLabeller {
 public:
  MapLabeller(Canvas& c, const Scene& scene, const FrameLayout& l, MapLayout& out, LabelField field)
      : c_(c), scene_(scene), l_(l), out_(out), placer_(std::move(field)) {}

  /// The text's box with `pad_x`, `pad_y` pixels around it at `px` (whole pixels).
  [[nodiscard]] std::pair<float, float> size(const std::string& text, int px, float pad_x, float pad_y) {
    const LineMetrics m = c_.metrics(px);
    return {std::ceil(static_cast<float>(c_.text_width(text, px)) + 2 * pad_x),
            std::ceil(static_cast<float>(m.ascender + m.descender) + 2 * pad_y)};
  }

  /// Places a label of `text` at `px` (or `small_px`, 0: none) with the given padding.
  const MapLabel& add(MapLabelKind kind, std::string text, std::string names, int px, int small_px, float pad_x,
                      float pad_y, LabelRequest request) {
    std::tie(request.width, request.height) = size(text, px, pad_x, pad_y);
    if (small_px > 0 && small_px < px)
      std::tie(request.small_width, request.small_height) = size(text, small_px, pad_x, pad_y);
    MapLabel label{kind, std::move(text), std::move(names), px, request.anchor, request.room, request.owner, {}};
    label.where = placer_.place(request);
    if (label.where.small) label.px = small_px;
    out_.labels.push_back(std::move(label));
    return out_.labels.back();
  }

  void agents(const MapSizes& s) {
    const float pad = s.pad + 1;  // the box's padding and its one-pixel border
    LabelRequest h;
    h.anchor = square(out_.bodies[0].center, out_.bodies[0].radius);
    h.side = LabelSide::above;
    h.room = room_of(*scene_.plan, scene_.human.position);
    add(MapLabelKind::activity, scene_.human.activity.empty() ? "idle" : scene_.human.activity, "human",
        l_.text_normal, l_.text_small, pad, pad / 2, h);
    // Each robot's action, the first robot's first: robot k is body 1 + k (MapLayout::bodies).
    for (std::size_t k = 0; k < robot_count(scene_); ++k) {
      const MapBody& body = out_.bodies[1 + k];
      LabelRequest r;
      r.anchor = square(body.center, body.radius);
      r.side = LabelSide::below;
      r.room = room_of(*scene_.plan, robot_view(scene_, k).position);
      add(MapLabelKind::action, robot_caption(scene_, k), robot_name(scene_, k), l_.text_normal, l_.text_small, pad,
          pad / 2, r);
    }
  }

  void rooms() {
    const MapTransform& t = out_.transform;
    for (std::size_t i = 0; i < scene_.plan->rooms.size(); ++i) {
      const sim::Room& room = scene_.plan->rooms[i];
      if (room.outline.vertices.empty()) continue;
      // The top-left-most vertex is always a convex corner: the name's home, inside the room.
      Point corner = t(room.outline.vertices.front());
      Box extent{corner.x, corner.y, corner.x, corner.y};
      for (const sim::Vec2 v : room.outline.vertices) {
        const Point p = t(v);
        if (p.x + p.y < corner.x + corner.y) corner = p;
        extent = {std::min(extent.x0, p.x), std::min(extent.y0, p.y), std::max(extent.x1, p.x), std::max(extent.y1, p.y)};
      }
      const float pad_x = l_.px(3), pad_y = l_.px(1);
      const auto [w, h] = size(room.name, l_.text_large, pad_x, pad_y);
      const float in = l_.px(5);
      LabelRequest name;
      name.anchor = {corner.x + in, corner.y + in + l_.px(2), corner.x + in + w, corner.y + in + l_.px(2) + h};
      // Then the other corners of the room, then around the first.
      name.preferred = {name.anchor, {extent.x1 - in - w, extent.y0 + in, extent.x1 - in, extent.y0 + in + h},
                        {extent.x0 + in, extent.y1 - in - h, extent.x0 + in + w, extent.y1 - in},
                        {extent.x1 - in - w, extent.y1 - in - h, extent.x1 - in, extent.y1 - in}};
      name.side = LabelSide::below;
      name.room = static_cast<int>(i);
      const MapLabel& placed = add(MapLabelKind::room, room.name, room.name, l_.text_large, l_.text_normal, pad_x,
                                   pad_y, name);
      const double dirt = scene_.dirt.count(room.name) ? scene_.dirt.at(room.name) : 0.0;
      LabelRequest d;
      d.anchor = placed.where.placed ? placed.where.box : name.anchor;
      const std::string text = dirt > 0.0 ? "dirt " + sim::format_number(std::round(dirt * 100) / 100) : "clean";
      const auto [dw, dh] = size(text, l_.text_small, 1, 1);
      // Right under the name, aligned with its text.
      d.preferred = {{d.anchor.x0 + pad_x - 1, d.anchor.y1, d.anchor.x0 + pad_x - 1 + dw, d.anchor.y1 + dh}};
      d.side = LabelSide::below;
      d.room = static_cast<int>(i);
      add(MapLabelKind::dirt, text, room.name, l_.text_small, l_.text_tiny, 1, 1, d);
    }
  }

  void sensors(std::size_t first_body) {
    for (std::size_t i = 0; i < scene_.sensors.size(); ++i) {
      const SensorView& s = scene_.sensors[i];
      if (!s.lit) continue;  // quiet sensors go unnamed: the map would drown in names
      LabelRequest r;
      r.owner = static_cast<int>(first_body + i);
      r.anchor = out_.bodies[first_body + i].box;
      r.side = LabelSide::right;
      r.room = room_of(*scene_.plan, s.position);
      add(MapLabelKind::sensor, s.name, s.name, l_.text_small, l_.text_tiny, 2, 1, r);
    }
  }

  void dock(int body) {
    if (body < 0) return;
    LabelRequest r;
    r.owner = body;
    r.anchor = out_.bodies[static_cast<std::size_t>(body)].box;
    r.side = LabelSide::above;
    r.room = room_of(*scene_.plan, *scene_.dock);
    add(MapLabelKind::dock, "dock", "dock", l_.text_small, l_.text_tiny, 1, 1, r);
  }

  void items(std::size_t first_body) {
    for (std::size_t i = 0; i < scene_.plan->items.size(); ++i) {
      const sim::Item& item = scene_.plan->items[i];
      const Box a = out_.bodies[first_body + i].box;
      const bool on = scene_.appliances_on.count(item.name) > 0;
      const std::string text = on ? item.name + " ON" : item.name;
      const int px = l_.text_tiny, small = std::max(7, l_.text_tiny - 2);
      const auto [w, h] = size(text, px, 1, 1);
      LabelRequest r;
      r.owner = static_cast<int>(first_body + i);
      r.anchor = a;
      r.side = LabelSide::below;
      r.room = room_of(*scene_.plan, item.position);
      const float cx = std::round(a.center().x - w / 2);
      if (a.height() >= 2.5F * h) {
        // A tall item: along its top edge, else its bottom edge, else across its middle.
        r.preferred = {{cx, a.y0 + l_.px(2), cx + w, a.y0 + l_.px(2) + h},
                       {cx, a.y1 - l_.px(2) - h, cx + w, a.y1 - l_.px(2)}};
      }
      if (h <= a.height() + l_.px(2)) {
        const float cy = std::round(a.center().y - h / 2);
        r.preferred.push_back({cx, cy, cx + w, cy + h});
      }
      add(MapLabelKind::item, text, item.name, px, small, 1, 1, r);
    }
  }

 private:
  Canvas& c_;
  const Scene& scene_;
  const FrameLayout& l_;
  MapLayout& out_;
  LabelPlacer placer_;
};

}  // namespace

std::vector<std::string> MapLayout::hidden() const {
  std::vector<std::string> out;
  for (const MapLabel& l : labels)
    if (!l.where.placed) {
      // A robot's label among several already starts with its name ("vac: robot-clean(hall)").
      const bool named = l.names == l.text || l.text.rfind(l.names + ": ", 0) == 0;
      out.push_back(named ? l.text : l.names + ": " + l.text);
    }
  return out;
}

float robot_radius(const RobotView& robot, const FrameLayout& l, const MapTransform& t) {
  return std::max(l.px(6), t.len(robot.radius));
}

MapSizes map_sizes(const Scene& scene, const FrameLayout& l, const MapTransform& t) {
  MapSizes s;
  s.human = std::max(l.px(7), t.len(scene.human.radius));
  s.robot = robot_radius(scene.robot, l, t);
  s.ring = l.px(1.5F);
  s.sensor = l.px(5);
  s.dock = std::max(l.px(8), t.len(0.22));
  s.pad = l.px(4);
  return s;
}

MapLayout layout_map(Canvas& canvas, const Scene& scene, const FrameLayout& l) {
  MapLayout out;
  if (scene.plan == nullptr || scene.plan->rooms.empty()) return out;
  out.has_map = true;
  const MapTransform t = map_transform(*scene.plan, l);
  out.transform = t;
  out.bounds = {l.px(2), l.header + l.px(2), l.panel_x - l.px(2), static_cast<float>(l.height) - l.px(2)};
  out.wall_width = std::max(3.0F, std::round(t.len(0.09)));
  const MapSizes s = map_sizes(scene, l, t);

  // Bodies, in the order MapLayout promises.
  const Point h = t(scene.human.position);
  out.bodies.push_back({BodyKind::human, "human", square(h, s.human + s.ring), h, s.human + s.ring});
  // Every robot the same way, the first one first (render/frame_map.cpp draws them alike).
  for (std::size_t k = 0; k < robot_count(scene); ++k) {
    const RobotView& view = robot_view(scene, k);
    const Point r = t(view.position);
    const float disc = robot_radius(view, l, t);
    const float rr = disc + s.ring;
    // The battery gauge stands at the disc's right, as tall as the disc.
    const Box robot{r.x - rr, r.y - rr, std::max(r.x + rr, r.x + disc + l.px(4) + l.px(5) + 1), r.y + rr};
    out.bodies.push_back({BodyKind::robot, robot_name(scene, k), robot, r, rr});
  }
  const std::size_t first_item = out.bodies.size();
  for (const sim::Item& item : scene.plan->items) {
    const sim::Vec2 size = item.size.value_or(sim::Vec2{0.3, 0.3});
    const Point a = t(item.position + sim::Vec2{-size.x / 2, size.y / 2});
    const Point b = t(item.position + sim::Vec2{size.x / 2, -size.y / 2});
    Box box{a.x, a.y, b.x, b.y};
    // A fridge against a wall would be drawn under the wall's thickness: its rectangle is cut
    // back to the room's inner face (of its bounding box; rooms are mostly rectangles).
    const int room = room_of(*scene.plan, item.position);
    if (room >= 0) {
      Box inner{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest(),
                std::numeric_limits<float>::lowest()};
      for (const sim::Vec2 v : scene.plan->rooms[static_cast<std::size_t>(room)].outline.vertices) {
        const Point p = t(v);
        inner = {std::min(inner.x0, p.x), std::min(inner.y0, p.y), std::max(inner.x1, p.x), std::max(inner.y1, p.y)};
      }
      const float in = out.wall_width / 2 + 1;
      const Box cut{std::max(box.x0, inner.x0 + in), std::max(box.y0, inner.y0 + in), std::min(box.x1, inner.x1 - in),
                    std::min(box.y1, inner.y1 - in)};
      if (cut.x0 < cut.x1 && cut.y0 < cut.y1) box = cut;
    }
    out.bodies.push_back({BodyKind::item, item.name, box, t(item.position), 0});
  }
  const std::size_t first_sensor = out.bodies.size();
  for (const SensorView& sensor : scene.sensors) {
    const Point p = t(sensor.position);
    const float e = s.sensor;
    // The symbol's extent by kind: a mat, a bar, a diamond or a disc (render/frame_map.cpp).
    const Box box = sensor.kind == "contact"     ? Box{p.x - e * 1.4F - 1, p.y - e * 0.6F - 1, p.x + e * 1.4F + 1, p.y + e * 0.6F + 1}
                    : sensor.kind == "appliance" ? square(p, e * 1.3F + 1)
                                                 : square(p, e + 1);
    out.bodies.push_back({BodyKind::sensor, sensor.name, box, p, 0});
  }
  int dock = -1;
  if (scene.dock) {
    dock = static_cast<int>(out.bodies.size());
    const Point p = t(*scene.dock);
    out.bodies.push_back({BodyKind::dock, "dock", square(p, s.dock), p, 0});
  }

  LabelField field;
  field.bounds = out.bounds;
  for (const MapBody& b : out.bodies) field.bodies.push_back(b.box);
  for (const sim::Room& room : scene.plan->rooms) {
    std::vector<Point> outline;
    for (const sim::Vec2 v : room.outline.vertices) outline.push_back(t(v));
    field.rooms.push_back(std::move(outline));
  }
  for (const sim::Segment& w : sim::walls(*scene.plan)) field.walls.emplace_back(t(w.a), t(w.b));
  field.wall_width = out.wall_width;
  field.gap = l.px(3);

  MapLabeller labeller(canvas, scene, l, out, std::move(field));
  labeller.agents(s);
  labeller.rooms();
  labeller.sensors(first_sensor);
  labeller.dock(dock);
  labeller.items(first_item);
  return out;
}

}  // namespace cohabit::render
