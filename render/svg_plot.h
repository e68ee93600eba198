// Line charts as SVG text (axes, nice ticks, labels, legend, error bars, step
// lines, categorical y ticks) and a coloured timeline chart. Used for episode
// profiles (paper Fig. 2b-d) and results charts (metric vs training effort).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/colours.h"
#include "render/image.h"

namespace efsim::render {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> y_err;  // empty, or one half-height error bar per point
  Rgba colour = colours::series_black;
  bool step = false;          // hold each y until the next x (piecewise constant)
  bool markers = false;       // a dot at every point
  bool band = false;          // y ± y_err as a translucent band around the line (no error-bar caps)
  bool dashed = false;        // a dashed line (reference values, e.g. the paper's)
  // The marker's shape at each point (and in the legend): 0 disc, 1 square,
  // 2 triangle, 3 diamond, 4 ring (an open circle). Series of one colour
  // differ by it (render/colours.h: one meaning per colour).
  int marker = 0;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::optional<double> x_min, x_max, y_min, y_max;  // default: the data range, padded to ticks
  // Categorical y axis (e.g. {0,"before"},{1,"at"}...): replaces numeric ticks.
  std::vector<std::pair<double, std::string>> y_categories;
  int width = 800, height = 360;
};

// Throws std::invalid_argument when a series' x, y (and y_err) sizes differ
// or a value is NaN.
std::string line_chart_svg(const LineChart& chart);

struct TimelineSegment {
  double t0 = 0, t1 = 0;
  std::string label;  // e.g. "stop"
  Rgba colour;
};
struct TimelineChart {
  std::string title, x_label = "time [s]";
  std::vector<TimelineSegment> segments;
  std::vector<std::pair<std::string, Rgba>> legend;
  int width = 800, height = 160;
};
std::string timeline_svg(const TimelineChart& chart);

// Tick positions covering [lo, hi] with a 1/2/5·10^k step (about `target` ticks).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace efsim::render
