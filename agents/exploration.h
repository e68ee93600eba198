// Seeded exploration for training episodes (issue 9): with probability
// `rate`, a planner step's action is replaced by one drawn uniformly among
// the actions the stop-sign rule allows (only stop before the release, so
// nothing changes there; stop, edge, go after it). The planner's own policy
// visits some (s, a) rows almost never (edge: 0.6 % of the training steps);
// exploration gives those rows data. Draws come from their own stream
// (seed, env, "explore"), so the traffic's random numbers do not shift, and
// rate 0 draws nothing: a run with rate 0 is byte-identical to one without.
#pragma once
#include <cstdint>
#include <string>

#include "agents/random.h"
#include "planner/stop_uncontrolled.h"

namespace efsim::agents {

struct Exploration {
  double rate = 0;  // [0, 1]: probability that a released planner step explores
};

class Explorer {
 public:
  // Throws std::invalid_argument unless 0 <= rate <= 1.
  Explorer(Exploration settings, std::uint64_t seed, const std::string& env);
  // The action to execute at a planner step; `explored()` tells whether the
  // last call replaced `wanted` by a random draw (possibly the same action).
  planner::Action choose(planner::Action wanted, bool released);
  bool explored() const { return explored_; }

 private:
  Exploration settings_;
  Rng rng_;
  bool explored_ = false;
};

}  // namespace efsim::agents
