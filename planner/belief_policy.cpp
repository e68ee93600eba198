// The shared argmax of every BeliefPolicy.
#include "planner/belief_policy.h"

#include <stdexcept>

namespace efsim::planner {

int argmax_lowest(std::span<const double> values) {
  int best = values.empty() ? -1 : 0;
  for (std::size_t a = 1; a < values.size(); ++a)
    if (values[a] > values[static_cast<std::size_t>(best)]) best = static_cast<int>(a);  // strict: ties keep the lowest
  return best;
}

int BeliefPolicy::action(std::span<const double> belief) const {
  if (num_actions() == 0) throw std::invalid_argument("policy has no actions");
  const std::vector<double> v = values(belief);
  return argmax_lowest(v);
}

}  // namespace efsim::planner
