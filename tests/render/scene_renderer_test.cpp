// Offscreen rendering of a hand-made snapshot: colours land where the camera
// projects the bodies.
#include <doctest/doctest.h>

#include <cmath>

#include "render/colours.h"
#include "render/scene_renderer.h"
#include "tests/render/test_scene.h"

using namespace efsim::render;
using efsim::test::make_scene;
using efsim::test::make_snapshot;

namespace {
Rgba pixel_at(const Image& img, const Camera& cam, efsim::sim::Vec2 p, double z = 0) {
  const Pixel px = cam.project(Vec3{p.x, p.y, z});
  return img.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
}
}  // namespace

TEST_CASE("OSMesa context gives a working GL renderer string") {
  OsmesaContext ctx(64, 32);
  CHECK(ctx.width() == 64);
  CHECK(ctx.pixels().size() == 64u * 32u * 4u);
  CHECK(!ctx.renderer().empty());  // NULL when libGL is linked beside OSMesa
  CHECK_THROWS_WITH(OsmesaContext(0, 10), doctest::Contains("out of range"));
}

TEST_CASE("top-down camera centres the junction and keeps square pixels") {
  const auto scene = make_scene();
  const Camera cam = topdown_camera(scene, 640, 360);
  const Pixel c = cam.project(Vec3{0, 0, 0});
  CHECK(c.x == doctest::Approx(320));
  CHECK(c.y == doctest::Approx(180));
  // extent 40 m on the short side: 360 px / 80 m = 4.5 px per metre both ways.
  const Pixel e = cam.project(Vec3{10, 10, 3});
  CHECK(e.x == doctest::Approx(365));
  CHECK(e.y == doctest::Approx(135));  // north is up
}

TEST_CASE("top-down frame: ego and occluder colours where they stand, background when removed") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.legend = false;
  o.caption = false;
  const auto snap = make_snapshot();
  for (bool occluders : {true, false}) {
    const auto scene = make_scene(occluders);
    const Image img = renderer.render(scene, snap, o);
    REQUIRE(img.width == 640);
    REQUIRE(img.height == 360);
    const Camera cam = SceneRenderer::camera(scene, snap, o);
    CHECK(pixel_at(img, cam, {1.75, -10}) == colours::ego);
    CHECK(pixel_at(img, cam, {-25, 1.75}) == colours::rival_normal);
    CHECK(pixel_at(img, cam, {20, -1.75}) == colours::road);
    if (occluders) {
      CHECK(pixel_at(img, cam, {-6, -12}) == colours::parked_car);
      CHECK(pixel_at(img, cam, {-20, -20}) == colours::building);
    } else {
      CHECK(pixel_at(img, cam, {-6, -12}) == colours::background);
      CHECK(pixel_at(img, cam, {-20, -20}) == colours::background);
    }
    // Neither colour appears anywhere once the occluders are gone.
    int parked = 0, buildings = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        parked += img.at(x, y) == colours::parked_car;
        buildings += img.at(x, y) == colours::building;
      }
    if (occluders) {
      // The building is 16 m x 16 m = 72 x 72 px.
      CHECK(buildings == doctest::Approx(72 * 72).epsilon(0.05));
      CHECK(parked > 0);
    } else {
      CHECK(parked == 0);
      CHECK(buildings == 0);
    }
  }
}

TEST_CASE("overlays: sight rays red up to the hit point, green when clear; route drawn") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.legend = false;
  o.caption = false;
  o.overlays = parse_overlays("rays,route");
  const auto scene = make_scene();
  const auto snap = make_snapshot();
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  // Midpoint of the blocked ray (from (1.75,-9) to hit (-12,-6)).
  CHECK(pixel_at(img, cam, {(1.75 - 12) / 2, (-9 - 6) / 2.0}) == colours::ray_blocked);
  // Three quarters along the clear ray to (30,-1.75).
  CHECK(pixel_at(img, cam, {1.75 + 0.75 * 28.25, -9 + 0.75 * 7.25}) == colours::ray_clear);
  // The route on the stem south of the ego.
  CHECK(pixel_at(img, cam, {1.75, -30}) == colours::route);
  CHECK_THROWS_WITH(parse_overlays("rays,sky"), doctest::Contains("unknown overlay 'sky'"));
}

TEST_CASE("chase view puts the ego low in the middle of the frame, sky at the top") {
  SceneRenderer renderer(320, 180);
  FrameOptions o;
  o.view = View::chase;
  o.width = 320;
  o.height = 180;
  o.legend = false;
  o.caption = false;
  const auto scene = make_scene();
  const auto snap = make_snapshot();
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  const Pixel ego_top = cam.project(Vec3{1.75, -10, 1.5});
  CHECK(ego_top.x == doctest::Approx(160).epsilon(0.01));
  CHECK(ego_top.y > 90);
  CHECK(pixel_at(img, cam, {1.75, -10}, 1.5) == colours::ego);
  CHECK(img.at(160, 2) == colours::sky);
  efsim::sim::Snapshot no_ego;
  CHECK_THROWS_WITH(renderer.render(scene, no_ego, o), doctest::Contains("no ego vehicle"));
}
