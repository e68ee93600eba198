// Kinematic bicycle: exact integration of held steer + acceleration, with
// stop/speed-cap events inside the step, and pure-pursuit steering.
#include "sim/kinematic_bicycle.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

namespace efsim::sim {

namespace {

void require_positive(double v, const char* field) {
  if (!(v > 0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("BicycleParams.") + field + " must be a finite number > 0, got " +
                                std::to_string(v));
}

double wrap_angle(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);  // in [-pi, pi]
  return a;
}

}  // namespace

void BicycleParams::validate() const {
  require_positive(wheelbase, "wheelbase");
  require_positive(max_steer, "max_steer");
  if (max_steer >= std::numbers::pi / 2)
    throw std::invalid_argument("BicycleParams.max_steer must be < pi/2, got " + std::to_string(max_steer));
  require_positive(max_steer_rate, "max_steer_rate");
  require_positive(max_accel, "max_accel");
  require_positive(max_brake, "max_brake");
  require_positive(max_speed, "max_speed");
  if (!std::isfinite(rear_axle_to_center))
    throw std::invalid_argument("BicycleParams.rear_axle_to_center must be finite");
}

double step_distance(double speed, double accel, double dt, const BicycleParams& p) {
  const double v0 = std::clamp(speed, 0.0, p.max_speed);
  const double a = std::clamp(accel, -p.max_brake, p.max_accel);
  if (a < 0) {
    const double t_stop = v0 / -a;
    if (t_stop < dt) return v0 * v0 / (2 * -a);
    return v0 * dt + 0.5 * a * dt * dt;
  }
  if (a > 0) {
    const double t_cap = (p.max_speed - v0) / a;
    if (t_cap < dt) return v0 * t_cap + 0.5 * a * t_cap * t_cap + p.max_speed * (dt - t_cap);
    return v0 * dt + 0.5 * a * dt * dt;
  }
  return v0 * dt;
}

BicycleState step(const BicycleState& s, double accel_cmd, double steer_cmd, double dt, const BicycleParams& p) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("bicycle step: dt must be > 0");
  if (!std::isfinite(accel_cmd)) throw std::invalid_argument("bicycle step: accel_cmd is not finite");
  if (!std::isfinite(steer_cmd)) throw std::invalid_argument("bicycle step: steer_cmd is not finite");
  BicycleState n = s;
  const double target = std::clamp(steer_cmd, -p.max_steer, p.max_steer);
  const double max_delta = p.max_steer_rate * dt;
  n.steer = std::clamp(s.steer + std::clamp(target - s.steer, -max_delta, max_delta), -p.max_steer, p.max_steer);

  const double a = std::clamp(accel_cmd, -p.max_brake, p.max_accel);
  const double v0 = std::clamp(s.speed, 0.0, p.max_speed);
  const double d = step_distance(v0, a, dt, p);
  n.speed = std::clamp(v0 + a * dt, 0.0, p.max_speed);

  // Constant curvature: the path depends only on arc length d, so this is
  // exact whatever the speed profile inside the step.
  const double kappa = std::tan(n.steer) / p.wheelbase;
  const double th0 = s.pose.yaw, dth = kappa * d;
  if (std::abs(dth) < 1e-9) {
    const double th = th0 + dth / 2;
    n.pose.p = s.pose.p + Vec2{std::cos(th), std::sin(th)} * d;
  } else {
    const double th1 = th0 + dth;
    n.pose.p = s.pose.p + Vec2{(std::sin(th1) - std::sin(th0)) / kappa, (std::cos(th0) - std::cos(th1)) / kappa};
  }
  n.pose.yaw = wrap_angle(th0 + dth);
  return n;
}

Pose2 center_pose(const BicycleState& s, const BicycleParams& p) {
  return {s.pose.p + s.pose.forward() * p.rear_axle_to_center, s.pose.yaw};
}

OrientedBox footprint(const BicycleState& s, double length, double width, const BicycleParams& p) {
  return {center_pose(s, p), length, width};
}

Pose2 rear_axle_pose(const Pose2& center, const BicycleParams& p) {
  return {center.p - center.forward() * p.rear_axle_to_center, center.yaw};
}

double pure_pursuit_steer(const BicycleState& s, const Polyline& path, double lookahead, const BicycleParams& p) {
  if (!(lookahead > 0)) throw std::invalid_argument("pure_pursuit_steer: lookahead must be > 0");
  const double s0 = path.project(s.pose.p);
  const Vec2 rel = path.point_at(s0 + lookahead) - s.pose.p;
  const double dx = rel.dot(s.pose.forward()), dy = rel.dot(s.pose.left());
  const double ld2 = dx * dx + dy * dy;
  if (ld2 < 1e-12) return 0.0;  // at the end of the path: keep straight
  const double curvature = 2 * dy / ld2;
  return std::clamp(std::atan(p.wheelbase * curvature), -p.max_steer, p.max_steer);
}

}  // namespace efsim::sim
