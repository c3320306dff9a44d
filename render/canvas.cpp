#include "render/canvas.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/gl_api.h"

namespace cohabit::render {

namespace {

constexpr float kFeather = 1.0F;  // width of the soft edge of lines and discs, pixels

// Segments for a circle of `radius` pixels: a chord error well below half a pixel. Triangles
// are what llvmpipe spends its time on in these pictures, so small discs get few.
int circle_segments(float radius) { return std::clamp(static_cast<int>(radius * 1.2F) + 8, 8, 128); }

}  // namespace

Canvas::Canvas(FontAtlas& font) : font_(font) {
  font_.on_clear([this] { flush(); });
}

void Canvas::begin(int width, int height, Color background) {
  const GlApi& api = gl_api();
  width_ = width;
  height_ = height;
  vertices_.clear();
  api.glDisable(GL_DEPTH_TEST);
  api.glDisable(GL_CULL_FACE);
  api.glDisable(GL_LIGHTING);
  api.glDisable(GL_DITHER);  // dithering would make colours depend on the pixel position
  api.glMatrixMode(GL_PROJECTION);
  api.glLoadIdentity();
  api.glOrtho(0.0, width, height, 0.0, -1.0, 1.0);
  api.glMatrixMode(GL_MODELVIEW);
  api.glLoadIdentity();
  api.glEnable(GL_BLEND);
  // Colour blends over what is there; alpha accumulates so an opaque background stays opaque.
  api.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  api.glEnable(GL_TEXTURE_2D);
  api.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  api.glClearColor(background.r / 255.0F, background.g / 255.0F, background.b / 255.0F, background.a / 255.0F);
  // Only colour: 2-D drawing does not test depth (the depth buffer is there for a later 3-D view).
  api.glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas::end() { flush(); }

void Canvas::flush() {
  if (vertices_.empty()) return;
  const GlApi& api = gl_api();
  // Glyphs met since the last draw go to the texture first (the context is current here).
  font_.upload();
  api.glBindTexture(GL_TEXTURE_2D, font_.texture());
  api.glEnableClientState(GL_VERTEX_ARRAY);
  api.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  api.glEnableClientState(GL_COLOR_ARRAY);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  api.glVertexPointer(2, GL_FLOAT, stride, &vertices_[0].x);
  api.glTexCoordPointer(2, GL_FLOAT, stride, &vertices_[0].u);
  api.glColorPointer(4, GL_UNSIGNED_BYTE, stride, &vertices_[0].r);
  api.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  api.glDisableClientState(GL_COLOR_ARRAY);
  api.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  api.glDisableClientState(GL_VERTEX_ARRAY);
  vertices_.clear();
}

void Canvas::quad(Point p0, Point p1, Point p2, Point p3, Color c0, Color c1, Color c2, Color c3) {
  vertex(p0.x, p0.y, c0);
  vertex(p1.x, p1.y, c1);
  vertex(p2.x, p2.y, c2);
  vertex(p0.x, p0.y, c0);
  vertex(p2.x, p2.y, c2);
  vertex(p3.x, p3.y, c3);
}

void Canvas::fill_rect(float x0, float y0, float x1, float y1, Color color) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, color, color, color, color);
}

void Canvas::stroke_rect(float x0, float y0, float x1, float y1, float width, Color color) {
  fill_rect(x0, y0, x1, y0 + width, color);
  fill_rect(x0, y1 - width, x1, y1, color);
  fill_rect(x0, y0 + width, x0 + width, y1 - width, color);
  fill_rect(x1 - width, y0 + width, x1, y1 - width, color);
}

void Canvas::fill_rounded_rect(float x0, float y0, float x1, float y1, float radius, Color color) {
  radius = std::min({radius, (x1 - x0) / 2, (y1 - y0) / 2});
  if (radius <= 0.5F) {
    fill_rect(x0, y0, x1, y1, color);
    return;
  }
  fill_rect(x0 + radius, y0, x1 - radius, y1, color);
  fill_rect(x0, y0 + radius, x0 + radius, y1 - radius, color);
  fill_rect(x1 - radius, y0 + radius, x1, y1 - radius, color);
  // Quarter discs in the corners (angles in pixel space, y down).
  constexpr float kQuarter = std::numbers::pi_v<float> / 2;
  arc({x1 - radius, y1 - radius}, radius, 0 * kQuarter, color);
  arc({x0 + radius, y1 - radius}, radius, 1 * kQuarter, color);
  arc({x0 + radius, y0 + radius}, radius, 2 * kQuarter, color);
  arc({x1 - radius, y0 + radius}, radius, 3 * kQuarter, color);
}

void Canvas::arc(Point center, float radius, float from, Color color) {
  const int n = std::max(2, circle_segments(radius) / 4);
  const float inner = std::max(0.0F, radius - kFeather / 2);
  const float outer = radius + kFeather / 2;
  const Color clear = color.with_alpha(0);
  for (int i = 0; i < n; ++i) {
    const double t0 = from + std::numbers::pi / 2 * i / n, t1 = from + std::numbers::pi / 2 * (i + 1) / n;
    const auto c0 = static_cast<float>(std::cos(t0)), s0 = static_cast<float>(std::sin(t0));
    const auto c1 = static_cast<float>(std::cos(t1)), s1 = static_cast<float>(std::sin(t1));
    triangle(center, {center.x + c0 * inner, center.y + s0 * inner}, {center.x + c1 * inner, center.y + s1 * inner},
             color);
    quad({center.x + c0 * inner, center.y + s0 * inner}, {center.x + c1 * inner, center.y + s1 * inner},
         {center.x + c1 * outer, center.y + s1 * outer}, {center.x + c0 * outer, center.y + s0 * outer}, color,
         color, clear, clear);
  }
}

void Canvas::fill_polygon(const std::vector<Point>& polygon, Color color) {
  for (const auto& t : triangulate(polygon))
    triangle(polygon[static_cast<std::size_t>(t[0])], polygon[static_cast<std::size_t>(t[1])],
             polygon[static_cast<std::size_t>(t[2])], color);
}

void Canvas::triangle(Point a, Point b, Point c, Color color) {
  vertex(a.x, a.y, color);
  vertex(b.x, b.y, color);
  vertex(c.x, c.y, color);
}

void Canvas::line(Point a, Point b, float width, Color color, bool square_caps) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::hypot(dx, dy);
  if (len <= 0.0F) return;
  const float ux = dx / len, uy = dy / len;  // along
  const float nx = -uy, ny = ux;             // across
  if (square_caps) {
    a = {a.x - ux * width / 2, a.y - uy * width / 2};
    b = {b.x + ux * width / 2, b.y + uy * width / 2};
  }
  // A line thinner than the feather is drawn as the feather alone, fainter.
  const float core = std::max(0.0F, width / 2 - kFeather / 2);
  if (width < kFeather) color = color.with_alpha(static_cast<std::uint8_t>(color.a * width / kFeather));
  const float outer = core + kFeather;
  const Color clear = color.with_alpha(0);
  const auto off = [&](Point p, float d) { return Point{p.x + nx * d, p.y + ny * d}; };
  if (core > 0) quad(off(a, -core), off(b, -core), off(b, core), off(a, core), color, color, color, color);
  quad(off(a, core), off(b, core), off(b, outer), off(a, outer), color, color, clear, clear);
  quad(off(a, -core), off(b, -core), off(b, -outer), off(a, -outer), color, color, clear, clear);
}

void Canvas::dashed_line(Point a, Point b, float width, float dash, Color color) {
  const float len = std::hypot(b.x - a.x, b.y - a.y);
  if (len <= 0.0F || dash <= 0.0F) return;
  for (float s = 0; s < len; s += 2 * dash) {
    const float e = std::min(len, s + dash);
    line({a.x + (b.x - a.x) * s / len, a.y + (b.y - a.y) * s / len},
         {a.x + (b.x - a.x) * e / len, a.y + (b.y - a.y) * e / len}, width, color);
  }
}

void Canvas::disc(Point center, float radius, Color color) {
  if (radius <= 0.0F) return;
  const int n = circle_segments(radius);
  const float inner = std::max(0.0F, radius - kFeather / 2);
  const float outer = radius + kFeather / 2;
  const Color clear = color.with_alpha(0);
  for (int i = 0; i < n; ++i) {
    const double t0 = 2 * std::numbers::pi * i / n, t1 = 2 * std::numbers::pi * (i + 1) / n;
    const auto c0 = static_cast<float>(std::cos(t0)), s0 = static_cast<float>(std::sin(t0));
    const auto c1 = static_cast<float>(std::cos(t1)), s1 = static_cast<float>(std::sin(t1));
    triangle(center, {center.x + c0 * inner, center.y + s0 * inner}, {center.x + c1 * inner, center.y + s1 * inner},
             color);
    quad({center.x + c0 * inner, center.y + s0 * inner}, {center.x + c1 * inner, center.y + s1 * inner},
         {center.x + c1 * outer, center.y + s1 * outer}, {center.x + c0 * outer, center.y + s0 * outer}, color,
         color, clear, clear);
  }
}

void Canvas::ring(Point center, float radius, float width, Color color) {
  if (radius <= 0.0F || width <= 0.0F) return;
  const int n = circle_segments(radius);
  const float r0 = std::max(0.0F, radius - width / 2), r1 = radius + width / 2;
  const Color clear = color.with_alpha(0);
  for (int i = 0; i < n; ++i) {
    const double t0 = 2 * std::numbers::pi * i / n, t1 = 2 * std::numbers::pi * (i + 1) / n;
    const auto c0 = static_cast<float>(std::cos(t0)), s0 = static_cast<float>(std::sin(t0));
    const auto c1 = static_cast<float>(std::cos(t1)), s1 = static_cast<float>(std::sin(t1));
    const auto at = [&](float c, float s, float r) { return Point{center.x + c * r, center.y + s * r}; };
    quad(at(c0, s0, r0), at(c1, s1, r0), at(c1, s1, r1), at(c0, s0, r1), color, color, color, color);
    quad(at(c0, s0, r1), at(c1, s1, r1), at(c1, s1, r1 + kFeather), at(c0, s0, r1 + kFeather), color, color,
         clear, clear);
    if (r0 > kFeather)
      quad(at(c0, s0, r0 - kFeather), at(c1, s1, r0 - kFeather), at(c1, s1, r0), at(c0, s0, r0), clear, clear,
           color, color);
  }
}

int Canvas::text(float x, float baseline, std::string_view text, int pixel_size, Color color, Align align) {
  const std::u32string codes = decode_utf8(text);
  int width = 0;
  for (const char32_t c : codes) width += font_.glyph(c, pixel_size).advance;
  float pen = align == Align::left ? x : align == Align::center ? x - static_cast<float>(width) / 2 : x - static_cast<float>(width);
  // Whole pixels: each glyph texel lands on exactly one pixel.
  pen = std::round(pen);
  const float base = std::round(baseline);
  constexpr float kTexel = 1.0F / FontAtlas::kSize;
  for (const char32_t c : codes) {
    const Glyph g = font_.glyph(c, pixel_size);  // a copy: a full atlas may be cleared later
    if (g.width > 0) {
      const float x0 = pen + static_cast<float>(g.left), y0 = base - static_cast<float>(g.top);
      const float x1 = x0 + static_cast<float>(g.width), y1 = y0 + static_cast<float>(g.height);
      const float u0 = static_cast<float>(g.x) * kTexel, v0 = static_cast<float>(g.y) * kTexel;
      const float u1 = static_cast<float>(g.x + g.width) * kTexel, v1 = static_cast<float>(g.y + g.height) * kTexel;
      vertex(x0, y0, u0, v0, color);
      vertex(x1, y0, u1, v0, color);
      vertex(x1, y1, u1, v1, color);
      vertex(x0, y0, u0, v0, color);
      vertex(x1, y1, u1, v1, color);
      vertex(x0, y1, u0, v1, color);
    }
    pen += static_cast<float>(g.advance);
  }
  return width;
}

std::string Canvas::fit(std::string_view text, int pixel_size, int max_width) {
  if (font_.text_width(text, pixel_size) <= max_width) return std::string(text);
  static constexpr std::string_view kEllipsis = "\u2026";
  const int budget = max_width - font_.text_width(kEllipsis, pixel_size);
  std::string out;
  int w = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    // One whole UTF-8 sequence at a time.
    std::size_t len = 1;
    while (i + len < text.size() && (static_cast<unsigned char>(text[i + len]) & 0xC0) == 0x80) ++len;
    const int cw = font_.text_width(text.substr(i, len), pixel_size);
    if (w + cw > budget) break;
    out.append(text.substr(i, len));
    w += cw;
    i += len;
  }
  return out + std::string(kEllipsis);
}

std::vector<std::string> Canvas::wrap(std::string_view text, int pixel_size, int max_width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i <= text.size()) {
    const std::size_t space = std::min(text.find(' ', i), text.size());
    const std::string_view word = text.substr(i, space - i);
    const std::string candidate = line.empty() ? std::string(word) : line + " " + std::string(word);
    if (font_.text_width(candidate, pixel_size) <= max_width || (line.empty() && word.empty())) {
      line = candidate;
    } else {
      if (!line.empty()) lines.push_back(line);
      line = std::string(word);
      // A word wider than a line is cut wherever it must be.
      while (font_.text_width(line, pixel_size) > max_width && line.size() > 1) {
        std::string head = fit(line, pixel_size, max_width);
        head.resize(head.size() - 3);  // drop the ellipsis (3 bytes of UTF-8)
        if (head.empty()) head = line.substr(0, 1);
        lines.push_back(head);
        line.erase(0, head.size());
      }
    }
    i = space + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace cohabit::render
