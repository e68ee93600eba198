// Plane geometry of the world (metres, radians, x east, y north, yaw from +x
// counter-clockwise): points, poses and oriented boxes.
#pragma once
#include <array>
#include <cmath>

namespace efsim::sim {

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double k) const { return {x * k, y * k}; }
  double dot(Vec2 o) const { return x * o.x + y * o.y; }
  double cross(Vec2 o) const { return x * o.y - y * o.x; }
  double norm() const { return std::hypot(x, y); }
  bool operator==(const Vec2&) const = default;
};

struct Pose2 {
  Vec2 p;
  double yaw = 0;
  Vec2 forward() const { return {std::cos(yaw), std::sin(yaw)}; }
  Vec2 left() const { return {-std::sin(yaw), std::cos(yaw)}; }
};

// A rectangle centred on pose.p, `length` along the heading, `width` across.
struct OrientedBox {
  Pose2 pose;
  double length = 0, width = 0;
  std::array<Vec2, 4> corners() const;  // counter-clockwise, front-left first
  bool contains(Vec2 q) const;
};

bool overlaps(const OrientedBox& a, const OrientedBox& b);  // separating axis test
double gap(const OrientedBox& a, const OrientedBox& b);     // 0 when overlapping

}  // namespace efsim::sim
