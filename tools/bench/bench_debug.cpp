// Cost of planner debugging: one episode with and without the trace
// observer (the trace's overhead), one trace record's JSON line, reading a
// whole trace back, explaining a step, and the belief summaries of one
// 192-state belief. Run from the project root (reads worlds/t_intersection.xml).
#include <benchmark/benchmark.h>

#include "planner/belief_summary.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/debug/explain.h"
#include "tools/debug/trace_run.h"
#include "worlds/world_file.h"

using namespace efsim;

namespace {

debug::TraceRunArgs args() {
  debug::TraceRunArgs a;
  a.env = "no-high-aggressive";
  a.seed = 0;
  return a;
}

const debug::TracedEpisode& traced() {
  static const debug::TracedEpisode t = debug::run_traced(args());
  return t;
}

void BM_EpisodeUntraced(benchmark::State& st) {
  const auto sc = worlds::load_world(args().world);
  const auto env = agents::select_environment(sc, args().env);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  for (auto _ : st) benchmark::DoNotOptimize(agents::run_episode(sc, env, 0, model, policy));
}
BENCHMARK(BM_EpisodeUntraced)->Unit(benchmark::kMillisecond);

void BM_EpisodeTraced(benchmark::State& st) {
  const auto sc = worlds::load_world(args().world);
  const auto env = agents::select_environment(sc, args().env);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  for (auto _ : st) {
    debug::TraceRecorder rec;
    benchmark::DoNotOptimize(agents::run_episode(sc, env, 0, model, policy, {}, &rec));
    benchmark::DoNotOptimize(rec.jsonl());
  }
  st.counters["steps"] = static_cast<double>(traced().steps.size());
}
BENCHMARK(BM_EpisodeTraced)->Unit(benchmark::kMillisecond);

void BM_ParseTrace(benchmark::State& st) {
  const auto& t = traced();
  for (auto _ : st) benchmark::DoNotOptimize(debug::parse_trace(t.jsonl, "bench"));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.jsonl.size()));
}
BENCHMARK(BM_ParseTrace)->Unit(benchmark::kMillisecond);

void BM_ExplainAt(benchmark::State& st) {
  const auto& t = traced();
  for (auto _ : st) benchmark::DoNotOptimize(debug::explain_at(t.steps, 6.3));
}
BENCHMARK(BM_ExplainAt)->Unit(benchmark::kMicrosecond);

void BM_BeliefSummary(benchmark::State& st) {
  const auto& space = planner::stop_uncontrolled_space();
  std::vector<double> b(planner::kNumStates);
  for (std::size_t s = 0; s < b.size(); ++s) b[s] = 1.0 + static_cast<double>(s % 7);
  for (auto _ : st) {
    benchmark::DoNotOptimize(planner::marginals(space, b));
    benchmark::DoNotOptimize(planner::top_states(space, b, 3));
  }
}
BENCHMARK(BM_BeliefSummary)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
