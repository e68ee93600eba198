// IDM (see driver_model.h).
#include "agents/driver_model.h"

#include <algorithm>
#include <cmath>

namespace efsim::agents {

double idm_acceleration(const BehaviorPreset& b, double v, double v0, const Leader& leader) {
  const double a = b.accel_mps2;
  double acc = a * (1.0 - std::pow(std::max(v, 0.0) / std::max(v0, 0.1), b.accel_exponent));
  if (leader.present) {
    if (leader.gap <= 1e-3) return -b.max_braking_mps2;
    const double dv = v - leader.speed;
    const double s_star =
        b.min_gap_m + std::max(0.0, v * b.headway_s + v * dv / (2.0 * std::sqrt(a * b.comfortable_braking_mps2)));
    acc -= a * (s_star / leader.gap) * (s_star / leader.gap);
  }
  return std::clamp(acc, -b.max_braking_mps2, a);
}

}  // namespace efsim::agents
