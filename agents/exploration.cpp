// Seeded ε-exploration among the actions the stop-sign rule allows (see exploration.h).
#include "agents/exploration.h"

#include <stdexcept>

namespace efsim::agents {

Explorer::Explorer(Exploration settings, std::uint64_t seed, const std::string& env)
    : settings_(settings), rng_(episode_rng(seed, env + "/explore")) {
  if (!(settings.rate >= 0 && settings.rate <= 1))
    throw std::invalid_argument("exploration rate " + std::to_string(settings.rate) + " outside [0, 1]");
}

planner::Action Explorer::choose(planner::Action wanted, bool released) {
  explored_ = false;
  // Before the release only stop is allowed: nothing to explore (and no draw,
  // so the stream does not depend on how long the ego waited at the line).
  if (settings_.rate == 0 || !released) return wanted;
  if (uniform01(rng_) >= settings_.rate) return wanted;
  explored_ = true;
  const auto k = static_cast<int>(uniform01(rng_) * planner::kNumActions);
  return static_cast<planner::Action>(k < planner::kNumActions ? k : planner::kNumActions - 1);
}

}  // namespace efsim::agents
