// Policy map computation and drawing (see policy_map.h).
#include "render/policy_map.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "render/colours.h"
#include "render/text.h"

namespace efsim::render {

void PolicyMapOptions::validate() const {
  if (resolution < 2 || resolution > 1000)
    throw std::invalid_argument("resolution: must be in 2..1000, got " + std::to_string(resolution));
}

std::vector<double> policy_map_belief(double x, double y, const PolicyMapOptions& o) {
  if (!(x >= 1 && x <= 4)) throw std::invalid_argument("policy map: x (rival position) must be in [1,4]");
  if (!(y >= 1 && y <= 2)) throw std::invalid_argument("policy map: y (blocking) must be in [1,2]");
  std::vector<double> b(planner::kNumStates, 0.0);
  const int lo = std::min(2, static_cast<int>(std::floor(x)) - 1);  // 0..2; x = 4 → lo 2, f 1
  const double f = x - (lo + 1);
  const double p_blocking_yes = 2 - y;
  const int ego = static_cast<int>(planner::Position::at);
  const int aggr = static_cast<int>(o.aggressiveness);
  const int los = o.clear_line_of_sight ? 0 : 1;  // factor value 0 = yes
  for (int r = 0; r < 2; ++r) {
    const double pr = r == 0 ? 1 - f : f;
    for (int blk = 0; blk < 2; ++blk) {
      const double pb = blk == 0 ? p_blocking_yes : 1 - p_blocking_yes;
      // SPEC §1 indexing: ego + 4·rival + 16·blk + 32·aggr + 96·los.
      b[ego + 4 * (lo + r) + 16 * blk + 32 * aggr + 96 * los] += pr * pb;
    }
  }
  return b;
}

PolicyMap compute_policy_map(const planner::QmdpPolicy& policy, const PolicyMapOptions& o) {
  o.validate();
  if (policy.num_actions() != 3 || policy.alpha[0].size() != planner::kNumStates)
    throw std::invalid_argument("policy map: needs a stop-uncontrolled policy (3 actions, 192 states)");
  PolicyMap map;
  map.resolution = o.resolution;
  const int n = o.resolution;
  map.cells.resize(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      auto& c = map.cells[j * n + i];
      c.x = 1 + 3 * (i + 0.5) / n;
      c.y = 1 + (j + 0.5) / n;
      const auto b = policy_map_belief(c.x, c.y, o);
      const auto v = policy.values(b);
      for (int a = 0; a < 3; ++a) c.value[a] = v[a];
      c.action = policy.action(b);
    }
  return map;
}

std::array<int, 2> PolicyMapLayout::pixel_of(double x, double y) const {
  const int px = left + static_cast<int>(std::floor((x - 1) / 3 * plot_width));
  const int py = top + plot_height - 1 - static_cast<int>(std::floor((y - 1) * plot_height));
  return {std::min(px, left + plot_width - 1), std::max(py, top)};
}

namespace {
const char* kAggrNames[] = {"cautious", "normal", "aggressive"};
}

Image draw_policy_map(const PolicyMap& map, const PolicyMapOptions& o, const PolicyMapLayout& L) {
  const Rgba white{255, 255, 255, 255}, ink = colours::text_dark;
  Image img(L.width, L.height, white);
  const int n = map.resolution;
  // Each image pixel of the plot shows the cell containing its belief point.
  for (int py = 0; py < L.plot_height; ++py) {
    const double y = 1 + (L.plot_height - 1 - py + 0.5) / L.plot_height;
    const int j = std::min(n - 1, static_cast<int>((y - 1) * n));
    for (int px = 0; px < L.plot_width; ++px) {
      const double x = 1 + 3 * (px + 0.5) / L.plot_width;
      const int i = std::min(n - 1, static_cast<int>((x - 1) / 3 * n));
      img.set(L.left + px, L.top + py, colours::for_action(map.cell(i, j).action));
    }
  }
  img.draw_rect(L.left - 1, L.top - 1, L.plot_width + 2, L.plot_height + 2, ink);
  const Font font;
  const int s = 16;  // font pixel size
  const auto measure_text = [&](const std::string& t, int px) { return font.measure(t, px); };
  const auto draw_text = [&](Image& im, int x, int y, const std::string& t, Rgba c, int px) {
    font.draw(im, x, y, t, c, px);
  };
  // x axis: the four rival positions at x = 1..4.
  const char* pos[] = {"before", "at", "inside", "after"};
  for (int k = 0; k < 4; ++k) {
    const int px = L.left + static_cast<int>(std::lround(k / 3.0 * (L.plot_width - 1)));
    img.draw_line(px, L.top + L.plot_height, px, L.top + L.plot_height + 6, ink);
    const auto sz = measure_text(pos[k], s);
    draw_text(img, px - sz.width / 2, L.top + L.plot_height + 10, pos[k], ink, s);
  }
  {
    const std::string xl = "rival position (belief mixed between neighbours)";
    const auto sz = measure_text(xl, s);
    draw_text(img, L.left + (L.plot_width - sz.width) / 2, L.top + L.plot_height + 34, xl, ink, s);
  }
  // y axis: blocking yes at the bottom (y = 1), no at the top (y = 2).
  for (int k = 0; k < 2; ++k) {
    const int py = L.top + L.plot_height - 1 - k * (L.plot_height - 1);
    img.draw_line(L.left - 7, py, L.left - 1, py, ink);
    const char* name = k == 0 ? "yes" : "no";
    const auto sz = measure_text(name, s);
    draw_text(img, L.left - 10 - sz.width, py - sz.height / 2, name, ink, s);
  }
  draw_text(img, 8, L.top + L.plot_height / 2 - 30, "rival", ink, s);
  draw_text(img, 8, L.top + L.plot_height / 2 - 12, "blocking", ink, s);
  std::string title = o.title;
  if (title.empty())
    title = std::string("QMDP policy: ego at stop sign, line of sight ") +
            (o.clear_line_of_sight ? "yes" : "no") + ", rival " +
            kAggrNames[static_cast<int>(o.aggressiveness)];
  draw_text(img, L.left, 16, title, ink, s);
  // Legend right of the plot.
  const char* actions[] = {"stop", "edge", "go"};
  for (int a = 0; a < 3; ++a) {
    const int x = L.left + L.plot_width + 20, y = L.top + 10 + a * 30;
    img.fill_rect(x, y, 20, 20, colours::for_action(a));
    img.draw_rect(x, y, 20, 20, ink);
    draw_text(img, x + 28, y + 3, actions[a], ink, s);
  }
  return img;
}

std::string policy_map_csv(const PolicyMap& map) {
  std::ostringstream out;
  out << "x,y,action,value_stop,value_edge,value_go\n";
  char buf[200];
  for (const auto& c : map.cells) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%s,%.6f,%.6f,%.6f\n", c.x, c.y,
                  planner::action_name(static_cast<planner::Action>(c.action)), c.value[0],
                  c.value[1], c.value[2]);
    out << buf;
  }
  return out.str();
}

PolicyMap write_policy_map(const planner::Pomdp& pomdp, const PolicyMapOptions& options,
                           const std::filesystem::path& dir) {
  options.validate();
  const auto policy = planner::solve_qmdp(pomdp);
  auto map = compute_policy_map(policy, options);
  std::filesystem::create_directories(dir);
  write_png(dir / "policy_map.png", draw_policy_map(map, options), false);
  write_text_file(dir / "policy_map.csv", policy_map_csv(map));
  return map;
}

}  // namespace efsim::render
