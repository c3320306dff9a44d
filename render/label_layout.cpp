#include "render/label_layout.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cohabit::render {

namespace {

/// Soft costs: a label outside its room misleads more than one lying across a wall.
constexpr int kOutsideRoomCost = 2;
constexpr int kAcrossWallCost = 1;

/// The twelve spots of a ring, by where they lie relative to the anchor.
enum class Spot { below, below_right, below_left, above, above_right, above_left, right, left,
                  down_right, down_left, up_right, up_left };

/// The order spots are tried in, by the side a label prefers: its own side first, then the
/// sides beside it, the opposite side last.
constexpr std::array<Spot, 12> order(LabelSide side) {
  using enum Spot;
  switch (side) {
    case LabelSide::above:
      return {above, above_right, above_left, right, left, up_right, up_left, below, below_right, below_left,
              down_right, down_left};
    case LabelSide::right:
      return {right, up_right, down_right, left, up_left, down_left, above, below, above_right, above_left,
              below_right, below_left};
    case LabelSide::below:
      break;
  }
  return {below, below_right, below_left, right, left, down_right, down_left, above, above_right, above_left,
          up_right, up_left};
}

/// The w x h box at `spot` around `a`, `g` pixels away.
Box spot_box(Spot spot, const Box& a, float w, float h, float g) {
  const Point c = a.center();
  float x = 0, y = 0;
  switch (spot) {
    case Spot::below: x = c.x - w / 2, y = a.y1 + g; break;
    case Spot::below_right: x = a.x0, y = a.y1 + g; break;
    case Spot::below_left: x = a.x1 - w, y = a.y1 + g; break;
    case Spot::above: x = c.x - w / 2, y = a.y0 - g - h; break;
    case Spot::above_right: x = a.x0, y = a.y0 - g - h; break;
    case Spot::above_left: x = a.x1 - w, y = a.y0 - g - h; break;
    case Spot::right: x = a.x1 + g, y = c.y - h / 2; break;
    case Spot::left: x = a.x0 - g - w, y = c.y - h / 2; break;
    case Spot::down_right: x = a.x1 + g, y = a.y1 + g; break;
    case Spot::down_left: x = a.x0 - g - w, y = a.y1 + g; break;
    case Spot::up_right: x = a.x1 + g, y = a.y0 - g - h; break;
    case Spot::up_left: x = a.x0 - g - w, y = a.y0 - g - h; break;
  }
  return {x, y, x + w, y + h};
}

/// `box` shifted into `bounds` (whole pixels, so text lands crisp); unchanged if it is larger.
Box clamp_into(Box box, const Box& bounds) {
  const float dx = box.x0 < bounds.x0 ? bounds.x0 - box.x0 : box.x1 > bounds.x1 ? bounds.x1 - box.x1 : 0.0F;
  const float dy = box.y0 < bounds.y0 ? bounds.y0 - box.y0 : box.y1 > bounds.y1 ? bounds.y1 - box.y1 : 0.0F;
  box = box.moved(dx, dy);
  const float rx = std::round(box.x0) - box.x0, ry = std::round(box.y0) - box.y0;
  const Box snapped = box.moved(rx, ry);
  return snapped.inside(bounds) ? snapped : box;
}

/// Even-odd test of a point against a polygon.
bool point_in(const std::vector<Point>& poly, Point p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

float box_gap(const Box& a, const Box& b) noexcept {
  const float dx = std::max({0.0F, a.x0 - b.x1, b.x0 - a.x1});
  const float dy = std::max({0.0F, a.y0 - b.y1, b.y0 - a.y1});
  return std::hypot(dx, dy);
}

bool segment_hits_box(Point a, Point b, float half_width, const Box& box) noexcept {
  // Separating axes of a box and a widened segment (a rotated rectangle): the two box axes and
  // the segment's normal; its direction is covered by the box axes for this conservative test.
  const Box grown{box.x0 - half_width, box.y0 - half_width, box.x1 + half_width, box.y1 + half_width};
  if (std::max(a.x, b.x) <= grown.x0 || std::min(a.x, b.x) >= grown.x1 || std::max(a.y, b.y) <= grown.y0 ||
      std::min(a.y, b.y) >= grown.y1)
    return false;
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::hypot(dx, dy);
  if (len <= 0.0F) return true;  // a point inside the grown box
  const float nx = -dy / len, ny = dx / len;
  const float d0 = nx * (box.x0 - a.x) + ny * (box.y0 - a.y), d1 = nx * (box.x1 - a.x) + ny * (box.y0 - a.y);
  const float d2 = nx * (box.x0 - a.x) + ny * (box.y1 - a.y), d3 = nx * (box.x1 - a.x) + ny * (box.y1 - a.y);
  const float lo = std::min({d0, d1, d2, d3}), hi = std::max({d0, d1, d2, d3});
  return lo < half_width && hi > -half_width;
}

int LabelPlacer::judge(const LabelRequest& label, const Box& box) const {
  if (!box.inside(field_.bounds)) return -1;
  for (std::size_t i = 0; i < field_.bodies.size(); ++i)
    if (static_cast<int>(i) != label.owner && box.intersects(field_.bodies[i])) return -1;
  for (const Box& other : placed_)
    if (box.intersects(other)) return -1;
  int soft = 0;
  const float half = field_.wall_width / 2;
  for (const auto& [a, b] : field_.walls)
    if (segment_hits_box(a, b, half, box)) {
      soft += kAcrossWallCost;
      break;
    }
  if (label.room >= 0 && static_cast<std::size_t>(label.room) < field_.rooms.size()) {
    const std::vector<Point>& room = field_.rooms[static_cast<std::size_t>(label.room)];
    const std::array<Point, 4> corners{Point{box.x0, box.y0}, Point{box.x1, box.y0}, Point{box.x0, box.y1},
                                       Point{box.x1, box.y1}};
    if (room.size() < 3 || !std::all_of(corners.begin(), corners.end(), [&](Point p) { return point_in(room, p); }))
      soft += kOutsideRoomCost;
  }
  return soft;
}

Placement LabelPlacer::scan(const LabelRequest& label, float w, float h) const {
  Placement best;
  const Box& b = field_.bounds;
  if (w <= 0 || h <= 0 || w > b.width() || h > b.height()) return best;
  // Steps of half a line down and a line across, coarser when that would exceed the spot budget.
  float sx = std::max(2.0F, h), sy = std::max(2.0F, h / 2);
  const auto spots = [&] {
    return (std::floor((b.width() - w) / sx) + 1) * (std::floor((b.height() - h) / sy) + 1);
  };
  for (int i = 0; i < 64 && spots() > static_cast<float>(kMaxScanSpots); ++i) sx *= 1.5F, sy *= 1.5F;
  float best_gap = 0;
  for (float y = b.y0; y + h <= b.y1; y += sy)
    for (float x = b.x0; x + w <= b.x1; x += sx) {
      const Box box = clamp_into({x, y, x + w, y + h}, b);
      const int soft = judge(label, box);
      if (soft < 0) continue;
      const float gap = box_gap(box, label.anchor);
      if (!best.placed || soft < best.soft || (soft == best.soft && gap < best_gap)) {
        best = {true, box, false, true, soft};
        best_gap = gap;
      }
    }
  return best;
}

Placement LabelPlacer::place(const LabelRequest& label) {
  Placement best;
  const auto consider = [&](const Box& raw, bool small) {
    const Box box = clamp_into(raw, field_.bounds);
    const int soft = judge(label, box);
    if (soft < 0 || (best.placed && soft >= best.soft)) return false;
    // Away from what it names (a farther ring, or pushed there by the picture's edge): a leader.
    const bool leader = box_gap(box, label.anchor) > 2.5F * field_.gap + 1.0F;
    best = {true, box, small, leader, soft};
    return soft == 0;
  };
  const auto rings = [&](float w, float h, bool small) {
    if (w <= 0 || h <= 0) return false;
    const float step = h + field_.gap;
    for (int k = 0; k < kRings; ++k)
      for (const Spot spot : order(label.side))
        if (consider(spot_box(spot, label.anchor, w, h, field_.gap + step * static_cast<float>(k)), small)) return true;
    return false;
  };
  bool done = false;
  for (const Box& p : label.preferred)
    if ((done = consider(p, false))) break;
  if (!done && !rings(label.width, label.height, false)) rings(label.small_width, label.small_height, true);
  if (!best.placed) best = scan(label, label.width, label.height);
  if (!best.placed && label.small_width > 0) {
    best = scan(label, label.small_width, label.small_height);
    best.small = best.placed;
  }
  if (best.placed) placed_.push_back(best.box);
  return best;
}

std::vector<Placement> place_labels(const std::vector<LabelRequest>& labels, const LabelField& field) {
  LabelPlacer placer(field);
  std::vector<Placement> out;
  out.reserve(labels.size());
  for (const LabelRequest& l : labels) out.push_back(placer.place(l));
  return out;
}

}  // namespace cohabit::render
