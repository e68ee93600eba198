// Monte-Carlo evaluation of any BeliefPolicy on a Pomdp: per episode a
// start state drawn from the start belief (uniform when none), then for
// `horizon` steps a = policy.action(b), reward R(s,a) discounted by γ^t,
// s' ~ T(·|s,a), o ~ Z(·|s',a), b' = the exact belief update. Reports the
// mean discounted return and a 95 % normal interval (mean ± 1.96 sd/√N).
// Deterministic: one std::mt19937_64 seeded with `seed`.
#pragma once
#include <cstdint>

#include "planner/belief_policy.h"
#include "planner/pomdp.h"

namespace efsim::planner {

struct SimulationResult {
  int episodes = 0;
  double mean = 0;     // mean discounted return
  double stddev = 0;   // sample standard deviation of the returns
  double ci95 = 0;     // half-width of the 95 % interval of the mean
};

// Throws std::invalid_argument when episodes < 1, horizon < 1 or the policy
// does not fit the model.
SimulationResult simulate_policy(const Pomdp& pomdp, const BeliefPolicy& policy, int episodes, int horizon,
                                 std::uint64_t seed);

}  // namespace efsim::planner
