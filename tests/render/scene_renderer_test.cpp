// Offscreen rendering of a hand-made snapshot: colours land where the camera
// projects the bodies.
#include <doctest/doctest.h>

#include <cmath>

#include "render/colours.h"
#include "render/text.h"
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
  o.rival_ids = false;  // the id would sit on the rival's roof centre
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
      // Default extent 32 m: 360 px / 64 m = 5.625 px/m, so the 16 m x 16 m
      // building is 90 x 90 px.
      CHECK(buildings == doctest::Approx(90 * 90).epsilon(0.05));
      CHECK(parked > 0);
    } else {
      CHECK(parked == 0);
      CHECK(buildings == 0);
    }
  }
}

TEST_CASE("overlays: sight rays black up to the hit point, white when clear, route dashed") {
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
  // The route on the stem south of the ego: dashes of 2 m every 3.5 m from
  // its start at y = -40: -29.5..-27.5 drawn, the gap -31..-29.5 not.
  CHECK(pixel_at(img, cam, {1.75, -28.5}) == colours::route);
  CHECK(pixel_at(img, cam, {1.75, -30.2}) == colours::road);
  CHECK_THROWS_WITH(parse_overlays("rays,sky"), doctest::Contains("unknown overlay 'sky'"));
}

TEST_CASE("chase view: high behind the ego looking at the junction over it, walls shaded") {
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
  // Centred on the ego, in the lower half; the junction (10 m ahead) above
  // it and clear of its roof, so the ego does not hide it.
  const Pixel ego_top = cam.project(Vec3{1.75, -10, 1.5});
  const Pixel ego_front = cam.project(Vec3{1.75, -7.75, 1.5});
  const Pixel junction = cam.project(Vec3{0, 0, 0});
  CHECK(ego_top.x == doctest::Approx(160).epsilon(0.1));
  CHECK(ego_top.y > 90);
  CHECK(junction.y < ego_front.y - 10);
  CHECK(junction.y > 0);
  CHECK(pixel_at(img, cam, {1.75, -10}, 1.5) == colours::ego);
  // The camera is above the 9 m building, so its roof shows, in the exact
  // chase building colour; its walls are Lambert-shaded and darker towards
  // the ground: two points of the east wall (x = -12) at 8 m and 1 m differ.
  CHECK(pixel_at(img, cam, {-12.5, -12.5}, 9) == colours::building_chase);
  const Pixel hi = cam.project(Vec3{-11.95, -14, 8}), lo = cam.project(Vec3{-11.95, -14, 1});
  const Rgba a = img.at(static_cast<int>(hi.x), static_cast<int>(hi.y));
  const Rgba b = img.at(static_cast<int>(lo.x), static_cast<int>(lo.y));
  CHECK(a.r > b.r + 10);
  CHECK(a.r < colours::building_chase.r * 1.2);
  efsim::sim::Snapshot no_ego;
  CHECK_THROWS_WITH(renderer.render(scene, no_ego, o), doctest::Contains("no ego vehicle"));
}

TEST_CASE("chase view: a rival behind a building gets a badge that says so") {
  auto scene = make_scene();
  auto snap = make_snapshot();
  FrameOptions o;
  o.view = View::chase;
  o.overlays.dcs = true;
  // Rival 3 west of the building (-28..-12, -28..-12, 9 m high): the camera
  // (24 m up, 14 m behind the ego) looks over its roof but not down behind
  // it; rival 4 in the open east of the junction.
  snap.vehicles[1].box.pose.p = {-34, -20};
  efsim::sim::BodySnapshot open = snap.vehicles[1];
  open.id = 4;
  open.box.pose.p = {8, -1.75};
  snap.vehicles.push_back(open);
  o.badges = {{3, "stop", "rv=before .90", true}, {4, "go", "rv=after .80", false}};
  SceneRenderer renderer(1280, 720);
  const Camera cam = renderer.frame_camera(scene, snap, o);
  CHECK(hiding_occluder(scene, cam.eye, snap.vehicles[1]) == &scene.occluders[1]);
  CHECK(hiding_occluder(scene, cam.eye, snap.vehicles[2]) == nullptr);
  const auto placed = renderer.place_badges(scene, snap, o);
  REQUIRE(placed.size() == 2);
  for (const auto& p : placed) {
    CHECK(p.hidden == (p.badge.rival_id == 3));
    CHECK((p.label.find("(behind a building)") != std::string::npos) == (p.badge.rival_id == 3));
  }
  // Top-down sees everything: nothing is marked hidden.
  o.view = View::topdown;
  for (const auto& p : renderer.place_badges(scene, snap, o)) CHECK_FALSE(p.hidden);
}

namespace {
FrameOptions bare(int w = 640, int h = 360) {
  FrameOptions o;
  o.width = w;
  o.height = h;
  o.legend = false;
  o.caption = false;
  o.rival_ids = false;
  return o;
}
efsim::sim::BodySnapshot rival(int id, efsim::sim::Vec2 p, bool perceived) {
  efsim::sim::BodySnapshot r;
  r.id = id;
  r.role = efsim::sim::BodyRole::rival;
  r.behavior = 1;
  r.box = {{p, 0}, 4.5, 1.8};
  r.perceived = perceived;
  return r;
}
}  // namespace

TEST_CASE("top-down framing: --extent metres to the nearer edge, no empty north, shifted to keep the ego in") {
  const auto scene = make_scene();
  auto snap = make_snapshot();
  FrameOptions o = bare();
  o.extent = 20;  // 360 px / 40 m = 9 px per metre
  Camera cam = SceneRenderer::camera(scene, snap, o);
  CHECK(cam.project(Vec3{0, 0, 0}).x == doctest::Approx(320));  // junction centred across
  // Nothing north of the through road (its edge at y = 3.5): the top edge
  // sits frame_margin = 8 m above it, so the centre is at y = 11.5 - 20.
  CHECK(cam.project(Vec3{0, 0, 0}).y == doctest::Approx(180 - 8.5 * 9));
  CHECK(cam.project(Vec3{0, 11.5, 0}).y == doctest::Approx(0));
  CHECK(cam.project(Vec3{10, 10, 0}).x == doctest::Approx(410));
  CHECK(cam.project(Vec3{10, 10, 0}).y == doctest::Approx(180 - 18.5 * 9));
  // The ego 40 m down the stem: the centre moves to y = -40 + 20 - 7 = -27
  // (7 m margin), x stays on the junction.
  snap.vehicles[0].box.pose.p = {1.75, -40};
  cam = SceneRenderer::camera(scene, snap, o);
  CHECK(cam.project(Vec3{1.75, -40, 0}).x == doctest::Approx(320 + 1.75 * 9));
  CHECK(cam.project(Vec3{1.75, -40, 0}).y == doctest::Approx(180 + 13 * 9));
  CHECK(cam.project(Vec3{0, -27, 0}).y == doctest::Approx(180));
  // extent <= 0 falls back to the scene's own (40 m): 4.5 px per metre.
  o.extent = 0;
  snap = make_snapshot();
  CHECK(SceneRenderer::camera(scene, snap, o).project(Vec3{10, 10, 0}).x == doctest::Approx(365));
  CHECK_THROWS_WITH(topdown_camera({0, 0}, -1, 64, 64), doctest::Contains("extent must be a positive"));
}

TEST_CASE("the ego is drawn over everything, ringed white then black, perceived rivals ringed white") {
  SceneRenderer renderer(640, 360);
  FrameOptions o = bare();
  o.extent = 10;  // 18 px per metre: rings of 0.3 m are 5 px wide
  const auto scene = make_scene(false);
  auto snap = make_snapshot();
  // A 3 m tall truck overlapping the ego's rear would hide it from above.
  efsim::sim::BodySnapshot truck = rival(7, {1.75, -12}, false);
  truck.box.pose.yaw = std::numbers::pi / 2;  // along the stem, under the ego
  truck.height = 3;
  snap.vehicles.push_back(truck);
  snap.vehicles.push_back(rival(8, {-6, 1.75}, true));   // perceived
  snap.vehicles.push_back(rival(9, {6, -1.75}, false));  // not perceived
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  CHECK(pixel_at(img, cam, {1.75, -11}) == colours::ego);            // over the truck
  CHECK(pixel_at(img, cam, {1.75 + 0.9 + 0.15, -10}) == colours::ego_ring_inner);
  CHECK(pixel_at(img, cam, {1.75 + 0.9 + 0.45, -10}) == colours::ego_ring_outer);
  CHECK(pixel_at(img, cam, {1.75, -13.8}) == colours::rival_normal);  // the truck beyond the rings
  CHECK(pixel_at(img, cam, {-6, 1.75 + 0.9 + 0.17}) == colours::perceived_ring);
  CHECK(pixel_at(img, cam, {-6, 1.75}) == colours::rival_normal);
  CHECK(pixel_at(img, cam, {6, -1.75 - 0.9 - 0.17}) == colours::road);  // no ring when unseen
  CHECK(pixel_at(img, cam, {6, -1.75}) == colours::rival_normal);
}

TEST_CASE("choose_badges: deciding DC first, then perceived, then near, at most max_badges") {
  auto snap = make_snapshot();  // ego at (1.75, -10); rival 3 perceived at (-25, 1.75)
  snap.vehicles.push_back(rival(4, {1.75, 30}, false));    // 40.0 m away, unseen
  snap.vehicles.push_back(rival(5, {11.75, -10}, false));  // 10 m, unseen
  snap.vehicles.push_back(rival(6, {21.75, -10}, false));  // 20 m, unseen
  snap.vehicles.push_back(rival(7, {1.75, -70}, false));   // 60 m, unseen, but deciding
  FrameOptions o = bare();
  o.badges = {{3, "go", "", false}, {4, "go", "", false}, {5, "edge", "", false},
              {6, "stop", "", false}, {7, "stop", "", true}, {42, "go", "", false}};
  auto c = choose_badges(snap, o);
  REQUIRE(c.shown.size() == 4);
  CHECK(c.shown[0].rival_id == 7);  // deciding
  CHECK(c.shown[1].rival_id == 3);  // perceived (26.9 m)
  CHECK(c.shown[2].rival_id == 5);  // near, nearest first
  CHECK(c.shown[3].rival_id == 6);
  CHECK(c.omitted == 2);  // 4 is beyond 35 m and unseen; 42 is not in the snapshot
  o.max_badges = 2;
  c = choose_badges(snap, o);
  REQUIRE(c.shown.size() == 2);
  CHECK(c.shown[1].rival_id == 3);
  CHECK(c.omitted == 4);
  o.max_badges = 0;  // the deciding DC is never dropped
  c = choose_badges(snap, o);
  REQUIRE(c.shown.size() == 1);
  CHECK(c.shown[0].rival_id == 7);
}

TEST_CASE("badges: one line each, no two overlapping, clear of the ego, deciding badge framed white") {
  SceneRenderer renderer(640, 360);
  FrameOptions o = bare();
  o.caption = true;
  o.legend = true;
  o.text_size = 10;
  o.overlays = parse_overlays("dcs");
  o.ego_action = "stop";
  const auto scene = make_scene();
  auto snap = make_snapshot();
  // Five rivals bunched on the through road near the junction.
  for (int k = 0; k < 5; ++k) snap.vehicles.push_back(rival(10 + k, {-8.0 + 5 * k, k % 2 ? 1.75 : -1.75}, true));
  o.badges.push_back({3, "go", "rv=before .70 blk=no .90 los=no .55", false});
  for (int k = 0; k < 5; ++k)
    o.badges.push_back({10 + k, k == 2 ? "stop" : "go", "rv=at .62 blk=yes .81 los=no .55", k == 2});
  const auto placed = renderer.place_badges(scene, snap, o);
  REQUIRE(placed.size() == 6);
  const Camera cam = renderer.frame_camera(scene, snap, o);
  Pixel e0 = cam.project(Vec3{1.75 - 1.5, -10 - 2.9, 0}), e1 = cam.project(Vec3{1.75 + 1.5, -10 + 2.9, 1.5});
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const auto& a = placed[i];
    CHECK(a.h == Font().line_height(10) + 2);  // one line of text plus its pad (1 px each side)
    CHECK(a.label.find('\n') == std::string::npos);
    CHECK(a.x >= 0);
    CHECK(a.x + a.w <= 640);
    CHECK(a.y >= 0);
    // Not over the ego (its footprint plus rings).
    CHECK((a.x + a.w <= e0.x || a.x >= e1.x || a.y + a.h <= e1.y || a.y >= e0.y));
    for (std::size_t j = 0; j < i; ++j) {
      const auto& b = placed[j];
      CHECK_MESSAGE((a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y),
                    a.label << " overlaps " << b.label);
    }
  }
  CHECK(placed[0].badge.rival_id == 12);  // the deciding DC is placed first
  CHECK(placed[0].label == "12 stop  rv=at .62 blk=yes .81 los=no .55");
  const Image img = renderer.render(scene, snap, o);
  CHECK(img.at(placed[0].x - 1, placed[0].y + placed[0].h / 2) == colours::text);  // white frame
  CHECK(pixel_at(img, cam, {1.75, -10}, 1.5) == colours::ego);
}
