// Vector figures through cairo: a figure is drawn once into a recording
// surface, then replayed into each requested format (SVG, PDF, PNG), so the
// three files show the same picture. Text is DejaVu Sans through cairo's
// FreeType backend (embedded as outlines in SVG/PDF).
#pragma once
#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace efsim::render {

enum class FigureFormat { svg, pdf, png };
// "svg,pdf,png" (any non-empty subset, comma separated, no repeats).
// Throws std::invalid_argument naming the bad item.
std::vector<FigureFormat> parse_formats(const std::string& list);
const char* format_extension(FigureFormat f);  // "svg" | "pdf" | "png"

struct FigureSize {
  double width = 640, height = 360;  // points (1/72 in); PNG pixels = points × png_scale
  double png_scale = 2;              // PNG pixels per point (2: sharp on screens and slides)
};

// Draws with `draw(cr)` once (coordinates in points, origin top-left) and
// writes DIR/NAME.EXT for each format (each to a temporary name, then
// renamed). Returns the paths written. Throws std::runtime_error naming the
// file when cairo cannot write it.
std::vector<std::filesystem::path> write_figure(const std::filesystem::path& dir, const std::string& name,
                                                const FigureSize& size, const std::vector<FigureFormat>& formats,
                                                const std::function<void(cairo_t*)>& draw);

// Small drawing helpers shared by the figures.
void set_rgb(cairo_t* cr, unsigned char r, unsigned char g, unsigned char b, double alpha = 1);
enum class Align { left, centre, right };
// Text with its baseline at y, aligned at x; `size` in points.
void figure_text(cairo_t* cr, double x, double y, const std::string& text, double size, Align align = Align::left,
                 bool bold = false);

}  // namespace efsim::render
