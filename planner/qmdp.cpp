// QMDP solver. Value iteration on the underlying MDP, done as Gauss-Seidel
// sweeps (alternating direction) with each state's self-loop solved exactly:
// given the other states' values, V(s) = max_a c_a / (1 - γ T(s|s,a)) with
// c_a = R(s,a) + γ Σ_{s'≠s} T(s'|s,a) V(s') is the exact fixed point of that
// state's backup. This reaches the same fixed point as plain (Jacobi) value
// iteration in far fewer sweeps. The stopping rule is the plain one: a full
// Jacobi backup Q = R + γ T V is taken once the sweeps have settled, and we
// stop only when its max-norm Bellman residual max_s |max_a Q(s,a) - V(s)| is
// below the tolerance; alpha_a = that Q.
#include "planner/qmdp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>

namespace efsim::planner {

namespace {

// The MDP in one flat layout, (s,a) rows contiguous, self-loops split out.
struct FlatMdp {
  std::size_t S = 0, A = 0;
  std::vector<std::int32_t> start;  // (s*A+a) -> first off-diagonal entry
  std::vector<std::int32_t> col;
  std::vector<double> p;
  std::vector<double> diag;          // T(s|s,a)
  std::vector<double> reward;        // R(s,a)
};

FlatMdp flatten(const Pomdp& m) {
  FlatMdp f;
  f.S = m.num_states();
  f.A = m.num_actions();
  f.start.reserve(f.S * f.A + 1);
  f.diag.assign(f.S * f.A, 0.0);
  f.reward = m.R;
  for (std::size_t s = 0; s < f.S; ++s)
    for (std::size_t a = 0; a < f.A; ++a) {
      f.start.push_back(static_cast<std::int32_t>(f.col.size()));
      for (const SparseRows::Entry& e : m.T[a].row(s)) {
        if (static_cast<std::size_t>(e.col) == s) {
          f.diag[s * f.A + a] += e.p;
        } else {
          f.col.push_back(e.col);
          f.p.push_back(e.p);
        }
      }
    }
  f.start.push_back(static_cast<std::int32_t>(f.col.size()));
  return f;
}

inline double off_diagonal(const FlatMdp& f, std::size_t row, const double* V) {
  const std::int32_t b = f.start[row], e = f.start[row + 1];
  const std::int32_t* col = f.col.data();
  const double* p = f.p.data();
  double acc0 = 0, acc1 = 0;
  std::int32_t i = b;
  for (; i + 1 < e; i += 2) {
    acc0 += p[i] * V[col[i]];
    acc1 += p[i + 1] * V[col[i + 1]];
  }
  if (i < e) acc0 += p[i] * V[col[i]];
  return acc0 + acc1;
}

// One Gauss-Seidel backup of state s; returns the new value.
inline double gs_backup(const FlatMdp& f, std::size_t s, double gamma, const double* V) {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < f.A; ++a) {
    const std::size_t row = s * f.A + a;
    const double c = f.reward[row] + gamma * off_diagonal(f, row, V);
    const double denom = 1.0 - gamma * f.diag[row];
    // γ = 1 with an absorbing self-loop has no finite fixed point: plain backup.
    const double q = denom > 1e-12 ? c / denom : c + gamma * f.diag[row] * V[s];
    best = std::max(best, q);
  }
  return best;
}

}  // namespace

QmdpPolicy solve_qmdp(const Pomdp& pomdp, double tolerance, int max_iterations) {
  if (!(tolerance > 0)) throw std::invalid_argument("QMDP tolerance must be > 0");
  if (max_iterations < 1) throw std::invalid_argument("QMDP max_iterations must be >= 1");
  if (pomdp.T.size() != pomdp.num_actions() || pomdp.R.size() != pomdp.num_states() * pomdp.num_actions())
    throw std::invalid_argument("QMDP: POMDP sizes disagree (call validate())");
  const FlatMdp f = flatten(pomdp);
  const double gamma = pomdp.discount;
  std::vector<double> V(f.S, 0.0);
  std::vector<double> Q(f.S * f.A, 0.0);
  QmdpPolicy out;
  out.residual = std::numeric_limits<double>::infinity();
  bool forward = true;
  for (int it = 1; it <= max_iterations; ++it) {
    double change = 0;
    for (std::size_t k = 0; k < f.S; ++k) {
      const std::size_t s = forward ? k : f.S - 1 - k;
      const double v = gs_backup(f, s, gamma, V.data());
      change = std::max(change, std::abs(v - V[s]));
      V[s] = v;
    }
    forward = !forward;
    out.iterations = it;
    if (change >= tolerance && it < max_iterations) continue;
    // Settled: the plain Bellman backup decides whether we are done.
    double residual = 0;
    for (std::size_t s = 0; s < f.S; ++s) {
      double best = -std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < f.A; ++a) {
        const std::size_t row = s * f.A + a;
        const double q = f.reward[row] + gamma * (off_diagonal(f, row, V.data()) + f.diag[row] * V[s]);
        Q[row] = q;
        best = std::max(best, q);
      }
      residual = std::max(residual, std::abs(best - V[s]));
    }
    out.residual = residual;
    if (residual < tolerance) break;
  }
  out.alpha.assign(f.A, std::vector<double>(f.S));
  for (std::size_t s = 0; s < f.S; ++s)
    for (std::size_t a = 0; a < f.A; ++a) out.alpha[a][s] = Q[s * f.A + a];
  return out;
}

}  // namespace efsim::planner

// The registry's "qmdp" (planner/solver_registry.h).
#include "planner/solver_registry.h"

namespace efsim::planner {

SolvedPolicy solve_qmdp_entry(const Pomdp& pomdp, const SolverOptions& o) {
  QmdpPolicy p = solve_qmdp(pomdp, o.qmdp_tolerance, o.qmdp_max_iterations);
  char buf[96];
  std::snprintf(buf, sizeof buf, "QMDP: %d iterations, residual %.3g", p.iterations, p.residual);
  SolvedPolicy out;
  out.converged = p.residual < o.qmdp_tolerance;
  out.summary = buf;
  out.policy = std::move(static_cast<AlphaPolicy&>(p));
  return out;
}

}  // namespace efsim::planner
