// BeliefUpdater: the Bayes filter in pull form. T is transposed once so that
// each predicted entry Σ_s T(s'|s,a) b(s) is one contiguous dot product over
// the states that can reach s'. The dot products run on 1x2 blocks (two
// adjacent source states at once, one 16-byte load of b), which halves the
// indexed loads wherever predecessors are neighbours and costs one zero
// product where they are not. The result only depends on the model (block
// layout, fixed summation order), never on the CPU: plain SSE2-width double
// arithmetic, no FMA, no reassociation by the compiler.
#include "planner/belief.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

namespace efsim::planner {

namespace {

// Two doubles; GCC/Clang lower this to one SSE2 register op on x86-64 and
// to the equivalent on other targets. Lanes never mix until the row's end,
// so the arithmetic is the same as two scalar accumulators; that is also the
// portable path (other compilers, or -DEFSIM_PORTABLE_LANES, built and tested
// as test_planner_portable_lanes), which gives the same bits.
#if (defined(__GNUC__) || defined(__clang__)) && !defined(EFSIM_PORTABLE_LANES)
#define EFSIM_VECTOR_LANES 1
using v2d = double __attribute__((vector_size(16)));
#else
struct v2d {
  double lane[2];
  double operator[](int i) const { return lane[i]; }
  friend v2d operator+(v2d a, v2d b) { return {{a.lane[0] + b.lane[0], a.lane[1] + b.lane[1]}}; }
  friend v2d operator*(v2d a, v2d b) { return {{a.lane[0] * b.lane[0], a.lane[1] * b.lane[1]}}; }
  v2d& operator+=(v2d b) { return *this = *this + b; }
};
#endif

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

// Sum in a fixed order with four accumulators (short dependency chains).
double sum_fixed(const double* x, std::size_t n) {
  double a0 = 0, a1 = 0, a2 = 0, a3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    a0 += x[i];
    a1 += x[i + 1];
    a2 += x[i + 2];
    a3 += x[i + 3];
  }
  for (; i < n; ++i) a0 += x[i];
  return (a0 + a1) + (a2 + a3);
}

void scale(double* x, std::size_t n, double f) {
  for (std::size_t i = 0; i < n; ++i) x[i] *= f;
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

namespace {

// Loads of two doubles: a stored pair (16-byte aligned) and two neighbours of
// b (only 8-byte aligned; memcpy makes that explicit to every compiler).
#ifdef EFSIM_VECTOR_LANES
using v2d_a = double __attribute__((vector_size(16), may_alias));
inline v2d ld_a(const void* p) { return *static_cast<const v2d_a*>(p); }
#else
inline v2d ld_a(const void* p) {
  v2d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
#endif
inline v2d ld_u(const double* p) {
  v2d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Σ_j val[j]·(b[c_j], b[c_j+1]) over one stored row of n blocks (n = N when
// N > 0), lanes not yet added: even blocks and odd blocks go to two
// accumulators (short add chains for dense learned rows), then are added. A
// fixed order whatever N, so the unrolled and the generic kernels agree bit
// for bit.
template <int N, class PairT>
inline v2d row_lanes(std::size_t n, const std::int32_t* __restrict c, const PairT* __restrict v,
                     const double* __restrict b) {
  if (N == 0 && n == 0) return v2d{0, 0};
  v2d even = ld_a(v) * ld_u(b + c[0]);
  if (n == 1) return even;
  v2d odd = ld_a(v + 1) * ld_u(b + c[1]);
  std::size_t j = 2;
  for (; j + 2 <= n; j += 2) {
    even += ld_a(v + j) * ld_u(b + c[j]);
    odd += ld_a(v + j + 1) * ld_u(b + c[j + 1]);
  }
  if (j < n) even += ld_a(v + j) * ld_u(b + c[j]);
  return even + odd;
}

// One group of m stored rows with n blocks each:
// out[target[r]] = z[r] · (row r's lane 0 + lane 1). Rows go two at a time so
// the lane sums, the Z product and the normalizer are one vector op for both;
// `norm` collects pairs, `norm_tail` the odd row out.
template <int N, bool kWithZ, class PairT>
void pull_group(std::size_t n_runtime, const std::int32_t* __restrict col, const PairT* __restrict val,
                const std::int32_t* __restrict target, const double* __restrict z, std::size_t m,
                const double* __restrict b, double* __restrict out, v2d& norm, double& norm_tail) {
  const std::size_t n = N > 0 ? std::size_t{N} : n_runtime;
  std::size_t r = 0;
  for (; r + 2 <= m; r += 2) {
    const v2d x = row_lanes<N>(n, col + r * n, val + r * n, b);
    const v2d y = row_lanes<N>(n, col + (r + 1) * n, val + (r + 1) * n, b);
    v2d s = v2d{x[0], y[0]} + v2d{x[1], y[1]};
    if constexpr (kWithZ) s = ld_u(z + r) * s;
    norm += s;
    out[target[r]] = s[0];
    out[target[r + 1]] = s[1];
  }
  if (r < m) {
    const v2d x = row_lanes<N>(n, col + r * n, val + r * n, b);
    double s = x[0] + x[1];
    if constexpr (kWithZ) s = z[r] * s;
    norm_tail += s;
    out[target[r]] = s;
  }
}

// All groups of one action; z is in stored-row order (or null without Z).
// Returns Σ out in a fixed order (the normalizer).
template <bool kWithZ, class Rows>
double pull_all(const Rows& t, const double* b, const double* z, double* out) {
  const std::int32_t* col = t.col.data();
  const auto* val = t.val.data();
  const std::int32_t* target = t.target.data();
  v2d norm = {0, 0};
  double norm_tail = 0;
  for (const auto& g : t.groups) {
    const std::size_t m = static_cast<std::size_t>(g.rows);
    const std::size_t n = static_cast<std::size_t>(g.blocks_per_row);
    switch (n) {
#define EFSIM_PULL_CASE(K) \
  case K: pull_group<K, kWithZ>(n, col, val, target, z, m, b, out, norm, norm_tail); break;
      EFSIM_PULL_CASE(1)
      EFSIM_PULL_CASE(2)
      EFSIM_PULL_CASE(3)
      EFSIM_PULL_CASE(4)
      EFSIM_PULL_CASE(5)
      EFSIM_PULL_CASE(6)
      EFSIM_PULL_CASE(7)
      EFSIM_PULL_CASE(8)
#undef EFSIM_PULL_CASE
      default: pull_group<0, kWithZ>(n, col, val, target, z, m, b, out, norm, norm_tail); break;
    }
    col += m * n;
    val += m * n;
    target += m;
    if constexpr (kWithZ) z += m;
  }
  return (norm[0] + norm[1]) + norm_tail;
}

}  // namespace

BeliefUpdater::BeliefUpdater(const Pomdp& pomdp) : pomdp_(&pomdp) {
  const std::size_t S = pomdp.num_states(), A = pomdp.num_actions(), O = pomdp.num_observations();
  std::vector<SparseRows> z_by_obs;
  for (std::size_t a = 0; a < A; ++a) {
    const SparseRows by_next = transpose(pomdp.T[a], S);
    // Cut each row into blocks (c, c+1): a pair of neighbouring predecessors
    // when there is one, else the entry with a zero partner (on the left at
    // the last state). With |S| = 1 the partner is the padding slot update() adds.
    // Two passes over the rows (count, then emit in stored order) instead of
    // a vector per row: a Modia, so a BeliefUpdater, is built per episode.
    const auto cut = [&](std::size_t n, auto&& emit) {
      const auto row = by_next.row(n);
      std::int32_t count = 0;
      for (std::size_t i = 0; i < row.size(); ++count) {
        const std::int32_t c = row[i].col;
        if (i + 1 < row.size() && row[i + 1].col == c + 1) {
          emit(c, Pair{row[i].p, row[i + 1].p});
          i += 2;
        } else {
          if (static_cast<std::size_t>(c) + 1 < S || c == 0) emit(c, Pair{row[i].p, 0.0});
          else emit(c - 1, Pair{0.0, row[i].p});
          i += 1;
        }
      }
      return count;
    };
    std::vector<std::int32_t> blocks(S);  // blocks per row
    std::size_t total = 0;
    for (std::size_t n = 0; n < S; ++n) {
      blocks[n] = cut(n, [](std::int32_t, Pair) {});
      total += static_cast<std::size_t>(blocks[n]);
    }
    std::vector<std::int32_t> order(S);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t x, std::int32_t y) {
      return blocks[static_cast<std::size_t>(x)] < blocks[static_cast<std::size_t>(y)];
    });
    PullRows p;
    p.target.reserve(S);
    p.col.reserve(total);
    p.val.reserve(total);
    for (std::int32_t n : order) {
      const auto count = blocks[static_cast<std::size_t>(n)];
      if (p.groups.empty() || p.groups.back().blocks_per_row != count) p.groups.push_back({count, 0});
      ++p.groups.back().rows;
      p.target.push_back(n);
      cut(static_cast<std::size_t>(n), [&](std::int32_t c, Pair v) {
        p.col.push_back(c);
        p.val.push_back(v);
      });
    }
    pull_.push_back(std::move(p));
  }
  // A Modia (so a BeliefUpdater) is built per episode: tabulate Z straight
  // from its rows (s' -> o) instead of transposing it first; the entries land
  // in the same cells (a repeated (s', o) entry: the later one wins, as before).
  if (A * O * S <= kMaxDenseZ) {
    z_dense_.assign(A * O * S, 0.0);
    std::vector<std::size_t> stored(S);  // s' -> its stored row
    for (std::size_t a = 0; a < A; ++a) {
      for (std::size_t r = 0; r < S; ++r) stored[static_cast<std::size_t>(pull_[a].target[r])] = r;
      for (std::size_t n = 0; n < S; ++n)
        for (const SparseRows::Entry& e : pomdp.Z[a].row(n))
          z_dense_[(a * O + static_cast<std::size_t>(e.col)) * S + stored[n]] = e.p;
    }
  } else {
    for (std::size_t a = 0; a < A; ++a) z_by_obs.push_back(transpose(pomdp.Z[a], O));
    Z_by_obs_ = std::move(z_by_obs);
  }
}

std::vector<double> BeliefUpdater::uniform(std::size_t n) {
  return std::vector<double>(n, n ? 1.0 / static_cast<double>(n) : 0.0);
}

void BeliefUpdater::predict(std::span<const double> belief, int action, std::span<double> out) const {
  check_args(*pomdp_, belief, action, out);
  const PullRows& t = pull_[static_cast<std::size_t>(action)];
  const double padded[2] = {belief.empty() ? 0.0 : belief[0], 0.0};  // |S| = 1: block (0, 1)
  const double* b = belief.size() == 1 ? padded : belief.data();
  pull_all<false>(t, b, nullptr, out.data());
}

BeliefUpdateResult BeliefUpdater::update(std::span<const double> belief, int action, int observation,
                                         std::span<double> out) const {
  check_args(*pomdp_, belief, action, out);
  if (observation < 0 || static_cast<std::size_t>(observation) >= pomdp_->num_observations())
    throw std::invalid_argument("belief update: observation " + std::to_string(observation) +
                                " out of range");
  const std::size_t a = static_cast<std::size_t>(action), o = static_cast<std::size_t>(observation);
  const std::size_t S = out.size();
  const PullRows& t = pull_[a];
  const double padded[2] = {belief.empty() ? 0.0 : belief[0], 0.0};  // |S| = 1: block (0, 1)
  const double* b = S == 1 ? padded : belief.data();
  double* x = out.data();
  double norm;
  if (!z_dense_.empty()) {
    // Fused: predict, times Z(o|s',a), and the normalizer in one pass.
    const double* z = z_dense_.data() + (a * pomdp_->num_observations() + o) * S;
    norm = pull_all<true>(t, b, z, x);
  } else {
    // Large model: predict, then multiply by the sparse Z row (0 where absent).
    pull_all<false>(t, b, nullptr, x);
    std::size_t next = 0;
    for (const SparseRows::Entry& e : Z_by_obs_[a].row(o)) {
      const std::size_t s = static_cast<std::size_t>(e.col);
      for (; next < s; ++next) x[next] = 0.0;
      x[s] = e.p * x[s];
      next = s + 1;
    }
    for (; next < S; ++next) x[next] = 0.0;
    norm = sum_fixed(x, S);
  }
  BeliefUpdateResult result;
  if (norm > 0 && std::isfinite(norm)) {
    scale(x, S, 1.0 / norm);
    return result;
  }
  // The observation is impossible under this model: keep the prediction.
  result.fallback = true;
  const double sum = pull_all<false>(t, b, nullptr, x);
  if (sum > 0 && std::isfinite(sum)) {
    scale(x, S, 1.0 / sum);
  } else {
    const double u = 1.0 / static_cast<double>(S);
    for (std::size_t s = 0; s < S; ++s) x[s] = u;  // not even a prediction (b = 0): know nothing
  }
  return result;
}

}  // namespace efsim::planner
