// Closed-loop episode speed (sim + perception + MODIA) on one core:
// steps per second at densities 5 / 15 / 40 (target >= 20,000 steps/s at 15)
// and episodes per second.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "agents/episode.h"
#include "agents/episode_stepper.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

namespace {

void BM_Episode(benchmark::State& state, const char* env_name) {
  // The world: $EFSIM_WORLD, else worlds/t_intersection.xml from the current folder.
  static const auto sc = efsim::worlds::load_world(std::getenv("EFSIM_WORLD") ? std::getenv("EFSIM_WORLD")
                                                                               : "worlds/t_intersection.xml");
  static const auto model = efsim::planner::make_stop_uncontrolled();
  static const auto policy = efsim::planner::solve_qmdp(model);
  const auto env = efsim::agents::select_environment(sc, env_name);
  std::uint64_t seed = 0;
  long steps = 0, episodes = 0;
  for (auto _ : state) {
    const auto r = efsim::agents::run_episode(sc, env, seed++ % 50, model, policy);
    steps += static_cast<long>(r.trace.size());
    ++episodes;
    benchmark::DoNotOptimize(r.metrics.min_distance);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["episodes_per_s"] = benchmark::Counter(static_cast<double>(episodes), benchmark::Counter::kIsRate);
}

// An episode's setup alone (world, ego, traffic spawn, perception; no step):
// what every episode pays before its first step. The route geometry (junction
// spans, conflict areas, yield zones) is computed once per world, not here.
void BM_EpisodeSetup(benchmark::State& state, const char* env_name) {
  static const auto sc = efsim::worlds::load_world(std::getenv("EFSIM_WORLD") ? std::getenv("EFSIM_WORLD")
                                                                               : "worlds/t_intersection.xml");
  static const auto model = efsim::planner::make_stop_uncontrolled();
  static const auto policy = efsim::planner::solve_qmdp(model);
  const auto env = efsim::agents::select_environment(sc, env_name);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    efsim::agents::EpisodeStepper stepper(sc, env, seed++ % 50, model, policy);
    benchmark::DoNotOptimize(stepper.done());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_EpisodeSetup, density15, "no-med-normal")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Episode, density5, "no-low-normal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, density15, "no-med-normal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, density40, "no-high-normal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, density40_aggressive, "no-high-aggressive")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
