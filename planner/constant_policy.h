// A policy that always wants the same action and looks at no belief; the
// always-go baseline is ConstantPolicy(3, go). With it MODIA keeps no
// decision components, so the stop-sign rule alone holds the ego back.
#pragma once
#include "planner/belief_policy.h"

namespace efsim::planner {

class ConstantPolicy final : public BeliefPolicy {
 public:
  // Throws std::invalid_argument unless 0 <= action < num_actions.
  ConstantPolicy(std::size_t num_actions, int action);
  std::size_t num_actions() const override { return num_actions_; }
  // 1 for the constant action, 0 for the others, whatever the belief.
  std::vector<double> values(std::span<const double> belief) const override;
  int action(std::span<const double>) const override { return action_; }
  bool needs_belief() const override { return false; }

 private:
  std::size_t num_actions_;
  int action_;
};

// ConstantPolicy(kNumActions, go): the paper's always-go baseline.
ConstantPolicy always_go_policy();

}  // namespace efsim::planner
