// Small statistics for the experiment's tables and verdicts: normalization by
// the maximum, mean ± std, and percentile-bootstrap confidence intervals of a
// mean (paired differences over shared seeds).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace efsim::experiment {

// Divides every value by the largest one (values are non-negative metrics);
// all-zero input stays zero.
std::vector<double> normalize_by_max(std::span<const double> values);

struct MeanStd {
  double mean = 0;
  double std = 0;  // population standard deviation (ddof = 0, as numpy's np.std)
  std::size_t n = 0;
};
MeanStd mean_std(std::span<const double> values);

struct Interval {
  double lo = 0, hi = 0;
};

// Percentile bootstrap of the mean of `values`: `samples` resamples with
// replacement drawn from a std::mt19937_64 seeded with `seed`.
Interval bootstrap_mean_ci(std::span<const double> values, int samples, std::uint64_t seed,
                           double confidence = 0.95);

// Verdict on "A is better than B" from the CI of mean(A − B) for a metric
// where lower is better: "holds" when the whole interval is below 0, "does not
// hold" when it is above 0, otherwise "undecided".
std::string lower_is_better_verdict(const Interval& ci_of_a_minus_b);

}  // namespace efsim::experiment
