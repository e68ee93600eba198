// The ego car (see ego.h).
#include "agents/ego.h"

#include <algorithm>
#include <cmath>

#include "planner/modia.h"

namespace efsim::agents {

Ego::Ego(const EgoSettings& settings, double stop_hold_s, const sim::Polyline& route, double stop_line_s)
    : settings_(settings), hold_s_(stop_hold_s), route_(&route), line_s_(stop_line_s) {
  params_.wheelbase = settings.wheelbase_m;
  params_.max_steer = settings.max_steer_rad;
  params_.max_steer_rate = settings.max_steer_rate;
  params_.max_accel = settings.max_accel_mps2;
  params_.max_brake = settings.max_braking_mps2;
  params_.rear_axle_to_center = 0.5 * settings.wheelbase_m;
  params_.validate();
  s_ = std::max(0.0, line_s_ - settings.start_before_line_m - 0.5 * settings.length_m);
  state_.pose = sim::rear_axle_pose(route.pose_at(s_), params_);
  state_.speed = settings.start_speed_kmh / 3.6;
}

sim::OrientedBox Ego::footprint() const {
  return sim::footprint(state_, settings_.length_m, settings_.width_m, params_);
}
sim::Pose2 Ego::center() const { return sim::center_pose(state_, params_); }

double Ego::speed_control(double target) const {
  return std::clamp(settings_.speed_gain * (target - state_.speed), -settings_.max_braking_mps2,
                    settings_.max_accel_mps2);
}

planner::Action Ego::apply(planner::Action wanted, double dt) {
  planner::Action applied = wanted;
  double a = 0;
  if (!released_) {
    const double d = line_s_ - front_s();
    const bool stopped_at_line = state_.speed < settings_.stopped_speed_mps && d < settings_.stop_line_window_m;
    if (stopped_at_line || d <= 0.05) {
      a = -settings_.max_braking_mps2;
      applied = stopped_at_line ? planner::Action::stop : planner::Action::go;
    } else {
      const double v = state_.speed;
      const double need = v * v / (2.0 * d);
      a = need >= settings_.approach_braking_mps2 ? -std::min(need, settings_.max_braking_mps2)
                                                  : speed_control(settings_.go_speed_kmh / 3.6);
      applied = planner::Action::go;
    }
  } else {
    switch (wanted) {
      case planner::Action::stop: a = -settings_.max_braking_mps2; break;
      case planner::Action::edge: a = speed_control(settings_.creep_speed_kmh / 3.6); break;
      case planner::Action::go: a = speed_control(settings_.go_speed_kmh / 3.6); break;
    }
    if (wanted != planner::Action::stop && leader_.present) {
      BehaviorPreset follow;
      follow.headway_s = settings_.follow_headway_s;
      follow.min_gap_m = settings_.follow_min_gap_m;
      follow.accel_mps2 = settings_.max_accel_mps2;
      follow.comfortable_braking_mps2 = settings_.follow_braking_mps2;
      follow.max_braking_mps2 = settings_.max_braking_mps2;
      const double target = (wanted == planner::Action::go ? settings_.go_speed_kmh : settings_.creep_speed_kmh) / 3.6;
      a = std::min(a, idm_acceleration(follow, state_.speed, target, leader_));
    }
  }
  const double lookahead = settings_.lookahead_base_m + settings_.lookahead_gain_s * state_.speed;
  const double steer = sim::pure_pursuit_steer(state_, *route_, lookahead, params_);
  const double v0 = state_.speed;
  state_ = sim::step(state_, a, steer, dt, params_);
  accel_ = (state_.speed - v0) / dt;
  t_ += dt;
  // Progress: project near the previous progress (the route never doubles back).
  s_ = route_->project(center().p);
  // Stop-sign bookkeeping.
  const double d = line_s_ - front_s();
  if (!released_) {
    if (state_.speed < settings_.stopped_speed_mps && d < settings_.stop_line_window_m && d > -0.5)
      stopped_at_line_ += dt;
    else
      stopped_at_line_ = 0;
    if (planner::stop_sign_released(stopped_at_line_ + 1e-9, hold_s_)) {
      released_ = true;
      release_time_ = t_;
    }
  }
  return applied;
}

}  // namespace efsim::agents
