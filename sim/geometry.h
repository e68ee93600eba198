// Plane geometry of the world (metres, radians, x east, y north, yaw from +x
// counter-clockwise): points, poses and oriented boxes.
#pragma once
#include <array>
#include <cmath>
#include <vector>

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

// d.norm() < r, bit for bit, without the hypot where the squared norm
// already decides (hypot is within an ulp of |d|, the square within a few;
// the 1e-9 band leaves hypot the cases near the boundary).
inline bool norm_less(Vec2 d, double r) {
  const double d2 = d.x * d.x + d.y * d.y;
  if (r > 0 && d2 < r * r * (1 - 1e-9)) return true;
  if (r > 0 && d2 > r * r * (1 + 1e-9)) return false;
  return d.norm() < r;
}
// d.norm() > r, the same way.
inline bool norm_greater(Vec2 d, double r) {
  const double d2 = d.x * d.x + d.y * d.y;
  if (r > 0 && d2 > r * r * (1 + 1e-9)) return true;
  if (r > 0 && d2 < r * r * (1 - 1e-9)) return false;
  return d.norm() > r;
}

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

// --- Added by sim (additive): segment helpers and an arc-length polyline. ---

// Shortest distance from q to the segment [a, b] (a == b allowed).
double point_segment_distance(Vec2 q, Vec2 a, Vec2 b);
// True when segments [a, b] and [c, d] share a point (touching counts).
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// Shortest distance between segments [a, b] and [c, d]; 0 when they intersect.
double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// The entry parameter t in [0, 1] at which the segment from->to first touches
// the box footprint (0 if `from` is inside), or a negative value if it misses.
// Slab test in the box frame: the cheap exact ray-box query the raycaster uses.
double segment_box_entry(Vec2 from, Vec2 to, const OrientedBox& box);
// Same, with the box's unit axes and half sizes precomputed (no trig: the
// collision world caches them per body for the ray hot path).
double segment_box_entry(Vec2 from, Vec2 to, Vec2 center, Vec2 forward, Vec2 left, double half_length,
                         double half_width);

// A path through the plane parametrised by arc length s (metres from the first
// point). Queries clamp s to [0, length()]. Built from >= 2 points; repeated
// consecutive points are dropped (a zero-length segment has no heading).
class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Vec2> points);  // throws std::invalid_argument if < 2 distinct points

  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<double>& cumulative() const { return s_; }  // s_[i] = arc length at points_[i]
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  bool empty() const { return points_.empty(); }

  Vec2 point_at(double s) const;
  double heading_at(double s) const;  // yaw of the segment holding s
  Pose2 pose_at(double s) const { return {point_at(s), heading_at(s)}; }
  // pose_at(s) with its pose's forward() and left(), bit for bit, from the
  // segment's cached cos/sin (no trig per query: rivals ask this per step).
  struct Frame {
    Pose2 pose;
    Vec2 forward, left;
  };
  Frame frame_at(double s) const;
  // Arc length of the point of the polyline closest to q (first one on ties).
  double project(Vec2 q) const;
  // Distance from q to the polyline.
  double distance(Vec2 q) const;
  // Points every `spacing` metres from s0 to s1 inclusive of s0 (for sight
  // samples along a road); spacing > 0.
  std::vector<Vec2> sample(double s0, double s1, double spacing) const;

 private:
  std::size_t segment_index(double s) const;  // i such that s_[i] <= s <= s_[i+1]
  std::vector<Vec2> points_;
  std::vector<double> s_;
  std::vector<double> yaw_;   // yaw_[i]: heading of segment i (atan2)
  std::vector<Vec2> dir_;     // dir_[i] = Pose2{.., yaw_[i]}.forward()
};

}  // namespace efsim::sim
