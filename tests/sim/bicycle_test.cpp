// Kinematic bicycle and pure pursuit, checked against closed-form motion.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/kinematic_bicycle.h"

using namespace efsim::sim;
using doctest::Approx;

TEST_CASE("straight line at constant speed travels v*dt") {
  const BicycleParams p;
  BicycleState s;
  s.speed = 10;
  const auto n = step(s, 0, 0, 0.05, p);
  CHECK(n.pose.p.x == Approx(0.5));
  CHECK(n.pose.p.y == Approx(0));
  CHECK(n.speed == Approx(10));
}

TEST_CASE("full braking from 10 m/s stops in v^2/(2 max_brake)") {
  const BicycleParams p;  // max_brake 8 -> 6.25 m, 1.25 s
  BicycleState s;
  s.speed = 10;
  int steps = 0;
  while (s.speed > 0 && steps < 100) {
    s = step(s, -1e9, 0, 0.05, p);  // clamped to -max_brake
    ++steps;
  }
  CHECK(steps == doctest::Approx(25).epsilon(0.05));
  CHECK(s.pose.p.x == Approx(100.0 / 16.0).epsilon(1e-6));
  const auto again = step(s, -8, 0, 0.05, p);  // stopped: stays put, speed not negative
  CHECK(again.speed == 0.0);
  CHECK(again.pose.p.x == Approx(s.pose.p.x));
}

TEST_CASE("speed never negative, stop inside a long step is exact") {
  const BicycleParams p;
  BicycleState s;
  s.speed = 1;
  const auto n = step(s, -8, 0, 1.0, p);  // stops after 0.125 s, 1/16 m
  CHECK(n.speed == 0.0);
  CHECK(n.pose.p.x == Approx(0.0625));
}

TEST_CASE("acceleration and speed limits") {
  const BicycleParams p;  // max_accel 3, max_speed 30
  BicycleState s;
  auto n = step(s, 100, 0, 1.0, p);
  CHECK(n.speed == Approx(3));
  CHECK(n.pose.p.x == Approx(1.5));
  s.speed = 29;  // reaches 30 after 1/3 s: 29/3 + 1.5/9 + 30*2/3
  n = step(s, 3, 0, 1.0, p);
  CHECK(n.speed == Approx(30));
  CHECK(n.pose.p.x == Approx(29.0 / 3 + 1.5 / 9 + 20));
}

TEST_CASE("steer rate and steer limit") {
  const BicycleParams p;  // 1 rad/s, 0.6 rad
  BicycleState s;
  CHECK(step(s, 0, 0.6, 0.05, p).steer == Approx(0.05));
  s.steer = 0.58;
  CHECK(step(s, 0, 5, 0.05, p).steer == Approx(0.6));
}

TEST_CASE("constant steer drives a circle of radius L/tan(delta)") {
  const BicycleParams p;
  BicycleState s;
  s.speed = 5;
  s.steer = 0.3;
  const double r = 2.7 / std::tan(0.3);
  CHECK(r == Approx(8.7283).epsilon(1e-4));
  const Vec2 centre{0, r};  // a left turn from the origin heading +x
  for (int i = 0; i < 200; ++i) {
    s = step(s, 0, 0.3, 0.05, p);
    REQUIRE((s.pose.p - centre).norm() == Approx(r).epsilon(1e-9));
  }
  // 200 steps = 50 m of arc = 50 / r rad of heading.
  CHECK(std::remainder(s.pose.yaw - 50 / r, 2 * std::numbers::pi) == Approx(0).epsilon(1e-9));
}

TEST_CASE("body centre and footprint are ahead of the rear axle") {
  const BicycleParams p;
  BicycleState s;
  s.pose = {{1, 2}, std::numbers::pi / 2};
  const auto c = center_pose(s, p);
  CHECK(c.p.x == Approx(1));
  CHECK(c.p.y == Approx(3.35));
  const auto back = rear_axle_pose(c, p);
  CHECK(back.p.y == Approx(2));
  CHECK(footprint(s, 4.5, 1.8, p).length == 4.5);
}

TEST_CASE("pure pursuit steers towards the lookahead point and converges") {
  const BicycleParams p;
  const Polyline path({{-10, 2}, {200, 2}});
  BicycleState s;
  // Target (5, 2) from the origin: curvature 2*2/29, steer atan(L*kappa).
  CHECK(pure_pursuit_steer(s, path, 5, p) == Approx(std::atan(2.7 * 4 / 29)));
  s.speed = 5;
  for (int i = 0; i < 400; ++i) s = step(s, 0, pure_pursuit_steer(s, path, 5, p), 0.05, p);
  CHECK(s.pose.p.y == Approx(2).epsilon(0.01));
  CHECK(s.pose.yaw == Approx(0).epsilon(0.01));
}

TEST_CASE("bicycle bad input names the field") {
  BicycleParams p;
  p.wheelbase = -1;
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("BicycleParams.wheelbase"), std::invalid_argument);
  p = {};
  p.max_steer = 2;
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("BicycleParams.max_steer"), std::invalid_argument);
  p = {};
  p.max_brake = NAN;
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("BicycleParams.max_brake"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(step({}, 0, 0, 0, BicycleParams{}), doctest::Contains("dt must be > 0"),
                       std::invalid_argument);
}
