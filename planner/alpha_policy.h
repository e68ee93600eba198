// A policy as a set of α-vectors, each labelled with an action (pomdp-solve's
// .alpha): the value of action a at belief b is max over a's vectors of b·α,
// and V(b) = max over all vectors. QMDP has one vector per action; a
// point-based solver has many. An action without a vector scores -inf.
#pragma once
#include <span>
#include <vector>

#include "planner/belief_policy.h"

namespace efsim::planner {

struct AlphaPolicy : BeliefPolicy {
  std::vector<std::vector<double>> alpha;  // alpha[k][s]
  // The action of alpha[k]. Empty: alpha[k] belongs to action k, one vector
  // per action (QMDP's layout; num_actions() = alpha.size()).
  std::vector<int> vector_action;
  std::size_t action_count = 0;  // |A| when vector_action is set

  std::size_t num_actions() const override { return vector_action.empty() ? alpha.size() : action_count; }
  std::size_t num_vectors() const { return alpha.size(); }
  std::size_t num_states() const { return alpha.empty() ? 0 : alpha[0].size(); }
  int action_of(std::size_t k) const { return vector_action.empty() ? static_cast<int>(k) : vector_action[k]; }
  std::vector<double> values(std::span<const double> belief) const override;
  int action(std::span<const double> belief) const override;
  double value(std::span<const double> belief) const;  // max over all vectors (-inf when none)
  // Throws std::invalid_argument unless every vector has `states` entries and
  // every label is in [0, actions).
  void check(std::size_t states, std::size_t actions) const;
};

}  // namespace efsim::planner
