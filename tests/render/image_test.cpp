// Image value type, PNG round trip through libpng, contact sheet.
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

TEST_CASE("contact sheet lays frames out in a grid with captions") {
  std::vector<Image> frames = {Image(40, 20, {255, 0, 0, 255}), Image(40, 20, {0, 255, 0, 255}),
                               Image(40, 20, {0, 0, 255, 255})};
  ContactSheetOptions o;
  o.columns = 2;
  o.thumb_width = 20;
  o.margin = 4;
  o.caption_size = 10;
  const Image sheet = contact_sheet(frames, {"a", "b", "c"}, o);
  // 2 columns of (20 + 4) + 4; 2 rows of (10 + caption + 4) + 4, where the
  // caption row is the font's line height at 10 px plus 4.
  const int cap = Font().line_height(10) + 4, row = 10 + cap + 4;
  CHECK(sheet.width == 52);
  CHECK(sheet.height == 2 * row + 4);
  CHECK(sheet.at(4 + 10, 4 + 5) == Rgba{255, 0, 0, 255});
  CHECK(sheet.at(28 + 10, 4 + 5) == Rgba{0, 255, 0, 255});
  CHECK(sheet.at(4 + 10, 4 + row + 5) == Rgba{0, 0, 255, 255});
  CHECK(sheet.at(28 + 10, 4 + row + 5) == o.background);
  CHECK_THROWS_WITH(contact_sheet(frames, {"a"}), doctest::Contains("1 captions for 3 frames"));
  CHECK_THROWS_WITH(contact_sheet({}, {}), doctest::Contains("no frames"));
}
