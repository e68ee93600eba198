// Rival driver models behind one interface, chosen per behavior preset by
// name (<behavior model="idm|krauss">) from a registry, one instance per
// rival (after SUMO's MSCFModel and its MSCFModel_IDM / MSCFModel_Krauss,
// and BARK's behavior models). A model turns "my speed, my desired speed,
// what is ahead" into the acceleration for the next step; a stochastic
// model draws from the episode's engine passed in (no hidden randomness:
// same seed, same bytes). Adding a model: one new file defining its
// DriverModelInfo factory (see driver_idm.cpp) plus one line in
// driver_model.cpp's registry.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "agents/random.h"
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
// With a gap <= 0 the driver brakes with max_braking. (Also the ego's car
// following, agents/ego.cpp.)
double idm_acceleration(const BehaviorPreset& b, double speed, double desired_speed, const Leader& leader);

// One rival's driver. Called once per simulation step.
class DriverModel {
 public:
  virtual ~DriverModel() = default;
  // Acceleration (m/s²) over the next step of length dt, within
  // [-max_braking_mps2, accel_mps2] of the preset. `rng` is the episode's
  // engine; a deterministic model never touches it.
  virtual double acceleration(double speed, double desired_speed, const Leader& leader, double dt, Rng& rng) = 0;
};

// A model-specific parameter of <behavior> (the common ones are the fields
// of BehaviorPreset); read by worlds/world_file.cpp into
// BehaviorPreset::params[name], documented in worlds/README.md.
struct DriverParam {
  const char* name;
  double def, lo, hi;  // default and closed range
  const char* unit;
  const char* doc;
};

struct DriverModelInfo {
  const char* name;  // the value of <behavior model=...>
  const char* doc;   // one line: what it is, which common fields it uses
  std::vector<DriverParam> params;
  std::unique_ptr<DriverModel> (*make)(const BehaviorPreset& preset);
};

// Every registered model, in registry order (idm first: the default).
const std::vector<DriverModelInfo>& driver_models();
// nullptr when there is no model of that name.
const DriverModelInfo* find_driver_model(const std::string& name);
// "idm, krauss" (for error messages and help).
std::string driver_model_names();
// A new instance of the preset's model; throws std::invalid_argument for an
// unknown model name.
std::unique_ptr<DriverModel> make_driver_model(const BehaviorPreset& preset);
// The preset's value of model parameter `name` (its default when unset).
double driver_param(const BehaviorPreset& preset, const DriverModelInfo& model, const std::string& name);

}  // namespace efsim::agents
