// Text drawn into images after GL read-back: antialiased glyphs from a
// TrueType font through FreeType (DejaVu Sans by default, Debian
// fonts-dejavu-core), at a pixel size given per call. UTF-8 input; a code
// point the font lacks draws the font's missing-glyph box.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"

namespace efsim::render {

// The font every image uses unless told otherwise.
inline constexpr const char* kDefaultFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct TextSize {
  int width = 0, height = 0;
};

// The text size (font pixel size, the em height) that reads well on an image
// of this size: 1/40 of the shorter side (18 px at 1280×720), at least 10 px
// and at most 64 px. Images that go into a paper are scaled down as a whole,
// so text grows with the image instead of staying at a fixed pixel height.
int text_size_for(int width, int height);

// A loaded font face with a glyph cache. Owns its FT_Library and FT_Face
// (released in the destructor). Not thread-safe (the cache is filled while
// drawing): one Font per thread, as one SceneRenderer per thread.
class Font {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened as a font.
  explicit Font(const std::filesystem::path& file = kDefaultFontFile);
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Line height (ascender − descender) and ascender at pixel size `px`.
  int line_height(int px) const;
  int ascender(int px) const;
  // The box a string occupies at `px` (newlines start new lines): the widest
  // line's advance width × lines × line_height.
  TextSize measure(const std::string& utf8, int px) const;
  // Draws `utf8` with its box's top-left at (x, y), blending each glyph's
  // coverage over the image in `colour` (its alpha scales the coverage);
  // returns the box size. Pixels outside the image are skipped.
  TextSize draw(Image& image, int x, int y, const std::string& utf8, Rgba colour, int px) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Draws text on a filled background box with `pad` pixels around it (badges,
// legends); returns the box size including the pad.
TextSize draw_label(Image& image, const Font& font, int x, int y, const std::string& text,
                    Rgba colour, Rgba background, int px, int pad = 2);

}  // namespace efsim::render
