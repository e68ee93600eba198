// SVG chart writer (see svg_plot.h). Plain SVG 1.1, no scripts, no fonts
// beyond the generic sans-serif, so the files view anywhere offline.
#include "render/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace efsim::render {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::abs(v) < step * 1e-9 ? 0 : v);
  return t;
}

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string colour(Rgba c) {
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string tick_label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Frame {
  double left = 70, right = 170, top = 36, bottom = 50;  // margins; legend on the right
  double w, h;
  double x0, x1, y0, y1;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (w - left - right); }
  double py(double y) const { return h - bottom - (y - y0) / (y1 - y0) * (h - top - bottom); }
};

void header(std::ostringstream& o, int w, int h, const std::string& title) {
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
    << "\" viewBox=\"0 0 " << w << ' ' << h << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title.empty())
    o << "<text x=\"" << w / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">"
      << esc(title) << "</text>\n";
}

// One point's marker (Series::marker).
std::string marker_svg(int shape, double x, double y, const std::string& col) {
  std::ostringstream o;
  const std::string fill = " fill=\"" + col + "\" stroke=\"" + col + "\"/>\n";
  switch (shape) {
    case 1: o << "<rect x=\"" << num(x - 3.5) << "\" y=\"" << num(y - 3.5) << "\" width=\"7\" height=\"7\"" << fill; break;
    case 2:
      o << "<path d=\"M" << num(x) << ',' << num(y - 4.5) << "L" << num(x + 4.5) << ',' << num(y + 3.5) << "L"
        << num(x - 4.5) << ',' << num(y + 3.5) << "Z\"" << fill;
      break;
    case 3:
      o << "<path d=\"M" << num(x) << ',' << num(y - 5) << "L" << num(x + 5) << ',' << num(y) << "L" << num(x) << ','
        << num(y + 5) << "L" << num(x - 5) << ',' << num(y) << "Z\"" << fill;
      break;
    case 4:
      o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"3.5\" fill=\"white\" stroke=\"" << col
        << "\" stroke-width=\"1.5\"/>\n";
      break;
    default: o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"3.5\"" << fill;
  }
  return o.str();
}

}  // namespace

std::string line_chart_svg(const LineChart& c) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : c.series) {
    if (s.x.size() != s.y.size() || (!s.y_err.empty() && s.y_err.size() != s.y.size()))
      throw std::invalid_argument("chart '" + c.title + "': series '" + s.name +
                                  "': x, y and y_err sizes differ");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double e = s.y_err.empty() ? 0 : std::abs(s.y_err[i]);
      if (std::isnan(s.x[i]) || std::isnan(s.y[i]) || std::isnan(e))
        throw std::invalid_argument("chart '" + c.title + "': series '" + s.name + "': NaN value");
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i] - e);
      ymax = std::max(ymax, s.y[i] + e);
    }
  }
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  for (const auto& [v, name] : c.y_categories) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
  Frame f;
  f.w = c.width;
  f.h = c.height;
  f.x0 = c.x_min.value_or(xmin);
  f.x1 = c.x_max.value_or(xmax);
  if (!(f.x1 > f.x0)) f.x1 = f.x0 + 1;
  std::vector<double> yt;
  if (c.y_categories.empty()) {
    yt = nice_ticks(c.y_min.value_or(ymin), c.y_max.value_or(ymax));
    f.y0 = c.y_min.value_or(std::min(ymin, yt.front()));
    f.y1 = c.y_max.value_or(std::max(ymax, yt.back()));
  } else {
    f.y0 = c.y_min.value_or(ymin - 0.3);
    f.y1 = c.y_max.value_or(ymax + 0.3);
  }
  if (!(f.y1 > f.y0)) f.y1 = f.y0 + 1;

  std::ostringstream o;
  header(o, c.width, c.height, c.title);
  const double L = f.left, R = f.w - f.right, T = f.top, B = f.h - f.bottom;
  // Grid and ticks.
  o << "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  const auto xt = nice_ticks(f.x0, f.x1, 8);
  for (double x : xt)
    if (x >= f.x0 - 1e-9 && x <= f.x1 + 1e-9)
      o << "<line x1=\"" << num(f.px(x)) << "\" y1=\"" << T << "\" x2=\"" << num(f.px(x)) << "\" y2=\"" << B << "\"/>\n";
  std::vector<std::pair<double, std::string>> ylabels = c.y_categories;
  if (ylabels.empty())
    for (double y : yt) ylabels.push_back({y, tick_label(y)});
  for (const auto& [y, name] : ylabels)
    if (y >= f.y0 - 1e-9 && y <= f.y1 + 1e-9)
      o << "<line x1=\"" << L << "\" y1=\"" << num(f.py(y)) << "\" x2=\"" << R << "\" y2=\"" << num(f.py(y)) << "\"/>\n";
  o << "</g>\n<g font-size=\"12\">\n";
  for (double x : xt)
    if (x >= f.x0 - 1e-9 && x <= f.x1 + 1e-9)
      o << "<text x=\"" << num(f.px(x)) << "\" y=\"" << B + 16 << "\" text-anchor=\"middle\">" << tick_label(x) << "</text>\n";
  for (const auto& [y, name] : ylabels)
    if (y >= f.y0 - 1e-9 && y <= f.y1 + 1e-9)
      o << "<text x=\"" << L - 6 << "\" y=\"" << num(f.py(y) + 4) << "\" text-anchor=\"end\">" << esc(name) << "</text>\n";
  o << "</g>\n";
  o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << R - L << "\" height=\"" << B - T
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << (L + R) / 2 << "\" y=\"" << f.h - 10 << "\" text-anchor=\"middle\">" << esc(c.x_label) << "</text>\n";
  o << "<text transform=\"translate(16," << (T + B) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << esc(c.y_label) << "</text>\n";
  // Data, clipped to the plot area.
  o << "<clipPath id=\"plot\"><rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << R - L
    << "\" height=\"" << B - T << "\"/></clipPath>\n<g clip-path=\"url(#plot)\" fill=\"none\">\n";
  for (const auto& s : c.series) {
    const std::string col = colour(s.colour);
    if (s.band && s.y_err.size() == s.x.size() && s.x.size() >= 2) {
      o << "<polygon fill=\"" << col << "\" fill-opacity=\"0.18\" stroke=\"none\" points=\"";
      for (std::size_t i = 0; i < s.x.size(); ++i) o << num(f.px(s.x[i])) << ',' << num(f.py(s.y[i] + s.y_err[i])) << ' ';
      for (std::size_t i = s.x.size(); i-- > 0;) o << num(f.px(s.x[i])) << ',' << num(f.py(s.y[i] - s.y_err[i])) << ' ';
      o << "\"/>\n";
    }
    if (s.x.size() >= 2) {
      o << "<polyline stroke=\"" << col << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "")
        << " points=\"";
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (s.step && i > 0) o << num(f.px(s.x[i])) << ',' << num(f.py(s.y[i - 1])) << ' ';
        o << num(f.px(s.x[i])) << ',' << num(f.py(s.y[i])) << ' ';
      }
      o << "\"/>\n";
    }
    for (std::size_t i = 0; !s.band && i < s.y_err.size(); ++i) {
      const double x = f.px(s.x[i]), lo = f.py(s.y[i] - s.y_err[i]), hi = f.py(s.y[i] + s.y_err[i]);
      o << "<path stroke=\"" << col << "\" stroke-width=\"1.5\" d=\"M" << num(x) << ',' << num(lo)
        << "V" << num(hi) << "M" << num(x - 5) << ',' << num(lo) << "h10M" << num(x - 5) << ','
        << num(hi) << "h10\"/>\n";
    }
    if (s.markers || s.x.size() == 1)
      for (std::size_t i = 0; i < s.x.size(); ++i) o << marker_svg(s.marker, f.px(s.x[i]), f.py(s.y[i]), col);
  }
  o << "</g>\n";
  // Legend.
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const double y = T + 10 + 20.0 * k;
    o << "<line x1=\"" << R + 14 << "\" y1=\"" << y << "\" x2=\"" << R + 38 << "\" y2=\"" << y
      << "\" stroke=\"" << colour(c.series[k].colour) << "\" stroke-width=\"3\""
      << (c.series[k].dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n"
      << (c.series[k].markers ? marker_svg(c.series[k].marker, R + 26, y, colour(c.series[k].colour)) : "")
      << "<text x=\"" << R + 44 << "\" y=\"" << y + 4 << "\">" << esc(c.series[k].name) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string timeline_svg(const TimelineChart& c) {
  double t0 = 0, t1 = 1;
  if (!c.segments.empty()) {
    t0 = c.segments.front().t0;
    t1 = c.segments.front().t1;
    for (const auto& s : c.segments) t0 = std::min(t0, s.t0), t1 = std::max(t1, s.t1);
  }
  if (!(t1 > t0)) t1 = t0 + 1;
  Frame f;
  f.w = c.width;
  f.h = c.height;
  f.x0 = t0;
  f.x1 = t1;
  f.y0 = 0;
  f.y1 = 1;
  std::ostringstream o;
  header(o, c.width, c.height, c.title);
  const double L = f.left, R = f.w - f.right, T = f.top, B = f.h - f.bottom;
  for (const auto& s : c.segments)
    o << "<rect x=\"" << num(f.px(s.t0)) << "\" y=\"" << T << "\" width=\""
      << num(std::max(0.0, f.px(s.t1) - f.px(s.t0))) << "\" height=\"" << B - T << "\" fill=\""
      << colour(s.colour) << "\"><title>" << esc(s.label) << " " << num(s.t0) << "-" << num(s.t1)
      << " s</title></rect>\n";
  o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << R - L << "\" height=\"" << B - T
    << "\" fill=\"none\" stroke=\"black\"/>\n<g font-size=\"12\">\n";
  for (double x : nice_ticks(t0, t1, 8))
    if (x >= t0 - 1e-9 && x <= t1 + 1e-9)
      o << "<line x1=\"" << num(f.px(x)) << "\" y1=\"" << B << "\" x2=\"" << num(f.px(x)) << "\" y2=\""
        << B + 5 << "\" stroke=\"black\"/><text x=\"" << num(f.px(x)) << "\" y=\"" << B + 18
        << "\" text-anchor=\"middle\">" << tick_label(x) << "</text>\n";
  o << "</g>\n<text x=\"" << (L + R) / 2 << "\" y=\"" << f.h - 8 << "\" text-anchor=\"middle\">"
    << esc(c.x_label) << "</text>\n";
  for (std::size_t k = 0; k < c.legend.size(); ++k) {
    const double y = T + 4 + 20.0 * k;
    o << "<rect x=\"" << R + 14 << "\" y=\"" << y << "\" width=\"14\" height=\"14\" fill=\""
      << colour(c.legend[k].second) << "\"/><text x=\"" << R + 34 << "\" y=\"" << y + 12 << "\">"
      << esc(c.legend[k].first) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace efsim::render
