// An RGBA8 image value type (rows top-down, origin top-left), PNG input/output
// through libpng, and simple compositing (filled shapes, a contact sheet).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace efsim::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgba fill = {255, 255, 255, 255});
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);     // ignores pixels outside the image
  void blend(int x, int y, Rgba c);   // alpha-over; ignores pixels outside
  void fill_rect(int x, int y, int w, int h, Rgba c);  // clipped, alpha-blended if c.a < 255
  void draw_rect(int x, int y, int w, int h, Rgba c, int thickness = 1);
  void draw_line(double x0, double y0, double x1, double y1, Rgba c, int thickness = 1);
  void blit(const Image& src, int x, int y);  // copies src with its top-left at (x, y), clipped
  // Resample to w×h: area-averaged when shrinking (so text in contact-sheet
  // thumbnails stays legible), nearest-neighbour when growing.
  Image scaled(int w, int h) const;
  // From a GL colour buffer (rows bottom-up): flips rows.
  static Image from_bottom_up(const std::uint8_t* rgba, int w, int h);
};

// Writes an 8-bit RGBA PNG to `path` atomically (a temporary name in the same
// folder, then rename). `fast` trades file size for encoding speed.
// Throws std::runtime_error naming the path on failure.
void write_png(const std::filesystem::path& path, const Image& image, bool fast = true);
// Reads any PNG into RGBA8. Throws std::runtime_error naming the path.
Image read_png(const std::filesystem::path& path);

// Writes text to `path` atomically (temporary name + rename).
void write_text_file(const std::filesystem::path& path, const std::string& text);

struct ContactSheetOptions {
  int columns = 4;          // frames per row
  int thumb_width = 480;    // each frame is scaled (area-averaged) to this width, keeping aspect
  int caption_size = 16;    // caption font pixel size (FreeType, render/text.h)
  int header_size = 20;     // header font pixel size
  int margin = 8;
  // At most this many frames: beyond it, this many evenly spaced ones (the
  // first and the last always among them) and the header says how many were
  // left out. Caps the sheet at ceil(max_frames / columns) rows, e.g. 6 rows
  // of 4 × 480 px thumbnails: 1960 × about 1900 px for 16:9 frames.
  int max_frames = 24;
  std::string header;       // one line above the grid (e.g. env, seed, model); "" = none
  Rgba background{32, 32, 32, 255};
  Rgba caption_colour{235, 235, 235, 255};
};

// The frames a contact sheet shows out of n (indices ascending): all when
// n <= max_frames, else max_frames evenly spaced ones including 0 and n − 1.
std::vector<std::size_t> contact_sheet_picks(std::size_t n, int max_frames);

// A grid of frames, each with its caption (e.g. "t = 6.30 s") under it, and
// the header line above. Throws std::invalid_argument when frames is empty,
// captions differ in count, or an option is not positive.
Image contact_sheet(const std::vector<Image>& frames, const std::vector<std::string>& captions,
                    const ContactSheetOptions& options = {});

}  // namespace efsim::render
