#include "tools/experiment/stats.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace efsim::experiment {

std::vector<double> normalize_by_max(std::span<const double> values) {
  double top = 0;
  for (double v : values) top = std::max(top, v);
  std::vector<double> out(values.begin(), values.end());
  if (top > 0)
    for (double& v : out) v /= top;
  return out;
}

MeanStd mean_std(std::span<const double> values) {
  MeanStd r;
  r.n = values.size();
  if (values.empty()) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  double ss = 0;
  for (double v : values) ss += (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(ss / static_cast<double>(r.n));
  return r;
}

Interval bootstrap_mean_ci(std::span<const double> values, int samples, std::uint64_t seed,
                           double confidence) {
  if (values.empty()) throw std::invalid_argument("bootstrap of an empty sample");
  if (samples < 1) throw std::invalid_argument("bootstrap needs at least one resample");
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("confidence must be in (0,1)");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<double> means(static_cast<std::size_t>(samples));
  for (double& m : means) {
    double sum = 0;
    for (std::size_t i = 0; i < values.size(); ++i) sum += values[pick(rng)];
    m = sum / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  // Nearest-rank percentiles: deterministic and exact for small resample counts.
  const double tail = (1 - confidence) / 2;
  auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(samples - 1) + 0.5));
    return means[std::min(k, means.size() - 1)];
  };
  return {rank(tail), rank(1 - tail)};
}

std::string lower_is_better_verdict(const Interval& ci) {
  if (ci.hi < 0) return "holds";
  if (ci.lo > 0) return "does not hold";
  return "undecided";
}

}  // namespace efsim::experiment
