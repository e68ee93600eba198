// The rival driver model: the Intelligent Driver Model (Treiber et al.)
// along the rival's path, with the behavior preset's parameters.
#pragma once
#include "agents/scenario.h"

namespace efsim::agents {

// What is ahead of a rival in its path: bumper-to-bumper gap and its speed
// along the rival's path. `present = false`: free road.
struct Leader {
  bool present = false;
  double gap = 0;    // m, >= 0
  double speed = 0;  // m/s, component along the follower's heading
};

// IDM acceleration, clamped to [-max_braking, accel]:
//   a (1 - (v/v0)^δ - (s*/s)^2),  s* = s0 + v T + v Δv / (2 sqrt(a b)).
// With a gap <= 0 the driver brakes with max_braking.
double idm_acceleration(const BehaviorPreset& b, double speed, double desired_speed, const Leader& leader);

}  // namespace efsim::agents
