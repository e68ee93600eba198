// Human-sized views of a belief over a FactoredSpace, for the debug trace,
// `efsim explain` and render badges: per-factor marginals, the k most likely
// joint states, a one-line "leading belief" text, and an observation index
// spelled out as {factor: value name}. Pure planner code (no sim types).
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "planner/factored_space.h"

namespace efsim::planner {

// One factor's marginal: (value name, probability) in the factor's value order.
struct FactorMarginal {
  std::string factor;
  std::vector<std::pair<std::string, double>> values;
  // The most likely value (ties -> the lower value index).
  const std::pair<std::string, double>& leading() const;
};

struct StateProbability {
  std::size_t index = 0;
  std::string name;  // FactoredSpace::name(index), e.g. "at-before-no-normal-yes"
  double p = 0;
};

// Marginal of every factor, in factor order. The belief need not be
// normalized: each marginal is divided by the belief's total, so it sums to 1
// (up to rounding). Throws std::invalid_argument when the size does not match
// the space, an entry is negative or not finite, or the total is not positive.
std::vector<FactorMarginal> marginals(const FactoredSpace& space, std::span<const double> belief);

// The k most likely joint states (fewer if the space is smaller), by
// normalized probability descending; ties go to the lower state index.
std::vector<StateProbability> top_states(const FactoredSpace& space, std::span<const double> belief,
                                         std::size_t k = 3);

// "rival_pos=at 0.62, rival_blocking=no 0.81": the leading value of each
// factor with its probability (two decimals), comma separated. `factors`
// picks and orders the factors by name (empty = all, in space order);
// `labels` optionally renames them in the text (same length as `factors`,
// e.g. {"rival_pos", "blocking"} for a badge). Unknown factor names throw
// std::invalid_argument.
std::string leading_belief_text(const FactoredSpace& space, std::span<const double> belief,
                                const std::vector<std::string>& factors = {},
                                const std::vector<std::string>& labels = {});
std::string leading_belief_text(const std::vector<FactorMarginal>& marginals,
                                const std::vector<std::string>& factors = {},
                                const std::vector<std::string>& labels = {});

// Observation (or state) index -> (factor name, value name) in factor order.
// Throws std::out_of_range for an index outside the space.
std::vector<std::pair<std::string, std::string>> tuple_values(const FactoredSpace& space,
                                                              std::size_t index);

}  // namespace efsim::planner
