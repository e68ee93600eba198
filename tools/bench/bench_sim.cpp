// Cost of sim/'s per-step work in a T-intersection-like scene: 20 occluders
// (16 parked cars + 4 corner buildings) and N rivals on the roads.
//   BM_VisibilityRays/<method>/<N>  24 sight rays along the through road
//   BM_Detection/<method>/<N>       perceived_rivals() over every rival
//   BM_SimStep/<method>/<N>         the whole sim share of one 0.05 s step:
//                                   move N rivals + ego (set_pose), 24 sight
//                                   rays, detection, contacts(), nearest
//                                   centre + gap, one bicycle step
// method: 0 broadphase_analytic (default), 1 bullet rayTest, 2 brute_force.
// Counters: time_per_ray (CPU time / rays cast; read CPU, not wall, on a loaded machine), time_per_step (SI prefixes: n, u).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "sim/kinematic_bicycle.h"
#include "sim/raycaster.h"
#include "sim/world.h"

using namespace efsim::sim;

namespace {

struct Scene {
  World world;
  int ego = -1;
  std::vector<int> rivals;
  std::vector<Pose2> rival_pose;
  std::vector<double> rival_speed;
  std::vector<Vec2> samples;
  Eye eye;
};

// Through road along y = 0 (x -100..100), stem along x = 0 southwards.
Scene make_scene(int n_rivals, RayMethod m) {
  Scene s;
  s.world.set_ray_method(m);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 4; ++k) {  // 16 parked cars: both kerbs, both sides of the junction
    for (double side : {-1.0, 1.0}) {
      s.world.add_occluder({{{side * (12 + 6 * k), -5.2}, 0}, 4.5, 1.8}, 1.5, BodyRole::parked_car);
      s.world.add_occluder({{{side * (12 + 6 * k), 5.2}, 0}, 4.5, 1.8}, 1.5, BodyRole::parked_car);
    }
  }
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) s.world.add_occluder({{{sx * 20, sy * 20}, 0}, 22, 22}, 8.0, BodyRole::building);
  s.ego = s.world.add_vehicle({{{1.75, -10}, std::numbers::pi / 2}, 4.5, 1.8}, 1.5, BodyRole::ego);
  for (int i = 0; i < n_rivals; ++i) {
    Pose2 p;
    if (u(rng) < 0.75) {  // through road, either lane
      const bool east = u(rng) < 0.5;
      p = {{-90 + 180 * u(rng), east ? -1.75 : 1.75}, east ? 0.0 : std::numbers::pi};
    } else {  // stem, heading to the junction
      p = {{-1.75, -90 + 80 * u(rng)}, std::numbers::pi / 2};
    }
    s.rivals.push_back(s.world.add_vehicle({p, 4.5, 1.8}, 1.5, BodyRole::rival));
    s.rival_pose.push_back(p);
    s.rival_speed.push_back(5 + 20 * u(rng));
  }
  for (int k = 0; k < 24; ++k) s.samples.push_back({-57.5 + 5 * k, 0});
  s.eye = {{1.75, -8.5}, 1.2, s.ego};
  return s;
}

RayMethod method(const benchmark::State& st) { return static_cast<RayMethod>(st.range(0)); }

void BM_VisibilityRays(benchmark::State& st) {
  Scene s = make_scene(static_cast<int>(st.range(1)), method(st));
  RaycasterParams params;
  params.reuse_static_visibility = false;  // the eye stands still here: cast every time
  Raycaster rc(s.world, params);
  double frac = 0;
  for (auto _ : st) {
    frac += rc.visibility(s.eye, s.samples).fraction;
    benchmark::DoNotOptimize(frac);
  }
  st.counters["time_per_ray"] = benchmark::Counter(static_cast<double>(rc.rays_cast()),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["visibility"] = frac / st.iterations();
}

void BM_Detection(benchmark::State& st) {
  Scene s = make_scene(static_cast<int>(st.range(1)), method(st));
  Raycaster rc(s.world);
  std::size_t seen = 0;
  for (auto _ : st) {
    seen += rc.perceived_rivals(s.eye).size();
    benchmark::DoNotOptimize(seen);
  }
  st.counters["time_per_ray"] = benchmark::Counter(static_cast<double>(rc.rays_cast()),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["rays_per_call"] = static_cast<double>(rc.rays_cast()) / st.iterations();
  st.counters["perceived"] = static_cast<double>(seen) / st.iterations();
}

void BM_SimStep(benchmark::State& st) {
  Scene s = make_scene(static_cast<int>(st.range(1)), method(st));
  Raycaster rc(s.world);
  const BicycleParams bp;
  BicycleState ego;
  ego.pose = {{1.75, -12}, std::numbers::pi / 2};
  ego.speed = 2;
  const double dt = 0.05;
  std::vector<SightRay> rays;
  double sink = 0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < s.rivals.size(); ++i) {  // rivals drive along their heading, wrapping around
      Pose2& p = s.rival_pose[i];
      p.p = p.p + p.forward() * (s.rival_speed[i] * dt);
      if (std::abs(p.p.x) > 95 || p.p.y > 10) p.p = p.p - p.forward() * 170.0;
      s.world.set_pose(s.rivals[i], p);
    }
    ego = step(ego, 0.5, 0, dt, bp);
    if (ego.pose.p.y > -6) ego.pose.p.y = -14;  // creep back and forth at the stop line
    s.world.set_pose(s.ego, center_pose(ego, bp));
    s.eye.p = center_pose(ego, bp).p;
    sink += rc.visibility(s.eye, s.samples, &rays).fraction;
    sink += static_cast<double>(rc.perceived_rivals(s.eye).size());
    sink += static_cast<double>(s.world.contacts().size());
    sink += s.world.nearest_center(s.ego, BodyRole::rival).distance;
    sink += s.world.nearest_gap(s.ego, BodyRole::rival).distance;
    benchmark::DoNotOptimize(sink);
  }
  st.counters["time_per_step"] = benchmark::Counter(static_cast<double>(st.iterations()),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["rays_per_step"] = static_cast<double>(rc.rays_cast()) / st.iterations();
}

void BM_Contacts(benchmark::State& st) {
  Scene s = make_scene(static_cast<int>(st.range(0)), RayMethod::broadphase_analytic);
  std::size_t n = 0;
  for (auto _ : st) {
    s.world.set_pose(s.rivals[0], s.rival_pose[0]);  // something moved, as in an episode
    n += s.world.contacts().size();
    benchmark::DoNotOptimize(n);
  }
}

void BM_BicycleStep(benchmark::State& st) {
  const BicycleParams bp;
  BicycleState s;
  s.speed = 7;
  for (auto _ : st) {
    s = step(s, 0.1, 0.05, 0.05, bp);
    benchmark::DoNotOptimize(s);
  }
}

void methods_and_density(benchmark::internal::Benchmark* b) {
  for (int m : {0, 1, 2})
    for (int n : {5, 15, 40}) b->Args({m, n});
}

}  // namespace

BENCHMARK(BM_VisibilityRays)->Apply(methods_and_density);
BENCHMARK(BM_Detection)->Apply(methods_and_density);
BENCHMARK(BM_SimStep)->Apply(methods_and_density)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Contacts)->Arg(5)->Arg(15)->Arg(40);
BENCHMARK(BM_BicycleStep);
BENCHMARK_MAIN();
