// Camera matrices and projection (see camera.h).
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace efsim::render {

Mat4 mat_mul(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
      m[c * 4 + r] = s;
    }
  return m;
}

Mat4 ortho(double l, double r, double b, double t, double n, double f) {
  Mat4 m{};
  m[0] = 2 / (r - l);
  m[5] = 2 / (t - b);
  m[10] = -2 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  m[15] = 1;
  return m;
}

Mat4 perspective(double fovy, double aspect, double n, double f) {
  const double k = 1 / std::tan(fovy / 2);
  Mat4 m{};
  m[0] = k / aspect;
  m[5] = k;
  m[10] = (f + n) / (n - f);
  m[11] = -1;
  m[14] = 2 * f * n / (n - f);
  return m;
}

namespace {
Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 normalized(Vec3 a) {
  const double n = std::sqrt(dot(a, a));
  return {a.x / n, a.y / n, a.z / n};
}
void check_size(int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("camera: image size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
}
// A camera from its projection and view, with the eye (for shading and
// what the camera can see) and the image size.
Camera make_camera(const Mat4& proj, const Mat4& view, const Vec3& eye, int width, int height) {
  Camera cam;
  cam.view_proj = mat_mul(proj, view);
  cam.width = width;
  cam.height = height;
  cam.eye = eye;
  return cam;
}

}  // namespace

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalized(sub(target, eye));
  const Vec3 s = normalized(cross(f, up));
  const Vec3 u = cross(s, f);
  Mat4 m{};
  m[0] = s.x, m[4] = s.y, m[8] = s.z;
  m[1] = u.x, m[5] = u.y, m[9] = u.z;
  m[2] = -f.x, m[6] = -f.y, m[10] = -f.z;
  m[12] = -dot(s, eye);
  m[13] = -dot(u, eye);
  m[14] = dot(f, eye);
  m[15] = 1;
  return m;
}

Pixel Camera::project(Vec3 p) const {
  const auto& m = view_proj;
  const double cx = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12];
  const double cy = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13];
  const double cz = m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14];
  const double cw = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  Pixel px;
  px.in_front = cw > 0;
  const double w = std::abs(cw) < 1e-12 ? 1e-12 : cw;
  px.x = (cx / w + 1) * 0.5 * width;
  px.y = top + (1 - cy / w) * 0.5 * height;  // GL's window y is bottom-up; images are top-down
  px.depth = cz / w;
  return px;
}

sim::Vec2 topdown_half_size(double half_extent, int width, int height) {
  check_size(width, height);
  if (!(half_extent > 0) || !std::isfinite(half_extent))
    throw std::invalid_argument("camera: top-down extent must be a positive number of metres");
  const double aspect = static_cast<double>(width) / height;
  return aspect >= 1 ? sim::Vec2{half_extent * aspect, half_extent}
                     : sim::Vec2{half_extent, half_extent / aspect};
}

Camera topdown_camera(sim::Vec2 c, double half_extent, int width, int height) {
  const sim::Vec2 h = topdown_half_size(half_extent, width, height);
  // Eye 200 m up looking straight down; everything between the ground and
  // 199 m lies inside the depth range.
  const Vec3 eye{c.x, c.y, 200};
  const Mat4 view = look_at(eye, {c.x, c.y, 0}, {0, 1, 0});
  const Mat4 proj = ortho(-h.x, h.x, -h.y, h.y, 1, 400);
  return make_camera(proj, view, eye, width, height);
}

Camera topdown_camera(const sim::StaticScene& scene, int width, int height) {
  check_size(width, height);
  if (!(scene.extent > 0)) throw std::invalid_argument("camera: scene extent must be positive");
  return topdown_camera(scene.junction.pose.p, scene.extent, width, height);
}

Camera chase_camera(const sim::Pose2& ego, sim::Vec2 target, int width, int height, const ChaseOptions& o) {
  check_size(width, height);
  const sim::Vec2 f = ego.forward();
  const Vec3 eye{ego.p.x - f.x * o.distance_behind, ego.p.y - f.y * o.distance_behind, o.height};
  const Mat4 view = look_at(eye, {target.x, target.y, 0}, {0, 0, 1});
  const Mat4 proj = perspective(o.fovy_deg * std::numbers::pi / 180,
                                static_cast<double>(width) / height, o.near, o.far);
  return make_camera(proj, view, eye, width, height);
}

Camera chase_camera(const sim::Pose2& ego, int width, int height, const ChaseOptions& o) {
  return chase_camera(ego, ego.p + ego.forward() * o.look_ahead, width, height, o);
}

sim::Vec2 chase_target(const sim::Pose2& ego, sim::Vec2 junction, const ChaseOptions& o) {
  const sim::Vec2 ahead = ego.p + ego.forward() * o.look_ahead;
  const double along = (junction - ego.p).dot(ego.forward());
  const double w = std::clamp(std::min(along / 10, (60 - along) / 20), 0.0, 1.0);
  return ahead + (junction - ahead) * w;
}

}  // namespace efsim::render
