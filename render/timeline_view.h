// Drawing a run's Timeline (render/timeline.h): lanes of labelled bars over a time axis, and
// markers where the policy branched.
//
// Layout comes first because the picture's height depends on the text: a bar whose label does
// not fit inside it gets the label in a row below its lane (with a leader line), placed in the
// first row where it overlaps no other label, and marker texts are stacked the same way above
// the lanes. layout_timeline() measures everything with the canvas's font and decides where each
// label goes; draw_timeline_view() then only paints. Renderer::draw_timeline() runs both.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/timeline.h"

namespace cohabit::render {

/// Where one label of the timeline goes.
struct PlacedLabel {
  float x = 0.0F;          ///< left edge of the text, pixels
  float baseline = 0.0F;   ///< baseline of the text, pixels
  float anchor_x = 0.0F;   ///< where its bar or marker is, for a leader line
  bool inside = false;     ///< drawn inside its bar (no leader line)
  bool shown = true;       ///< false when no row was free
};

/// The geometry of a timeline picture.
struct TimelineLayout {
  int width = 0;              ///< picture width
  int height = 0;             ///< picture height (what the labels need)
  float axis_x0 = 0.0F;       ///< pixel of time 0
  float axis_x1 = 0.0F;       ///< pixel of the end of the span
  double span_ms = 1.0;       ///< the time the axis covers
  float lanes_top = 0.0F;     ///< top of the first lane (markers start above it)
  float axis_y = 0.0F;        ///< where the time axis is drawn
  float bar_height = 0.0F;    ///< height of a bar
  std::vector<float> lane_top;                     ///< per lane, the top of its bars
  std::vector<std::vector<PlacedLabel>> bar_labels;  ///< per lane, per bar
  std::vector<PlacedLabel> marker_labels;          ///< per marker
  int text_title = 18;        ///< pixel sizes
  int text_label = 13;        ///< pixel sizes
  int text_axis = 11;         ///< pixel sizes

  /// The pixel column of time `ms`.
  [[nodiscard]] float x_of(double ms) const noexcept {
    return axis_x0 + static_cast<float>(ms / span_ms) * (axis_x1 - axis_x0);
  }
};

/// The colour of every bar kind of `timeline` (and of "wait", "idle" and "walk"): kind_color()
/// of each (render/kind_colors.h), so a kind looks the same in every run.
[[nodiscard]] std::map<std::string, Color> timeline_colors(const Timeline& timeline);

/// Lays out `timeline` `width` pixels wide (measuring text with `canvas`'s font; needs a current
/// GL context for glyphs not rasterized yet).
[[nodiscard]] TimelineLayout layout_timeline(Canvas& canvas, const Timeline& timeline, int width);

/// Paints `timeline` as laid out; call between Canvas::begin() and end().
void draw_timeline_view(Canvas& canvas, const Timeline& timeline, const TimelineLayout& layout);

}  // namespace cohabit::render
