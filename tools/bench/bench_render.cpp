// Render benchmarks: one top-down 1280x720 frame of a T-intersection snapshot
// (GL draw + read-back + flip, then the text overlays), and PNG encoding of
// that frame (fast and default zlib settings). Target: frame <= 15 ms. The
// frame has 15 DCs, so badge choice and placement are part of the time.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>

#include "render/image.h"
#include "render/scene_renderer.h"
#include "tools/bench/bench_scene.h"

namespace {

using namespace efsim;

using bench::scene;

sim::Snapshot snapshot() {
  sim::Snapshot snap;
  snap.t = 6.3;
  sim::BodySnapshot ego;
  ego.role = sim::BodyRole::ego;
  ego.box = {{{1.75, -8}, std::numbers::pi / 2}, 4.5, 1.8};
  snap.vehicles.push_back(ego);
  for (int k = 0; k < 15; ++k) {  // a "high density" frame
    sim::BodySnapshot r;
    r.id = k + 1;
    r.role = sim::BodyRole::rival;
    r.behavior = k % 3;
    r.box = {{{-45.0 + 7 * k, k % 2 ? 1.75 : -1.75}, k % 2 ? std::numbers::pi : 0.0}, 4.5, 1.8};
    r.perceived = k % 3 == 0;  // some ringed
    snap.vehicles.push_back(r);
  }
  for (int k = 0; k < 50; ++k)
    snap.rays.push_back({{1.75, -7}, {-50.0 + 2 * k, k % 2 ? 1.75 : -1.75}, k < 20, {-5, -5}});
  return snap;
}

render::FrameOptions options() {
  render::FrameOptions o;
  o.overlays = render::parse_overlays("rays,route,dcs");
  o.ego_action = "edge";
  // A DC per rival (15): the badge choice and placement run over all of them.
  for (int k = 1; k <= 15; ++k)
    o.badges.push_back({k, k % 3 ? "go" : "stop", "rv=at .62 blk=yes .81 los=no .55", k == 7});
  return o;
}

void BM_TopdownFrame1280x720(benchmark::State& state) {
  render::SceneRenderer renderer(1280, 720);
  const auto s = scene();
  const auto snap = snapshot();
  const auto o = options();
  for (auto _ : state) {
    auto img = renderer.render(s, snap, o);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}
BENCHMARK(BM_TopdownFrame1280x720)->Unit(benchmark::kMillisecond);

void BM_ChaseFrame1280x720(benchmark::State& state) {
  render::SceneRenderer renderer(1280, 720);
  const auto s = scene();
  const auto snap = snapshot();
  auto o = options();
  o.view = render::View::chase;
  for (auto _ : state) {
    auto img = renderer.render(s, snap, o);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}
BENCHMARK(BM_ChaseFrame1280x720)->Unit(benchmark::kMillisecond);

void BM_PngEncode1280x720(benchmark::State& state) {
  render::SceneRenderer renderer(1280, 720);
  const auto img = renderer.render(scene(), snapshot(), options());
  const auto path = std::filesystem::temp_directory_path() / "efsim_bench_render.png";
  const bool fast = state.range(0) != 0;
  for (auto _ : state) render::write_png(path, img, fast);
  state.SetLabel(fast ? "fast" : "default");
  std::filesystem::remove(path);
}
BENCHMARK(BM_PngEncode1280x720)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
