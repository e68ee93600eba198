// Visibility fractions and rival detection, with hand-checked geometry.
#include <doctest/doctest.h>

#include <stdexcept>
#include <vector>

#include "sim/raycaster.h"

using namespace efsim::sim;
using doctest::Approx;

namespace {
OrientedBox box(double x, double y, double yaw = 0, double length = 4, double width = 2) {
  return {{{x, y}, yaw}, length, width};
}
const RayMethod kMethods[] = {RayMethod::broadphase_analytic, RayMethod::bullet, RayMethod::brute_force};
}  // namespace

TEST_CASE("a parked car between the eye and a rival hides it, removing it reveals it") {
  for (RayMethod m : kMethods) {
    CAPTURE(static_cast<int>(m));
    World w;
    w.set_ray_method(m);
    const int ego = w.add_vehicle(box(0, 0), 1.5, BodyRole::ego);
    const int rival = w.add_vehicle(box(20, 0), 1.5, BodyRole::rival);
    // Spans x 8..12, y -1..1: every ray to the rival's (inset) corners
    // crosses x = 8 at |y| <= 0.9 * 8 / 18.1 < 1.
    const int parked = w.add_occluder(box(10, 0), 1.5, BodyRole::parked_car);
    const Raycaster rc(w);
    const Eye eye{{0, 0}, 1.2, ego};  // the ego's own box never blocks
    SightRay ray;
    CHECK_FALSE(rc.perceives(eye, rival, &ray));
    CHECK(ray.blocked);
    CHECK(rc.perceived_rivals(eye).empty());
    w.remove(parked);
    CHECK(rc.perceives(eye, rival, &ray));
    CHECK_FALSE(ray.blocked);
    CHECK(ray.to == Vec2{20, 0});  // the centre ray is clear
    CHECK(rc.perceived_rivals(eye) == std::vector<int>{rival});
  }
}

TEST_CASE("a rival whose centre is hidden is still perceived by a corner ray") {
  World w;
  const int rival = w.add_vehicle(box(20, 0), 1.5, BodyRole::rival);
  // Spans y -0.8..0.2 around x = 10: blocks the centre ray (y = 0) but not the
  // ray to the front-left corner (21.9, 0.9), which is at y ~ 0.41 there.
  w.add_occluder(box(10, -0.3, 0, 1, 1), 1.5, BodyRole::parked_car);
  const Raycaster rc(w);
  SightRay ray;
  REQUIRE(rc.perceives({{0, 0}, 1.2, -1}, rival, &ray));
  CHECK(ray.to.x == Approx(21.9));
  CHECK(ray.to.y == Approx(0.9));
}

TEST_CASE("other vehicles block detection, the target itself does not") {
  World w;
  const int rival = w.add_vehicle(box(20, 0), 1.5, BodyRole::rival);
  const int other = w.add_vehicle(box(10, 0, 0, 4, 4), 1.5, BodyRole::rival);  // y -2..2
  const Raycaster rc(w);
  CHECK_FALSE(rc.perceives({{0, 0}, 1.2, -1}, rival));
  CHECK(rc.perceives({{0, 0}, 1.2, -1}, other));
  CHECK(rc.perceived_rivals({{0, 0}, 1.2, -1}) == std::vector<int>{other});
  // Looking over it: an eye higher than the car sees both.
  CHECK(rc.perceives({{0, 0}, 1.8, -1}, rival));
}

TEST_CASE("a rival beyond the 50 m detection range is not perceived") {
  World w;
  const int r = w.add_vehicle(box(50.5, 0), 1.5, BodyRole::rival);
  const Raycaster rc(w);
  CHECK_FALSE(rc.perceives({{0, 0}, 1.2, -1}, r));
  w.set_pose(r, {{49.5, 0}, 0});
  CHECK(rc.perceives({{0, 0}, 1.2, -1}, r));
  RaycasterParams wide;
  wide.detection_range = 60;
  w.set_pose(r, {{55, 0}, 0});
  CHECK(Raycaster(w, wide).perceives({{0, 0}, 1.2, -1}, r));
}

// A building x -20..-2, y 0..8 at the left corner; the through road's sample
// points at y = 10, x = -30..30 every 5 (13 points). From the eye (0, ye) the
// ray to a left sample (sx, 10) crosses x = -2 at y = ye + 2 (10 - ye) / |sx|:
// hidden iff that is <= 8. ye = 5: all 6 left samples hidden (7/13); ye = 7:
// |sx| >= 6 hidden (8/13); ye = 7.6: |sx| >= 12 hidden (9/13); ye = 7.9:
// |sx| >= 42, none hidden (13/13).
TEST_CASE("visibility rises as the eye moves forward past the occluder's edge") {
  std::vector<Vec2> samples;
  for (int k = -6; k <= 6; ++k) samples.push_back({5.0 * k, 10});
  const double ye[] = {5, 7, 7.6, 7.9};
  const int visible[] = {7, 8, 9, 13};
  for (RayMethod m : kMethods) {
    CAPTURE(static_cast<int>(m));
    World w;
    w.set_ray_method(m);
    w.add_occluder(box(-11, 4, 0, 18, 8), 5.0, BodyRole::building);
    const Raycaster rc(w);
    double last = -1;
    for (int i = 0; i < 4; ++i) {
      CAPTURE(ye[i]);
      std::vector<SightRay> rays;
      const Visibility v = rc.visibility({{0, ye[i]}, 1.2, -1}, samples, &rays);
      CHECK(v.total == 13);
      CHECK(v.visible == visible[i]);
      CHECK(v.fraction == Approx(visible[i] / 13.0));
      CHECK(v.fraction > last);
      last = v.fraction;
      CHECK(rc.visibility({{0, ye[i]}, 1.2, -1}, samples).visible == visible[i]);  // no-ray path agrees
      REQUIRE(rays.size() == 13);
      if (ye[i] == 7) {  // the ray to (-30, 10) stops on the building's face at (-2, 7.2)
        CHECK(rays[0].blocked);
        CHECK(rays[0].hit.x == Approx(-2).epsilon(1e-3));
        CHECK(rays[0].hit.y == Approx(7.2).epsilon(1e-3));
        CHECK_FALSE(rays[12].blocked);
        CHECK(rays[12].hit == Vec2{30, 10});
      }
    }
  }
}

TEST_CASE("vehicles hide the road only when vehicles_block_visibility is set") {
  World w;
  w.add_vehicle(box(0, 10, 0, 4, 2), 1.5, BodyRole::rival);  // on the road, covering the sample (0, 10)
  const std::vector<Vec2> samples = {{0, 10.5}, {20, 10}};
  CHECK(Raycaster(w).visibility({{0, 0}, 1.2, -1}, samples).visible == 2);  // default: false
  RaycasterParams p;
  p.vehicles_block_visibility = true;
  CHECK(Raycaster(w, p).visibility({{0, 0}, 1.2, -1}, samples).visible == 1);
  CHECK(Raycaster(w).visibility({{0, 0}, 1.2, -1}, {}).fraction == 0.0);
}

TEST_CASE("raycaster bad parameters name the field") {
  World w;
  RaycasterParams p;
  p.detection_range = 0;
  CHECK_THROWS_WITH_AS(Raycaster(w, p), doctest::Contains("RaycasterParams.detection_range"), std::invalid_argument);
  p = {};
  p.corner_inset = -1;
  CHECK_THROWS_WITH_AS(Raycaster(w, p), doctest::Contains("RaycasterParams.corner_inset"), std::invalid_argument);
}

TEST_CASE("the raycaster's blocker cache follows moving vehicles") {
  World w;
  const int rival = w.add_vehicle(box(20, 0), 1.5, BodyRole::rival);
  const int other = w.add_vehicle(box(10, 0, 0, 4, 4), 1.5, BodyRole::rival);
  const Raycaster rc(w);
  const Eye eye{{0, 0}, 1.2, -1};
  CHECK_FALSE(rc.perceives(eye, rival));  // caches `other` as the blocker
  w.set_pose(other, {{10, 20}, 0});
  CHECK(rc.perceives(eye, rival));
  w.set_pose(other, {{10, 0}, 0});
  CHECK_FALSE(rc.perceives(eye, rival));
  // Per-sample cache: blockers removed or added between queries.
  const std::vector<Vec2> samples = {{30, 0}};
  RaycasterParams p;
  p.vehicles_block_visibility = true;
  const Raycaster vis(w, p);
  CHECK(vis.visibility(eye, samples).visible == 0);  // `other` blocks
  w.remove(other);
  CHECK(vis.visibility(eye, samples).visible == 0);  // now `rival` does
  w.remove(rival);
  CHECK(vis.visibility(eye, samples).visible == 1);
  w.add_occluder(box(5, 0), 2.0, BodyRole::building);
  CHECK(vis.visibility(eye, samples).visible == 0);
}
