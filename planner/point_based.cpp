// Perseus (see point_based.h). The backup of belief b against the vector
// set V, per action a:
//   pred(s')   = Σ_s T(s'|s,a) b(s)
//   i*(o)      = argmax_i Σ_s' pred(s') Z(o|s',a) α_i(s')
//   g(s')      = Σ_o Z(o|s',a) α_{i*(o)}(s')
//   α_a(s)     = R(s,a) + γ Σ_s' T(s'|s,a) g(s')
// and the new vector is the α_a with the largest b·α_a. V is kept
// transposed during a stage ([s'][i]) so the argmax over i is one
// contiguous loop per (s', o) entry.
#include "planner/point_based.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "planner/belief.h"
#include "planner/qmdp.h"
#include "planner/sampling.h"

namespace efsim::planner {

namespace {

double dot(const std::vector<double>& b, const std::vector<double>& a) {
  double sum = 0;
  for (std::size_t s = 0; s < b.size(); ++s) sum += b[s] * a[s];
  return sum;
}
double l1(const std::vector<double>& x, const std::vector<double>& y) {
  double d = 0;
  for (std::size_t s = 0; s < x.size(); ++s) d += std::abs(x[s] - y[s]);
  return d;
}

void check_options(const PointBasedOptions& o, const Pomdp& m) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("point-based solver: " + what); };
  for (const auto& p : kPointBasedParams) {
    const double v = p.get(o);
    if (p.in_range(v)) continue;
    // "belief_points must be in [1, 1000000]", "tolerance must be > 0".
    const bool interval = p.whole || (std::isfinite(p.lo) && std::isfinite(p.hi));
    const std::string range = p.whole ? "[" + param_number(p.lo) + ", " + param_number(p.hi) + "]" : param_range(p);
    bad(std::string(p.name) + " must be " + (interval ? "in " : "") + range);
  }
  if (!(m.discount < 1)) bad("needs a discount < 1 (the model's is " + std::to_string(m.discount) + ")");
  if (m.num_states() == 0 || m.num_actions() == 0 || m.num_observations() == 0) bad("empty model");
}

std::vector<double> start_belief(const Pomdp& m) {
  return m.start.empty() ? BeliefUpdater::uniform(m.num_states()) : m.start;
}

std::vector<std::vector<double>> collect_beliefs(const Pomdp& m, const PointBasedOptions& o,
                                                 std::span<const std::vector<double>> recorded,
                                                 std::mt19937_64& rng) {
  const BeliefUpdater updater(m);
  const std::vector<double> b0 = start_belief(m);
  // The guide policy; not solved when every step is random (collect_epsilon 1,
  // which then draws exactly the numbers the random-only collection drew).
  const bool guided = o.collect_epsilon < 1;
  const QmdpPolicy guide = guided ? solve_qmdp(m) : QmdpPolicy{};
  std::vector<std::vector<double>> set{b0};
  const auto fresh_in = [&](const std::vector<double>& b) {
    for (const auto& x : set)
      if (l1(x, b) <= o.min_distance) return false;
    return true;
  };
  // Recorded beliefs first, stratified by the QMDP action at each: an equal
  // share of recorded_points per action, evenly spaced within its stratum
  // (index k·n/share), so the rare decisions are represented — in MODIA's
  // own episodes 98 % of DC beliefs are go-beliefs, and the stop-line
  // beliefs where edge could pay are 0.1 % (README "In the world").
  if (!recorded.empty() && o.recorded_points > 0) {
    const QmdpPolicy q = solve_qmdp(m);
    std::vector<std::vector<std::size_t>> strata(m.num_actions());
    for (std::size_t k = 0; k < recorded.size(); ++k)
      strata[static_cast<std::size_t>(q.action(recorded[k]))].push_back(k);
    const std::size_t share = static_cast<std::size_t>(o.recorded_points) / m.num_actions() +
                              (static_cast<std::size_t>(o.recorded_points) % m.num_actions() ? 1 : 0);
    std::size_t taken = 0;
    for (const auto& stratum : strata) {
      const std::size_t n = std::min(share, stratum.size());
      for (std::size_t k = 0; k < n; ++k) {
        if (taken == static_cast<std::size_t>(o.recorded_points) ||
            set.size() == static_cast<std::size_t>(o.belief_points))
          break;
        const std::vector<double>& b = recorded[stratum[k * stratum.size() / n]];
        ++taken;
        if (fresh_in(b)) set.push_back(b);
      }
    }
  }
  std::vector<double> b = b0, next(m.num_states());
  std::size_t s = sample_dense(b0, rng);
  // Enough tries for models that reach few distinct beliefs (Tiger) to end.
  const long long max_steps = 50LL * o.belief_points * o.collect_horizon;
  int t = 0;
  for (long long step = 0; step < max_steps && set.size() < static_cast<std::size_t>(o.belief_points); ++step) {
    if (t == o.collect_horizon) {
      b = b0;
      s = sample_dense(b0, rng);
      t = 0;
    }
    const std::size_t a = !guided || uniform01(rng) < o.collect_epsilon
                              ? uniform_index(rng, m.num_actions())
                              : static_cast<std::size_t>(guide.action(b));
    const std::size_t s2 = sample_entry(m.T[a].row(s), rng);
    const std::size_t obs = sample_entry(m.Z[a].row(s2), rng);
    updater.update(b, static_cast<int>(a), static_cast<int>(obs), next);
    b.swap(next);
    s = s2;
    ++t;
    if (fresh_in(b)) set.push_back(b);
  }
  return set;
}

// The blind policy of each action: α_a = R(·,a) + γ T_a α_a.
std::vector<std::vector<double>> blind_vectors(const Pomdp& m, double tolerance) {
  const std::size_t S = m.num_states(), A = m.num_actions();
  std::vector<std::vector<double>> out(A);
  for (std::size_t a = 0; a < A; ++a) {
    std::vector<double> v(S, 0.0), nv(S);
    for (int it = 0; it < 100000; ++it) {
      double change = 0;
      for (std::size_t s = 0; s < S; ++s) {
        double acc = 0;
        for (const auto& e : m.T[a].row(s)) acc += e.p * v[static_cast<std::size_t>(e.col)];
        nv[s] = m.reward(s, a) + m.discount * acc;
        change = std::max(change, std::abs(nv[s] - v[s]));
      }
      v.swap(nv);
      if (change * m.discount < tolerance * (1 - m.discount)) break;  // within tolerance of the fixed point
    }
    out[a] = std::move(v);
  }
  return out;
}

class Backup {
 public:
  explicit Backup(const Pomdp& m) : m_(m), S_(m.num_states()), O_(m.num_observations()) {}

  // Installs the vector set of this stage.
  void set_vectors(const std::vector<std::vector<double>>& V) {
    n_ = V.size();
    at_.assign(S_ * n_, 0.0);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t s = 0; s < S_; ++s) at_[s * n_ + i] = V[i][s];
    V_ = &V;
  }

  // The best backed-up vector at b and its action.
  //
  // The cost is acc[o][i] = Σ_s' pred(s') Z(o|s',a) α_i(s'), a product of an
  // |O|×k weight matrix (k = states the prediction reaches) with the k×n
  // transposed vectors. It runs over a compact weight table (only reached
  // states, only observations they can emit) and four observations at a
  // time, so each vector row is read once per four observations instead of
  // the whole |O|×n accumulator being swept once per state. Each acc[o][i]
  // still adds the same products in the same order (s' ascending; the added
  // zeros change no bit), so the result is the plain loop's, bit for bit.
  std::pair<std::vector<double>, int> operator()(const std::vector<double>& b) {
    const std::vector<std::vector<double>>& V = *V_;
    std::vector<double> best_alpha;
    int best_a = -1;
    double best_v = -std::numeric_limits<double>::infinity();
    pred_.resize(S_);
    acc_.resize(4 * n_);
    choice_.resize(O_);
    g_.resize(S_);
    reached_.clear();
    for (std::size_t a = 0; a < m_.num_actions(); ++a) {
      std::fill(pred_.begin(), pred_.end(), 0.0);
      for (std::size_t s = 0; s < S_; ++s) {
        if (b[s] == 0) continue;
        for (const auto& e : m_.T[a].row(s)) pred_[static_cast<std::size_t>(e.col)] += e.p * b[s];
      }
      reached_.clear();
      for (std::size_t s2 = 0; s2 < S_; ++s2)
        if (pred_[s2] != 0) reached_.push_back(s2);
      const std::size_t k = reached_.size();
      // w_[o*k + j] = pred(s'_j) Z(o|s'_j,a); live_[o]: o has positive probability.
      w_.assign(O_ * k, 0.0);
      live_.assign(O_, 0);
      for (std::size_t j = 0; j < k; ++j) {
        const std::size_t s2 = reached_[j];
        for (const auto& z : m_.Z[a].row(s2)) {
          const std::size_t o = static_cast<std::size_t>(z.col);
          w_[o * k + j] = pred_[s2] * z.p;
          if (z.p != 0) live_[o] = 1;
        }
      }
      // An observation no reached state emits keeps acc = 0, so vector 0.
      std::fill(choice_.begin(), choice_.end(), std::size_t{0});
      live_list_.clear();
      for (std::size_t o = 0; o < O_; ++o)
        if (live_[o]) live_list_.push_back(o);
      for (std::size_t q = 0; q < live_list_.size(); q += 4) {
        const std::size_t nq = std::min<std::size_t>(4, live_list_.size() - q);
        std::fill(acc_.begin(), acc_.begin() + static_cast<std::ptrdiff_t>(4 * n_), 0.0);
        double* r0 = acc_.data();
        double* r1 = r0 + n_;
        double* r2 = r1 + n_;
        double* r3 = r2 + n_;
        const double* w0 = w_.data() + live_list_[q] * k;
        const double* w1 = nq > 1 ? w_.data() + live_list_[q + 1] * k : w0;
        const double* w2 = nq > 2 ? w_.data() + live_list_[q + 2] * k : w0;
        const double* w3 = nq > 3 ? w_.data() + live_list_[q + 3] * k : w0;
        for (std::size_t j = 0; j < k; ++j) {
          const double* col = at_.data() + reached_[j] * n_;
          const double c0 = w0[j], c1 = w1[j], c2 = w2[j], c3 = w3[j];
          for (std::size_t i = 0; i < n_; ++i) {
            const double x = col[i];
            r0[i] += c0 * x;
            r1[i] += c1 * x;
            r2[i] += c2 * x;
            r3[i] += c3 * x;
          }
        }
        for (std::size_t u = 0; u < nq; ++u) {
          const double* row = acc_.data() + u * n_;
          std::size_t bi = 0;
          for (std::size_t i = 1; i < n_; ++i)
            if (row[i] > row[bi]) bi = i;
          choice_[live_list_[q + u]] = bi;
        }
      }
      for (std::size_t s2 = 0; s2 < S_; ++s2) {
        double acc = 0;
        for (const auto& z : m_.Z[a].row(s2)) acc += z.p * V[choice_[static_cast<std::size_t>(z.col)]][s2];
        g_[s2] = acc;
      }
      std::vector<double> alpha(S_);
      for (std::size_t s = 0; s < S_; ++s) {
        double acc = 0;
        for (const auto& e : m_.T[a].row(s)) acc += e.p * g_[static_cast<std::size_t>(e.col)];
        alpha[s] = m_.reward(s, a) + m_.discount * acc;
      }
      const double v = dot(b, alpha);
      if (v > best_v) {
        best_v = v;
        best_a = static_cast<int>(a);
        best_alpha = std::move(alpha);
      }
    }
    return {std::move(best_alpha), best_a};
  }

 private:
  const Pomdp& m_;
  std::size_t S_, O_, n_ = 0;
  const std::vector<std::vector<double>>* V_ = nullptr;
  std::vector<double> at_, pred_, acc_, g_, w_;
  std::vector<std::size_t> choice_, reached_, live_list_;
  std::vector<char> live_;
};

}  // namespace

PointBasedPolicy solve_point_based(const Pomdp& m, const PointBasedOptions& o,
                                   std::span<const std::vector<double>> recorded) {
  check_options(o, m);
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    double sum = 0;
    for (const double x : recorded[k]) sum += x;
    if (recorded[k].size() != m.num_states() || !(std::abs(sum - 1) <= 1e-6))
      throw std::invalid_argument("point-based solver: recorded belief " + std::to_string(k) +
                                  " is not a distribution over the model's " + std::to_string(m.num_states()) +
                                  " states");
  }
  if (m.T.size() != m.num_actions() || m.Z.size() != m.num_actions() ||
      m.R.size() != m.num_states() * m.num_actions())
    throw std::invalid_argument("point-based solver: POMDP sizes disagree (call validate())");
  std::mt19937_64 rng(o.seed);
  const std::vector<std::vector<double>> B = collect_beliefs(m, o, recorded, rng);
  const std::size_t nb = B.size();

  std::vector<std::vector<double>> V = blind_vectors(m, o.tolerance);
  std::vector<int> act(m.num_actions());
  for (std::size_t a = 0; a < act.size(); ++a) act[a] = static_cast<int>(a);

  PointBasedPolicy out;
  out.belief_points = nb;
  out.tolerance = 0;
  Backup backup(m);
  double reward_scale = 0;
  for (const double r : m.R) reward_scale = std::max(reward_scale, std::abs(r));
  const double tol = o.tolerance * (reward_scale > 0 ? reward_scale : 1.0);
  std::vector<double> vb(nb), vnb(nb);
  std::vector<std::size_t> argv(nb);
  for (int stage = 1; stage <= o.max_iterations; ++stage) {
    for (std::size_t j = 0; j < nb; ++j) {
      vb[j] = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < V.size(); ++i) {
        const double v = dot(B[j], V[i]);
        if (v > vb[j]) vb[j] = v, argv[j] = i;
      }
    }
    backup.set_vectors(V);
    std::vector<std::vector<double>> NV;
    std::vector<int> nact;
    std::fill(vnb.begin(), vnb.end(), -std::numeric_limits<double>::infinity());
    std::vector<std::size_t> todo(nb);
    for (std::size_t j = 0; j < nb; ++j) todo[j] = j;
    while (!todo.empty()) {
      const std::size_t j = todo[uniform_index(rng, todo.size())];
      auto [alpha, a] = backup(B[j]);
      if (dot(B[j], alpha) < vb[j]) {  // no improvement at b_j: keep its old best vector
        alpha = V[argv[j]];
        a = act[argv[j]];
      }
      for (std::size_t k = 0; k < nb; ++k) vnb[k] = std::max(vnb[k], dot(B[k], alpha));
      NV.push_back(std::move(alpha));
      nact.push_back(a);
      std::erase_if(todo, [&](std::size_t k) { return vnb[k] >= vb[k]; });
    }
    double improvement = 0;
    for (std::size_t j = 0; j < nb; ++j) improvement = std::max(improvement, vnb[j] - vb[j]);
    V = std::move(NV);
    act = std::move(nact);
    out.iterations = stage;
    if (improvement <= tol) {
      // A quiet Perseus stage proves little: one early backup can cover every
      // point without improving any (Tiger: the listen vector at the uniform
      // belief). So back up every point once; vectors that raise their point
      // by more than the tolerance join V and the stages go on.
      backup.set_vectors(V);
      std::vector<std::vector<double>> add;
      std::vector<int> add_act;
      for (std::size_t j = 0; j < nb; ++j) {
        double now = -std::numeric_limits<double>::infinity();
        for (const auto& v : V) now = std::max(now, dot(B[j], v));
        auto [alpha, a] = backup(B[j]);
        const double rise = dot(B[j], alpha) - now;
        improvement = std::max(improvement, rise);
        if (rise > tol) {
          add.push_back(std::move(alpha));
          add_act.push_back(a);
        }
      }
      for (std::size_t k = 0; k < add.size(); ++k) {
        V.push_back(std::move(add[k]));
        act.push_back(add_act[k]);
      }
    }
    out.improvement = improvement;
    if (improvement <= tol) break;
  }
  // Every action keeps at least one vector (its blind policy's, a valid lower
  // bound), so values() is finite for each action (traces write them).
  const std::vector<std::vector<double>> blind = blind_vectors(m, o.tolerance);
  for (std::size_t a = 0; a < m.num_actions(); ++a)
    if (std::find(act.begin(), act.end(), static_cast<int>(a)) == act.end()) {
      V.push_back(blind[a]);
      act.push_back(static_cast<int>(a));
    }
  out.alpha = std::move(V);
  out.vector_action = std::move(act);
  out.action_count = m.num_actions();
  out.beliefs = B;
  out.tolerance = tol;
  return out;
}

}  // namespace efsim::planner

// The registry's "pbvi" (planner/solver_registry.h).
#include "planner/solver_registry.h"

namespace efsim::planner {

SolvedPolicy solve_point_based_entry(const Pomdp& pomdp, const SolverOptions& o) {
  PointBasedPolicy p = solve_point_based(pomdp, o.point_based, o.recorded_beliefs);
  char buf[160];
  std::snprintf(buf, sizeof buf, "PBVI (Perseus): %zu beliefs, %d stages, %zu vectors, last rise %.3g",
                p.belief_points, p.iterations, p.alpha.size(), p.improvement);
  SolvedPolicy out;
  out.converged = p.improvement <= p.tolerance;
  out.summary = buf;
  out.policy = std::move(static_cast<AlphaPolicy&>(p));
  return out;
}

}  // namespace efsim::planner
