// The Krauss model (Krauss 1998), SUMO's default car-following model, as a
// DriverModel, in the Euler form of SUMO's MSCFModel_Krauss:
//   v_safe = v_l + (g - v_l τ) / ((v + v_l) / (2 b) + τ)     (g = gap - min_gap)
//   v_max  = min(v + a dt, v_safe, v_desired)
//   v_next = max(0, v_max - σ u dt · (v_max < a ? v_max : a)),  u ~ U[0,1)
// (dawdle2: a starting driver dawdles in proportion to its speed so that it
// does start). τ = headway_s, b = comfortable_braking_mps2, a = accel_mps2;
// the applied deceleration is limited to max_braking_mps2. The driver
// imperfection σ draws one uniform per step from the episode engine, so the
// bytes are the same for the same seed; σ = 0 draws nothing.
#include "agents/driver_model.h"

#include <algorithm>
#include <cmath>

namespace efsim::agents {
namespace {

class Krauss final : public DriverModel {
 public:
  Krauss(const BehaviorPreset& b, double sigma) : b_(b), sigma_(sigma) {}
  double acceleration(double v, double desired, const Leader& leader, double dt, Rng& rng) override {
    const double a = b_.accel_mps2, tau = b_.headway_s, decel = b_.comfortable_braking_mps2;
    double v_max = std::min(v + a * dt, std::max(desired, 0.0));
    if (leader.present) {
      const double g = std::max(0.0, leader.gap - b_.min_gap_m), vl = std::max(0.0, leader.speed);
      const double v_safe = vl + (g - vl * tau) / ((v + vl) / (2.0 * decel) + tau);
      v_max = std::min(v_max, std::max(0.0, v_safe));
    }
    double v_next = v_max;
    if (sigma_ > 0) v_next = std::max(0.0, v_max - sigma_ * uniform01(rng) * dt * (v_max < a ? v_max : a));
    return std::clamp((v_next - v) / dt, -b_.max_braking_mps2, a);
  }

 private:
  BehaviorPreset b_;
  double sigma_;
};

}  // namespace

DriverModelInfo krauss_model() {
  return {"krauss",
          "Krauss (SUMO's default); uses accel_mps2 (a), comfortable_braking_mps2 (b), headway_s (tau), "
          "min_gap_m, max_braking_mps2 (clamp)",
          {{"sigma", 0.5, 0.0, 1.0, "", "driver imperfection: random slow-down of up to sigma * a * dt per step (SUMO's sigma)"}},
          [](const BehaviorPreset& b) -> std::unique_ptr<DriverModel> {
            return std::make_unique<Krauss>(b, driver_param(b, krauss_model(), "sigma"));
          }};
}

}  // namespace efsim::agents
