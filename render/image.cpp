// Image value type, PNG I/O via libpng's simplified API (no setjmp/longjmp
// across C++ frames), and the contact sheet.
#include "planner/atomic_file.h"
#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "render/text.h"

namespace efsim::render {

Image::Image(int w, int h, Rgba fill) : width(w), height(h) {
  if (w < 0 || h < 0) throw std::invalid_argument("Image: negative size");
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  if (!contains(x, y)) throw std::out_of_range("Image::at: pixel outside the image");
  const auto* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba c) {
  if (!contains(x, y)) return;
  auto* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

void Image::blend(int x, int y, Rgba c) {
  if (!contains(x, y)) return;
  if (c.a == 255) return set(x, y, c);
  auto* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  const int a = c.a;
  p[0] = static_cast<std::uint8_t>((c.r * a + p[0] * (255 - a)) / 255);
  p[1] = static_cast<std::uint8_t>((c.g * a + p[1] * (255 - a)) / 255);
  p[2] = static_cast<std::uint8_t>((c.b * a + p[2] * (255 - a)) / 255);
  p[3] = static_cast<std::uint8_t>(std::min(255, a + p[3] * (255 - a) / 255));
}

void Image::fill_rect(int x, int y, int w, int h, Rgba c) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width, x + w), y1 = std::min(height, y + h);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) blend(xx, yy, c);
}

void Image::draw_rect(int x, int y, int w, int h, Rgba c, int t) {
  fill_rect(x, y, w, t, c);
  fill_rect(x, y + h - t, w, t, c);
  fill_rect(x, y + t, t, h - 2 * t, c);
  fill_rect(x + w - t, y + t, t, h - 2 * t, c);
}

void Image::draw_line(double x0, double y0, double x1, double y1, Rgba c, int thickness) {
  // DDA with a square brush: plenty for axes, ticks and chart lines.
  const double len = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  const int steps = std::max(1, static_cast<int>(std::ceil(len)));
  const int half = (thickness - 1) / 2;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int px = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int py = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = -half; dy < thickness - half; ++dy)
      for (int dx = -half; dx < thickness - half; ++dx) set(px + dx, py + dy, c);
  }
}

void Image::blit(const Image& src, int x, int y) {
  for (int sy = 0; sy < src.height; ++sy) {
    const int dy = y + sy;
    if (dy < 0 || dy >= height) continue;
    const int sx0 = std::max(0, -x), sx1 = std::min(src.width, width - x);
    if (sx1 <= sx0) continue;
    std::memcpy(&rgba[(static_cast<std::size_t>(dy) * width + x + sx0) * 4],
                &src.rgba[(static_cast<std::size_t>(sy) * src.width + sx0) * 4],
                static_cast<std::size_t>(sx1 - sx0) * 4);
  }
}

Image Image::scaled(int w, int h) const {
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    // Source rows [sy0, sy1) and columns [sx0, sx1) map onto this pixel; at
    // least one each (growing repeats the nearest).
    const int sy0 = std::min(height - 1, static_cast<int>(static_cast<long long>(y) * height / h));
    const int sy1 = std::max(sy0 + 1, static_cast<int>(static_cast<long long>(y + 1) * height / h));
    for (int x = 0; x < w; ++x) {
      const int sx0 = std::min(width - 1, static_cast<int>(static_cast<long long>(x) * width / w));
      const int sx1 = std::max(sx0 + 1, static_cast<int>(static_cast<long long>(x + 1) * width / w));
      unsigned sum[4] = {0, 0, 0, 0};
      for (int sy = sy0; sy < std::min(sy1, height); ++sy)
        for (int sx = sx0; sx < std::min(sx1, width); ++sx)
          for (int c = 0; c < 4; ++c) sum[c] += rgba[(static_cast<std::size_t>(sy) * width + sx) * 4 + c];
      const unsigned n = static_cast<unsigned>((std::min(sy1, height) - sy0) * (std::min(sx1, width) - sx0));
      for (int c = 0; c < 4; ++c)
        out.rgba[(static_cast<std::size_t>(y) * w + x) * 4 + c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

Image Image::from_bottom_up(const std::uint8_t* src, int w, int h) {
  Image out;
  out.width = w;
  out.height = h;
  out.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(&out.rgba[static_cast<std::size_t>(y) * row],
                src + static_cast<std::size_t>(h - 1 - y) * row, row);
  return out;
}


void write_png(const std::filesystem::path& path, const Image& image, bool fast) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("write_png: " + path.string() + ": empty image");
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  if (fast) png.flags |= PNG_IMAGE_FLAG_FAST;
  planner::refuse_directory(path);
  const auto tmp = planner::temporary_sibling(path);
  const int ok = png_image_write_to_file(&png, tmp.c_str(), 0, image.rgba.data(),
                                         image.width * 4, nullptr);
  if (!ok) {
    const std::string msg = png.message;
    png_image_free(&png);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot write PNG: " + msg);
  }
  planner::move_into_place(tmp, path);
}

Image read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error(path.string() + ": cannot read PNG: " + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = static_cast<int>(png.width);
  out.height = static_cast<int>(png.height);
  out.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, out.rgba.data(), out.width * 4, nullptr)) {
    const std::string msg = png.message;
    png_image_free(&png);
    throw std::runtime_error(path.string() + ": cannot decode PNG: " + msg);
  }
  return out;
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  planner::write_file_atomic(path, text);
}

std::vector<std::size_t> contact_sheet_picks(std::size_t n, int max_frames) {
  std::vector<std::size_t> picks;
  if (n == 0 || max_frames <= 0) return picks;
  const std::size_t m = std::min<std::size_t>(n, static_cast<std::size_t>(max_frames));
  if (m == 1) return {0};
  for (std::size_t k = 0; k < m; ++k) picks.push_back((k * (n - 1) + (m - 1) / 2) / (m - 1));
  return picks;
}

Image contact_sheet(const std::vector<Image>& frames, const std::vector<std::string>& captions,
                    const ContactSheetOptions& o) {
  if (frames.empty()) throw std::invalid_argument("contact_sheet: no frames");
  if (captions.size() != frames.size())
    throw std::invalid_argument("contact_sheet: " + std::to_string(captions.size()) +
                                " captions for " + std::to_string(frames.size()) + " frames");
  if (o.columns <= 0 || o.thumb_width <= 0 || o.max_frames <= 0 || o.caption_size <= 0 ||
      o.header_size <= 0)
    throw std::invalid_argument(
        "contact_sheet: columns, thumb_width, max_frames, caption_size and header_size must be positive");
  const Font font;
  const auto picks = contact_sheet_picks(frames.size(), o.max_frames);
  std::string header = o.header;
  if (picks.size() < frames.size())
    header += std::string(header.empty() ? "" : "   ") + std::to_string(picks.size()) + " of " +
              std::to_string(frames.size()) + " frames, evenly spaced";
  const int n = static_cast<int>(picks.size());
  const int cols = std::min(o.columns, n);
  const int rows = (n + cols - 1) / cols;
  const int tw = o.thumb_width;
  const int th = std::max(1, static_cast<int>(std::lround(
                                 static_cast<double>(frames[0].height) * tw / frames[0].width)));
  const int caption_h = font.line_height(o.caption_size) + 4;
  const int header_h = header.empty() ? 0 : font.line_height(o.header_size) + o.margin;
  const int cell_w = tw + o.margin, cell_h = th + caption_h + o.margin;
  Image sheet(cols * cell_w + o.margin, header_h + rows * cell_h + o.margin, o.background);
  if (!header.empty()) font.draw(sheet, o.margin, o.margin, header, o.caption_colour, o.header_size);
  for (int i = 0; i < n; ++i) {
    const int c = i % cols, r = i / cols;
    const int x = o.margin + c * cell_w, y = header_h + o.margin + r * cell_h;
    sheet.blit(frames[picks[i]].scaled(tw, th), x, y);
    font.draw(sheet, x, y + th + 2, captions[picks[i]], o.caption_colour, o.caption_size);
  }
  return sheet;
}

}  // namespace efsim::render
