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
//     drawn, then uniformly random actions, sampled transitions and
//     observations and the exact belief update, restarting every
//     `collect_horizon` steps. The start belief is always point 0.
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
#include <vector>

#include "planner/alpha_policy.h"
#include "planner/pomdp.h"

namespace efsim::planner {

struct PointBasedOptions {
  int belief_points = 200;       // [1, 1e6] size of the belief set
  int collect_horizon = 20;      // [1, 1e6] steps per simulated collection episode
  double min_distance = 1e-3;    // [0, 2] L1 distance below which a belief counts as already collected
  int max_iterations = 500;      // [1, 1e7] Perseus stages at most
  double tolerance = 1e-5;       // (0, inf) stop when no point's value rises more than this × max|R| in a stage
  std::uint64_t seed = 1;        // collection and backup order
};

struct PointBasedPolicy : AlphaPolicy {
  int iterations = 0;            // stages run
  double improvement = 0;        // max rise of a point's value in the last stage
  std::size_t belief_points = 0; // points actually collected (fewer when the model reaches fewer)
  double tolerance = 0;          // the absolute tolerance used: options.tolerance × max|R|
  std::vector<std::vector<double>> beliefs;  // the belief set (for tests and diagnostics)
};

// Throws std::invalid_argument on options out of range or discount >= 1.
PointBasedPolicy solve_point_based(const Pomdp& pomdp, const PointBasedOptions& options = {});

}  // namespace efsim::planner
