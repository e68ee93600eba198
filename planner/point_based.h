// A point-based POMDP solver: Perseus (Spaan & Vlassis, JAIR 2005), offline,
// on any sparse Pomdp with discount < 1. Unlike QMDP it values information:
// a belief's value is a max over α-vectors backed up through the
// observations, so an action that only reveals the state (listen, edge) can
// win. The result is a lower bound on the optimal value (QMDP's is an upper
// bound) and many α-vectors per action.
//
// How it runs:
//  1. Beliefs: `belief_points` distinct beliefs (L1 distance > min_distance
//     from all collected so far) from simulated episodes of the model itself:
//     from the start belief (uniform when the model gives none) a state is
//     drawn, then at each step the QMDP action at the current belief, or
//     with probability `collect_epsilon` a uniformly random action, sampled
//     transitions and observations and the exact belief update, restarting
//     every `collect_horizon` steps. The start belief is always point 0.
//     collect_epsilon 1 (the default) is Perseus' published random
//     collection. Neither it nor the QMDP-guided one reaches the beliefs
//     where MODIA could edge (the ego held at the stop line, the rival's
//     blocking uncertain: 0.14 % of MODIA's DC beliefs), so beliefs MODIA
//     actually had can be given (`recorded`, below) — README "In the world".
//  2. Initial vectors: the blind policies, α_a = R(·,a) + γ T_a α_a (one
//     vector per action, solved to tolerance) — a lower bound.
//  3. Perseus stages: back up randomly chosen points until every point's
//     value has not decreased; stop after `max_iterations` stages or when no
//     point's value rose by more than tolerance × max|R(s,a)| in a stage
//     *and* a backup of every point (a full PBVI stage, run whenever a stage
//     was quiet) raises none by more than that either. Relative, so one
//     default serves Tiger (|R| ≤ 100), Hallway (1) and the stop-uncontrolled
//     model (20000).
// Every action ends with at least one vector (its blind vector when the
// stages left it none), so each action's value is finite.
// Deterministic: one std::mt19937_64 seeded with `seed`, nothing global.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "planner/alpha_policy.h"
#include "planner/param_table.h"
#include "planner/pomdp.h"

namespace efsim::planner {

struct PointBasedOptions {
  int belief_points = 200;       // [1, 1e6] size of the belief set
  int collect_horizon = 20;      // [1, 1e6] steps per simulated collection episode
  // [0, 1] probability that a collection step takes a uniformly random action
  // instead of QMDP's at the current belief. Default 1: random actions only,
  // Perseus' published collection (and this solver's so far). The guided
  // collection (< 1) is kept as an option, not the default, because on
  // MODIA's model it did not do what it was meant to (README "In the world":
  // no edge at any ε, and at 0.1 a belief set so uniform in its best action
  // that the blind vectors already "converge" and MODIA goes blind).
  double collect_epsilon = 1;
  // [0, 1e6] at most this many points from `recorded` beliefs (below); the
  // rest are simulated. 100: half the default set, so the recorded beliefs
  // neither crowd out the model's own reach nor vanish in it.
  int recorded_points = 100;
  double min_distance = 1e-3;    // [0, 2] L1 distance below which a belief counts as already collected
  int max_iterations = 500;      // [1, 1e7] Perseus stages at most
  double tolerance = 1e-5;       // (0, inf) stop when no point's value rises more than this × max|R| in a stage
  std::uint64_t seed = 1;        // collection and backup order
};

// The numeric options, each declared once (planner/param_table.h): the
// solver's range checks and their messages come from this table (the
// README's table and `model solve --help` are written by hand beside it);
// `seed` (a u64) is any value.
inline constexpr Param<PointBasedOptions> kPointBasedParams[] = {
    {"belief_points", &PointBasedOptions::belief_points, 1, 1000000, "", "size of the belief set"},
    {"collect_horizon", &PointBasedOptions::collect_horizon, 1, 1000000, "",
     "steps per simulated collection episode before restarting at the start belief"},
    {"collect_epsilon", &PointBasedOptions::collect_epsilon, 0, 1, "",
     "probability that a collection step takes a uniformly random action instead of QMDP's (1 = random actions only)"},
    {"recorded_points", &PointBasedOptions::recorded_points, 0, 1000000, "",
     "at most this many belief points from recorded beliefs (model solve --beliefs-from), stratified by their QMDP action"},
    {"min_distance", &PointBasedOptions::min_distance, 0, 2, "",
     "L1 distance below which a belief counts as already collected"},
    {"max_iterations", &PointBasedOptions::max_iterations, 1, 10000000, "", "Perseus stages at most"},
    {"tolerance", &PointBasedOptions::tolerance, 0, kParamInf, "",
     "stop when no point's value rises by more than this × max|R(s,a)| in a stage (nor in a backup of every point)",
     Lower::open},
};

struct PointBasedPolicy : AlphaPolicy {
  int iterations = 0;            // stages run
  double improvement = 0;        // max rise of a point's value in the last stage
  std::size_t belief_points = 0; // points actually collected (fewer when the model reaches fewer)
  double tolerance = 0;          // the absolute tolerance used: options.tolerance × max|R|
  std::vector<std::vector<double>> beliefs;  // the belief set (for tests and diagnostics)
};

// Throws std::invalid_argument on options out of range or discount >= 1.
// `recorded`: beliefs an agent actually had (e.g. MODIA's DC beliefs replayed
// from episode histories, planner/history_beliefs.h). At most
// `recorded_points` of them join the set right after the start belief,
// stratified by the QMDP action at each (an equal share per action, evenly
// spaced within each action's beliefs, so rare decisions are represented),
// each unless within min_distance of one already in; the simulated
// collection fills the rest up to belief_points. Each must
// have |S| entries summing to 1 (else std::invalid_argument).
PointBasedPolicy solve_point_based(const Pomdp& pomdp, const PointBasedOptions& options = {},
                                   std::span<const std::vector<double>> recorded = {});

}  // namespace efsim::planner
