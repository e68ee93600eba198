// The region hidden from the ego's eye on a hand-made scene: occluder shadows
// cast from the eye are shaded (once, however many overlap), hidden road
// sample points are marked, blocked rays fade past their hit, and the legend
// says what the shade means.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/colours.h"
#include "render/scene_renderer.h"
#include "tests/render/test_scene.h"

using namespace efsim::render;
namespace sim = efsim::sim;

namespace {

sim::BodySnapshot building(int id, sim::Vec2 centre, double length, double width) {
  sim::BodySnapshot b;
  b.id = id;
  b.role = sim::BodyRole::building;
  b.box = {{centre, 0}, length, width};
  b.height = 6;
  return b;
}

// Road along x (y in [-3.5, 3.5]); the eye south of it at (0, -10); one
// 4 m x 4 m building at (-6, -6) between the eye and the road's west part,
// and a second one behind it, inside its shadow's wedge, at (-12, -8).
sim::StaticScene occluded_scene() {
  sim::StaticScene s;
  s.lanes.push_back({{{-60, -1.75}, {60, -1.75}}, 3.5});
  s.lanes.push_back({{{60, 1.75}, {-60, 1.75}}, 3.5});
  s.stop_line_a = {-1.75, -4};
  s.stop_line_b = {1.75, -4};
  s.junction = {{{0, 0}, 0}, 3.5, 7};
  s.occluders.push_back(building(100, {-6, -6}, 4, 4));
  s.occluders.push_back(building(101, {-13, -9}, 2, 2));
  s.extent = 30;
  return s;
}

sim::Snapshot eye_snapshot() {
  sim::Snapshot snap;
  sim::BodySnapshot ego;
  ego.id = 0;
  ego.role = sim::BodyRole::ego;
  ego.box = {{{0, -12}, std::numbers::pi / 2}, 4.5, 1.8};
  snap.vehicles.push_back(ego);
  return snap;
}

FrameOptions options() {
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.legend = false;
  o.caption = false;
  o.extent = 20;  // 9 px per metre
  o.eye = sim::Vec2{0, -10};
  return o;
}

Rgba at(const Image& img, const Camera& cam, sim::Vec2 p) {
  const Pixel px = cam.project(Vec3{p.x, p.y, 0});
  return img.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
}

bool near(Rgba a, Rgba b, int tol = 2) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

}  // namespace

TEST_CASE("shadow_polygon: the silhouette corners and their rays pushed out to the reach") {
  const sim::OrientedBox box{{{10, 0}, 0}, 2, 2};  // x 9..11, y -1..1
  const auto poly = shadow_polygon(box, {0, 0}, 100);
  REQUIRE(poly.size() == 4);
  CHECK(poly[0].x == doctest::Approx(9));  // lowest angle: (9, -1)
  CHECK(poly[0].y == doctest::Approx(-1));
  CHECK(poly[3].x == doctest::Approx(9));  // highest angle: (9, 1)
  CHECK(poly[3].y == doctest::Approx(1));
  const double n = std::hypot(9.0, 1.0);
  CHECK(poly[1].x == doctest::Approx(9 * 100 / n));
  CHECK(poly[1].y == doctest::Approx(-100 / n));
  CHECK(poly[2].y == doctest::Approx(100 / n));
  CHECK(shadow_polygon(box, {10, 0.5}, 100).empty());  // eye inside: no shadow
}

TEST_CASE("the region hidden from the eye is shaded once, what the eye sees is not") {
  SceneRenderer renderer(640, 360);
  const auto scene = occluded_scene();
  const auto snap = eye_snapshot();
  const FrameOptions o = options();
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  // Behind the building (on the line from the eye through its centre, past
  // it): ground, then the road, shaded.
  const sim::Vec2 eye{0, -10}, dir{-6, 4};  // eye -> building centre
  const sim::Vec2 ground_behind = eye + dir * 1.5;  // (-9, -4): ground past the building
  const sim::Vec2 road_behind = eye + dir * 2.25;   // (-13.5, -1): the through road
  CHECK(near(at(img, cam, ground_behind), colours::hidden_over(colours::background)));
  CHECK(near(at(img, cam, road_behind), colours::hidden_over(colours::road)));
  // Where both shadows overlap (behind the second building, which stands in
  // the first one's wedge), the shade is the same: applied once.
  const sim::Vec2 both = eye + sim::Vec2{-13, 1} * 1.4;  // past (-13, -9), inside the first wedge
  CHECK(near(at(img, cam, both), colours::hidden_over(colours::background)));
  // In plain sight: the road east of the eye and the ground beside it.
  CHECK(at(img, cam, {10, -1.75}) == colours::road);
  CHECK(at(img, cam, {6, -8}) == colours::background);
  CHECK(at(img, cam, {-6, -6}) == colours::building);  // the occluder itself is not shaded
  // Off: no shade anywhere.
  FrameOptions off = o;
  off.hidden_region = false;
  const Image plain = renderer.render(scene, snap, off);
  CHECK(at(plain, cam, road_behind) == colours::road);
  CHECK(at(plain, cam, ground_behind) == colours::background);
  // The legend names it only when it is drawn.
  const auto names = legend_labels(scene, snap, o);
  CHECK(std::find(names.begin(), names.end(), "hidden from the ego") != names.end());
  const auto names_off = legend_labels(scene, snap, off);
  CHECK(std::find(names_off.begin(), names_off.end(), "hidden from the ego") == names_off.end());
}

TEST_CASE("hidden road points are marked, blocked rays are solid to the hit and faded beyond") {
  SceneRenderer renderer(640, 360);
  const auto scene = occluded_scene();
  auto snap = eye_snapshot();
  // A ray to (-16, 1.75) blocked by the building's south-east face at
  // x = -4, y = -10 + 11.75 * 4/16 = -7.0625 (hand-computed hit).
  const sim::Vec2 eye{0, -10}, target{-16, 1.75}, hit{-4, -10 + 11.75 * 0.25};
  snap.rays.push_back({eye, target, true, hit});
  snap.rays.push_back({eye, {16, 1.75}, false, {}});
  FrameOptions o = options();
  o.overlays.rays = true;
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  CHECK(at(img, cam, target) == colours::hidden_point);                    // the marked point
  CHECK(at(img, cam, target + sim::Vec2{0.5, 0}) == colours::text);        // its white ring
  CHECK(at(img, cam, eye + (hit - eye) * 0.5) == colours::ray_blocked);    // solid up to the hit
  // Past the hit, over the shaded road: black at ray_blocked_beyond's alpha
  // over the shaded road (the point lies in the building's shadow).
  const sim::Vec2 beyond = hit + (target - hit) * 0.7;  // (-12.4, -0.9): road, clear of the y = 0 marking
  const Rgba under = colours::hidden_over(colours::road);
  const auto k = [](int v) { return v * (255 - colours::ray_blocked_beyond.a) / 255; };
  CHECK(near(at(img, cam, beyond), Rgba{static_cast<std::uint8_t>(k(under.r)),
                                        static_cast<std::uint8_t>(k(under.g)),
                                        static_cast<std::uint8_t>(k(under.b)), 255}, 3));
  CHECK(at(img, cam, eye + (sim::Vec2{16, 1.75} - eye) * 0.7) == colours::ray_clear);
  const auto names = legend_labels(scene, snap, o);
  CHECK(std::find(names.begin(), names.end(), "hidden road point") != names.end());
}
