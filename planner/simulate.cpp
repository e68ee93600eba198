// Policy simulation (see simulate.h).
#include "planner/simulate.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/belief.h"
#include "planner/sampling.h"

namespace efsim::planner {

SimulationResult simulate_policy(const Pomdp& m, const BeliefPolicy& policy, int episodes, int horizon,
                                 std::uint64_t seed) {
  if (episodes < 1) throw std::invalid_argument("simulate: episodes must be >= 1");
  if (horizon < 1) throw std::invalid_argument("simulate: horizon must be >= 1");
  if (policy.num_actions() != m.num_actions())
    throw std::invalid_argument("simulate: the policy has " + std::to_string(policy.num_actions()) +
                                " actions, the model " + std::to_string(m.num_actions()));
  const BeliefUpdater updater(m);
  const std::vector<double> b0 = m.start.empty() ? BeliefUpdater::uniform(m.num_states()) : m.start;
  std::mt19937_64 rng(seed);
  std::vector<double> b, next(m.num_states());
  double sum = 0, sum2 = 0;
  for (int e = 0; e < episodes; ++e) {
    b = b0;
    std::size_t s = sample_dense(b0, rng);
    double ret = 0, disc = 1;
    for (int t = 0; t < horizon; ++t) {
      const int a = policy.action(b);
      const auto au = static_cast<std::size_t>(a);
      ret += disc * m.reward(s, au);
      disc *= m.discount;
      const std::size_t s2 = sample_entry(m.T[au].row(s), rng);
      const std::size_t o = sample_entry(m.Z[au].row(s2), rng);
      updater.update(b, a, static_cast<int>(o), next);
      b.swap(next);
      s = s2;
    }
    sum += ret;
    sum2 += ret * ret;
  }
  SimulationResult r;
  r.episodes = episodes;
  r.mean = sum / episodes;
  const double var = episodes > 1 ? std::max(0.0, (sum2 - episodes * r.mean * r.mean) / (episodes - 1)) : 0.0;
  r.stddev = std::sqrt(var);
  r.ci95 = 1.96 * r.stddev / std::sqrt(static_cast<double>(episodes));
  return r;
}

}  // namespace efsim::planner
