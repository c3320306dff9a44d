// The OSMesa back end of GlContext: Mesa's software rasterizer (llvmpipe) drawing into a buffer
// in our memory, so no display, X server or GPU is needed.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "render/gl_api.h"
#include "render/gl_context.h"

namespace cohabit::render {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : api_(gl_api()) {
    // Ask for the depth buffer explicitly: OSMesa's default depends on how Mesa was built.
    // The compatibility profile keeps the fixed-function pipeline the canvas uses.
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS,     24,
                           OSMESA_STENCIL_BITS, 8,           OSMESA_ACCUM_BITS,     0,
                           OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE, 0};
    context_ = api_.OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) throw RenderError("OSMesa: cannot create a GL context (OSMesaCreateContextAttribs)");
  }

  ~OsMesaContext() override {
    if (context_ != nullptr) api_.OSMesaDestroyContext(context_);
  }

  void bind(int width, int height) override {
    if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
      throw RenderError("OSMesa: cannot draw " + std::to_string(width) + "x" + std::to_string(height) +
                        " pixels (1.." + std::to_string(kMaxImageSide) + " each way)");
    if (width != width_ || height != height_) {
      buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
      width_ = width;
      height_ = height;
    }
    if (api_.OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) != GL_TRUE)
      throw RenderError("OSMesa: cannot make the context current (OSMesaMakeCurrent)");
    api_.glViewport(0, 0, width_, height_);
  }

  void finish_and_read(Image& out) override {
    api_.glFinish();
    out.width = width_;
    out.height = height_;
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    out.rgba.resize(row * static_cast<std::size_t>(height_));
    // OSMesa keeps GL's convention, bottom row first (OSMESA_Y_UP); images are top row first.
    for (int y = 0; y < height_; ++y)
      std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * row,
                  buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }

  [[nodiscard]] int width() const noexcept override { return width_; }
  [[nodiscard]] int height() const noexcept override { return height_; }

  [[nodiscard]] std::string description() const override {
    const auto text = [this](GLenum name) {
      const GLubyte* s = api_.glGetString(name);
      return s == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(s));
    };
    return "OSMesa: " + text(GL_VERSION) + ", " + text(GL_RENDERER);
  }

private:
  const GlApi& api_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace

std::unique_ptr<GlContext> create_gl_context(int width, int height) {
  auto context = std::make_unique<OsMesaContext>();
  context->bind(width, height);
  return context;
}

}  // namespace cohabit::render
