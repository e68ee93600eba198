// Discrete Bayes filter: b'(s') ∝ Z(o|s',a) Σ_s T(s'|s,a) b(s), on sparse T.
#pragma once
#include <span>
#include <vector>

#include "planner/pomdp.h"

namespace efsim::planner {

struct BeliefUpdateResult {
  bool fallback = false;  // the normalizer was zero: b' is the prediction Σ_s T b
};

class BeliefUpdater {
 public:
  explicit BeliefUpdater(const Pomdp& pomdp);  // keeps a reference; precomputes T transposes
  // Writes the posterior into `out` (size |S|; may not alias `belief`).
  BeliefUpdateResult update(std::span<const double> belief, int action, int observation,
                            std::span<double> out) const;
  // Prediction only (no observation): out = Σ_s T(·|s,a) b(s).
  void predict(std::span<const double> belief, int action, std::span<double> out) const;
  static std::vector<double> uniform(std::size_t n);

 private:
  const Pomdp* pomdp_;
  std::vector<SparseRows> T_by_next_;  // per action, row s': (s, T(s'|s,a))
  std::vector<SparseRows> Z_by_obs_;   // per action, row o: (s', Z(o|s',a))
};

}  // namespace efsim::planner
