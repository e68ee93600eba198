// Reading and solving a large sparse .pomdp (issue 10): a 20,000-state,
// 2-action, 20,000-observation identity model written entry by entry, as a
// generator or another tool would write it (120,000 T and O lines). Before
// the sparse reader this took 53 s and 9.4 GB. Target: parse + QMDP solve
// well under 1 s and peak RSS under 100 MB (reported as the peak_rss_MB
// counter: the process's maximum resident size, file text included).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <string>

#include "planner/pomdp_file.h"
#include "planner/qmdp.h"

using namespace efsim::planner;

namespace {

constexpr int kStates = 20000;

const std::string& identity_text() {
  static const std::string text = [] {
    std::string t = "discount: 0.95\nvalues: reward\nstates: " + std::to_string(kStates) +
                    "\nactions: stay go\nobservations: " + std::to_string(kStates) + "\n";
    for (const char* a : {"stay", "go"})
      for (int s = 0; s < kStates; ++s) {
        const std::string n = std::to_string(s);
        t += std::string("T: ") + a + " : " + n + " : " + n + " 1.0\n";
        t += std::string("O: ") + a + " : " + n + " : " + n + " 1.0\n";
      }
    t += "R: go : 0 : * : * 1\n";
    return t;
  }();
  return text;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void BM_ParseIdentity20k(benchmark::State& state) {
  const std::string& text = identity_text();
  for (auto _ : state) {
    Pomdp m = parse_pomdp(text, "identity20k.pomdp");
    benchmark::DoNotOptimize(m);
  }
  state.counters["peak_rss_MB"] = peak_rss_mb();
  state.counters["file_MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_ParseIdentity20k)->Unit(benchmark::kMillisecond);

void BM_ParseAndSolveIdentity20k(benchmark::State& state) {
  const std::string& text = identity_text();
  for (auto _ : state) {
    const Pomdp m = parse_pomdp(text, "identity20k.pomdp");
    QmdpPolicy p = solve_qmdp(m);
    benchmark::DoNotOptimize(p);
  }
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_ParseAndSolveIdentity20k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
