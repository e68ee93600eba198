// A finite POMDP with sparse per-action transition and observation matrices,
// dense rewards R(s,a) and a discount. Validated on construction.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace efsim::planner {

// Compressed sparse rows: row r's entries are [row_start[r], row_start[r+1]).
struct SparseRows {
  struct Entry {
    std::int32_t col;
    double p;
  };
  std::vector<std::int32_t> row_start;  // size rows+1
  std::vector<Entry> entries;

  std::size_t rows() const { return row_start.empty() ? 0 : row_start.size() - 1; }
  std::span<const Entry> row(std::size_t r) const {
    return {entries.data() + row_start[r], entries.data() + row_start[r + 1]};
  }
  double at(std::size_t r, std::size_t c) const;  // 0 when absent
  // Builds from dense rows, dropping exact zeros.
  static SparseRows from_dense(const std::vector<std::vector<double>>& rows);
};

struct Pomdp {
  std::vector<std::string> state_names, action_names, observation_names;
  double discount = 0.95;
  std::vector<SparseRows> T;  // T[a].row(s): s' -> T(s'|s,a)
  std::vector<SparseRows> Z;  // Z[a].row(s'): o -> Z(o|s',a)
  std::vector<double> R;      // R[s * num_actions + a]
  std::vector<double> start;  // initial belief; empty = uniform

  std::size_t num_states() const { return state_names.size(); }
  std::size_t num_actions() const { return action_names.size(); }
  std::size_t num_observations() const { return observation_names.size(); }
  double reward(std::size_t s, std::size_t a) const { return R[s * num_actions() + a]; }

  // Throws std::invalid_argument naming the offending part, e.g.
  // "T: action 2 (go), state 17 (at-inside-yes-normal-no): row sums to 0.9 (want 1)".
  // Checks sizes agree, probabilities in [0,1], rows sum to 1 within 1e-9, no NaN/inf.
  void validate() const;
};

}  // namespace efsim::planner
