// Text drawn into images after GL read-back: a built-in 5×7 bitmap font for
// printable ASCII (one column byte per glyph column, bit 0 = top row), drawn
// in 6×8 cells scaled by an integer factor (descenders of g j p q y use the
// cell's bottom row). Non-printable characters draw '?'.
#pragma once
#include <string>

#include "render/image.h"

namespace efsim::render {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
inline constexpr int kCellWidth = 6, kCellHeight = 8;  // glyph plus one pixel of spacing

struct TextSize {
  int width = 0, height = 0;
};
// The box a string occupies at `scale` (newlines start new lines); the
// descenders of g j p q y reach one row (× scale) below it, inside a label's pad.
TextSize measure_text(const std::string& text, int scale = 1);

// Draws `text` with its top-left at (x, y); returns the drawn box size.
TextSize draw_text(Image& image, int x, int y, const std::string& text, Rgba colour, int scale = 1);

// Draws text on a filled background box with `pad` pixels around it (badges, legends).
TextSize draw_label(Image& image, int x, int y, const std::string& text, Rgba colour,
                    Rgba background, int scale = 1, int pad = 2);

// True when the glyph of `c` has its pixel (col, row) set (col < 5, row < 8;
// row 7 is only used by the descenders of g j p q y).
bool glyph_pixel(char c, int col, int row);

}  // namespace efsim::render
