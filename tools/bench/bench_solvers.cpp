// Each registered solver (planner/solver_registry.h) on the prior
// stop-uncontrolled model and on a learned-like one (tools/bench/learned_like.h):
// the offline solve (default options) and one MODIA step with five decision
// components over its policy (QMDP: 3 vectors; pbvi: one per surviving
// belief-point backup). The solve time bounds what `efsim experiment
// --solver pbvi` spends per model (one solve per evaluation cell).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "planner/modia.h"
#include "planner/solver_registry.h"
#include "planner/stop_uncontrolled.h"
#include "tools/bench/learned_like.h"

using namespace efsim::planner;

namespace {

int obs(Position e, Position r, bool blk, Aggressiveness ag, bool los) {
  return StateTuple{e, r, blk, ag, los}.index();
}

void BM_Solve(benchmark::State& state, const char* solver, bool learned) {
  const Pomdp m = learned ? efsim::bench::learned_like_model() : make_stop_uncontrolled();
  std::size_t vectors = 0;
  for (auto _ : state) {
    SolvedPolicy p = solve_policy(solver, m);
    vectors = p.policy.num_vectors();
    benchmark::DoNotOptimize(p.policy.alpha.data());
  }
  state.counters["vectors"] = static_cast<double>(vectors);
}

// Solved once per solver: Google Benchmark calls a benchmark several times.
const SolvedPolicy& solved(const std::string& solver, const Pomdp& m) {
  static std::map<std::string, SolvedPolicy> cache;
  auto it = cache.find(solver);
  if (it == cache.end()) it = cache.emplace(solver, solve_policy(solver, m)).first;
  return it->second;
}

void BM_ModiaStep5Dcs(benchmark::State& state, const char* solver) {
  static const Pomdp m = make_stop_uncontrolled();
  const SolvedPolicy& p = solved(solver, m);
  Modia agent(m, p.policy);
  std::vector<DcInput> in;
  for (int r = 0; r < 5; ++r)
    in.push_back({r, obs(Position::at, Position(r % 4), r % 2 == 0, Aggressiveness(r % 3), r % 2 == 1)});
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent.step(t, Action::edge, in, true));
    t += 0.05;
  }
  state.counters["vectors"] = static_cast<double>(p.policy.num_vectors());
}

BENCHMARK_CAPTURE(BM_Solve, qmdp_prior, "qmdp", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solve, pbvi_prior, "pbvi", false)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Solve, qmdp_learned_like, "qmdp", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solve, pbvi_learned_like, "pbvi", true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ModiaStep5Dcs, qmdp, "qmdp")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModiaStep5Dcs, pbvi, "pbvi")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
