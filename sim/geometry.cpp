// Plane geometry: oriented boxes (SAT overlap, footprint gap), segment
// distances and the arc-length polyline.
#include "sim/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace efsim::sim {

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 f = pose.forward() * (length / 2), l = pose.left() * (width / 2);
  const Vec2 c = pose.p;
  return {c + f + l, c - f + l, c - f - l, c + f - l};
}

bool OrientedBox::contains(Vec2 q) const {
  const Vec2 d = q - pose.p;
  return std::abs(d.dot(pose.forward())) <= length / 2 && std::abs(d.dot(pose.left())) <= width / 2;
}

namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return (b - a).cross(c - a); }

bool on_segment(Vec2 a, Vec2 b, Vec2 q) {  // q collinear with a-b: inside its bounding box?
  return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
         q.y <= std::max(a.y, b.y);
}

}  // namespace

bool overlaps(const OrientedBox& a, const OrientedBox& b) {
  // Most pairs asked about are far apart (a route swept against the junction,
  // a rival's path against the ego): bounding circles reject them without
  // the 8 sin/cos of the axes. Exact: boxes whose centres are farther apart
  // than their half-diagonals (plus a margin far above rounding) cannot
  // overlap, so the separating-axis test below would answer false too.
  const Vec2 d = b.pose.p - a.pose.p;
  const double reach = 0.5 * (std::sqrt(a.length * a.length + a.width * a.width) +
                              std::sqrt(b.length * b.length + b.width * b.width)) + 1e-6;
  if (d.dot(d) > reach * reach) return false;
  // Each box's axes once (computed once, not per projection).
  const Vec2 af = a.pose.forward(), al = a.pose.left(), bf = b.pose.forward(), bl = b.pose.left();
  const auto project = [](const OrientedBox& x, Vec2 f, Vec2 l, Vec2 axis, double& lo, double& hi) {
    const double c = x.pose.p.dot(axis);
    const double r = std::abs(f.dot(axis)) * x.length / 2 + std::abs(l.dot(axis)) * x.width / 2;
    lo = c - r;
    hi = c + r;
  };
  const Vec2 axes[4] = {af, al, bf, bl};
  for (const Vec2& ax : axes) {
    double alo, ahi, blo, bhi;
    project(a, af, al, ax, alo, ahi);
    project(b, bf, bl, ax, blo, bhi);
    if (ahi < blo || bhi < alo) return false;  // a separating axis: touching still overlaps
  }
  return true;
}

namespace {
double point_segment_distance2(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = d.dot(d);
  const double t = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  const Vec2 e = q - (a + d * t);
  return e.dot(e);
}
}  // namespace

double gap(const OrientedBox& a, const OrientedBox& b) {
  if (overlaps(a, b)) return 0.0;
  // Two disjoint convex polygons: the closest pair is a vertex of one and an
  // edge of the other (squared distances, one sqrt: this runs per rival per step).
  const auto ca = a.corners(), cb = b.corners();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, point_segment_distance2(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, point_segment_distance2(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  return std::sqrt(best);
}

double point_segment_distance(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = d.dot(d);
  double t = len2 > 0 ? (q - a).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (q - (a + d * t)).norm();
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

double segment_box_entry(Vec2 from, Vec2 to, const OrientedBox& box) {
  return segment_box_entry(from, to, box.pose.p, box.pose.forward(), box.pose.left(), box.length / 2,
                           box.width / 2);
}

double segment_box_entry(Vec2 from, Vec2 to, Vec2 center, Vec2 forward, Vec2 left, double half_length,
                         double half_width) {
  const Vec2 rel = from - center, dir = to - from;
  const double o[2] = {rel.dot(forward), rel.dot(left)};
  const double v[2] = {dir.dot(forward), dir.dot(left)};
  const double h[2] = {half_length, half_width};
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(v[i]) < 1e-12) {
      if (std::abs(o[i]) > h[i]) return -1.0;  // parallel to this slab and outside it
      continue;
    }
    double ta = (-h[i] - o[i]) / v[i], tb = (h[i] - o[i]) / v[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return -1.0;
  }
  return t0;
}

// --- Polyline -------------------------------------------------------------

Polyline::Polyline(std::vector<Vec2> points) {
  for (const Vec2& q : points) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y))
      throw std::invalid_argument("polyline: point is not finite");
    if (points_.empty() || !(points_.back() == q)) points_.push_back(q);
  }
  if (points_.size() < 2)
    throw std::invalid_argument("polyline: needs at least 2 distinct points, got " +
                                std::to_string(points_.size()));
  s_.resize(points_.size());
  s_[0] = 0;
  for (std::size_t i = 1; i < points_.size(); ++i) s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec2 d = points_[i + 1] - points_[i];
    yaw_.push_back(std::atan2(d.y, d.x));
    dir_.push_back(Pose2{{}, yaw_.back()}.forward());
  }
}

std::size_t Polyline::segment_index(double s) const {
  // Last i with s_[i] <= s, capped so that i + 1 is a valid point.
  auto it = std::upper_bound(s_.begin(), s_.end(), s);
  std::size_t i = it == s_.begin() ? 0 : static_cast<std::size_t>(it - s_.begin()) - 1;
  return std::min(i, points_.size() - 2);
}

Vec2 Polyline::point_at(double s) const {
  if (points_.empty()) throw std::logic_error("polyline: empty");
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segment_index(s);
  const double seg = s_[i + 1] - s_[i];
  const double t = seg > 0 ? (s - s_[i]) / seg : 0.0;
  return points_[i] + (points_[i + 1] - points_[i]) * t;
}

double Polyline::heading_at(double s) const {
  if (points_.empty()) throw std::logic_error("polyline: empty");
  return yaw_[segment_index(std::clamp(s, 0.0, length()))];
}

Polyline::Frame Polyline::frame_at(double s) const {
  if (points_.empty()) throw std::logic_error("polyline: empty");
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segment_index(s);
  const double seg = s_[i + 1] - s_[i];
  const double t = seg > 0 ? (s - s_[i]) / seg : 0.0;
  Frame f;
  f.pose = {points_[i] + (points_[i + 1] - points_[i]) * t, yaw_[i]};
  f.forward = dir_[i];
  f.left = {-dir_[i].y, dir_[i].x};  // Pose2::left(): {-sin, cos}
  return f;
}

double Polyline::project(Vec2 q) const {
  double best_d2 = std::numeric_limits<double>::infinity(), best_s = 0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec2 a = points_[i], d = points_[i + 1] - a;
    const double len2 = d.dot(d);
    const double t = std::clamp((q - a).dot(d) / len2, 0.0, 1.0);
    const Vec2 e = q - (a + d * t);
    const double d2 = e.dot(e);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = s_[i] + t * (s_[i + 1] - s_[i]);
    }
  }
  return best_s;
}

double Polyline::distance(Vec2 q) const { return (q - point_at(project(q))).norm(); }

std::vector<Vec2> Polyline::sample(double s0, double s1, double spacing) const {
  if (!(spacing > 0)) throw std::invalid_argument("polyline sample: spacing must be > 0");
  if (s1 < s0) throw std::invalid_argument("polyline sample: s1 must be >= s0");
  std::vector<Vec2> out;
  const int n = static_cast<int>(std::floor((s1 - s0) / spacing + 1e-9));
  out.reserve(n + 1);
  for (int k = 0; k <= n; ++k) out.push_back(point_at(s0 + k * spacing));
  return out;
}

}  // namespace efsim::sim
