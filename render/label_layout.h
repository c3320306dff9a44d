// Placing labels so that none covers another label or a body.
//
// A frame names many things in a small space: rooms, their dirt, furniture, firing sensors, the
// dock, what the human and the robot are doing. Drawn each at a fixed offset from what it names,
// labels fell on each other and under sensor glyphs and the agents' discs. place_labels() takes
// the labels in order of importance, each with its size, the box of what it names (its anchor)
// and a few preferred spots, and puts each at the first candidate spot that stays inside the
// picture and intersects neither a body nor a label placed before it:
//
//   1. the caller's preferred boxes (e.g. inside the item it names), in order;
//   2. rings around the anchor, kRings of them, each a little farther out, twelve spots per ring
//      (the side the caller prefers first: above, below or right, then the others);
//   3. the same at the label's smaller size, when it has one;
//   4. a scan of the whole picture in rows, nearest spot to the anchor first, drawn with a
//      leader line back to the anchor.
//
// Among the spots that break no hard rule, soft rules choose: a label should lie inside its room
// and cross no wall; the first spot (in the order above) with the fewest broken soft rules wins.
// A label no spot fits (the picture is full) is not drawn on the map: its placement says so and
// the frame lists it in the panel's notes instead, so no overlap is ever silent.
//
// Cost: at most (preferred + 2 x kRings x 12) spots per label before the scan, each tested
// against every body and placed label: O(n^2) for the few dozen labels of a frame. The scan
// (rare) tests at most kMaxScanSpots spots. Deterministic: plain float arithmetic in a fixed
// order, no hashing, no randomness.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "render/polygon.h"

namespace cohabit::render {

/// An axis-aligned box in pixels, [x0, x1) x [y0, y1) (y down).
struct Box {
  float x0 = 0;  ///< left
  float y0 = 0;  ///< top
  float x1 = 0;  ///< right
  float y1 = 0;  ///< bottom

  [[nodiscard]] float width() const noexcept { return x1 - x0; }
  [[nodiscard]] float height() const noexcept { return y1 - y0; }
  [[nodiscard]] Point center() const noexcept { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  /// True if the interiors meet (boxes that only touch do not intersect).
  [[nodiscard]] bool intersects(const Box& o) const noexcept {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  /// True if this box lies within `outer` (edges may touch).
  [[nodiscard]] bool inside(const Box& outer) const noexcept {
    return x0 >= outer.x0 && y0 >= outer.y0 && x1 <= outer.x1 && y1 <= outer.y1;
  }
  /// The box moved by (dx, dy).
  [[nodiscard]] Box moved(float dx, float dy) const noexcept { return {x0 + dx, y0 + dy, x1 + dx, y1 + dy}; }
};

/// Gap between two boxes: 0 when they meet, else the length of the shortest segment joining them.
[[nodiscard]] float box_gap(const Box& a, const Box& b) noexcept;

/// True if the segment a-b, widened by `half_width` on each side, meets the box's interior.
[[nodiscard]] bool segment_hits_box(Point a, Point b, float half_width, const Box& box) noexcept;

/// Which side of its anchor a label tries first.
enum class LabelSide { above, below, right };

/// One label to place.
struct LabelRequest {
  float width = 0;         ///< at its normal size, pixels
  float height = 0;        ///< at its normal size
  float small_width = 0;   ///< at its smaller size (0: it has none)
  float small_height = 0;  ///< at its smaller size
  Box anchor;              ///< what it names (a point is a box of no size)
  LabelSide side = LabelSide::below;  ///< the side tried first
  std::vector<Box> preferred;  ///< spots tried before the rings, normal size (e.g. inside its item)
  int room = -1;   ///< the room it should stay in (an index into LabelField::rooms; -1: any)
  int owner = -1;  ///< the body it names and may cover (an index into LabelField::bodies; -1: none)
};

/// Where labels may go.
struct LabelField {
  Box bounds;                                ///< the picture's part labels stay in
  std::vector<Box> bodies;                   ///< what no label may cover (discs by their bounding box)
  std::vector<std::vector<Point>> rooms;     ///< room outlines in pixels, for LabelRequest::room
  std::vector<std::pair<Point, Point>> walls;  ///< wall segments in pixels, crossed only at a cost
  float wall_width = 0;                      ///< their drawn width
  float gap = 3;                             ///< space kept between a label and its anchor
};

/// Where one label went.
struct Placement {
  bool placed = false;  ///< false: no spot fitted; the label is not drawn on the map
  Box box;              ///< where it is drawn (when placed)
  bool small = false;   ///< drawn at its smaller size
  bool leader = false;  ///< away from its anchor: drawn with a line back to it
  int soft = 0;         ///< soft rules broken (outside its room: 2, across a wall: 1)
};

/// Rings of spots around an anchor before the scan of the whole picture.
inline constexpr int kRings = 5;
/// The most spots the scan of the whole picture tests for one label.
inline constexpr int kMaxScanSpots = 4000;

/// Places labels one at a time, each clear of the field's bodies (but its owner) and of every
/// label placed before it, inside the field's bounds: earlier labels get the better spots, and a
/// label may be anchored at one placed before it (a room's dirt under its name).
class LabelPlacer {
 public:
  /// A placer over `field` (copied), with no label placed yet.
  explicit LabelPlacer(LabelField field) : field_(std::move(field)) {}

  /// Places `label`; a placed label becomes an obstacle for the next ones.
  Placement place(const LabelRequest& label);

  /// The field labels are placed in.
  [[nodiscard]] const LabelField& field() const noexcept { return field_; }

 private:
  /// -1 if `box` breaks a hard rule for `label`, else the soft rules it breaks.
  [[nodiscard]] int judge(const LabelRequest& label, const Box& box) const;
  /// The spot nearest to the anchor in a scan of the whole field, or nothing.
  [[nodiscard]] Placement scan(const LabelRequest& label, float w, float h) const;

  LabelField field_;
  std::vector<Box> placed_;
};

/// Places `labels` in order with one LabelPlacer.
[[nodiscard]] std::vector<Placement> place_labels(const std::vector<LabelRequest>& labels, const LabelField& field);

}  // namespace cohabit::render
