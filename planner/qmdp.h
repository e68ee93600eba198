// QMDP: value iteration on the POMDP's underlying MDP, then one alpha vector
// per action, alpha_a(s) = Q(s,a). Action of a belief = argmax_a b·alpha_a,
// ties to the lowest action index (the safest, for the stop-uncontrolled model).
#pragma once
#include <span>
#include <vector>

#include "planner/pomdp.h"

namespace efsim::planner {

struct QmdpPolicy {
  std::vector<std::vector<double>> alpha;  // alpha[a][s]
  int iterations = 0;
  double residual = 0;                     // max-norm Bellman residual at the end

  std::size_t num_actions() const { return alpha.size(); }
  std::vector<double> values(std::span<const double> belief) const;  // b·alpha_a per a
  int action(std::span<const double> belief) const;
};

QmdpPolicy solve_qmdp(const Pomdp& pomdp, double tolerance = 1e-4, int max_iterations = 100000);

}  // namespace efsim::planner
