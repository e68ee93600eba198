// Conflict metrics (agents/conflict_metrics.h) on hand-placed vehicles with
// hand-computed TTC and PET.
#include <doctest/doctest.h>

#include <cmath>

#include "agents/conflict_metrics.h"

using namespace efsim;
using agents::PathState;

namespace {
// Ego drives north along x = 0 from y = -50; the rival east along y = 0 from x = -50.
const sim::Polyline kEgo({{0, -50}, {0, 50}});
const sim::Polyline kCross({{-50, 0}, {50, 0}});
const sim::Polyline kParallel({{3.5, -50}, {3.5, 50}});  // the adjacent lane: never meets
PathState ego_at(double s, double v) { return {-1, -1, s, v, 4.5, 2.0}; }
PathState rival_at(int id, int route, double s, double v) { return {id, route, s, v, 4.5, 2.0}; }
}  // namespace

TEST_CASE("conflict point: crossing paths meet where they cross, parallel lanes never") {
  const auto p = agents::conflict_point(kEgo, kCross, 1.0);
  CHECK(p.any);
  // First ego sample (every 0.25 m) within 1 m of y = 0 is y = -1 (s = 49); its projection x = 0 (s = 50).
  CHECK(p.ego_s == doctest::Approx(49));
  CHECK(p.rival_s == doctest::Approx(50));
  CHECK_FALSE(agents::conflict_point(kEgo, kParallel, 1.0).any);
}

TEST_CASE("time to collision at one step: constant speeds along the paths") {
  // Conflict point at c = 50 on both paths; h = 4.5/2 + 2/2 = 3.25 m.
  // Ego 20 m before it at 5 m/s: occupies [(50-3.25-30)/5, (50+3.25-30)/5] = [3.35, 4.65] s.
  // Rival 35 m before at 10 m/s: [(50-3.25-15)/10, (53.25-15)/10] = [3.175, 3.825] s -> overlap, TTC 3.35.
  CHECK(agents::time_to_collision(ego_at(30, 5), 50, rival_at(1, 0, 15, 10), 50) == doctest::Approx(3.35));
  // The ego standing still before the point: no collision whatever comes.
  CHECK(std::isinf(agents::time_to_collision(ego_at(30, 0), 50, rival_at(1, 0, 15, 10), 50)));
  // Rival gone through before the ego arrives: [0.075, 0.725] s vs [3.35, 4.65] s.
  CHECK(std::isinf(agents::time_to_collision(ego_at(30, 5), 50, rival_at(1, 0, 46, 10), 50)));
  // Both in the zone now: 0.
  CHECK(agents::time_to_collision(ego_at(49, 1), 50, rival_at(1, 0, 51, 1), 50) == doctest::Approx(0));
  // Rival past the point: none.
  CHECK(std::isinf(agents::time_to_collision(ego_at(30, 5), 50, rival_at(1, 0, 54, 10), 50)));
}

TEST_CASE("monitor: PET from occupancy times, the adjacent lane does not count, caps") {
  agents::ConflictMonitor m(kEgo, {kCross, kParallel});
  REQUIRE(m.points().size() == 2);
  // Ego points: c_e = 49 (route 0). Rival on route 0 crosses first, the ego
  // follows; a rival in the parallel lane drives right beside the ego.
  // Rival occupies c_r = 50 ± 3.25 while s in [46.75, 53.25]; ego while s in [45.75, 52.25].
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    const double rs = 40 + 10 * t;   // in the zone from t = 0.675 to 1.325 s -> sampled 0.7 .. 1.3
    const double es = 30 + 5 * t;    // in the zone from t = 3.15 to 4.45 s -> sampled 3.2 .. 4.4
    m.observe(t, ego_at(es, 5), {rival_at(7, 0, rs, 10), rival_at(8, 1, es, 5)});
  }
  const auto r = m.result();
  CHECK(r.min_pet == doctest::Approx(3.2 - 1.3));
  // TTC: the two occupancy intervals never overlap ([0.675,1.325] vs [3.15,4.45]) -> capped at 10.
  CHECK(r.min_ttc == doctest::Approx(10));
  CHECK(r.conflict_rivals == 0);

  agents::ConflictMonitor hit(kEgo, {kCross});
  // A rival timed to arrive with the ego: ego s = 30 at 5 m/s, rival s = 15 at 10 m/s (TTC 3.35 s at t = 0).
  hit.observe(0, ego_at(30, 5), {rival_at(3, 0, 15, 10)});
  // In the monitor c_e = 49 (the first ego sample within 1 m), c_r = 50.
  // t = 0: ego enters at (49 - 3.25 - 30)/5 = 3.15 s, rival at (50 - 3.25 - 15)/10 = 3.175 s -> 3.175.
  // t = 1: ego (49 - 3.25 - 35)/5 = 2.15, rival (46.75 - 25)/10 = 2.175 (exits 2.825) -> 2.175.
  hit.observe(1, ego_at(35, 5), {rival_at(3, 0, 25, 10)});
  const auto h = hit.result();
  CHECK(h.min_ttc == doctest::Approx(2.175));
  CHECK(h.conflict_rivals == 1);
  CHECK(h.min_pet == doctest::Approx(10));  // neither occupied the point yet
}
