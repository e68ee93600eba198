// Discrete Bayes filter: b'(s') ∝ Z(o|s',a) Σ_s T(s'|s,a) b(s), on sparse T.
#pragma once
#include <cstdint>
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

  // Above this many doubles (|A|·|O|·|S|) Z is not tabulated densely and the
  // update multiplies by the sparse Z row in a second pass instead.
  static constexpr std::size_t kMaxDenseZ = std::size_t{1} << 21;  // 16 MiB

 private:
  // Two adjacent T entries of one pull row: T(s'|c,a) and T(s'|c+1,a).
  struct alignas(16) Pair {
    double lo, hi;
  };
  // One action's T in pull form as 1x2 blocks: row s' = Σ_k val[k]·(b[col[k]], b[col[k]+1]).
  // Rows are stored back to back sorted by block count, in groups of equal
  // count, so each group runs a fixed-trip (unrolled) kernel; target[r] is
  // the s' of stored row r.
  struct PullRows {
    struct Group {
      std::int32_t blocks_per_row, rows;
    };
    std::vector<Group> groups;
    std::vector<std::int32_t> target;
    std::vector<std::int32_t> col;
    std::vector<Pair> val;
  };

  const Pomdp* pomdp_;
  std::vector<PullRows> pull_;        // per action
  std::vector<double> z_dense_;       // [(a·|O| + o)·|S| + r] = Z(o|target[r],a) (stored-row order); empty when too large
  std::vector<SparseRows> Z_by_obs_;  // per action, row o: (s', Z(o|s',a)); used when z_dense_ is empty
};

}  // namespace efsim::planner
