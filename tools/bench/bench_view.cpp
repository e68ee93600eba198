// Cost of writing an efsim view page: the page (data with every step's and
// every DC's explain text, quantized JSON, inlined assets) of the longest
// episode there is (30 s: yes-high-cautious seed 34, a timeout with 37
// rivals). Load and frame times in a browser: tools/bench/view_load.py.
// Run from the project root (reads worlds/t_intersection.xml).
#include <benchmark/benchmark.h>

#include "tools/debug/trace_run.h"
#include "tools/debug/view_data.h"

using namespace efsim;

namespace {

const debug::Trace& long_trace() {
  static const debug::Trace t = [] {
    debug::TraceRunArgs a;
    a.env = "yes-high-cautious";
    a.seed = 34;
    return debug::run_traced(a).trace;
  }();
  return t;
}

void BM_ViewPage(benchmark::State& st) {
  const std::vector<debug::ViewRun> runs{{"", "bench", long_trace()}};
  std::size_t bytes = 0;
  for (auto _ : st) {
    const std::string page = debug::view_page(runs);
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  st.counters["steps"] = static_cast<double>(long_trace().steps.size());
  st.counters["page_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ViewPage)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
