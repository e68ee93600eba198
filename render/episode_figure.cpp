#include "render/episode_figure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace efsim::render {

EpisodeEvents episode_events(const EpisodeTrace& tr, bool goal_reached) {
  constexpr double kStanding = 0.1;  // m/s
  EpisodeEvents e;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (e.hold < 0 && tr.speed[i] < kStanding && tr.ego_pos[i] <= 1 && i > 0) e.hold = tr.t[i];
    if (e.cross < 0 && i > 0 && tr.ego_pos[i - 1] <= 1 && tr.ego_pos[i] >= 2) e.cross = tr.t[i];
  }
  if (goal_reached && !tr.t.empty()) e.goal = tr.t.back();
  return e;
}

namespace {

struct Style {
  unsigned char grey;
  std::vector<double> dash;
};
const Style kStyles[kMaxEpisodeCurves] = {{0, {}},           {120, {6, 3}},      {0, {1.5, 2.5}},
                                          {120, {8, 2, 2, 2}}, {0, {10, 3, 2, 3}}, {170, {}}};

// Value of the trace at time t (the step at or before it).
double at_time(const std::vector<double>& t, const std::vector<double>& v, double when) {
  const auto it = std::upper_bound(t.begin(), t.end(), when);
  return v[it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin() - 1)];
}

void marker(cairo_t* cr, int kind, double x, double y) {
  cairo_new_path(cr);
  if (kind == 0) cairo_rectangle(cr, x - 3.5, y - 3.5, 7, 7);  // hold: square
  else if (kind == 1) {                                        // cross: triangle
    cairo_move_to(cr, x, y - 4.5);
    cairo_line_to(cr, x + 4.5, y + 3.5);
    cairo_line_to(cr, x - 4.5, y + 3.5);
    cairo_close_path(cr);
  } else {  // goal: diamond
    cairo_move_to(cr, x, y - 5);
    cairo_line_to(cr, x + 5, y);
    cairo_line_to(cr, x, y + 5);
    cairo_line_to(cr, x - 5, y);
    cairo_close_path(cr);
  }
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_stroke(cr);
}

}  // namespace

std::vector<std::filesystem::path> write_episode_figure(const std::vector<EpisodeCurve>& eps,
                                                        const std::filesystem::path& dir, const std::string& name,
                                                        const std::vector<FigureFormat>& formats) {
  if (eps.empty()) throw std::invalid_argument("episode figure: no episodes");
  if (eps.size() > kMaxEpisodeCurves)
    throw std::invalid_argument("episode figure: at most " + std::to_string(kMaxEpisodeCurves) + " episodes (line styles)");
  double t_max = 0, v_max = 1;
  for (const auto& e : eps) {
    if (e.trace.t.empty()) throw std::invalid_argument("episode figure: episode '" + e.label + "' has no rows");
    t_max = std::max(t_max, e.trace.t.back());
    for (double v : e.trace.speed) v_max = std::max(v_max, v);
  }
  t_max = std::ceil(t_max);
  v_max = 2 * std::ceil(v_max / 2);  // speed ticks every 2 m/s (labels stay exact)
  constexpr double kLeft = 64, kRight = 150, kTop = 16, kPanelH = 110, kGap = 14, kBottom = 40, kPlotW = 420;
  FigureSize size;
  size.width = kLeft + kPlotW + kRight;
  size.height = kTop + 3 * kPanelH + 2 * kGap + kBottom;
  const auto X = [&](double t) { return kLeft + t / t_max * kPlotW; };
  const auto draw = [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const char* titles[3] = {"speed (m/s)", "ego position", "visibility"};
    for (int p = 0; p < 3; ++p) {
      const double y0 = kTop + p * (kPanelH + kGap);
      const double lo = 0, hi = p == 0 ? v_max : p == 1 ? 3 : 1;
      const auto Y = [&](double v) { return y0 + kPanelH - (v - lo) / (hi - lo) * kPanelH; };
      // Grid and axes.
      cairo_set_dash(cr, nullptr, 0, 0);
      set_rgb(cr, 225, 225, 225);
      cairo_set_line_width(cr, 0.6);
      const int yticks = p == 1 ? 3 : p == 0 ? static_cast<int>(v_max / 2) : 4;
      for (int k = 0; k <= yticks; ++k) {
        const double v = lo + (hi - lo) * k / yticks;
        cairo_move_to(cr, kLeft, Y(v));
        cairo_line_to(cr, kLeft + kPlotW, Y(v));
        cairo_stroke(cr);
        set_rgb(cr, 20, 20, 20);
        static const char* pos[] = {"before", "at", "inside", "after"};
        char buf[16];
        std::snprintf(buf, sizeof buf, p == 0 ? "%.0f" : "%.2g", v);
        figure_text(cr, kLeft - 5, Y(v) + 3, p == 1 ? pos[k] : buf, 8, Align::right);
        set_rgb(cr, 225, 225, 225);
      }
      set_rgb(cr, 20, 20, 20);
      cairo_set_line_width(cr, 0.8);
      cairo_rectangle(cr, kLeft, y0, kPlotW, kPanelH);
      cairo_stroke(cr);
      cairo_save(cr);
      cairo_translate(cr, 14, y0 + kPanelH / 2);
      cairo_rotate(cr, -M_PI / 2);
      figure_text(cr, 0, 0, titles[p], 9, Align::centre);
      cairo_restore(cr);
      // The episodes.
      for (std::size_t k = 0; k < eps.size(); ++k) {
        const auto& tr = eps[k].trace;
        const auto& v = p == 0 ? tr.speed : p == 2 ? tr.visibility : std::vector<double>(tr.ego_pos.begin(), tr.ego_pos.end());
        set_rgb(cr, kStyles[k].grey, kStyles[k].grey, kStyles[k].grey);
        cairo_set_line_width(cr, 1.6);
        cairo_set_dash(cr, kStyles[k].dash.data(), static_cast<int>(kStyles[k].dash.size()), 0);
        for (std::size_t i = 0; i < tr.t.size(); ++i) {
          if (i == 0) cairo_move_to(cr, X(tr.t[i]), Y(v[i]));
          else if (p == 1) {  // a step plot for the categorical position
            cairo_line_to(cr, X(tr.t[i]), Y(v[i - 1]));
            cairo_line_to(cr, X(tr.t[i]), Y(v[i]));
          } else cairo_line_to(cr, X(tr.t[i]), Y(v[i]));
        }
        cairo_stroke(cr);
        const EpisodeEvents ev = episode_events(tr, eps[k].goal_reached);
        const double times[3] = {ev.hold, ev.cross, ev.goal};
        for (int m = 0; m < 3; ++m)
          if (times[m] >= 0) marker(cr, m, X(times[m]), Y(at_time(tr.t, v, times[m])));
      }
    }
    // The shared time axis under the last panel.
    const double yb = kTop + 3 * kPanelH + 2 * kGap;
    set_rgb(cr, 20, 20, 20);
    cairo_set_dash(cr, nullptr, 0, 0);
    const double step = t_max > 20 ? 5 : t_max > 8 ? 2 : 1;
    for (double t = 0; t <= t_max + 1e-9; t += step) {
      cairo_move_to(cr, X(t), yb);
      cairo_line_to(cr, X(t), yb + 4);
      cairo_stroke(cr);
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.0f", t);
      figure_text(cr, X(t), yb + 14, buf, 8, Align::centre);
    }
    figure_text(cr, kLeft + kPlotW / 2, yb + 30, "time (s)", 9, Align::centre);
    // Legend: episodes (line styles), then events (markers).
    const double lx = kLeft + kPlotW + 14;
    double ly = kTop + 10;
    for (std::size_t k = 0; k < eps.size(); ++k, ly += 16) {
      set_rgb(cr, kStyles[k].grey, kStyles[k].grey, kStyles[k].grey);
      cairo_set_line_width(cr, 1.6);
      cairo_set_dash(cr, kStyles[k].dash.data(), static_cast<int>(kStyles[k].dash.size()), 0);
      cairo_move_to(cr, lx, ly - 3);
      cairo_line_to(cr, lx + 22, ly - 3);
      cairo_stroke(cr);
      set_rgb(cr, 20, 20, 20);
      figure_text(cr, lx + 28, ly, eps[k].label, 9);
    }
    ly += 8;
    const char* events[3] = {"stop-sign hold", "crossing the line", "goal"};
    for (int m = 0; m < 3; ++m, ly += 16) {
      marker(cr, m, lx + 11, ly - 3);
      set_rgb(cr, 20, 20, 20);
      figure_text(cr, lx + 28, ly, events[m], 9);
    }
  };
  return write_figure(dir, name, size, formats, draw);
}

}  // namespace efsim::render
