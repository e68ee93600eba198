// Leave-one-environment-out lengthscale fitting for the gaussian Experience Filter.
#include "planner/kernel_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace efsim::planner {

LooLikelihood::LooLikelihood(std::span<const FitSource> sources, double probability_floor)
    : floor_(probability_floor) {
  const std::size_t n = sources.size();
  if (n < 2) throw std::invalid_argument("kernel fit: want at least 2 environments, got " + std::to_string(n));
  for (std::size_t j = 0; j < n; ++j) {
    Held h;
    for (std::size_t i = 0; i < n; ++i)
      if (i != j) {
        h.others.push_back(i);
        for (int k = 0; k < 3; ++k) {
          const double d = sources[j].x[k] - sources[i].x[k];
          h.d2.push_back(d * d);
        }
      }
    std::vector<double> p(h.others.size());
    for (const auto& [key, c] : sources[j].counts.entries()) {
      bool any = false;
      for (std::size_t o = 0; o < h.others.size(); ++o) {
        const auto& T = sources[h.others[o]].T;
        if (key.a >= static_cast<int>(T.size()) || static_cast<std::size_t>(key.s) >= T[key.a].rows())
          throw std::invalid_argument("kernel fit: count (s,a) outside a source's T");
        p[o] = T[key.a].at(key.s, key.next);
        any = any || p[o] > 0;
      }
      if (!any) {
        ++skipped_entries_;
        skipped_counts_ += c;
        continue;
      }
      h.counts.push_back(c);
      h.p.insert(h.p.end(), p.begin(), p.end());
    }
    held_.push_back(std::move(h));
  }
}

double LooLikelihood::operator()(std::span<const double> ls) const {
  if (ls.size() != 1 && ls.size() != 3) throw std::invalid_argument("lengthscales: want 1 or 3 values");
  double inv[3];
  for (int k = 0; k < 3; ++k) {
    const double l = ls.size() == 1 ? ls[0] : ls[k];
    inv[k] = 1 / (2 * l * l);
  }
  // Per held-out environment in parallel, summed serially in a fixed order:
  // the same bits whatever the thread count.
  std::vector<double> per(held_.size(), 0.0);
  const long nh = static_cast<long>(held_.size());
#pragma omp parallel for schedule(static)
  for (long jj = 0; jj < nh; ++jj) {
    const Held& h = held_[jj];
    const std::size_t no = h.others.size();
    std::vector<double> w(no);
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t o = 0; o < no; ++o) {
      w[o] = -(h.d2[3 * o] * inv[0] + h.d2[3 * o + 1] * inv[1] + h.d2[3 * o + 2] * inv[2]);
      top = std::max(top, w[o]);
    }
    double sum = 0;
    for (auto& v : w) sum += (v = std::exp(v - top));
    for (auto& v : w) v /= sum;
    double ll = 0;
    for (std::size_t e = 0; e < h.counts.size(); ++e) {
      const double* p = h.p.data() + e * no;
      double q = 0;
      for (std::size_t o = 0; o < no; ++o) q += w[o] * p[o];
      ll += h.counts[e] * std::log(std::max(q, floor_));
    }
    per[jj] = ll;
  }
  double total = 0;
  for (double v : per) total += v;
  return total;
}

namespace {

// Maximizes f over log ℓ in [lo, hi] (log units) by golden section.
template <class F>
std::pair<double, double> golden_max(F&& f, double lo, double hi, double tol) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc >= fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = f(d);
    }
  }
  return fc >= fd ? std::pair{c, fc} : std::pair{d, fd};
}

// Grid then golden section on one coordinate of `ls` (or all when global).
// Returns the best (value, LL) and fills `curve` with the grid if given.
template <class F>
std::pair<double, double> search_1d(F&& f, const KernelFitOptions& o,
                                    std::vector<std::pair<double, double>>* curve) {
  if (!(o.min_lengthscale > 0) || !(o.max_lengthscale > o.min_lengthscale) || o.grid_points < 3)
    throw std::invalid_argument("kernel fit: want 0 < min_lengthscale < max_lengthscale and grid_points >= 3");
  const double lmin = std::log(o.min_lengthscale), lmax = std::log(o.max_lengthscale);
  const double step = (lmax - lmin) / (o.grid_points - 1);
  int best = 0;
  double best_ll = -std::numeric_limits<double>::infinity();
  for (int g = 0; g < o.grid_points; ++g) {
    const double l = std::exp(lmin + g * step);
    const double ll = f(l);
    if (curve) curve->emplace_back(l, ll);
    if (ll > best_ll) best_ll = ll, best = g;  // ties keep the smaller ℓ
  }
  const double lo = lmin + std::max(0, best - 1) * step;
  const double hi = lmin + std::min(o.grid_points - 1, best + 1) * step;
  const auto [x, fx] = golden_max([&](double lx) { return f(std::exp(lx)); }, lo, hi, o.tolerance);
  if (fx > best_ll) return {std::exp(x), fx};
  return {std::exp(lmin + best * step), best_ll};
}

}  // namespace

KernelFitResult fit_lengthscale(std::span<const FitSource> sources, const KernelFitOptions& options) {
  const LooLikelihood ll(sources, options.probability_floor);
  KernelFitResult r;
  r.skipped_entries = ll.skipped_entries();
  r.skipped_counts = ll.skipped_counts();
  auto [l0, f0] = search_1d([&](double l) { return ll(std::vector<double>{l}); }, options, &r.curve);
  r.lengthscales = {l0};
  r.log_likelihood = f0;
  if (!options.per_axis) return r;
  std::vector<double> ls{l0, l0, l0};
  double best = f0;
  for (int round = 0; round < options.max_rounds; ++round) {
    bool moved = false;
    for (int k = 0; k < 3; ++k) {
      auto trial = ls;
      const auto [lk, fk] = search_1d(
          [&](double l) {
            trial[k] = l;
            return ll(trial);
          },
          options, nullptr);
      // Only accept real improvements so the ascent terminates.
      if (fk > best + 1e-9 * std::fabs(best)) {
        best = fk;
        moved = moved || std::fabs(std::log(lk / ls[k])) > options.tolerance;
        ls[k] = lk;
      }
    }
    if (!moved) break;
  }
  r.lengthscales = ls;
  r.log_likelihood = best;
  return r;
}

namespace {
KernelFitResult fit_models(std::span<const ModelFile> models, const EnvPoint* target,
                           const KernelFitOptions& options) {
  std::vector<EnvPoint> pts;
  for (const auto& m : models) {
    if (m.kind != ModelFile::Kind::learned)
      throw std::invalid_argument("kernel fit: model '" + m.env + "' is not a learned model (no counts)");
    pts.push_back(m.coordinates);
  }
  if (target) pts.push_back(*target);
  const auto norm = AxisNormalization::fit(pts);
  std::vector<FitSource> sources;
  for (const auto& m : models) sources.push_back({norm.apply(m.coordinates), transition_table(m), m.counts});
  return fit_lengthscale(sources, options);
}
}  // namespace

KernelFitResult fit_lengthscale(std::span<const ModelFile> models, const KernelFitOptions& options) {
  return fit_models(models, nullptr, options);
}

KernelFitResult fit_lengthscale(std::span<const ModelFile> models, const EnvPoint& target,
                                const KernelFitOptions& options) {
  return fit_models(models, &target, options);
}

}  // namespace efsim::planner
