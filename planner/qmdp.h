// QMDP: value iteration on the POMDP's underlying MDP, then one alpha vector
// per action, alpha_a(s) = Q(s,a). Action of a belief = argmax_a b·alpha_a,
// ties to the lowest action index (the safest, for the stop-uncontrolled model).
#pragma once
#include <span>
#include <vector>

#include "planner/alpha_policy.h"
#include "planner/pomdp.h"

namespace efsim::planner {

// alpha[a][s] = Q(s,a), one vector per action (vector_action empty);
// values(b)[a] = b·alpha_a (planner/alpha_policy.h).
struct QmdpPolicy : AlphaPolicy {
  int iterations = 0;
  double residual = 0;  // max-norm Bellman residual at the end
};

QmdpPolicy solve_qmdp(const Pomdp& pomdp, double tolerance = 1e-4, int max_iterations = 100000);

}  // namespace efsim::planner
