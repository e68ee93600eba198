// Planner hot paths on the prior stop-uncontrolled model: the QMDP solve, one
// belief update on a realistic (non-uniform) belief, and a MODIA step with
// five decision components. Targets (one core, median): solve <= 0.5 ms,
// belief update <= 0.5 µs.
#include <benchmark/benchmark.h>

#include <random>

#include "planner/belief.h"
#include "planner/model_file.h"
#include "planner/modia.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/bench/learned_like.h"

using namespace efsim::planner;

namespace {

const Pomdp& prior() {
  static const Pomdp m = make_stop_uncontrolled();
  return m;
}

int obs(Position e, Position r, bool blk, Aggressiveness ag, bool los) {
  return StateTuple{e, r, blk, ag, los}.index();
}

// A learned-like model (tools/bench/learned_like.h), built once.
const Pomdp& learned() {
  static const Pomdp m = efsim::bench::learned_like_model();
  return m;
}

// A plausible approach: ego before -> at, rival before -> at, not blocking, occluded.
std::vector<double> realistic_belief(const BeliefUpdater& u) {
  const int seq[5] = {
      obs(Position::before, Position::before, false, Aggressiveness::normal, false),
      obs(Position::before, Position::before, false, Aggressiveness::normal, false),
      obs(Position::at, Position::before, false, Aggressiveness::normal, false),
      obs(Position::at, Position::at, false, Aggressiveness::aggressive, false),
      obs(Position::at, Position::at, false, Aggressiveness::normal, true),
  };
  const int act[5] = {2, 2, 0, 0, 1};
  std::vector<double> b = BeliefUpdater::uniform(kNumStates), out(kNumStates);
  for (int k = 0; k < 5; ++k) {
    u.update(b, act[k], seq[k], out);
    b.swap(out);
  }
  return b;
}

void BM_QmdpSolvePrior(benchmark::State& state) {
  const Pomdp& m = prior();
  int iterations = 0;
  for (auto _ : state) {
    QmdpPolicy p = solve_qmdp(m);
    iterations = p.iterations;
    benchmark::DoNotOptimize(p.alpha.data());
  }
  state.counters["sweeps"] = iterations;
}
BENCHMARK(BM_QmdpSolvePrior)->Unit(benchmark::kMicrosecond);

void BM_BeliefUpdatePrior(benchmark::State& state) {
  const BeliefUpdater u(prior());
  const std::vector<double> b = realistic_belief(u);
  std::vector<double> out(kNumStates);
  const int o = obs(Position::at, Position::at, false, Aggressiveness::normal, true);
  for (auto _ : state) {
    benchmark::DoNotOptimize(u.update(b, 1, o, out));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BeliefUpdatePrior)->Unit(benchmark::kNanosecond);

// Same update on the learned-like model (denser T; nonzeros as a counter).
void BM_BeliefUpdateLearned(benchmark::State& state) {
  const Pomdp& m = learned();
  const BeliefUpdater u(m);
  const std::vector<double> b = realistic_belief(u);
  std::vector<double> out(kNumStates);
  const int o = obs(Position::at, Position::at, false, Aggressiveness::normal, true);
  for (auto _ : state) {
    benchmark::DoNotOptimize(u.update(b, 1, o, out));
    benchmark::ClobberMemory();
  }
  state.counters["nnz_T_edge"] = static_cast<double>(m.T[1].entries.size());
}
BENCHMARK(BM_BeliefUpdateLearned)->Unit(benchmark::kNanosecond);

void BM_ModiaStep5Dcs(benchmark::State& state) {
  const Pomdp& m = prior();
  const QmdpPolicy p = solve_qmdp(m);
  Modia agent(m, p);
  std::vector<DcInput> in;
  for (int r = 0; r < 5; ++r)
    in.push_back({r, obs(Position::at, Position(r % 4), r % 2 == 0, Aggressiveness(r % 3), r % 2 == 1)});
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent.step(t, Action::edge, in, true));
    t += 0.05;
  }
}
BENCHMARK(BM_ModiaStep5Dcs)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
