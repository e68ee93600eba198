// Belief summaries (see belief_summary.h).
#include "planner/belief_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace efsim::planner {
namespace {

double checked_total(const FactoredSpace& space, std::span<const double> belief) {
  if (belief.size() != space.size())
    throw std::invalid_argument("belief: size " + std::to_string(belief.size()) + " does not match the space (" +
                                std::to_string(space.size()) + " states)");
  double total = 0;
  for (std::size_t s = 0; s < belief.size(); ++s) {
    if (!std::isfinite(belief[s]) || belief[s] < 0)
      throw std::invalid_argument("belief: entry " + std::to_string(s) + " is negative or not finite");
    total += belief[s];
  }
  if (!(total > 0)) throw std::invalid_argument("belief: total probability is zero");
  return total;
}

}  // namespace

const std::pair<std::string, double>& FactorMarginal::leading() const {
  if (values.empty()) throw std::invalid_argument("marginal of factor '" + factor + "' has no values");
  std::size_t best = 0;
  for (std::size_t v = 1; v < values.size(); ++v)
    if (values[v].second > values[best].second) best = v;  // strict: the lower index keeps a tie
  return values[best];
}

std::vector<FactorMarginal> marginals(const FactoredSpace& space, std::span<const double> belief) {
  const double total = checked_total(space, belief);
  std::vector<FactorMarginal> out(space.num_factors());
  std::vector<std::vector<double>> sums(space.num_factors());
  for (std::size_t k = 0; k < space.num_factors(); ++k) sums[k].assign(space.factor(k).values.size(), 0.0);
  // Walk the states in index order with a mixed-radix counter (first factor
  // fastest), so no tuple is allocated per state.
  std::vector<std::size_t> digit(space.num_factors(), 0);
  for (std::size_t s = 0; s < belief.size(); ++s) {
    for (std::size_t k = 0; k < digit.size(); ++k) sums[k][digit[k]] += belief[s];
    for (std::size_t k = 0; k < digit.size(); ++k) {
      if (++digit[k] < sums[k].size()) break;
      digit[k] = 0;
    }
  }
  for (std::size_t k = 0; k < space.num_factors(); ++k) {
    const Factor& f = space.factor(k);
    out[k].factor = f.name;
    for (std::size_t v = 0; v < f.values.size(); ++v) out[k].values.emplace_back(f.values[v], sums[k][v] / total);
  }
  return out;
}

std::vector<StateProbability> top_states(const FactoredSpace& space, std::span<const double> belief,
                                         std::size_t k) {
  const double total = checked_total(space, belief);
  std::vector<std::size_t> idx(belief.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  k = std::min(k, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(k), idx.end(),
                    [&](std::size_t a, std::size_t b) { return belief[a] != belief[b] ? belief[a] > belief[b] : a < b; });
  std::vector<StateProbability> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back({idx[i], space.name(idx[i]), belief[idx[i]] / total});
  return out;
}

std::string leading_belief_text(const std::vector<FactorMarginal>& margs, const std::vector<std::string>& factors,
                                const std::vector<std::string>& labels) {
  if (!labels.empty() && labels.size() != factors.size())
    throw std::invalid_argument("leading_belief_text: labels must match factors one to one");
  std::vector<const FactorMarginal*> picked;
  if (factors.empty()) {
    for (const auto& m : margs) picked.push_back(&m);
  } else {
    for (const auto& name : factors) {
      const auto it = std::find_if(margs.begin(), margs.end(), [&](const FactorMarginal& m) { return m.factor == name; });
      if (it == margs.end()) throw std::invalid_argument("leading_belief_text: unknown factor '" + name + "'");
      picked.push_back(&*it);
    }
  }
  std::string out;
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const auto& [value, p] = picked[i]->leading();
    char prob[32];
    std::snprintf(prob, sizeof prob, " %.2f", p);
    if (i) out += ", ";
    out += (labels.empty() ? picked[i]->factor : labels[i]) + "=" + value + prob;
  }
  return out;
}

std::string leading_belief_text(const FactoredSpace& space, std::span<const double> belief,
                                const std::vector<std::string>& factors, const std::vector<std::string>& labels) {
  return leading_belief_text(marginals(space, belief), factors, labels);
}

std::vector<std::pair<std::string, std::string>> tuple_values(const FactoredSpace& space, std::size_t index) {
  if (index >= space.size())
    throw std::out_of_range("observation " + std::to_string(index) + " outside the space (" +
                            std::to_string(space.size()) + " values)");
  const auto t = space.tuple(index);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t k = 0; k < t.size(); ++k)
    out.emplace_back(space.factor(k).name, space.factor(k).values[static_cast<std::size_t>(t[k])]);
  return out;
}

}  // namespace efsim::planner
