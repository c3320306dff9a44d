#include "render/renderer.h"

#include "render/frame_layout.h"

namespace cohabit::render {

Renderer::Renderer(const std::string& font_path)
    : context_(create_gl_context(kDefaultFrameWidth, kDefaultFrameHeight)),
      font_(std::make_unique<FontAtlas>(font_path)),
      canvas_(std::make_unique<Canvas>(*font_)) {}

// The canvas and the atlas's texture go before the context they live in, and in it: another
// renderer's context may be current, whose texture names are not ours.
Renderer::~Renderer() {
  try {
    context_->bind(context_->width(), context_->height());
  } catch (const RenderError&) {
    // The context cannot be made current: its texture goes with it.
  }
  canvas_.reset();
  font_.reset();
}

void Renderer::draw_frame(const Scene& scene, int width, int height, Image& out) {
  context_->bind(width, height);
  const FrameLayout layout = frame_layout(width, height);
  const MapLayout map = layout_map(*canvas_, scene, layout);
  canvas_->begin(width, height, colors::kBackground);
  draw_map(*canvas_, scene, layout, map);
  draw_panel(*canvas_, scene, layout, map.hidden());
  draw_header(*canvas_, scene, layout);
  canvas_->end();
  context_->finish_and_read(out);
}

MapLayout Renderer::map_layout(const Scene& scene, int width, int height) {
  return layout_map(*canvas_, scene, frame_layout(width, height));
}

Image Renderer::draw_frame(const Scene& scene, int width, int height) {
  Image out;
  draw_frame(scene, width, height, out);
  return out;
}

Image Renderer::draw_timeline(const Timeline& timeline, int width) {
  // The height depends on how many rows the labels need, which needs the font: measure first.
  const TimelineLayout layout = layout_timeline(*canvas_, timeline, width);
  context_->bind(width, layout.height);
  canvas_->begin(width, layout.height, colors::kWhite);
  draw_timeline_view(*canvas_, timeline, layout);
  canvas_->end();
  Image out;
  context_->finish_and_read(out);
  return out;
}

}  // namespace cohabit::render
