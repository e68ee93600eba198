// The Experience Filter (SPEC §4): a model for an unseen environment x* as the
// kernel-weighted mixture of stored environments' models,
// T(s'|s,a) = Σ_i w_i T_i(s'|s,a) with weights normalized to sum 1, and the
// paper's baselines.
//
// Coordinates are min–max normalized per axis over the sources' points ∪ {x*}.
// The SPEC says "over the stored points"; adding x* keeps it inside [0,1] when
// it lies outside the sources' range (with E farthest sources an axis can be
// constant over them, and x* would otherwise be undefined on it). With all 18
// environments stored it is the SPEC's normalization exactly.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "planner/environment.h"
#include "planner/model_file.h"

namespace efsim::planner {

enum class FilterMethod {
  gaussian,          // σ² exp(−Σ_k (x_k − x_ik)² / 2ℓ_k²)
  nearest,           // weight 1 on the closest source; ties to the first in order
  inverse_distance,  // 1/‖x − x_i‖; exact matches share all the weight equally
  entire_pooled,     // "entire dataset" as the paper words it: all sources' counts pooled, same prior
  entire_mean,       // "entire dataset" as the public code did it: mean of the sources' T
  explicit_training, // the target environment's own model (must be among the sources)
  // Beyond the paper (issue 9), coverage-aware: the gaussian weights mix the
  // sources' Dirichlet COUNTS per (s,a) row, m = Σ_i w_i m_i, and the model is
  // the posterior mean under the same prior, T = (c·T_prior + m)/(c + Σ m).
  // A source with no data in a row adds nothing there, where the paper's
  // filter averages its posterior mean, i.e. the prior, into that row.
  gaussian_counts,
};
// "gaussian" | "nearest" | "inverse-distance" | "entire-pooled" | "entire-mean" | "explicit" | "gaussian-counts"
const char* filter_method_name(FilterMethod m);
FilterMethod parse_filter_method(const std::string& name);  // throws std::invalid_argument

struct FilterOptions {
  FilterMethod method = FilterMethod::gaussian;
  double sigma = 1;                      // gaussian σ (cancels in the normalized weights)
  std::vector<double> lengthscales{1.0}; // gaussian ℓ in normalized units: 1 value or 3 (per axis)
};

// Normalized kernel weights of sources (normalized coordinates) for target,
// for the gaussian / nearest / inverse-distance kernels.
std::vector<double> kernel_weights(std::span<const EnvPoint> sources, const EnvPoint& target,
                                   const FilterOptions& options);

// Σ_i w_i T_i, row by row (each result row sums to 1 when the inputs do).
std::vector<SparseRows> mix_tables(std::span<const std::vector<SparseRows>> tables,
                                   std::span<const double> weights);

struct FilterResult {
  std::vector<double> weights;  // per source, in input order, sum 1
  ModelFile model;              // kind filtered, env = target
};

// Throws std::invalid_argument when there is no source, the sources' params
// differ, entire-pooled gets a non-learned source (or differing prior_count),
// or explicit finds no source of the target environment.
FilterResult experience_filter(std::span<const ModelFile> sources, const std::string& target_env,
                               const FilterOptions& options);

}  // namespace efsim::planner
