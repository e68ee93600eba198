// Values of an α-vector set.
#include "planner/alpha_policy.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace efsim::planner {

namespace {
double dot(std::span<const double> b, const std::vector<double>& a) {
  double sum = 0;
  for (std::size_t s = 0; s < b.size(); ++s) sum += b[s] * a[s];
  return sum;
}
}  // namespace

std::vector<double> AlphaPolicy::values(std::span<const double> belief) const {
  std::vector<double> v(num_actions(), -std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < alpha.size(); ++k) {
    if (alpha[k].size() != belief.size())
      throw std::invalid_argument("belief has " + std::to_string(belief.size()) + " entries, policy has " +
                                  std::to_string(alpha[k].size()) + " states");
    const double d = dot(belief, alpha[k]);
    double& slot = v[static_cast<std::size_t>(action_of(k))];
    if (d > slot) slot = d;
  }
  return v;
}

int AlphaPolicy::action(std::span<const double> belief) const {
  if (alpha.empty()) throw std::invalid_argument("policy has no alpha vectors");
  return BeliefPolicy::action(belief);
}

double AlphaPolicy::value(std::span<const double> belief) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const double v : values(belief)) best = v > best ? v : best;
  return best;
}

void AlphaPolicy::check(std::size_t states, std::size_t actions) const {
  if (num_actions() != actions)
    throw std::invalid_argument("policy has " + std::to_string(num_actions()) + " actions, model has " +
                                std::to_string(actions));
  if (!vector_action.empty() && vector_action.size() != alpha.size())
    throw std::invalid_argument("policy: " + std::to_string(vector_action.size()) + " action labels for " +
                                std::to_string(alpha.size()) + " vectors");
  for (std::size_t k = 0; k < alpha.size(); ++k) {
    if (alpha[k].size() != states)
      throw std::invalid_argument("policy: vector " + std::to_string(k) + " has " +
                                  std::to_string(alpha[k].size()) + " entries, model has " +
                                  std::to_string(states) + " states");
    const int a = action_of(k);
    if (a < 0 || static_cast<std::size_t>(a) >= actions)
      throw std::invalid_argument("policy: vector " + std::to_string(k) + " has action " + std::to_string(a) +
                                  ", model has " + std::to_string(actions) + " actions");
  }
}

}  // namespace efsim::planner
