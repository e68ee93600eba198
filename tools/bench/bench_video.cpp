// Video benchmark: rendering plus H.264 encoding of a 30 s episode at
// 1280x720 (600 frames at 0.05 s steps), on one core: llvmpipe limited to one
// thread (LP_NUM_THREADS=1, set before the first GL context) and a one-thread
// encoder, timed as process CPU time. Target: at least real time, i.e. the
// counter x_realtime = 30 s / CPU seconds >= 1.
//   BM_Video30sSynthetic: the bench_render scene with 15 rivals driving
//     along the through road and the ego creeping up the stem, rays and
//     badges on (a busy frame every step).
//   BM_VideoEpisode: a real episode of the shipped world (MODIA, prior
//     model, rays and badges), however long it runs; x_realtime uses its length.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "agents/episode.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "render/scene_renderer.h"
#include "tools/bench/bench_scene.h"
#include "render/video.h"
#include "tools/experiment/episode_frames.h"
#include "worlds/world_file.h"

namespace {

using namespace efsim;

using bench::scene;

// The snapshot at step k (t = 0.05 k).
sim::Snapshot snapshot(int k) {
  const double t = 0.05 * k;
  sim::Snapshot snap;
  snap.t = t;
  snap.visibility = 0.5;
  sim::BodySnapshot ego;
  ego.role = sim::BodyRole::ego;
  ego.box = {{{1.75, -30 + std::min(25.0, t)}, std::numbers::pi / 2}, 4.5, 1.8};
  ego.speed = 1;
  snap.vehicles.push_back(ego);
  for (int i = 0; i < 15; ++i) {
    sim::BodySnapshot r;
    r.id = i + 1;
    r.role = sim::BodyRole::rival;
    r.behavior = i % 3;
    const double dir = i % 2 ? -1 : 1;
    r.box = {{{std::fmod(-45.0 + 7 * i + dir * 8 * t + 300, 120) - 60, i % 2 ? 1.75 : -1.75},
              i % 2 ? std::numbers::pi : 0.0}, 4.5, 1.8};
    r.perceived = i % 3 == 0;
    snap.vehicles.push_back(r);
  }
  const sim::Vec2 eye = ego.box.pose.p + sim::Vec2{0, 1};
  for (int i = 0; i < 50; ++i)
    snap.rays.push_back({eye, {-50.0 + 2 * i, i % 2 ? 1.75 : -1.75}, i < 20, {-5, -5}});
  return snap;
}

void BM_Video30sSynthetic(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "1", 1);
  render::SceneRenderer renderer(1280, 720);
  const auto s = scene();
  render::FrameOptions o;
  o.overlays = render::parse_overlays("rays,route,dcs");
  o.header = "bench   synthetic 30 s";
  o.ego_action = "edge (cruising)";
  for (int k = 1; k <= 15; ++k)
    o.badges.push_back({k, k % 3 ? "go" : "stop", "rv=at .62 blk=yes .81 los=no .55", k == 7});
  const auto path = std::filesystem::temp_directory_path() / "efsim_bench_video.mp4";
  std::string codec;
  for (auto _ : state) {
    render::VideoWriter video(path, 1280, 720);
    for (int k = 0; k < 600; ++k) video.add(renderer.render(s, snapshot(k), o));
    video.finish();
    codec = video.codec_name();
  }
  state.SetLabel(codec + ", " + std::to_string(std::filesystem::file_size(path) / 1024) + " KiB");
  state.counters["x_realtime"] =
      benchmark::Counter(30.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Video30sSynthetic)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime();

void BM_VideoEpisode(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "1", 1);
  // Run from the source tree (./worlds) or found beside this file.
  std::filesystem::path world = "worlds/t_intersection.xml";
  if (!std::filesystem::exists(world))
    world = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "worlds/t_intersection.xml";
  const auto scenario = worlds::load_world(world.string());
  const auto env = agents::select_environment(scenario, "no-high-normal");
  const auto pomdp = planner::make_stop_uncontrolled(planner::StopUncontrolledParams{});
  const auto policy = planner::solve_qmdp(pomdp);
  const auto path = std::filesystem::temp_directory_path() / "efsim_bench_episode.mp4";
  double seconds = 0;
  for (auto _ : state) {
    render::FrameOptions o;
    o.overlays = render::parse_overlays("rays,dcs");
    experiment::FrameCapture capture({}, 0, o);
    render::VideoWriter video(path, 1280, 720);
    capture.set_video(&video);
    agents::EpisodeOptions eo;
    eo.record_rays = true;
    const auto r = agents::run_episode(scenario, env, 1, pomdp, policy, eo, &capture);
    video.finish();
    seconds += r.metrics.total_time;
  }
  state.counters["episode_s"] = seconds / static_cast<double>(state.iterations());
  state.counters["x_realtime"] = benchmark::Counter(seconds, benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}
BENCHMARK(BM_VideoEpisode)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
