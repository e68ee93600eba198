// Fitting the Experience Filter's gaussian lengthscale ℓ by maximizing the
// leave-one-environment-out log-likelihood (SPEC §4; beyond the paper):
//   LL(ℓ) = Σ_j Σ_{s,a,s'} m_j[s,a,s'] log T_{EF(−j)}(s'|s,a),
// where T_{EF(−j)} is the gaussian filter, at x_j, of every other source's model.
// Search: a log-spaced grid over [min_lengthscale, max_lengthscale], then a
// golden-section refinement (in log ℓ) around the best grid point. Per axis:
// start from the global fit, then coordinate ascent, one axis at a time, with
// the same grid + golden section, until no axis moves (or max_rounds).
#pragma once
#include <span>
#include <utility>
#include <vector>

#include "planner/environment.h"
#include "planner/model_file.h"
#include "planner/pomdp.h"
#include "planner/transition_counts.h"

namespace efsim::planner {

// One environment for fitting: its normalized coordinates, the model the
// others are filtered from (usually the posterior mean of `counts`), and the
// counts its likelihood is scored on.
struct FitSource {
  EnvPoint x{0, 0, 0};
  std::vector<SparseRows> T;  // T[a].row(s)
  TransitionCounts counts;
};

struct KernelFitOptions {
  bool per_axis = false;
  double min_lengthscale = 0.05;  // normalized units
  double max_lengthscale = 10;
  int grid_points = 41;           // log-spaced, both ends included
  double tolerance = 1e-4;        // golden section stops when the log-ℓ bracket is this narrow
  int max_rounds = 6;             // coordinate-ascent sweeps (per axis)
  // Guards log 0 when every source that gives an entry probability has ~0 weight (tiny ℓ).
  double probability_floor = 1e-300;
};

struct KernelFitResult {
  std::vector<double> lengthscales;                  // 1 (global) or 3 (per axis)
  double log_likelihood = 0;                         // at the fitted value(s)
  std::vector<std::pair<double, double>> curve;      // (ℓ, LL) on the global grid
  // Entries no other environment gives any probability (the same −∞ for every ℓ),
  // left out of LL: how many (s,a,s') entries and how many counts.
  std::size_t skipped_entries = 0;
  double skipped_counts = 0;
};

// Precomputed leave-one-out problem; LL needs T only at the counted entries.
class LooLikelihood {
 public:
  explicit LooLikelihood(std::span<const FitSource> sources, double probability_floor = 1e-300);
  // lengthscales: 1 value (all axes) or 3.
  double operator()(std::span<const double> lengthscales) const;
  std::size_t skipped_entries() const { return skipped_entries_; }
  double skipped_counts() const { return skipped_counts_; }

 private:
  struct Held {
    std::vector<std::size_t> others;       // source indices i ≠ j
    std::vector<double> d2;                // per other, per axis squared difference (3 each)
    std::vector<double> counts;            // per kept entry
    std::vector<double> p;                 // per kept entry, per other: T_i(s'|s,a)
  };
  std::vector<Held> held_;
  double floor_;
  std::size_t skipped_entries_ = 0;
  double skipped_counts_ = 0;
};

KernelFitResult fit_lengthscale(std::span<const FitSource> sources, const KernelFitOptions& options = {});
// From learned model files: T = posterior mean, counts = the file's counts,
// coordinates normalized over all the models' points. Needs ≥ 2 models.
KernelFitResult fit_lengthscale(std::span<const ModelFile> models, const KernelFitOptions& options = {});
// The same, with the coordinates normalized over the models' points and
// `target` — the normalization experience_filter() uses for that target, so
// the fitted ℓ is in the units the filter applies it in.
KernelFitResult fit_lengthscale(std::span<const ModelFile> models, const EnvPoint& target,
                                const KernelFitOptions& options = {});

}  // namespace efsim::planner
