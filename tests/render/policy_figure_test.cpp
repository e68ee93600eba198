// The Fig. 4 vector figure: smooth boundaries found by bisection agree with
// the policy; panels side by side with the actions' colours where the policy
// says; SVG, PDF and PNG from one drawing; --format parsing.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "render/colours.h"
#include "render/image.h"
#include "render/policy_figure.h"

using namespace efsim::render;
namespace planner = efsim::planner;

namespace {
planner::QmdpPolicy prior_policy() {
  return planner::solve_qmdp(planner::make_stop_uncontrolled(planner::StopUncontrolledParams{}));
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("policy strips: change points by bisection agree with the policy on either side") {
  const auto policy = prior_policy();
  PolicyMapOptions o;
  const auto strips = policy_strips(policy, o, 60);
  REQUIRE(strips.size() == 60);
  int changes = 0;
  for (const auto& s : strips) {
    REQUIRE(s.actions.size() == s.change_p.size() + 1);
    for (std::size_t i = 0; i < s.change_p.size(); ++i) {
      ++changes;
      const double p = s.change_p[i];
      CHECK(p > 0);
      CHECK(p < 1);
      if (i > 0) CHECK(p > s.change_p[i - 1]);
      // 1e-4 either side of the change: the actions below and above it.
      CHECK(policy.action(policy_map_belief(s.x, 2 - (p - 1e-4), o)) == s.actions[i]);
      CHECK(policy.action(policy_map_belief(s.x, 2 - (p + 1e-4), o)) == s.actions[i + 1]);
    }
  }
  CHECK(changes > 0);  // the prior's map is not one colour
  // Random points away from boundaries: the strip's run gives the policy's action.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    const auto& s = strips[static_cast<std::size_t>(u(rng) * 60) % 60];
    const double p = u(rng);
    std::size_t r = 0;
    while (r < s.change_p.size() && p > s.change_p[r]) ++r;
    bool near = false;
    for (double c : s.change_p) near = near || std::abs(c - p) < 1e-3;
    if (!near) CHECK(policy.action(policy_map_belief(s.x, 2 - p, o)) == s.actions[r]);
  }
  CHECK_THROWS_WITH(policy_strips(policy, o, 1), doctest::Contains("columns must be at least 2"));
}

TEST_CASE("policy figure: two panels side by side in SVG, PDF and PNG, colours where the policy says") {
  const auto policy = prior_policy();
  PolicyMapOptions occluded, clear;
  clear.clear_line_of_sight = true;
  const std::vector<PolicyPanel> panels = {{"los no", policy, occluded}, {"los yes", policy, clear}};
  const auto dir = std::filesystem::temp_directory_path() / "efsim_policy_figure_test";
  std::filesystem::remove_all(dir);
  const auto written = write_policy_figure(panels, dir, "fig4", parse_formats("svg,pdf,png"), 120);
  REQUIRE(written.size() == 3);
  CHECK(slurp(dir / "fig4.svg").find("<svg") != std::string::npos);
  CHECK(slurp(dir / "fig4.pdf").rfind("%PDF", 0) == 0);
  const Image png = read_png(dir / "fig4.png");
  // (58 + 2 × 240 + 34 + 16 + 86) × (34 + 170 + 52) points, 2 px per point.
  CHECK(png.width == 2 * (58 + 480 + 34 + 16 + 86));
  CHECK(png.height == 2 * (34 + 170 + 52));
  // Sample both panels mid-run in a few strips: the pixel is the action's colour.
  int checked = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto strips = policy_strips(policy, panels[k].options, 120);
    for (std::size_t c = 5; c < strips.size(); c += 23) {
      const auto& s = strips[c];
      const double p0 = s.change_p.empty() ? 0 : s.change_p.back(), p = (p0 + 1) / 2;  // the top run
      if (1 - p0 < 0.05) continue;
      const double X = 58 + k * (240 + 34) + (s.x - 1) / 3 * 240, Y = 34 + (1 - p) * 170;
      CHECK(png.at(static_cast<int>(2 * X), static_cast<int>(2 * Y)) == colours::for_action(s.actions.back()));
      ++checked;
    }
  }
  CHECK(checked >= 6);
  std::filesystem::remove_all(dir);
  CHECK_THROWS_WITH(write_policy_figure({}, dir, "x", parse_formats("svg")), doctest::Contains("no panels"));
}

TEST_CASE("--format: a subset of svg, pdf, png") {
  CHECK(parse_formats("png").size() == 1);
  CHECK(parse_formats("svg,pdf,png").size() == 3);
  CHECK_THROWS_WITH(parse_formats("svg,gif"), doctest::Contains("unknown format 'gif'"));
  CHECK_THROWS_WITH(parse_formats("svg,svg"), doctest::Contains("'svg' given twice"));
  CHECK_THROWS_WITH(parse_formats(""), doctest::Contains("no format given"));
}
