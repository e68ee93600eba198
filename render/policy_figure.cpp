#include "render/policy_figure.h"

#include <cmath>
#include <stdexcept>

#include "render/colours.h"

namespace efsim::render {
namespace {

// The QMDP action at rival position x and P(blocking) p (policy_map.h's y = 2 − p).
int action_at(const planner::QmdpPolicy& policy, const PolicyMapOptions& o, double x, double p) {
  return policy.action(policy_map_belief(x, 2 - p, o));
}

}  // namespace

std::vector<PolicyStrip> policy_strips(const planner::QmdpPolicy& policy, const PolicyMapOptions& o, int columns) {
  if (columns < 2) throw std::invalid_argument("policy figure: columns must be at least 2");
  constexpr int kCoarse = 200;     // samples along P per strip before refining
  constexpr double kTol = 1e-5;    // bisection tolerance in P
  std::vector<PolicyStrip> strips;
  for (int c = 0; c < columns; ++c) {
    PolicyStrip s;
    s.x = 1 + 3 * (c + 0.5) / columns;
    int prev = action_at(policy, o, s.x, 0);
    s.actions.push_back(prev);
    for (int k = 1; k <= kCoarse; ++k) {
      const double p = static_cast<double>(k) / kCoarse;
      const int a = action_at(policy, o, s.x, p);
      if (a == prev) continue;
      double lo = static_cast<double>(k - 1) / kCoarse, hi = p;
      while (hi - lo > kTol) {
        const double mid = (lo + hi) / 2;
        (action_at(policy, o, s.x, mid) == prev ? lo : hi) = mid;
      }
      s.change_p.push_back((lo + hi) / 2);
      s.actions.push_back(a);
      prev = a;
    }
    strips.push_back(std::move(s));
  }
  return strips;
}

std::vector<std::filesystem::path> write_policy_figure(const std::vector<PolicyPanel>& panels,
                                                       const std::filesystem::path& dir, const std::string& name,
                                                       const std::vector<FigureFormat>& formats, int columns) {
  if (panels.empty()) throw std::invalid_argument("policy figure: no panels");
  std::vector<std::vector<PolicyStrip>> strips;
  for (const auto& p : panels) strips.push_back(policy_strips(p.policy, p.options, columns));
  // Layout in points: each panel 240 × 170 plot, axes left and below,
  // a shared legend on the right.
  constexpr double kPlotW = 240, kPlotH = 170, kLeft = 58, kTop = 34, kGap = 34, kBottom = 52, kLegendW = 86;
  FigureSize size;
  size.width = kLeft + panels.size() * kPlotW + (panels.size() - 1) * kGap + 16 + kLegendW;
  size.height = kTop + kPlotH + kBottom;
  const auto draw = [&](cairo_t* cr) {
    set_rgb(cr, 255, 255, 255);
    cairo_paint(cr);
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const double x0 = kLeft + k * (kPlotW + kGap), y0 = kTop;
      const auto X = [&](double x) { return x0 + (x - 1) / 3 * kPlotW; };
      const auto Y = [&](double p) { return y0 + (1 - p) * kPlotH; };
      const auto& st = strips[k];
      const double half = 1.5 / columns;  // half a strip in x units
      // Regions: per strip, one rectangle per action run (a hair wider than
      // the strip so no seams show between neighbours).
      for (const auto& s : st) {
        for (std::size_t r = 0; r < s.actions.size(); ++r) {
          const double p0 = r == 0 ? 0 : s.change_p[r - 1];
          const double p1 = r == s.change_p.size() ? 1 : s.change_p[r];
          const Rgba c = colours::for_action(s.actions[r]);
          set_rgb(cr, c.r, c.g, c.b);
          const double xa = X(std::max(1.0, s.x - half)), xb = X(std::min(4.0, s.x + half));
          cairo_rectangle(cr, xa - 0.15, Y(p1), xb - xa + 0.3, Y(p0) - Y(p1));
          cairo_fill(cr);
        }
      }
      // Boundaries: join the k-th change point of neighbouring strips that
      // separate the same pair of actions.
      set_rgb(cr, 20, 20, 20, 0.9);
      cairo_set_line_width(cr, 0.9);
      for (std::size_t c = 0; c + 1 < st.size(); ++c)
        for (std::size_t i = 0; i < st[c].change_p.size(); ++i)
          for (std::size_t j = 0; j < st[c + 1].change_p.size(); ++j)
            if (st[c].actions[i] == st[c + 1].actions[j] && st[c].actions[i + 1] == st[c + 1].actions[j + 1] &&
                std::abs(st[c].change_p[i] - st[c + 1].change_p[j]) < 0.1) {
              cairo_move_to(cr, X(st[c].x), Y(st[c].change_p[i]));
              cairo_line_to(cr, X(st[c + 1].x), Y(st[c + 1].change_p[j]));
              cairo_stroke(cr);
              break;
            }
      // Frame, ticks, labels.
      set_rgb(cr, 20, 20, 20);
      cairo_set_line_width(cr, 1);
      cairo_rectangle(cr, x0, y0, kPlotW, kPlotH);
      cairo_stroke(cr);
      const char* pos[] = {"before", "at", "inside", "after"};
      for (int i = 0; i < 4; ++i) {
        const double x = X(1 + i);
        cairo_move_to(cr, x, y0 + kPlotH);
        cairo_line_to(cr, x, y0 + kPlotH + 4);
        cairo_stroke(cr);
        figure_text(cr, x, y0 + kPlotH + 15, pos[i], 9, Align::centre);
      }
      figure_text(cr, x0 + kPlotW / 2, y0 + kPlotH + 32, "rival position", 10, Align::centre);
      for (double p : {0.0, 0.5, 1.0}) {
        cairo_move_to(cr, x0 - 4, Y(p));
        cairo_line_to(cr, x0, Y(p));
        cairo_stroke(cr);
        figure_text(cr, x0 - 6, Y(p) + 3, p == 0.5 ? "0.5" : p == 0 ? "0" : "1", 9, Align::right);
      }
      if (k == 0) {
        cairo_save(cr);
        cairo_translate(cr, x0 - 30, y0 + kPlotH / 2);
        cairo_rotate(cr, -M_PI / 2);
        figure_text(cr, 0, 0, "P(blocking)", 10, Align::centre);
        cairo_restore(cr);
      }
      figure_text(cr, x0 + kPlotW / 2, y0 - 10, panels[k].label, 10, Align::centre, true);
    }
    // The shared legend.
    const double lx = size.width - kLegendW, ly = kTop + 8;
    const char* names[] = {"stop", "edge", "go"};
    for (int a = 0; a < 3; ++a) {
      const Rgba c = colours::for_action(a);
      set_rgb(cr, c.r, c.g, c.b);
      cairo_rectangle(cr, lx, ly + a * 20, 14, 14);
      cairo_fill_preserve(cr);
      set_rgb(cr, 20, 20, 20);
      cairo_set_line_width(cr, 0.6);
      cairo_stroke(cr);
      figure_text(cr, lx + 20, ly + a * 20 + 11, names[a], 10);
    }
  };
  return write_figure(dir, name, size, formats, draw);
}

}  // namespace efsim::render
