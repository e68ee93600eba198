#include "render/figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <memory>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace efsim::render {

std::vector<FigureFormat> parse_formats(const std::string& list) {
  std::vector<FigureFormat> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    FigureFormat f;
    if (item == "svg") f = FigureFormat::svg;
    else if (item == "pdf") f = FigureFormat::pdf;
    else if (item == "png") f = FigureFormat::png;
    else throw std::invalid_argument("--format: unknown format '" + item + "' (want a comma-separated subset of svg,pdf,png)");
    for (auto g : out)
      if (g == f) throw std::invalid_argument("--format: '" + item + "' given twice");
    out.push_back(f);
  }
  if (out.empty()) throw std::invalid_argument("--format: no format given");
  return out;
}

const char* format_extension(FigureFormat f) {
  return f == FigureFormat::svg ? "svg" : f == FigureFormat::pdf ? "pdf" : "png";
}

namespace {
struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceFree>;
using Context = std::unique_ptr<cairo_t, ContextFree>;

void check(cairo_status_t st, const std::filesystem::path& file) {
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("figure " + file.string() + ": " + cairo_status_to_string(st));
}
}  // namespace

std::vector<std::filesystem::path> write_figure(const std::filesystem::path& dir, const std::string& name,
                                                const FigureSize& size, const std::vector<FigureFormat>& formats,
                                                const std::function<void(cairo_t*)>& draw) {
  std::filesystem::create_directories(dir);
  const cairo_rectangle_t extents{0, 0, size.width, size.height};
  Surface recording(cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &extents));
  {
    Context cr(cairo_create(recording.get()));
    draw(cr.get());
    check(cairo_status(cr.get()), dir / name);
  }
  std::vector<std::filesystem::path> written;
  for (FigureFormat f : formats) {
    const auto path = dir / (name + "." + format_extension(f));
    auto temp = path;
    temp += ".partial";
    Surface target;
    if (f == FigureFormat::svg) target.reset(cairo_svg_surface_create(temp.c_str(), size.width, size.height));
    else if (f == FigureFormat::pdf) target.reset(cairo_pdf_surface_create(temp.c_str(), size.width, size.height));
    else
      target.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(size.width * size.png_scale),
                                              static_cast<int>(size.height * size.png_scale)));
    check(cairo_surface_status(target.get()), path);
    {
      Context cr(cairo_create(target.get()));
      if (f == FigureFormat::png) {
        cairo_scale(cr.get(), size.png_scale, size.png_scale);
        cairo_set_source_rgb(cr.get(), 1, 1, 1);  // opaque white under the figure
        cairo_paint(cr.get());
      }
      cairo_set_source_surface(cr.get(), recording.get(), 0, 0);
      cairo_paint(cr.get());
      check(cairo_status(cr.get()), path);
    }
    if (f == FigureFormat::png) check(cairo_surface_write_to_png(target.get(), temp.c_str()), path);
    cairo_surface_finish(target.get());
    check(cairo_surface_status(target.get()), path);
    target.reset();
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) throw std::runtime_error("figure " + path.string() + ": cannot rename: " + ec.message());
    written.push_back(path);
  }
  return written;
}

void set_rgb(cairo_t* cr, unsigned char r, unsigned char g, unsigned char b, double alpha) {
  cairo_set_source_rgba(cr, r / 255.0, g / 255.0, b / 255.0, alpha);
}

void figure_text(cairo_t* cr, double x, double y, const std::string& text, double size, Align align, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double dx = align == Align::left ? 0 : align == Align::centre ? -e.x_advance / 2 : -e.x_advance;
  cairo_move_to(cr, x + dx, y);
  cairo_show_text(cr, text.c_str());
}

}  // namespace efsim::render
