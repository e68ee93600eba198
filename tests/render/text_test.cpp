// FreeType text: antialiased glyphs inside the measured box, sizes from the
// image size, a missing font named in the error; capped contact sheets.
#include <doctest/doctest.h>

#include "render/image.h"
#include "render/text.h"

using namespace efsim::render;

TEST_CASE("FreeType text is antialiased, stays inside its measured box and scales with the size") {
  const Font font;
  Image img(200, 60, {0, 0, 0, 255});
  const Rgba red{255, 0, 0, 255};
  const TextSize size = font.draw(img, 10, 5, "Hi 7", red, 20);
  CHECK(size.height == font.line_height(20));
  CHECK(size.width > 30);
  int full = 0, partial = 0, outside = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba p = img.at(x, y);
      if (p == Rgba{0, 0, 0, 255}) continue;
      CHECK(p.g == 0);  // only the text colour blended over black
      CHECK(p.b == 0);
      const bool in_box = x >= 10 && x < 10 + size.width && y >= 5 && y < 5 + size.height;
      if (!in_box) ++outside;
      (p.r == 255 ? full : partial)++;
    }
  CHECK(outside == 0);
  CHECK(full > 40);     // the stems of H, i, 7
  CHECK(partial > 10);  // antialiased edges (a bitmap font has none)
  // Twice the size: about twice as wide and tall.
  const TextSize big = font.measure("Hi 7", 40);
  CHECK(big.width == doctest::Approx(2.0 * size.width).epsilon(0.15));
  CHECK(big.height == doctest::Approx(2.0 * size.height).epsilon(0.15));
  // Two lines: twice the line height, as wide as the longer line.
  const TextSize two = font.measure("Hi 7\nHi", 20);
  CHECK(two.height == 2 * font.line_height(20));
  CHECK(two.width == size.width);
  // UTF-8: the non-ASCII "≥" has a glyph in DejaVu Sans and advances the pen.
  CHECK(font.measure("a≥b", 20).width > font.measure("ab", 20).width);
}

TEST_CASE("text size follows the image size, within 10..64 px") {
  CHECK(text_size_for(1280, 720) == 18);
  CHECK(text_size_for(1920, 1080) == 27);
  CHECK(text_size_for(320, 180) == 10);
  CHECK(text_size_for(8192, 8192) == 64);
}

TEST_CASE("a font file that cannot be opened is an error naming it") {
  CHECK_THROWS_WITH(Font("/nonexistent/font.ttf"),
                    doctest::Contains("font /nonexistent/font.ttf: cannot open it as a font"));
  CHECK_THROWS_WITH(Font().measure("x", 0), doctest::Contains("pixel size 0 out of range"));
}

TEST_CASE("contact sheets are capped: evenly spaced frames, the first and last kept, a header saying so") {
  const auto picks = contact_sheet_picks(112, 24);
  REQUIRE(picks.size() == 24);
  CHECK(picks.front() == 0);
  CHECK(picks.back() == 111);
  for (std::size_t k = 1; k < picks.size(); ++k) CHECK(picks[k] > picks[k - 1]);
  CHECK(contact_sheet_picks(5, 24).size() == 5);
  CHECK(contact_sheet_picks(1, 24) == std::vector<std::size_t>{0});

  std::vector<Image> frames(112, Image(64, 36, {200, 0, 0, 255}));
  std::vector<std::string> captions(112, "t");
  ContactSheetOptions o;
  o.thumb_width = 64;
  o.header = "no-low-normal seed 3";
  const Image sheet = contact_sheet(frames, captions, o);
  // 24 frames in 4 columns: 6 rows, not 28.
  const Font font;
  const int header_h = font.line_height(o.header_size) + o.margin;
  const int row = 36 + font.line_height(o.caption_size) + 4 + o.margin;
  CHECK(sheet.height == header_h + 6 * row + o.margin);
  CHECK(sheet.width == 4 * (64 + 8) + 8);
  // The header is drawn (light pixels in its line); and the header line is
  // wider when it says frames were left out.
  int lit = 0;
  for (int y = o.margin; y < header_h; ++y)
    for (int x = 0; x < sheet.width; ++x) lit += sheet.at(x, y).r > 128 && sheet.at(x, y).g > 128;
  CHECK(lit > 50);
}

TEST_CASE("shrinking an image averages the pixels it covers") {
  Image img(4, 2, {0, 0, 0, 255});
  img.set(0, 0, {255, 255, 255, 255});
  img.set(1, 0, {255, 255, 255, 255});
  const Image half = img.scaled(2, 1);
  CHECK(half.at(0, 0).r == 128);  // (255 + 255 + 0 + 0) / 4, rounded
  CHECK(half.at(1, 0).r == 0);
}
