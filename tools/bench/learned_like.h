// A learned-like stop-uncontrolled model for benchmarks: the posterior mean
// (prior_count 2000) of 50000 seeded synthetic transitions drawn from the
// prior T, a quarter of them with one factor of the next state replaced at
// random (observation noise), so T has the prior's support plus scattered
// extra entries, as learned models do. bench_planner and bench_solvers both use it.
#pragma once
#include <random>

#include "planner/model_file.h"
#include "planner/stop_uncontrolled.h"

namespace efsim::bench {

inline planner::Pomdp learned_like_model() {
  using namespace efsim::planner;
  Pomdp p = make_stop_uncontrolled();
  std::mt19937_64 rng(20230604);
  std::uniform_real_distribution<double> u(0, 1);
  TransitionCounts counts;
  for (int k = 0; k < 50000; ++k) {
    const int s = static_cast<int>(rng() % kNumStates), a = static_cast<int>(rng() % kNumActions);
    double x = u(rng);
    int next = kNumStates - 1;
    for (const SparseRows::Entry& e : p.T[static_cast<std::size_t>(a)].row(static_cast<std::size_t>(s)))
      if ((x -= e.p) < 0) {
        next = e.col;
        break;
      }
    if (u(rng) < 0.25) {
      StateTuple t = StateTuple::from_index(next);
      switch (rng() % 5) {
        case 0: t.ego = Position(rng() % 4); break;
        case 1: t.rival = Position(rng() % 4); break;
        case 2: t.blocking = !t.blocking; break;
        case 3: t.aggressiveness = Aggressiveness(rng() % 3); break;
        default: t.clear_line_of_sight = !t.clear_line_of_sight; break;
      }
      next = t.index();
    }
    counts.add(s, a, next);
  }
  p.T = posterior_mean(counts, 2000, p.T);
  return p;
}

}  // namespace efsim::bench
