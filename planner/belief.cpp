// BeliefUpdater: the Bayes filter in pull form. T and Z are transposed once
// so that each posterior entry b'(s') is one contiguous dot product over the
// states that can reach s', and only the s' with Z(o|s',a) > 0 are visited.
#include "planner/belief.h"

#include <cmath>
#include <stdexcept>

namespace efsim::planner {

namespace {

// Transpose of per-action rows: out.row(c) = {(r, m.row(r)[c])}, columns ascending.
SparseRows transpose(const SparseRows& m, std::size_t cols) {
  SparseRows t;
  t.row_start.assign(cols + 1, 0);
  for (const SparseRows::Entry& e : m.entries) ++t.row_start[static_cast<std::size_t>(e.col) + 1];
  for (std::size_t c = 0; c < cols; ++c) t.row_start[c + 1] += t.row_start[c];
  t.entries.resize(m.entries.size());
  std::vector<std::int32_t> fill(t.row_start.begin(), t.row_start.end() - 1);
  for (std::size_t r = 0; r < m.rows(); ++r)
    for (const SparseRows::Entry& e : m.row(r))
      t.entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(e.col)]++)] = {
          static_cast<std::int32_t>(r), e.p};
  return t;
}

inline double dot(std::span<const SparseRows::Entry> row, const double* b) {
  double acc0 = 0, acc1 = 0;
  const SparseRows::Entry* e = row.data();
  const std::size_t n = row.size();
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) {
    acc0 += e[i].p * b[e[i].col];
    acc1 += e[i + 1].p * b[e[i + 1].col];
  }
  if (i < n) acc0 += e[i].p * b[e[i].col];
  return acc0 + acc1;
}

void check_args(const Pomdp& m, std::span<const double> belief, int action,
                std::span<double> out) {
  if (belief.size() != m.num_states() || out.size() != m.num_states())
    throw std::invalid_argument("belief update: belief/out size differs from the number of states (" +
                                std::to_string(m.num_states()) + ")");
  if (action < 0 || static_cast<std::size_t>(action) >= m.num_actions())
    throw std::invalid_argument("belief update: action " + std::to_string(action) + " out of range");
  if (belief.data() == out.data()) throw std::invalid_argument("belief update: out aliases belief");
}

}  // namespace

BeliefUpdater::BeliefUpdater(const Pomdp& pomdp) : pomdp_(&pomdp) {
  for (std::size_t a = 0; a < pomdp.num_actions(); ++a) {
    T_by_next_.push_back(transpose(pomdp.T[a], pomdp.num_states()));
    Z_by_obs_.push_back(transpose(pomdp.Z[a], pomdp.num_observations()));
  }
}

std::vector<double> BeliefUpdater::uniform(std::size_t n) {
  return std::vector<double>(n, n ? 1.0 / static_cast<double>(n) : 0.0);
}

void BeliefUpdater::predict(std::span<const double> belief, int action, std::span<double> out) const {
  check_args(*pomdp_, belief, action, out);
  const SparseRows& tn = T_by_next_[static_cast<std::size_t>(action)];
  for (std::size_t s = 0; s < out.size(); ++s) out[s] = dot(tn.row(s), belief.data());
}

BeliefUpdateResult BeliefUpdater::update(std::span<const double> belief, int action, int observation,
                                         std::span<double> out) const {
  check_args(*pomdp_, belief, action, out);
  if (observation < 0 || static_cast<std::size_t>(observation) >= pomdp_->num_observations())
    throw std::invalid_argument("belief update: observation " + std::to_string(observation) +
                                " out of range");
  const std::size_t a = static_cast<std::size_t>(action);
  const SparseRows& tn = T_by_next_[a];
  const double* b = belief.data();
  double* o = out.data();
  for (std::size_t s = 0; s < out.size(); ++s) o[s] = 0.0;
  double norm = 0;
  for (const SparseRows::Entry& z : Z_by_obs_[a].row(static_cast<std::size_t>(observation))) {
    const double v = z.p * dot(tn.row(static_cast<std::size_t>(z.col)), b);
    o[z.col] = v;
    norm += v;
  }
  BeliefUpdateResult result;
  if (norm > 0 && std::isfinite(norm)) {
    const double inv = 1.0 / norm;
    for (std::size_t s = 0; s < out.size(); ++s) o[s] *= inv;
    return result;
  }
  // The observation is impossible under this model: keep the prediction.
  result.fallback = true;
  predict(belief, action, out);
  double sum = 0;
  for (double v : out) sum += v;
  if (sum > 0 && std::isfinite(sum)) {
    for (double& v : out) v /= sum;
  } else {
    const double u = 1.0 / static_cast<double>(out.size());
    for (double& v : out) v = u;  // not even a prediction (b = 0): know nothing
  }
  return result;
}

}  // namespace efsim::planner
