// The ego car: a kinematic bicycle tracking its route with pure pursuit and
// executing the planner's actions (stop = full braking, go = target speed
// go_speed_kmh, edge = target creep_speed_kmh). Until the stop-sign rule
// releases it, it runs the stop-sign manoeuvre instead: drive to the stop
// line, come to a full stop with the front bumper at the line, and stand
// still for stop_hold_s (planner::stop_sign_released).
#pragma once
#include "agents/driver_model.h"
#include "agents/scenario.h"
#include "planner/stop_uncontrolled.h"
#include "sim/kinematic_bicycle.h"

namespace efsim::agents {

class Ego {
 public:
  // `route` must outlive the Ego; `stop_line_s` is the arc length of the
  // route's crossing of the stop line; the ego starts with its front bumper
  // start_before_line_m before it.
  Ego(const EgoSettings& settings, double stop_hold_s, const sim::Polyline& route, double stop_line_s);

  // One step of dt: executes `wanted` when released, else the stop-sign
  // manoeuvre. Returns the action actually applied: during the manoeuvre,
  // go while driving to the line and stop once stopped at it (documented in
  // worlds/README.md).
  planner::Action apply(planner::Action wanted, double dt);
  // The nearest rival ahead on the route going the same way (car
  // following, used after the release); call before apply().
  void set_leader(const Leader& leader) { leader_ = leader; }

  const sim::BicycleState& state() const { return state_; }
  const sim::BicycleParams& params() const { return params_; }
  sim::OrientedBox footprint() const;
  sim::Pose2 center() const;
  double speed() const { return state_.speed; }
  double accel() const { return accel_; }     // applied in the last step, m/s^2
  double center_s() const { return s_; }      // arc length of the body centre on the route
  double front_s() const { return s_ + 0.5 * settings_.length_m; }
  double stop_line_s() const { return line_s_; }
  bool released() const { return released_; }
  double stopped_at_line_s() const { return stopped_at_line_; }
  double release_time() const { return release_time_; }  // time of release (-1 if not yet)
  double time() const { return t_; }
  const sim::Polyline& route() const { return *route_; }
  const EgoSettings& settings() const { return settings_; }

 private:
  double speed_control(double target) const;
  EgoSettings settings_;
  double hold_s_;
  const sim::Polyline* route_;
  double line_s_;
  sim::BicycleParams params_;
  sim::BicycleState state_;
  double s_ = 0;
  double accel_ = 0;
  double stopped_at_line_ = 0;
  bool released_ = false;
  double release_time_ = -1;
  double t_ = 0;
  Leader leader_;
};

}  // namespace efsim::agents
