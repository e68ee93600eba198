// FreeType text: glyphs rendered once per (pixel size, code point) into 8-bit
// coverage bitmaps (FT_RENDER_MODE_NORMAL, i.e. greyscale antialiasing) and
// blended over the image. No hinting choices beyond FreeType's defaults, so
// the same font file gives the same pixels on every run.
#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace efsim::render {

int text_size_for(int width, int height) {
  return std::clamp(static_cast<int>(std::lround(std::min(width, height) / 40.0)), 10, 64);
}

namespace {

// Decodes one UTF-8 code point at s[i], advancing i; a malformed byte reads
// as U+FFFD so bad input still draws (a box) instead of throwing mid-frame.
char32_t next_code_point(const std::string& s, std::size_t& i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
  if (extra < 0 || i + extra >= s.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
  for (int k = 1; k <= extra; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) {
      ++i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  i += extra + 1;
  return cp;
}

struct Glyph {
  int width = 0, rows = 0, left = 0, top = 0, advance = 0;  // pixels
  std::vector<std::uint8_t> coverage;                       // width*rows
};

}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::filesystem::path file;
  mutable std::map<std::pair<int, char32_t>, Glyph> glyphs;
  mutable int current_px = 0;

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  void set_size(int px) const {
    if (px < 1 || px > 1000)
      throw std::invalid_argument("text: pixel size " + std::to_string(px) + " out of range 1..1000");
    if (px == current_px) return;
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px)) != 0)
      throw std::runtime_error("font " + file.string() + ": cannot set pixel size " + std::to_string(px));
    current_px = px;
  }
  const Glyph& glyph(int px, char32_t cp) const {
    const auto key = std::make_pair(px, cp);
    if (auto it = glyphs.find(key); it != glyphs.end()) return it->second;
    set_size(px);
    Glyph g;
    const FT_UInt index = FT_Get_Char_Index(face, cp);  // 0 = the missing-glyph box
    if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) == 0 &&
        FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) == 0) {
      const FT_Bitmap& bm = face->glyph->bitmap;
      g.width = static_cast<int>(bm.width);
      g.rows = static_cast<int>(bm.rows);
      g.left = face->glyph->bitmap_left;
      g.top = face->glyph->bitmap_top;
      g.advance = static_cast<int>(face->glyph->advance.x >> 6);
      g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
      for (int r = 0; r < g.rows; ++r)
        std::copy_n(bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch, g.width,
                    g.coverage.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
    }
    return glyphs.emplace(key, std::move(g)).first->second;
  }
};

Font::Font(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  impl_->file = file;
  if (FT_Init_FreeType(&impl_->library) != 0)
    throw std::runtime_error("font: cannot initialise FreeType");
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face) != 0)
    throw std::runtime_error("font " + file.string() +
                             ": cannot open it as a font (Debian: install fonts-dejavu-core)");
  if (!FT_IS_SCALABLE(impl_->face))
    throw std::runtime_error("font " + file.string() + ": not a scalable (outline) font");
}
Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

int Font::ascender(int px) const {
  impl_->set_size(px);
  return static_cast<int>(impl_->face->size->metrics.ascender >> 6);
}

int Font::line_height(int px) const {
  impl_->set_size(px);
  const auto& m = impl_->face->size->metrics;
  return static_cast<int>((m.ascender - m.descender) >> 6);
}

TextSize Font::measure(const std::string& s, int px) const {
  int lines = 1, longest = 0, current = 0;
  for (std::size_t i = 0; i < s.size();) {
    const char32_t cp = next_code_point(s, i);
    if (cp == U'\n') {
      ++lines;
      current = 0;
      continue;
    }
    current += impl_->glyph(px, cp).advance;
    longest = std::max(longest, current);
  }
  return {longest, lines * line_height(px)};
}

TextSize Font::draw(Image& img, int x, int y, const std::string& s, Rgba colour, int px) const {
  const int line = line_height(px), asc = ascender(px);
  int pen_x = x, baseline = y + asc;
  for (std::size_t i = 0; i < s.size();) {
    const char32_t cp = next_code_point(s, i);
    if (cp == U'\n') {
      pen_x = x;
      baseline += line;
      continue;
    }
    const Glyph& g = impl_->glyph(px, cp);
    const int gx = pen_x + g.left, gy = baseline - g.top;
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c) {
        const int cov = g.coverage[static_cast<std::size_t>(r) * g.width + c];
        if (cov == 0) continue;
        Rgba p = colour;
        p.a = static_cast<std::uint8_t>(cov * colour.a / 255);
        img.blend(gx + c, gy + r, p);
      }
    pen_x += g.advance;
  }
  return measure(s, px);
}

TextSize draw_label(Image& image, const Font& font, int x, int y, const std::string& text,
                    Rgba colour, Rgba background, int px, int pad) {
  const auto size = font.measure(text, px);
  image.fill_rect(x, y, size.width + 2 * pad, size.height + 2 * pad, background);
  font.draw(image, x + pad, y + pad, text, colour, px);
  return {size.width + 2 * pad, size.height + 2 * pad};
}

}  // namespace efsim::render
