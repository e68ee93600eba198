// The Experience Filter and its baselines.
#include "planner/experience_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/stop_uncontrolled.h"

namespace efsim::planner {

const char* filter_method_name(FilterMethod m) {
  switch (m) {
    case FilterMethod::gaussian: return "gaussian";
    case FilterMethod::nearest: return "nearest";
    case FilterMethod::inverse_distance: return "inverse-distance";
    case FilterMethod::entire_pooled: return "entire-pooled";
    case FilterMethod::entire_mean: return "entire-mean";
    case FilterMethod::explicit_training: return "explicit";
    case FilterMethod::gaussian_counts: return "gaussian-counts";
  }
  return "?";
}

FilterMethod parse_filter_method(const std::string& name) {
  for (auto m : {FilterMethod::gaussian, FilterMethod::nearest, FilterMethod::inverse_distance,
                 FilterMethod::entire_pooled, FilterMethod::entire_mean, FilterMethod::explicit_training,
                 FilterMethod::gaussian_counts})
    if (name == filter_method_name(m)) return m;
  throw std::invalid_argument("unknown filter method '" + name +
                              "': want gaussian|nearest|inverse-distance|entire-pooled|entire-mean|explicit|gaussian-counts");
}

std::vector<double> kernel_weights(std::span<const EnvPoint> sources, const EnvPoint& target,
                                   const FilterOptions& options) {
  const std::size_t n = sources.size();
  if (n == 0) throw std::invalid_argument("kernel_weights: no source");
  std::vector<double> w(n, 0.0);
  switch (options.method) {
    case FilterMethod::gaussian:
    case FilterMethod::gaussian_counts: {
      const auto& ls = options.lengthscales;
      if (ls.size() != 1 && ls.size() != 3)
        throw std::invalid_argument("lengthscales: want 1 or 3 values, got " + std::to_string(ls.size()));
      for (double l : ls)
        if (!(l > 0) || !std::isfinite(l))
          throw std::invalid_argument("lengthscale: " + std::to_string(l) + " must be > 0");
      // σ = 0 would make every weight 0 (0/0 below); model files also require σ > 0.
      if (!(options.sigma > 0) || !std::isfinite(options.sigma))
        throw std::invalid_argument("sigma: " + std::to_string(options.sigma) + " must be > 0");
      // Exponents relative to the largest: the nearest source never underflows
      // to 0, so tiny ℓ tends to nearest neighbour instead of 0/0.
      std::vector<double> e(n);
      for (std::size_t i = 0; i < n; ++i) {
        double q = 0;
        for (int k = 0; k < 3; ++k) {
          const double l = ls.size() == 1 ? ls[0] : ls[k];
          const double d = target[k] - sources[i][k];
          q += d * d / (2 * l * l);
        }
        e[i] = -q;
      }
      const double top = *std::max_element(e.begin(), e.end());
      for (std::size_t i = 0; i < n; ++i) w[i] = options.sigma * options.sigma * std::exp(e[i] - top);
      break;
    }
    case FilterMethod::nearest: {
      std::size_t best = 0;
      for (std::size_t i = 1; i < n; ++i)
        if (squared_distance(target, sources[i]) < squared_distance(target, sources[best])) best = i;
      w[best] = 1;
      break;
    }
    case FilterMethod::inverse_distance: {
      constexpr double kExact = 1e-12;  // normalized units: closer than this is the same point
      bool exact = false;
      for (std::size_t i = 0; i < n; ++i)
        if (std::sqrt(squared_distance(target, sources[i])) < kExact) w[i] = 1, exact = true;
      if (!exact)
        for (std::size_t i = 0; i < n; ++i) w[i] = 1 / std::sqrt(squared_distance(target, sources[i]));
      break;
    }
    default:
      throw std::invalid_argument(std::string("kernel_weights: '") + filter_method_name(options.method) +
                                  "' is not a kernel");
  }
  double sum = 0;
  for (double v : w) sum += v;
  for (double& v : w) v /= sum;
  return w;
}

std::vector<SparseRows> mix_tables(std::span<const std::vector<SparseRows>> tables,
                                   std::span<const double> weights) {
  if (tables.empty() || tables.size() != weights.size())
    throw std::invalid_argument("mix_tables: want one weight per table");
  const std::size_t na = tables[0].size();
  std::vector<SparseRows> out;
  for (std::size_t a = 0; a < na; ++a) {
    const std::size_t ns = tables[0][a].rows();
    std::vector<std::vector<double>> dense(ns, std::vector<double>(ns, 0.0));
    for (std::size_t i = 0; i < tables.size(); ++i) {
      if (weights[i] == 0) continue;
      if (tables[i].size() != na || tables[i][a].rows() != ns)
        throw std::invalid_argument("mix_tables: tables differ in size");
      for (std::size_t s = 0; s < ns; ++s)
        for (const auto& e : tables[i][a].row(s)) dense[s][e.col] += weights[i] * e.p;
    }
    out.push_back(SparseRows::from_dense(dense));
  }
  return out;
}

FilterResult experience_filter(std::span<const ModelFile> sources, const std::string& target_env,
                               const FilterOptions& options) {
  if (sources.empty()) throw std::invalid_argument("experience filter: no source model");
  // The target is named in the sources' space (their world's environments);
  // sources of two worlds have no common coordinates.
  const EnvironmentSpace& space = sources[0].space;
  for (const auto& s : sources)
    if (s.space != space)
      throw std::invalid_argument("experience filter: source '" + s.env + "' was learned in a world whose environments are " +
                                  s.space.describe() + ", but source '" + sources[0].env + "' in one whose are " +
                                  space.describe());
  const Environment target = space.parse(target_env);
  for (const auto& s : sources)
    if (!same_params(s.params, sources[0].params))
      throw std::invalid_argument("experience filter: source '" + s.env + "' has params different from '" +
                                  sources[0].env + "' (Z and R must agree)");
  FilterResult r;
  auto& m = r.model;
  m.kind = ModelFile::Kind::filtered;
  m.env = target_env;
  m.space = space;
  m.coordinates = space.coordinates(target);
  m.params = sources[0].params;
  m.method = filter_method_name(options.method);
  const std::size_t n = sources.size();

  if (options.method == FilterMethod::entire_pooled) {
    TransitionCounts pooled;
    for (const auto& s : sources) {
      if (s.kind != ModelFile::Kind::learned)
        throw std::invalid_argument("entire-pooled: source '" + s.env + "' is not a learned model (no counts)");
      if (s.prior_count != sources[0].prior_count)
        throw std::invalid_argument("entire-pooled: source '" + s.env + "' has a different prior_count");
      pooled.merge(s.counts);
    }
    // Weights for reporting: each source's share of the pooled transitions.
    const double total = pooled.total();
    for (const auto& s : sources) r.weights.push_back(total > 0 ? s.counts.total() / total : 1.0 / n);
    m.T = posterior_mean(pooled, sources[0].prior_count, make_stop_uncontrolled(m.params).T);
  } else {
    if (options.method == FilterMethod::entire_mean) {
      r.weights.assign(n, 1.0 / n);
    } else if (options.method == FilterMethod::explicit_training) {
      r.weights.assign(n, 0.0);
      bool found = false;
      for (std::size_t i = 0; i < n && !found; ++i)
        if (sources[i].env == target_env) r.weights[i] = 1, found = true;
      if (!found) throw std::invalid_argument("explicit: no source model of environment '" + target_env + "'");
    } else {
      std::vector<EnvPoint> pts;
      for (const auto& s : sources) pts.push_back(s.coordinates);
      pts.push_back(m.coordinates);
      const auto norm = AxisNormalization::fit(pts);
      std::vector<EnvPoint> xs;
      for (std::size_t i = 0; i < n; ++i) xs.push_back(norm.apply(pts[i]));
      r.weights = kernel_weights(xs, norm.apply(m.coordinates), options);
      if (options.method == FilterMethod::gaussian || options.method == FilterMethod::gaussian_counts) {
        m.sigma = options.sigma;
        m.lengthscales = options.lengthscales;
      }
    }
    if (options.method == FilterMethod::gaussian_counts) {
      TransitionCounts mixed;
      for (std::size_t i = 0; i < n; ++i) {
        const auto& s = sources[i];
        if (s.kind != ModelFile::Kind::learned)
          throw std::invalid_argument("gaussian-counts: source '" + s.env + "' is not a learned model (no counts)");
        if (s.prior_count != sources[0].prior_count)
          throw std::invalid_argument("gaussian-counts: source '" + s.env + "' has a different prior_count");
        if (r.weights[i] == 0) continue;
        for (const auto& [k, v] : s.counts.entries()) mixed.add(k.s, k.a, k.next, r.weights[i] * v);
      }
      m.T = posterior_mean(mixed, sources[0].prior_count, make_stop_uncontrolled(m.params).T);
      for (std::size_t i = 0; i < n; ++i) m.sources.push_back({sources[i].env, r.weights[i]});
      return r;
    }
    std::vector<std::vector<SparseRows>> tables;
    std::vector<double> used;
    for (std::size_t i = 0; i < n; ++i)
      if (r.weights[i] > 0) {
        tables.push_back(transition_table(sources[i]));
        used.push_back(r.weights[i]);
      }
    m.T = mix_tables(tables, used);
  }
  for (std::size_t i = 0; i < n; ++i) m.sources.push_back({sources[i].env, r.weights[i]});
  return r;
}

}  // namespace efsim::planner
