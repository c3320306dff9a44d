#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <vector>

#include "render/gl_api.h"
#include "render/gl_context.h"

namespace cohabit::render {

namespace {

// Glyphs sit this far apart in the atlas so that nearest-texel sampling of one never picks up
// a neighbour.
constexpr int kPadding = 1;
// The white block for solid shapes occupies the atlas's top-left corner.
constexpr int kWhiteBlock = 4;

FT_Library lib(void* p) { return static_cast<FT_Library>(p); }
FT_Face face(void* p) { return static_cast<FT_Face>(p); }

int round26_6(FT_Pos v) { return static_cast<int>((v + 32) >> 6); }

}  // namespace

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    char32_t code = 0;
    if (c < 0x80) {
      code = c;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      code = c & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    bool ok = i + static_cast<std::size_t>(extra) < text.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((cc & 0xC0) != 0x80) ok = false;
      code = (code << 6) | (cc & 0x3F);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(code);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

FontAtlas::FontAtlas(const std::string& path) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw RenderError("FreeType: cannot initialise the library");
  library_ = library;
  FT_Face f = nullptr;
  if (FT_New_Face(library, path.c_str(), 0, &f) != 0) {
    FT_Done_FreeType(library);
    throw RenderError(path + ": cannot load the font (Debian package fonts-dejavu-core)");
  }
  face_ = f;
  pixels_.assign(static_cast<std::size_t>(kSize) * kSize, 0);
  clear();
}

FontAtlas::~FontAtlas() {
  if (texture_ != 0) {
  const GlApi& api = gl_api();
    const GLuint tex = texture_;
    api.glDeleteTextures(1, &tex);
  }
  if (face_ != nullptr) FT_Done_Face(face(face_));
  if (library_ != nullptr) FT_Done_FreeType(lib(library_));
}

void FontAtlas::clear() {
  if (on_clear_) on_clear_();
  glyphs_.clear();
  std::fill(pixels_.begin(), pixels_.end(), std::uint8_t{0});
  for (int y = 0; y < kWhiteBlock; ++y)
    std::fill_n(pixels_.begin() + static_cast<std::ptrdiff_t>(y) * kSize, kWhiteBlock, std::uint8_t{255});
  upload_all_ = true;
  dirty_.clear();
  shelf_x_ = kWhiteBlock + kPadding;
  shelf_y_ = 0;
  shelf_height_ = kWhiteBlock;
}

void FontAtlas::upload() {
  const GlApi& api = gl_api();
  if (texture_ == 0) {
    GLuint tex = 0;
    api.glGenTextures(1, &tex);
    texture_ = tex;
    api.glBindTexture(GL_TEXTURE_2D, tex);
    // Nearest texels: glyph quads sit on whole pixels, so each texel maps to exactly one pixel.
    api.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    api.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    api.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    api.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    upload_all_ = true;
  }
  if (!upload_all_ && dirty_.empty()) return;
  api.glBindTexture(GL_TEXTURE_2D, texture_);
  api.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (upload_all_) {
    api.glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, kSize, kSize, 0, GL_ALPHA, GL_UNSIGNED_BYTE, pixels_.data());
  } else {
    // Each new glyph's rectangle, read out of the whole atlas in memory.
    api.glPixelStorei(GL_UNPACK_ROW_LENGTH, kSize);
    for (const Dirty& d : dirty_)
      api.glTexSubImage2D(GL_TEXTURE_2D, 0, d.x, d.y, d.width, d.height, GL_ALPHA, GL_UNSIGNED_BYTE,
                      pixels_.data() + static_cast<std::size_t>(d.y) * kSize + static_cast<std::size_t>(d.x));
    api.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }
  upload_all_ = false;
  dirty_.clear();
}

void FontAtlas::set_size(int pixel_size) {
  if (pixel_size == current_size_) return;
  FT_Set_Pixel_Sizes(face(face_), 0, static_cast<FT_UInt>(pixel_size));
  current_size_ = pixel_size;
}

LineMetrics FontAtlas::metrics(int pixel_size) {
  if (const auto it = metrics_.find(pixel_size); it != metrics_.end()) return it->second;
  set_size(pixel_size);
  const FT_Size_Metrics& m = face(face_)->size->metrics;
  const LineMetrics out{round26_6(m.ascender), -round26_6(m.descender), round26_6(m.height)};
  metrics_.emplace(pixel_size, out);
  return out;
}

const Glyph& FontAtlas::glyph(char32_t code, int pixel_size) {
  const std::uint64_t key = (static_cast<std::uint64_t>(pixel_size) << 32) | code;
  if (const auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  set_size(pixel_size);
  FT_Face f = face(face_);
  Glyph g;
  if (FT_Load_Char(f, code, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot slot = f->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.width = static_cast<int>(bm.width);
    g.height = static_cast<int>(bm.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = round26_6(slot->advance.x);
    if (g.width > 0 && g.height > 0 && g.width < kSize && g.height < kSize) {
      if (shelf_x_ + g.width + kPadding > kSize) {  // next shelf
        shelf_y_ += shelf_height_ + kPadding;
        shelf_x_ = 0;
        shelf_height_ = 0;
      }
      if (shelf_y_ + g.height + kPadding > kSize) clear();  // full: start again
      g.x = shelf_x_;
      g.y = shelf_y_;
      // Copy row by row: FreeType's pitch may be wider than the bitmap.
      for (int y = 0; y < g.height; ++y)
        std::copy_n(bm.buffer + static_cast<std::ptrdiff_t>(y) * bm.pitch, g.width,
                    pixels_.begin() + static_cast<std::ptrdiff_t>(g.y + y) * kSize + g.x);
      dirty_.push_back({g.x, g.y, g.width, g.height});
      shelf_x_ += g.width + kPadding;
      shelf_height_ = std::max(shelf_height_, g.height);
    } else {
      g.width = 0;
      g.height = 0;
    }
  }
  return glyphs_.emplace(key, g).first->second;
}

int FontAtlas::text_width(std::string_view text, int pixel_size) {
  int w = 0;
  for (const char32_t c : decode_utf8(text)) w += glyph(c, pixel_size).advance;
  return w;
}

}  // namespace cohabit::render
