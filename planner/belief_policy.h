// What MODIA, the episode runner, the experiment, the trace and the CLI hold:
// something that scores a belief per action (AI-Toolbox's PolicyInterface,
// BARK's BehaviorModel::Plan in spirit). QMDP, the point-based solver (both
// AlphaPolicy, planner/alpha_policy.h) and always-go (ConstantPolicy,
// planner/constant_policy.h) implement it; planner/solver_registry.h turns a
// solver name into one.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

namespace efsim::planner {

class BeliefPolicy {
 public:
  virtual ~BeliefPolicy() = default;

  virtual std::size_t num_actions() const = 0;
  // One value per action for `belief` (size |S|); throws std::invalid_argument
  // when the belief's size does not match the policy's states.
  virtual std::vector<double> values(std::span<const double> belief) const = 0;
  // argmax_a values(belief)[a], ties to the lowest index (the safest action
  // of the stop-uncontrolled model).
  virtual int action(std::span<const double> belief) const;
  // False for a policy that ignores beliefs (always-go): MODIA then keeps no
  // decision components at all, as the paper's baseline does.
  virtual bool needs_belief() const { return true; }
};

// The lowest index of a maximal value (-1 when `values` is empty).
int argmax_lowest(std::span<const double> values);

}  // namespace efsim::planner
