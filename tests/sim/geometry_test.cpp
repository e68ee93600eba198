// Boxes, segments and polylines, with hand-computed numbers.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "sim/geometry.h"

using namespace efsim::sim;
using doctest::Approx;

namespace {
OrientedBox box(double x, double y, double yaw, double length, double width) {
  return {{{x, y}, yaw}, length, width};
}
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST_CASE("box corners are counter-clockwise from front-left") {
  const auto c = box(0, 0, 0, 4, 2).corners();
  CHECK(c[0] == Vec2{2, 1});
  CHECK(c[1] == Vec2{-2, 1});
  CHECK(c[2] == Vec2{-2, -1});
  CHECK(c[3] == Vec2{2, -1});
  // Rotated 90°: the front-left corner of a 4x2 box at (1, 1) is (0, 3).
  const auto r = box(1, 1, kPi / 2, 4, 2).corners();
  CHECK(r[0].x == Approx(0));
  CHECK(r[0].y == Approx(3));
}

TEST_CASE("box contains") {
  const auto b = box(0, 0, 0, 4, 2);
  CHECK(b.contains({1.9, 0.9}));
  CHECK_FALSE(b.contains({2.1, 0}));
  CHECK_FALSE(b.contains({0, 1.1}));
  const auto d = box(0, 0, kPi / 4, 2, 2);  // diamond with vertices at distance sqrt(2)
  CHECK(d.contains({1.4, 0}));
  CHECK_FALSE(d.contains({0.8, 0.8}));  // x + y = 1.6 > sqrt(2)
}

TEST_CASE("axis-aligned boxes 1 m apart: gap 1, no overlap") {
  const auto a = box(0, 0, 0, 4, 2), b = box(5, 0, 0, 4, 2);
  CHECK_FALSE(overlaps(a, b));
  CHECK(gap(a, b) == Approx(1.0));
  CHECK(gap(a, box(3.9, 0, 0, 4, 2)) == 0.0);
  CHECK(overlaps(a, box(3.9, 0, 0, 4, 2)));
  // Diagonal offset: corner (2, 1) to corner (5, 5): distance 5.
  CHECK(gap(a, box(7, 6, 0, 4, 2)) == Approx(5.0));
}

TEST_CASE("45-degree box: vertex to edge gap and penetration") {
  const auto a = box(0, 0, 0, 2, 2);
  const double s2 = std::sqrt(2.0);
  // The rotated square's left vertex sits at cx - sqrt(2) = 1.5: gap 0.5.
  CHECK(gap(a, box(1 + s2 + 0.5, 0, kPi / 4, 2, 2)) == Approx(0.5));
  CHECK_FALSE(overlaps(a, box(1 + s2 + 0.5, 0, kPi / 4, 2, 2)));
  CHECK(overlaps(a, box(1 + s2 - 0.1, 0, kPi / 4, 2, 2)));
}

TEST_CASE("separating axis of the rotated box: AABBs overlap, boxes do not") {
  const auto diamond = box(0, 0, kPi / 4, 2, 2);  // edge x + y = sqrt(2) in the first quadrant
  const auto sq = box(2, 2, 0, 2, 2);             // [1,3] x [1,3], nearest corner (1, 1)
  CHECK_FALSE(overlaps(diamond, sq));
  CHECK_FALSE(overlaps(sq, diamond));
  CHECK(gap(diamond, sq) == Approx(std::sqrt(2.0) - 1));
}

TEST_CASE("segment distances") {
  CHECK(segment_distance({0, 0}, {1, 0}, {0, 1}, {1, 1}) == Approx(1));
  CHECK(segment_distance({0, 0}, {2, 2}, {0, 2}, {2, 0}) == 0.0);          // crossing
  CHECK(segment_distance({0, 0}, {1, 0}, {4, 4}, {4, 5}) == Approx(5));     // (1,0)-(4,4)
  CHECK(point_segment_distance({1, 3}, {0, 0}, {2, 0}) == Approx(3));
  CHECK(point_segment_distance({5, 4}, {0, 0}, {2, 0}) == Approx(5));       // to the end (2, 0)
  CHECK(segments_intersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));                // touching end points
  CHECK_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));          // collinear, apart
}

TEST_CASE("segment_box_entry") {
  const auto b = box(0, 0, 0, 4, 2);
  CHECK(segment_box_entry({-5, 0}, {5, 0}, b) == Approx(0.3));  // enters at x = -2
  CHECK(segment_box_entry({0, 0}, {5, 0}, b) == 0.0);           // starts inside
  CHECK(segment_box_entry({-5, 1.5}, {5, 1.5}, b) < 0);         // passes beside
  CHECK(segment_box_entry({-5, 0}, {-3, 0}, b) < 0);            // stops short
  // Rotated: a diamond with vertex at (sqrt 2, 0), hit from the right.
  CHECK(segment_box_entry({3, 0}, {-3, 0}, box(0, 0, kPi / 4, 2, 2)) == Approx((3 - std::sqrt(2.0)) / 6));
}

TEST_CASE("polyline arc length, points, headings, projection") {
  const Polyline p({{0, 0}, {10, 0}, {10, 0}, {10, 10}});  // the repeated point is dropped
  CHECK(p.points().size() == 3);
  CHECK(p.length() == Approx(20));
  CHECK(p.point_at(15).x == Approx(10));
  CHECK(p.point_at(15).y == Approx(5));
  CHECK(p.point_at(-3) == Vec2{0, 0});
  CHECK(p.point_at(99).y == Approx(10));
  CHECK(p.heading_at(5) == Approx(0));
  CHECK(p.heading_at(15) == Approx(kPi / 2));
  CHECK(p.project({12, 4}) == Approx(14));
  CHECK(p.project({5, -3}) == Approx(5));
  CHECK(p.distance({5, -3}) == Approx(3));
  const auto s = p.sample(0, 20, 5);
  REQUIRE(s.size() == 5);
  CHECK(s[3].x == Approx(10));
  CHECK(s[3].y == Approx(5));
}

TEST_CASE("polyline bad input") {
  CHECK_THROWS_WITH_AS(Polyline({{1, 1}, {1, 1}}), doctest::Contains("at least 2 distinct points"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Polyline({{0, 0}, {NAN, 1}}), doctest::Contains("not finite"), std::invalid_argument);
  const Polyline p({{0, 0}, {1, 0}});
  CHECK_THROWS_WITH_AS(p.sample(0, 1, 0), doctest::Contains("spacing must be > 0"), std::invalid_argument);
}

TEST_CASE("norm_less and norm_greater answer as hypot does, also at the boundary") {
  // A fixed pseudo-random walk (no hidden randomness): lengths near r, on r,
  // and far from it, in every direction; plus r <= 0 and huge values.
  std::uint64_t x = 12345;
  auto next = [&] {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(x >> 11) / 9007199254740992.0;  // [0, 1)
  };
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const double r = 0.1 + 100 * next(), a = 6.283185307179586 * next();
    const double scale = i % 3 == 0 ? 1.0 : 1.0 + (next() - 0.5) * (i % 3 == 1 ? 1e-15 : 1e-3);
    const Vec2 d{r * scale * std::cos(a), r * scale * std::sin(a)};
    for (double rr : {r, std::hypot(d.x, d.y), std::nextafter(std::hypot(d.x, d.y), 0.0)}) {
      CHECK(norm_less(d, rr) == (d.norm() < rr));
      CHECK(norm_greater(d, rr) == (d.norm() > rr));
      ++checked;
    }
  }
  CHECK(checked == 60000);
  CHECK_FALSE(norm_less({0, 0}, 0));
  CHECK_FALSE(norm_less({1, 0}, -2));
  CHECK(norm_greater({1, 0}, -2));
  CHECK(norm_greater({1e300, 1e300}, 1e10));
  CHECK_FALSE(norm_less({1e300, 1e300}, 1e10));
}
