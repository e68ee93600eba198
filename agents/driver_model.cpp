// IDM and the driver-model registry (see driver_model.h).
#include "agents/driver_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

// The registry: one line per model, each ending in a backslash so a new model
// is one added line; each factory `DriverModelInfo f()` lives in the model's
// own file (driver_<name>.cpp).
#define EFSIM_DRIVER_MODELS(X) \
  X(idm_model)                 \
  X(krauss_model)              \
  /* end of EFSIM_DRIVER_MODELS */

#define EFSIM_DECLARE(f) DriverModelInfo f();
EFSIM_DRIVER_MODELS(EFSIM_DECLARE)
#undef EFSIM_DECLARE

const std::vector<DriverModelInfo>& driver_models() {
#define EFSIM_ENTRY(f) f(),
  static const std::vector<DriverModelInfo> all{EFSIM_DRIVER_MODELS(EFSIM_ENTRY)};
#undef EFSIM_ENTRY
  return all;
}

const DriverModelInfo* find_driver_model(const std::string& name) {
  for (const auto& m : driver_models())
    if (name == m.name) return &m;
  return nullptr;
}

std::string driver_model_names() {
  std::string out;
  for (const auto& m : driver_models()) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

std::unique_ptr<DriverModel> make_driver_model(const BehaviorPreset& preset) {
  const DriverModelInfo* m = find_driver_model(preset.model);
  if (!m) throw std::invalid_argument("no driver model '" + preset.model + "' (known: " + driver_model_names() + ")");
  return m->make(preset);
}

double driver_param(const BehaviorPreset& preset, const DriverModelInfo& model, const std::string& name) {
  if (const auto it = preset.params.find(name); it != preset.params.end()) return it->second;
  for (const auto& p : model.params)
    if (name == p.name) return p.def;
  throw std::invalid_argument(std::string("driver model '") + model.name + "' has no parameter '" + name + "'");
}

}  // namespace efsim::agents
