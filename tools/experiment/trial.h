// One episode as the experiment sees it: the metrics of SPEC §6 and the
// history the learner needs. The protocol is written against EpisodeFn so it
// can be driven by the simulator (episode_source.h) or, in tests, by a
// hand-made function.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/belief_policy.h"
#include "planner/history.h"
#include "planner/pomdp.h"
#include "planner/qmdp.h"

namespace efsim::experiment {

struct TrialMetrics {
  std::string outcome;       // goal | collision | deadlock | timeout
  double min_distance = 0;   // m, centre to centre, over rivals and the episode
  double collision_risk = 0; // 1 / min_distance
  double discomfort = 0;     // ∫|a| dt of the ego
  double time_taken = 0;     // s, from the end of the stop at the sign to the end of the crossing
  double total_time = 0;     // s
  int collisions = 0;
  double min_ttc = 0;        // s, minimum time-to-collision with a crossing rival (capped, agents/conflict_metrics.h)
  double min_pet = 0;        // s, minimum post-encroachment time (capped)
};

struct EpisodeRun {
  TrialMetrics metrics;
  planner::EpisodeHistory history;
  // Every DC's belief after each planner step's update; filled only when the
  // caller asks (record_beliefs), for the action agreement on visited beliefs.
  std::vector<std::vector<double>> beliefs;
};

// Runs one episode of `env` with `seed`, the ego on MODIA with (model,
// policy: QMDP, point-based, ... planner/belief_policy.h), exploring with probability `exploration` (training; 0 in
// evaluation, agents/exploration.h). Must be safe to call from several threads at once, and a pure
// function of its arguments.
using EpisodeFn = std::function<EpisodeRun(const std::string& env, std::uint64_t seed,
                                           const planner::Pomdp& model,
                                           const planner::BeliefPolicy& policy, double exploration,
                                           bool record_beliefs)>;

}  // namespace efsim::experiment
