// Where the parts of a frame go, and the drawing of each part.
//
// A frame is a header strip (title, clock) across the top, the map of the home on the left and
// the side panel (robot, human, policy, recognized agendas, legend) on the right. Sizes scale
// with the picture (the reference is 960 x 640), so a small test frame shows the same layout.
// Renderer::draw_frame() (render/renderer.h) computes a FrameLayout and the map's layout
// (render/map_layout.h: bodies and labels placed) and calls the three draw_* functions in order;
// they only read the Scene and the layouts.
#pragma once

#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/scene.h"

namespace cohabit::render {

struct MapLayout;

/// The geometry of one frame, pixels.
struct FrameLayout {
  int width = 0;           ///< whole picture
  int height = 0;          ///< whole picture
  float scale = 1.0F;      ///< relative to the 960 x 640 reference
  float header = 0.0F;     ///< height of the header strip
  float panel_x = 0.0F;    ///< left edge of the side panel (the map ends here)
  int text_tiny = 10;      ///< pixel size of furniture names
  int text_small = 11;     ///< pixel size of small labels (dirt, legend, section titles)
  int text_normal = 13;    ///< pixel size of ordinary text
  int text_large = 16;     ///< pixel size of the title and room names
  int text_clock = 22;     ///< pixel size of the clock

  /// A length of `reference` pixels at the 960 x 640 reference, scaled.
  [[nodiscard]] float px(float reference) const noexcept { return reference * scale; }
};

/// Metres to pixels on the map: the plan's bounding box fitted into the map area, y flipped.
struct MapTransform {
  double k = 1.0;      ///< pixels per metre
  double min_x = 0.0;  ///< world x of the map's left edge
  double max_y = 0.0;  ///< world y of the map's top edge
  float ox = 0.0F;     ///< pixel column of min_x
  float oy = 0.0F;     ///< pixel row of max_y

  /// The pixel a world point lands on.
  [[nodiscard]] Point operator()(sim::Vec2 p) const noexcept {
    return {ox + static_cast<float>((p.x - min_x) * k), oy + static_cast<float>((max_y - p.y) * k)};
  }
  /// A world length in pixels.
  [[nodiscard]] float len(double metres) const noexcept { return static_cast<float>(metres * k); }
};

/// Where the map of `plan` goes in a frame laid out as `layout` (also for tests, to find a
/// world point's pixel).
[[nodiscard]] MapTransform map_transform(const sim::FloorPlan& plan, const FrameLayout& layout);

/// The layout of a `width` x `height` frame.
[[nodiscard]] FrameLayout frame_layout(int width, int height);

/// The title and the clock.
void draw_header(Canvas& canvas, const Scene& scene, const FrameLayout& layout);

/// The home: rooms, dirt, walls, doors, furniture, appliances, sensors, dock, human and robot,
/// and their labels where `map` (layout_map() of the same scene and layout) placed them.
void draw_map(Canvas& canvas, const Scene& scene, const FrameLayout& layout, const MapLayout& map);

/// The side panel: robot, human, policy node, recognized agendas, extra lines, the map's labels
/// that found no room on the map (`hidden_labels`, MapLayout::hidden()) and the legend.
void draw_panel(Canvas& canvas, const Scene& scene, const FrameLayout& layout,
                const std::vector<std::string>& hidden_labels = {});

/// "h:mm:ss" for a clock reading in milliseconds (negative times clamp to 0).
[[nodiscard]] std::string clock_text(sim::SimTime ms);

}  // namespace cohabit::render
