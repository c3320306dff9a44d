// The renderer: Scenes and Timelines in, RGBA images out.
//
// One Renderer owns one off-screen GL context (render/gl_context.h), the font atlas
// (render/font.h) and a canvas (render/canvas.h). draw_frame() lays out and draws a frame of the
// simulated home (render/frame_layout.h) and reads it back; draw_timeline() does the same for a
// run's timeline (render/timeline_view.h). The context is rebound to each picture's size, so one
// Renderer draws frames and timelines of any size, and glyphs rasterized for one picture are
// reused by the next.
//
// Determinism: the drawing is a pure function of the Scene or Timeline, the size and the font;
// the same inputs on the same Mesa give the same pixels.
//
// Not thread-safe: a GL context is current on one thread at a time.
#pragma once

#include <memory>
#include <string>

#include "render/canvas.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/map_layout.h"
#include "render/scene.h"
#include "render/timeline.h"
#include "render/timeline_view.h"

namespace cohabit::render {

/// The default frame size.
inline constexpr int kDefaultFrameWidth = 960;
/// The default frame size.
inline constexpr int kDefaultFrameHeight = 640;
/// The width of a timeline picture.
inline constexpr int kTimelineWidth = 1600;

/// Draws frames and timelines off screen.
class Renderer {
 public:
  /// A renderer with its own GL context, using the font at `font_path`. Throws RenderError if
  /// there is no GL back end or the font cannot be loaded.
  explicit Renderer(const std::string& font_path = kDefaultFontPath);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` as a `width` x `height` frame into `out` (reusing its storage).
  void draw_frame(const Scene& scene, int width, int height, Image& out);

  /// Draws `scene` as a `width` x `height` frame.
  [[nodiscard]] Image draw_frame(const Scene& scene, int width = kDefaultFrameWidth, int height = kDefaultFrameHeight);

  /// Where draw_frame() puts the map's bodies and labels in a `width` x `height` frame of
  /// `scene` (for tests: the very boxes drawn). Measures text only; needs no GL.
  [[nodiscard]] MapLayout map_layout(const Scene& scene, int width = kDefaultFrameWidth,
                                     int height = kDefaultFrameHeight);

  /// Draws `timeline` `width` pixels wide and as tall as its lanes and labels need.
  [[nodiscard]] Image draw_timeline(const Timeline& timeline, int width = kTimelineWidth);

  /// Where draw_timeline() puts everything (for tests: the pixel of a bar or a marker).
  [[nodiscard]] TimelineLayout timeline_layout(const Timeline& timeline, int width = kTimelineWidth) {
    return layout_timeline(*canvas_, timeline, width);
  }

  /// The GL back end in use, e.g. "OSMesa: 4.5 (Compatibility Profile) Mesa 22.3.6, llvmpipe ...".
  [[nodiscard]] std::string description() const { return context_->description(); }

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<FontAtlas> font_;
  std::unique_ptr<Canvas> canvas_;
};

}  // namespace cohabit::render
