// Image value type, PNG round trip through libpng, bitmap text, contact sheet.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "render/image.h"
#include "render/text.h"

using namespace efsim::render;

namespace {
struct Tmp {
  std::filesystem::path dir;
  Tmp() {
    std::random_device rd;
    dir = std::filesystem::temp_directory_path() / ("efsim-render-" + std::to_string(rd()));
    std::filesystem::create_directories(dir);
  }
  ~Tmp() { std::filesystem::remove_all(dir); }
};
}  // namespace

TEST_CASE("PNG written and read back has the requested size and the same pixels") {
  Tmp tmp;
  Image img(37, 21, {10, 20, 30, 255});
  img.set(0, 0, {255, 0, 0, 255});
  img.set(36, 20, {0, 255, 0, 128});
  img.fill_rect(5, 5, 3, 2, {1, 2, 3, 255});
  for (bool fast : {true, false}) {
    const auto path = tmp.dir / (fast ? "fast.png" : "small.png");
    write_png(path, img, fast);
    const Image back = read_png(path);
    CHECK(back.width == 37);
    CHECK(back.height == 21);
    CHECK(back.rgba == img.rgba);
    CHECK(back.at(36, 20) == Rgba{0, 255, 0, 128});
  }
  // Atomic write: no temporary file left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.dir)) files += e.is_regular_file();
  CHECK(files == 2);
}

TEST_CASE("read_png of a missing or non-PNG file names the path") {
  Tmp tmp;
  CHECK_THROWS_WITH(read_png(tmp.dir / "nope.png"), doctest::Contains("nope.png: cannot read PNG"));
  std::ofstream(tmp.dir / "bad.png") << "not a png";
  CHECK_THROWS_WITH(read_png(tmp.dir / "bad.png"), doctest::Contains("bad.png: cannot read PNG"));
  CHECK_THROWS_WITH(write_png(tmp.dir / "no_such_dir" / "x.png", Image(2, 2)),
                    doctest::Contains("x.png: cannot write PNG"));
}

TEST_CASE("from_bottom_up flips GL rows") {
  const std::uint8_t gl[] = {1, 1, 1, 255, 2, 2, 2, 255};  // 1x2: bottom row first
  const Image img = Image::from_bottom_up(gl, 1, 2);
  CHECK(img.at(0, 0).r == 2);
  CHECK(img.at(0, 1).r == 1);
}

TEST_CASE("bitmap text draws its glyph pixels in the text colour inside its box") {
  Image img(100, 40, {0, 0, 0, 255});
  const Rgba red{255, 0, 0, 255};
  const auto size = draw_text(img, 10, 5, "Hi 7", red, 2);
  CHECK(size.width == (4 * kCellWidth - 1) * 2);  // 46
  CHECK(size.height == (kCellHeight - 1) * 2);     // 14
  int inside = 0, outside = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const bool in_box = x >= 10 && x < 10 + size.width && y >= 5 && y < 5 + size.height;
      if (img.at(x, y) == red) (in_box ? inside : outside)++;
    }
  CHECK(outside == 0);
  // Set bits: 'H' 7+1+1+1+7 = 17, 'i' 0+2+6+1+0 = 9, ' ' 0, '7' 1+4+2+2+2 = 11.
  CHECK(glyph_pixel('H', 0, 6));
  CHECK(!glyph_pixel('H', 1, 0));
  CHECK(inside == (17 + 9 + 0 + 11) * 4);  // each pixel is 2x2 at scale 2
  // 'H' at scale 2: its left stroke covers x 10..11 for rows 5..18.
  CHECK(img.at(10, 5) == red);
  CHECK(img.at(11, 18) == red);
  CHECK(img.at(12, 5) == Rgba{0, 0, 0, 255});
}

TEST_CASE("contact sheet lays frames out in a grid with captions") {
  std::vector<Image> frames = {Image(40, 20, {255, 0, 0, 255}), Image(40, 20, {0, 255, 0, 255}),
                               Image(40, 20, {0, 0, 255, 255})};
  ContactSheetOptions o;
  o.columns = 2;
  o.thumb_width = 20;
  o.margin = 4;
  o.caption_height = 16;
  const Image sheet = contact_sheet(frames, {"a", "b", "c"}, o);
  // 2 columns of (20 + 4) + 4; 2 rows of (10 + 16 + 4) + 4.
  CHECK(sheet.width == 52);
  CHECK(sheet.height == 64);
  CHECK(sheet.at(4 + 10, 4 + 5) == Rgba{255, 0, 0, 255});
  CHECK(sheet.at(28 + 10, 4 + 5) == Rgba{0, 255, 0, 255});
  CHECK(sheet.at(4 + 10, 34 + 5) == Rgba{0, 0, 255, 255});
  CHECK(sheet.at(28 + 10, 34 + 5) == o.background);
  CHECK_THROWS_WITH(contact_sheet(frames, {"a"}), doctest::Contains("1 captions for 3 frames"));
  CHECK_THROWS_WITH(contact_sheet({}, {}), doctest::Contains("no frames"));
}
