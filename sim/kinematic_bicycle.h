// The kinematic bicycle model of a car (no slip, no reversing) and a
// pure-pursuit steering helper for following a Polyline.
//
// Reference point: BicycleState::pose is the centre of the REAR AXLE, yaw the
// heading of the car. With this choice a constant steer δ drives a circle of
// radius L / tan(δ) and the geometry only depends on distance travelled, so
// step() integrates constant inputs exactly. Use footprint() / center_pose()
// to get the body box (centred on the car) for the collision world.
#pragma once
#include "sim/geometry.h"

namespace efsim::sim {

struct BicycleParams {
  double wheelbase = 2.7;             // m, rear axle to front axle
  double max_steer = 0.6;             // rad, |front wheel angle| limit
  double max_steer_rate = 1.0;        // rad/s, how fast the wheel angle can change
  double max_accel = 3.0;             // m/s^2, largest forward acceleration
  double max_brake = 8.0;             // m/s^2, full braking deceleration (positive)
  double max_speed = 30.0;            // m/s, speed cap (108 km/h, above the aggressive preset)
  double rear_axle_to_center = 1.35;  // m, rear axle to the body centre, forward
  void validate() const;              // throws std::invalid_argument naming the bad field
};

struct BicycleState {
  Pose2 pose;          // rear axle centre + heading
  double speed = 0;    // m/s, never negative
  double steer = 0;    // rad, front wheel angle, + = left
};

// One step of length dt: the steer moves towards steer_cmd by at most
// max_steer_rate*dt (then clamped to ±max_steer) and is held for the step;
// the acceleration is accel_cmd clamped to [-max_brake, max_accel]; speed
// stays within [0, max_speed] (a car braking to a stop stays stopped, the
// exact stop time inside the step is honoured). Exact for the held inputs.
BicycleState step(const BicycleState& s, double accel_cmd, double steer_cmd, double dt,
                  const BicycleParams& p);

// Distance travelled by step() over dt (helper for odometry / discomfort).
double step_distance(double speed, double accel, double dt, const BicycleParams& p);

// The body centre pose and the box of a car of the given size.
Pose2 center_pose(const BicycleState& s, const BicycleParams& p);
OrientedBox footprint(const BicycleState& s, double length, double width, const BicycleParams& p);
// Inverse of center_pose(): rear axle pose of a car whose centre is at `center`.
Pose2 rear_axle_pose(const Pose2& center, const BicycleParams& p);

// Pure pursuit: the steer that puts the rear axle on the circle through the
// path point `lookahead` metres (arc length) beyond the car's projection on
// the path. Clamped to ±max_steer. lookahead > 0.
double pure_pursuit_steer(const BicycleState& s, const Polyline& path, double lookahead,
                          const BicycleParams& p);

}  // namespace efsim::sim
