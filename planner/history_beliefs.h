// MODIA's decision-component beliefs, replayed from recorded episodes: per
// rival, the uniform belief at its first observation, then the exact update
// with the action applied at the previous planner step (stop before the
// first, as the episode stepper starts) and each observation — what
// planner::Modia computes. A rival unseen for a step starts again from the
// uniform belief at its next observation (MODIA predicts through short gaps
// and drops a DC after <modia drop_after_unseen_s>; the history does not say
// which, so the replay takes the simpler, documented choice). Used to put
// the beliefs MODIA actually visits into the point-based solver's set
// (planner/point_based.h, `efsim model solve --beliefs-from`).
#pragma once
#include <span>
#include <vector>

#include "planner/history.h"
#include "planner/pomdp.h"

namespace efsim::planner {

// Every replayed belief in episode, step, rival order (deterministic).
// Throws std::invalid_argument when an observation index is outside the
// model's observations.
std::vector<std::vector<double>> replay_dc_beliefs(const Pomdp& model, std::span<const EpisodeHistory> histories);

}  // namespace efsim::planner
