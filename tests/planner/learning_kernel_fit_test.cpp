// Kernel fitting recovers a known lengthscale on synthetic data.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "planner/experience_filter.h"
#include "planner/kernel_fit.h"

using namespace efsim::planner;

namespace {

// 18 environments at their normalized coordinates. Each has a random "base"
// model B_i on 8 rows (s = 0..7, a = 0) over 6 next states (the other rows
// stay put). The counts of environment j are sampled from the gaussian filter
// of the OTHER bases at x_j with the true ℓ, and the sources given to the fit
// are the bases: the leave-one-out likelihood is then maximized, in
// expectation, at the true ℓ.
std::vector<FitSource> synthetic(double true_l, int draws_per_row, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<EnvPoint> raw;
  for (const auto& e : all_environments()) raw.push_back(coordinates(e));
  const auto norm = AxisNormalization::fit(raw);
  const std::size_t n = raw.size();
  constexpr int kRows = 8, kNext = 6, kStates = 192;
  std::vector<std::vector<std::vector<double>>> base(n);  // [env][row][next]
  std::gamma_distribution<double> gamma(0.5, 1.0);
  std::vector<FitSource> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    base[i].assign(kRows, std::vector<double>(kNext));
    for (auto& row : base[i]) {
      double sum = 0;
      for (auto& v : row) sum += (v = gamma(rng) + 1e-3);
      for (auto& v : row) v /= sum;
    }
    out[i].x = norm.apply(raw[i]);
    for (int a = 0; a < 3; ++a) {
      std::vector<std::vector<double>> dense(kStates, std::vector<double>(kStates, 0.0));
      for (int s = 0; s < kStates; ++s) dense[s][s] = 1;
      if (a == 0)
        for (int s = 0; s < kRows; ++s) {
          dense[s].assign(kStates, 0.0);
          for (int k = 0; k < kNext; ++k) dense[s][k] = base[i][s][k];
        }
      out[i].T.push_back(SparseRows::from_dense(dense));
    }
  }
  FilterOptions opt;
  opt.lengthscales = {true_l};
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<EnvPoint> others;
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < n; ++i)
      if (i != j) others.push_back(out[i].x), idx.push_back(i);
    const auto w = kernel_weights(others, out[j].x, opt);
    for (int s = 0; s < kRows; ++s) {
      std::vector<double> q(kNext, 0.0);
      for (std::size_t o = 0; o < idx.size(); ++o)
        for (int k = 0; k < kNext; ++k) q[k] += w[o] * base[idx[o]][s][k];
      std::discrete_distribution<int> pick(q.begin(), q.end());
      for (int d = 0; d < draws_per_row; ++d) out[j].counts.add(s, 0, pick(rng));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("learning: the LOO fit recovers a known global lengthscale") {
  for (double truth : {0.25, 0.6}) {
    const auto src = synthetic(truth, 3000, 42);
    const auto fit = fit_lengthscale(src);
    REQUIRE(fit.lengthscales.size() == 1);
    CAPTURE(truth);
    CAPTURE(fit.lengthscales[0]);
    CHECK(std::fabs(std::log(fit.lengthscales[0] / truth)) < 0.15);  // within ~15 %
    REQUIRE(fit.curve.size() == 41);
    CHECK(fit.curve.front().first == doctest::Approx(0.05));
    CHECK(fit.curve.back().first == doctest::Approx(10));
    for (const auto& [l, ll] : fit.curve) CHECK(ll <= fit.log_likelihood + 1e-9);
    CHECK(fit.skipped_entries == 0);
  }
}

TEST_CASE("learning: per-axis fitting never does worse than the global fit") {
  const auto src = synthetic(0.4, 1000, 7);
  KernelFitOptions o;
  const auto global = fit_lengthscale(src, o);
  o.per_axis = true;
  const auto axes = fit_lengthscale(src, o);
  REQUIRE(axes.lengthscales.size() == 3);
  CHECK(axes.log_likelihood >= global.log_likelihood);
  const LooLikelihood ll(src);
  CHECK(ll(axes.lengthscales) == doctest::Approx(axes.log_likelihood));
  for (double l : axes.lengthscales) CHECK(std::fabs(std::log(l / 0.4)) < 0.5);
}

TEST_CASE("learning: LOO likelihood on a two-environment hand example") {
  // Two environments: each is predicted by the other alone (weight 1 whatever ℓ).
  FitSource a, b;
  a.x = {0, 0, 0};
  b.x = {1, 1, 1};
  std::vector<std::vector<double>> da(192, std::vector<double>(192, 0.0)), db = da;
  for (int s = 0; s < 192; ++s) da[s][s] = db[s][s] = 1;
  da[0] = std::vector<double>(192, 0.0);
  da[0][0] = 0.25, da[0][1] = 0.75;
  db[0] = std::vector<double>(192, 0.0);
  db[0][0] = 0.5, db[0][1] = 0.5;
  for (int k = 0; k < 3; ++k) a.T.push_back(SparseRows::from_dense(da)), b.T.push_back(SparseRows::from_dense(db));
  a.counts.add(0, 0, 1, 2);   // scored under b: 2 log 0.5
  b.counts.add(0, 0, 0, 1);   // scored under a: log 0.25
  b.counts.add(0, 0, 2, 5);   // a gives 0: skipped
  const std::vector<FitSource> src{a, b};
  const LooLikelihood ll(src);
  CHECK(ll(std::vector<double>{1.0}) == doctest::Approx(2 * std::log(0.5) + std::log(0.25)));
  CHECK(ll.skipped_entries() == 1);
  CHECK(ll.skipped_counts() == 5);
}
