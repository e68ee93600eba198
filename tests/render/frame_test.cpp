// Frames that explain themselves: a header strip with the episode's facts,
// the legend in its own strip below the scene (never over the road), a scale
// bar of a round length, rival ids on the roofs, a collision marker, and
// badge leaders that cross no other badge.
#include <doctest/doctest.h>

#include <cmath>

#include "render/colours.h"
#include "render/scene_renderer.h"
#include "tests/render/test_scene.h"

using namespace efsim::render;
namespace sim = efsim::sim;
using efsim::test::make_scene;
using efsim::test::make_snapshot;

namespace {

sim::BodySnapshot rival(int id, sim::Vec2 p, bool perceived = true) {
  sim::BodySnapshot r;
  r.id = id;
  r.role = sim::BodyRole::rival;
  r.behavior = 1;
  r.box = {{p, 0}, 4.5, 1.8};
  r.perceived = perceived;
  return r;
}

int lit_pixels(const Image& img, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba p = img.at(x, y);
      n += p.r > 150 && p.g > 150 && p.b > 150;
    }
  return n;
}

// Liang–Barsky: does segment (x0,y0)-(x1,y1) pass through the box's interior?
bool segment_crosses(double x0, double y0, double x1, double y1, const BadgePlacement& b) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - b.x, b.x + b.w - x0, y0 - b.y, b.y + b.h - y0};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      if (q[i] <= 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

}  // namespace

TEST_CASE("the header strip names the episode, the time, the ego's speed and action, and the outcome") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.header = "no-low-normal   seed 3   model prior   policy modia";
  o.ego_action = "go (braking for the line)";
  o.outcome = "collision with rival 3";
  auto snap = make_snapshot();
  snap.vehicles[0].speed = 4.25;
  const auto lines = renderer.header_lines(snap, o);
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == o.header);
  CHECK(lines[1] == "t = 6.30 s   ego 4.2 m/s   go (braking for the line)   visibility 0.42");
  CHECK(lines[2] == "collision with rival 3");
  const auto scene = make_scene();
  const Image img = renderer.render(scene, snap, o);
  const Camera cam = renderer.frame_camera(scene, snap, o);
  // The scene starts below the three header lines, and the strip is the
  // panel colour with white text in it.
  CHECK(cam.top >= 3 * Font().line_height(text_size_for(640, 360)));
  CHECK(img.at(img.width - 2, 2) == colours::panel);
  CHECK(lit_pixels(img, 0, cam.top) > 300);
  // Without the header the text is gone and the scene gets the rows.
  FrameOptions bare = o;
  bare.caption = false;
  CHECK(renderer.header_lines(snap, bare).empty());
  CHECK(renderer.frame_camera(scene, snap, bare).top == 0);
}

TEST_CASE("the legend has its own strip below the scene, so it never covers the road") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  const auto scene = make_scene();
  const auto snap = make_snapshot();
  const Camera cam = renderer.frame_camera(scene, snap, o);
  const int legend_top = cam.top + cam.height;
  CHECK(legend_top < 360);
  CHECK(legend_top > 360 - 120);
  const Image img = renderer.render(scene, snap, o);
  // The stem runs down to y = -60, off the bottom of the scene area: the row
  // just above the legend strip still shows road on the stem, and the strip
  // itself is panel or legend, not road.
  const Pixel stem = cam.project(Vec3{1.75 + 1.2, 0, 0});
  CHECK(img.at(static_cast<int>(stem.x), legend_top - 1) == colours::road);
  for (int y = legend_top; y < 360; ++y) CHECK(img.at(static_cast<int>(stem.x), y) != colours::road);
}

TEST_CASE("the scale bar is a round length drawn at the camera's metres per pixel") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.legend = false;
  o.caption = false;
  o.extent = 20;  // 9 px per metre: a sixth of 640 px is 11.9 m, so 10 m = 90 px
  const auto scene = make_scene();
  const auto snap = make_snapshot();
  const ScaleBar b = renderer.scale_bar(scene, snap, o);
  CHECK(b.metres == 10);
  CHECK(b.pixels == 90);
  const Image img = renderer.render(scene, snap, o);
  for (int x = b.x; x < b.x + b.pixels; ++x) CHECK(img.at(x, b.y) == colours::text);
  CHECK(img.at(b.x + b.pixels + 1, b.y) != colours::text);
  o.extent = 100;  // 1.8 px/m: a sixth is 59 m, so 50 m
  CHECK(renderer.scale_bar(scene, snap, o).metres == 50);
  o.view = View::chase;  // no scale in a perspective view
  CHECK(renderer.scale_bar(scene, snap, o).metres == 0);
}

TEST_CASE("rival ids are written on their roofs, the collision marker sits where ego and rival meet") {
  SceneRenderer renderer(640, 360);
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.legend = false;
  o.caption = false;
  o.extent = 10;  // 18 px per metre: a car roof is 81 x 32 px
  const auto scene = make_scene(false);
  auto snap = make_snapshot();
  snap.vehicles[1].box.pose.p = {8, -1.75};
  const Camera cam = SceneRenderer::camera(scene, snap, o);
  const Pixel roof = cam.project(Vec3{8, -1.75, 1.5});
  const auto dark_on_roof = [&](const Image& img) {
    int n = 0;
    for (int y = static_cast<int>(roof.y) - 14; y < roof.y + 14; ++y)
      for (int x = static_cast<int>(roof.x) - 30; x < roof.x + 30; ++x) n += img.at(x, y).r < 100;
    return n;
  };
  const Image with_ids = renderer.render(scene, snap, o);
  o.rival_ids = false;
  const Image without = renderer.render(scene, snap, o);
  CHECK(dark_on_roof(with_ids) > 5);  // "3" in dark text (10 px) over the orange roof
  CHECK(dark_on_roof(without) == 0);

  // A rival overlapping the ego's front: the marker is at the midpoint.
  snap.vehicles[1].box = {{{1.75, -7}, std::numbers::pi / 2}, 4.5, 1.8};
  o.collided_with = 3;
  const Image crash = renderer.render(scene, snap, o);
  const Pixel mid = cam.project(Vec3{1.75, -8.5, 1.5});
  CHECK(crash.at(static_cast<int>(mid.x), static_cast<int>(mid.y)) == colours::collision);
  // Its white disc around the black centre.
  const int s = std::max(1, text_size_for(640, 360) / 9);
  CHECK(crash.at(static_cast<int>(mid.x) + 3 * s, static_cast<int>(mid.y)) == colours::text);
  o.collided_with = -1;
  const Image calm = renderer.render(scene, snap, o);
  CHECK(calm.at(static_cast<int>(mid.x) + 3 * s, static_cast<int>(mid.y)) != colours::text);
}

TEST_CASE("badges in a crowd: none overlaps another, no leader line crosses another badge") {
  SceneRenderer renderer(1280, 720);
  FrameOptions o;
  o.overlays = parse_overlays("dcs");
  o.ego_action = "stop (holding at the sign)";
  const auto scene = make_scene();
  auto snap = make_snapshot();
  // Three rivals queued down one column of the stem's far side plus a
  // platoon on the through road (the case where leaders used to run down
  // one column across each other's badges).
  for (int k = 0; k < 3; ++k) snap.vehicles.push_back(rival(20 + k, {-1.75, -8.0 - 6 * k}));
  for (int k = 0; k < 4; ++k) snap.vehicles.push_back(rival(30 + k, {-14.0 + 6 * k, 1.75}));
  o.max_badges = 8;
  for (int id : {20, 21, 22, 30, 31, 32, 33})
    o.badges.push_back({id, id == 31 ? "stop" : "go", "rv=at .62 blk=yes .81 los=no .55", id == 31});
  const auto placed = renderer.place_badges(scene, snap, o);
  CHECK(placed.size() >= 6);
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = 0; j < placed.size(); ++j) {
      if (i == j) continue;
      const auto& a = placed[i];
      const auto& b = placed[j];
      if (i < j)
        CHECK_MESSAGE((a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y),
                      a.label << " overlaps " << b.label);
      CHECK_MESSAGE(!segment_crosses(a.leader_x, a.leader_y, a.anchor_x, a.anchor_y, b),
                    "leader of " << a.badge.rival_id << " crosses the badge of " << b.badge.rival_id);
    }
}
