// The Bullet collision world: contacts, rays (all three methods), moving,
// removing, distances and bad input.
#include <doctest/doctest.h>

#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/world.h"

using namespace efsim::sim;
using doctest::Approx;

namespace {
OrientedBox box(double x, double y, double yaw = 0, double length = 4, double width = 2) {
  return {{{x, y}, yaw}, length, width};
}
const RayMethod kMethods[] = {RayMethod::broadphase_analytic, RayMethod::bullet, RayMethod::brute_force};
}  // namespace

TEST_CASE("overlapping vehicles give a contact, separated ones do not") {
  World w;
  const int a = w.add_vehicle(box(0, 0), 1.5, BodyRole::ego);
  const int b = w.add_vehicle(box(3.5, 0.5), 1.5, BodyRole::rival);  // overlaps by 0.5 m in x
  const int c = w.add_vehicle(box(20, 0), 1.5, BodyRole::rival);
  auto cs = w.contacts();
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].a == a);
  CHECK(cs[0].b == b);
  CHECK(cs[0].role_a == BodyRole::ego);
  CHECK(cs[0].role_b == BodyRole::rival);
  CHECK(cs[0].depth == Approx(0.5).epsilon(0.1));
  // Move b away: no contact; move c onto a: contact (a, c).
  w.set_pose(b, {{10, 0}, 0});
  w.set_pose(c, {{0, 1.5}, 0});
  cs = w.contacts();
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].a == a);
  CHECK(cs[0].b == c);
  w.set_pose(c, {{0, 2.5}, 0});  // 0.5 m apart
  CHECK(w.contacts().empty());
}

TEST_CASE("vehicle-occluder contacts count, occluder-occluder never") {
  World w;
  const int p1 = w.add_occluder(box(0, 0), 1.5, BodyRole::parked_car);
  w.add_occluder(box(1, 0), 1.5, BodyRole::parked_car);  // overlaps p1: ignored
  CHECK(w.contacts().empty());
  const int v = w.add_vehicle(box(-3.8, 0), 1.5, BodyRole::rival);
  auto cs = w.contacts();
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].a == p1);
  CHECK(cs[0].b == v);
  CHECK(cs[0].role_a == BodyRole::parked_car);
}

TEST_CASE("a rotated vehicle touching only by SAT overlap is a contact") {
  World w;
  w.add_vehicle(box(0, 0, std::numbers::pi / 4, 2, 2), 1.5, BodyRole::ego);  // diamond
  const int b = w.add_vehicle(box(2, 2, 0, 2, 2), 1.5, BodyRole::rival);    // AABBs overlap only
  CHECK(w.contacts().empty());
  w.set_pose(b, {{1.6, 1.6}, 0});  // corner (0.6, 0.6): x + y = 1.2 < sqrt(2)
  CHECK(w.contacts().size() == 1);
}

TEST_CASE("set_pose then ray_test hits the body at its new place") {
  for (RayMethod m : kMethods) {
    CAPTURE(static_cast<int>(m));
    World w;
    w.set_ray_method(m);
    const int v = w.add_vehicle(box(30, 0), 1.5, BodyRole::rival);
    CHECK_FALSE(w.ray_test({0, -10}, {0, 10}, 1.0, RayMask::all).hit);  // warm the broadphase
    w.set_pose(v, {{0, 0}, 0});
    const RayHit h = w.ray_test({0, -10}, {0, 10}, 1.0, RayMask::all);
    REQUIRE(h.hit);
    CHECK(h.id == v);
    CHECK(h.fraction == Approx(0.45).epsilon(1e-3));  // enters at y = -1
    CHECK(h.point.y == Approx(-1).epsilon(1e-2));
    CHECK(w.ray_blocked({0, -10}, {0, 10}, 1.0, RayMask::all));
    w.set_pose(v, {{30, 0}, 0});
    CHECK_FALSE(w.ray_blocked({0, -10}, {0, 10}, 1.0, RayMask::all));
  }
}

TEST_CASE("rays: closest hit, height, masks, ignores, removal") {
  for (RayMethod m : kMethods) {
    CAPTURE(static_cast<int>(m));
    World w;
    w.set_ray_method(m);
    const int near = w.add_vehicle(box(10, 0), 1.5, BodyRole::rival);
    const int far = w.add_occluder(box(20, 0), 3.0, BodyRole::building);
    RayHit h = w.ray_test({0, 0}, {30, 0}, 1.0, RayMask::all);
    CHECK(h.id == near);
    CHECK(h.point.x == Approx(8).epsilon(1e-3));
    // Above the car (1.5 m) but below the building (3 m): the building.
    h = w.ray_test({0, 0}, {30, 0}, 2.0, RayMask::all);
    CHECK(h.id == far);
    CHECK(h.point.x == Approx(18).epsilon(1e-3));
    CHECK_FALSE(w.ray_test({0, 0}, {30, 0}, 3.5, RayMask::all).hit);
    CHECK(w.ray_test({0, 0}, {30, 0}, 1.0, RayMask::occluders).id == far);
    CHECK(w.ray_test({0, 0}, {30, 0}, 1.0, RayMask::all, near).id == far);
    CHECK_FALSE(w.ray_test({0, 0}, {30, 0}, 1.0, RayMask::all, near, far).hit);
    CHECK_FALSE(w.ray_test({0, 0}, {30, 0}, 1.0, RayMask::vehicles, near).hit);
    w.remove(near);
    CHECK(w.ray_test({0, 0}, {30, 0}, 1.0, RayMask::all).id == far);
    CHECK_FALSE(w.alive(near));
  }
}

TEST_CASE("nearest rival by centre distance and by footprint gap") {
  World w;
  const int ego = w.add_vehicle(box(0, 0), 1.5, BodyRole::ego);
  const int r1 = w.add_vehicle(box(6.5, 0), 1.5, BodyRole::rival);                     // centre 6.5, gap 2.5
  const int r2 = w.add_vehicle(box(0, 6, std::numbers::pi / 2), 1.5, BodyRole::rival);  // centre 6, gap 3
  w.add_occluder(box(0, 3.5), 1.5, BodyRole::parked_car);                              // not a rival
  const Nearest c = w.nearest_center(ego, BodyRole::rival);
  CHECK(c.id == r2);
  CHECK(c.distance == Approx(6));
  const Nearest g = w.nearest_gap(ego, BodyRole::rival);
  CHECK(g.id == r1);
  CHECK(g.distance == Approx(2.5));
  CHECK(w.nearest_gap(ego, BodyRole::building).id == -1);
}

TEST_CASE("bookkeeping: ids, roles, snapshots") {
  World w;
  const int e = w.add_vehicle(box(0, 0), 1.5, BodyRole::ego);
  const int p = w.add_occluder(box(5, 5, 0.3, 4.5, 1.8), 1.6, BodyRole::parked_car);
  const int r = w.add_vehicle(box(9, 0), 1.5, BodyRole::rival);
  CHECK(w.size() == 3);
  CHECK(w.ids() == std::vector<int>{e, p, r});
  CHECK(w.ids(BodyRole::rival) == std::vector<int>{r});
  const auto occ = w.bodies(BodyRole::parked_car);
  REQUIRE(occ.size() == 1);
  CHECK(occ[0].id == p);
  CHECK(occ[0].height == Approx(1.6));
  CHECK(occ[0].box.pose.yaw == Approx(0.3));
  w.remove(e);
  CHECK(w.size() == 2);
  const int r2 = w.add_vehicle(box(9, 9), 1.5, BodyRole::rival);
  CHECK(r2 == 3);  // ids are not reused
  World moved = std::move(w);
  CHECK(moved.role(r2) == BodyRole::rival);
  CHECK(moved.ray_test({9, -10}, {9, 20}, 1.0, RayMask::all).id == r);
}

TEST_CASE("world bad input") {
  World w;
  CHECK_THROWS_WITH_AS(w.add_occluder(box(0, 0), 1.5, BodyRole::rival),
                       doctest::Contains("role must be parked_car or building"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.add_vehicle(box(0, 0), 1.5, BodyRole::building),
                       doctest::Contains("role must be ego or rival"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.add_vehicle(box(0, 0, 0, -4, 2), 1.5, BodyRole::rival),
                       doctest::Contains("body length must be > 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.add_vehicle(box(0, 0, 0, 4, 0), 1.5, BodyRole::rival),
                       doctest::Contains("body width must be > 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.add_occluder(box(0, 0), 0, BodyRole::building), doctest::Contains("body height must be > 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.box(7), doctest::Contains("no body with id 7"), std::out_of_range);
  const int v = w.add_vehicle(box(0, 0), 1.5, BodyRole::rival);
  CHECK_THROWS_WITH_AS(w.set_pose(v, {{NAN, 0}, 0}), doctest::Contains("not finite"), std::invalid_argument);
  w.remove(v);
  CHECK_THROWS_AS(w.remove(v), std::out_of_range);
  CHECK_THROWS_AS(w.set_pose(v, {}), std::out_of_range);
}

TEST_CASE("ray_blocked hint: tested first, updated, never changes the answer") {
  for (RayMethod m : kMethods) {
    CAPTURE(static_cast<int>(m));
    World w;
    w.set_ray_method(m);
    const int a = w.add_occluder(box(10, 0), 1.5, BodyRole::parked_car);
    const int off = w.add_occluder(box(10, 30), 1.5, BodyRole::parked_car);  // not on the ray
    int hint = off;
    CHECK(w.ray_blocked({0, 0}, {20, 0}, 1.0, RayMask::all, -1, -1, &hint));
    CHECK(hint == a);
    CHECK(w.ray_blocked({0, 0}, {20, 0}, 1.0, RayMask::all, -1, -1, &hint));  // via the hint
    // The hint is ignored when it is filtered out (ignored id, masked group, dead).
    CHECK_FALSE(w.ray_blocked({0, 0}, {20, 0}, 1.0, RayMask::all, a, -1, &hint));
    CHECK(hint == -1);
    hint = a;
    CHECK_FALSE(w.ray_blocked({0, 0}, {20, 0}, 1.0, RayMask::vehicles, -1, -1, &hint));
    hint = a;
    w.remove(a);
    CHECK_FALSE(w.ray_blocked({0, 0}, {20, 0}, 1.0, RayMask::all, -1, -1, &hint));
  }
}

TEST_CASE("few bodies (every body tested) and many (the Bullet tree walk) give brute force's hits exactly") {
  // A fixed pseudo-random scene of `count` bodies, moved and partly removed,
  // then rays in every direction: the default method must answer exactly as
  // brute force (hit, id, fraction), below 64 bodies (scan) and above (tree).
  for (int count : {20, 90}) {
    CAPTURE(count);
    std::uint64_t x = 99 + static_cast<std::uint64_t>(count);
    auto next = [&] {
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(x >> 11) / 9007199254740992.0;
    };
    World fast, brute;
    brute.set_ray_method(RayMethod::brute_force);
    std::vector<int> ids;
    for (int i = 0; i < count; ++i) {
      const OrientedBox b = box(-40 + 80 * next(), -40 + 80 * next(), 6.28 * next(), 1 + 5 * next(), 1 + 2 * next());
      const double h = 0.5 + 2 * next();
      const bool occ = i % 4 == 0;
      const int a = occ ? fast.add_occluder(b, h, BodyRole::building) : fast.add_vehicle(b, h, BodyRole::rival);
      const int c = occ ? brute.add_occluder(b, h, BodyRole::building) : brute.add_vehicle(b, h, BodyRole::rival);
      REQUIRE(a == c);
      ids.push_back(a);
    }
    for (int k = 1; k < count; k += 7) {
      if (fast.role(ids[k]) == BodyRole::building) continue;
      const Pose2 p{{-40 + 80 * next(), -40 + 80 * next()}, k % 2 ? 0.0 : 6.28 * next()};
      fast.set_pose(ids[k], p);
      brute.set_pose(ids[k], p);
    }
    fast.remove(ids[3]);
    brute.remove(ids[3]);
    int hits = 0;
    for (int r = 0; r < 400; ++r) {
      const Vec2 from{-50 + 100 * next(), -50 + 100 * next()}, to{-50 + 100 * next(), -50 + 100 * next()};
      const double z = 1.2 * next();
      for (int mask : {RayMask::all, RayMask::vehicles, RayMask::occluders}) {
        const RayHit a = fast.ray_test(from, to, z, mask, ids[5]), b = brute.ray_test(from, to, z, mask, ids[5]);
        CHECK(a.hit == b.hit);
        CHECK(a.id == b.id);
        CHECK(a.fraction == b.fraction);
        CHECK(fast.ray_blocked(from, to, z, mask, ids[5]) == b.hit);
        hits += b.hit ? 1 : 0;
      }
    }
    CHECK(hits > 100);  // the scene is dense enough to test something
    // Contacts need the Bullet world: built now, from the bodies' current
    // poses; a move after the build reaches Bullet too.
    (void)fast.contacts();
    fast.set_pose(ids[1], {{0, 0}, 0.3});
    bool found = false;
    for (const auto& c : fast.contacts()) found = found || c.a == ids[1] || c.b == ids[1];
    const auto& b1 = fast.box(ids[1]);
    bool overlaps_any = false;
    for (int id : fast.ids())
      if (id != ids[1] && overlaps(b1, fast.box(id))) overlaps_any = true;
    CHECK(found == overlaps_any);
  }
}
