// The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000) as a
// DriverModel: idm_acceleration with the preset's common fields (a =
// accel_mps2, b = comfortable_braking_mps2, T = headway_s, s0 = min_gap_m,
// δ = accel_exponent). Deterministic: never draws from the engine.
#include "agents/driver_model.h"

namespace efsim::agents {
namespace {

class Idm final : public DriverModel {
 public:
  explicit Idm(const BehaviorPreset& b) : b_(b) {}
  double acceleration(double speed, double desired, const Leader& leader, double, Rng&) override {
    return idm_acceleration(b_, speed, desired, leader);
  }

 private:
  BehaviorPreset b_;
};

}  // namespace

DriverModelInfo idm_model() {
  return {"idm",
          "Intelligent Driver Model; uses accel_mps2 (a), comfortable_braking_mps2 (b), headway_s (T), "
          "min_gap_m (s0), accel_exponent (delta), max_braking_mps2 (clamp)",
          {},
          [](const BehaviorPreset& b) -> std::unique_ptr<DriverModel> { return std::make_unique<Idm>(b); }};
}

}  // namespace efsim::agents
