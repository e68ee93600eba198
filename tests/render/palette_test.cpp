// The palette: the seven Okabe–Ito colours, each with one meaning, stay
// apart for colour-blind readers (simulated protanopia, deuteranopia and
// tritanopia, Machado et al. 2009, severity 1); every neutral is grey-ish so
// no chromatic colour means two things; rivals render in their behavior's colour.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render/colours.h"
#include "render/scene_renderer.h"
#include "tests/render/test_scene.h"

using namespace efsim::render;

namespace {

double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
using M3 = std::array<std::array<double, 3>, 3>;
std::array<double, 3> simulate(Rgba c, const M3& m) {
  const double lin[3] = {to_linear(c.r / 255.0), to_linear(c.g / 255.0), to_linear(c.b / 255.0)};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = 255 * to_srgb(m[i][0] * lin[0] + m[i][1] * lin[1] + m[i][2] * lin[2]);
  return out;
}
const M3 kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
const M3 kProtanopia{{{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}}};
const M3 kDeuteranopia{{{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}}};
const M3 kTritanopia{{{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}};

const std::vector<std::pair<const char*, Rgba>> kChromatic = {
    {"ego", colours::ego},
    {"cautious", colours::rival_cautious},
    {"normal", colours::rival_normal},
    {"aggressive", colours::rival_aggressive},
    {"stop", colours::action_stop},
    {"edge", colours::action_edge},
    {"go", colours::action_go}};

}  // namespace

TEST_CASE("palette: the seven Okabe-Ito colours, one meaning each") {
  CHECK(colours::ego == Rgba{0x00, 0x72, 0xB2, 255});
  CHECK(colours::rival_cautious == Rgba{0x56, 0xB4, 0xE9, 255});
  CHECK(colours::rival_normal == Rgba{0xE6, 0x9F, 0x00, 255});
  CHECK(colours::rival_aggressive == Rgba{0xCC, 0x79, 0xA7, 255});
  CHECK(colours::action_stop == Rgba{0xD5, 0x5E, 0x00, 255});
  CHECK(colours::action_edge == Rgba{0xF0, 0xE4, 0x42, 255});
  CHECK(colours::action_go == Rgba{0x00, 0x9E, 0x73, 255});
  // Every other colour is a neutral (channels within 16 of each other), so
  // none of them can be mistaken for a category colour.
  for (Rgba n : {colours::background, colours::sky, colours::road, colours::lane_edge, colours::stop_line,
                 colours::junction, colours::rival_unknown, colours::parked_car, colours::building,
                 colours::ray_clear, colours::ray_blocked, colours::hidden, colours::route,
                 colours::hidden_point, colours::unknown_action}) {
    const int hi = std::max({n.r, n.g, n.b}), lo = std::min({n.r, n.g, n.b});
    CHECK(hi - lo <= 16);
  }
}

TEST_CASE("palette: the category colours stay apart under simulated colour blindness") {
  for (const auto& vision : std::vector<std::pair<const char*, M3>>{
           {"normal vision", kIdentity}, {"protanopia", kProtanopia},
           {"deuteranopia", kDeuteranopia}, {"tritanopia", kTritanopia}}) {
    // Not a structured binding: INFO captures `name` in a lambda, which
    // clang 14 refuses for bindings.
    const char* name = vision.first;
    const M3& m = vision.second;
    double closest = 1e9;
    std::string pair;
    for (std::size_t i = 0; i < kChromatic.size(); ++i)
      for (std::size_t j = i + 1; j < kChromatic.size(); ++j) {
        const auto a = simulate(kChromatic[i].second, m), b = simulate(kChromatic[j].second, m);
        const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        if (d < closest) closest = d, pair = std::string(kChromatic[i].first) + "/" + kChromatic[j].first;
      }
    INFO(std::string(name) << ": closest pair " << pair << " at " << closest);
    CHECK(closest > 25);  // sRGB units (0..441); measured minimum: 29.9 (tritanopia, ego/go)
  }
  // The old palette's go green and aggressive red, for contrast: they merge
  // for deuteranopes, which is why it went.
  const auto a = simulate({26, 152, 80, 255}, kDeuteranopia), b = simulate({215, 48, 39, 255}, kDeuteranopia);
  CHECK(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < 60);
}

TEST_CASE("rivals are drawn in their behavior's colour, the ego in its own") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.legend = false;
  o.caption = false;
  const auto scene = efsim::test::make_scene(false);
  auto snap = efsim::test::make_snapshot();
  snap.rays.clear();
  for (int b = 0; b < 3; ++b) {
    auto r = snap.vehicles[1];
    r.id = 20 + b;
    r.behavior = b;
    r.perceived = false;
    r.box.pose.p = {8.0 + 8 * b, -1.75};
    snap.vehicles.push_back(r);
  }
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  const auto px = [&](double x, double y) {
    const Pixel p = cam.project(Vec3{x, y, 1.5});
    return img.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  CHECK(px(1.75, -10.5) == colours::ego);
  CHECK(px(8 - 1, -1.75) == colours::rival_cautious);
  CHECK(px(16 - 1, -1.75) == colours::rival_normal);
  CHECK(px(24 - 1, -1.75) == colours::rival_aggressive);
}
