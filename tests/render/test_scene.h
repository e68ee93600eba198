// A hand-made T-intersection snapshot for render tests: through road along x,
// the stem from the south, the ego on the stem heading north, one parked car
// beside the stem (off the road), one building at the south-west corner, and
// one normal rival on the through road.
#pragma once
#include <numbers>

#include "sim/snapshot.h"

namespace efsim::test {

inline sim::StaticScene make_scene(bool occluders = true) {
  sim::StaticScene s;
  s.lanes.push_back({{{-60, -1.75}, {60, -1.75}}, 3.5});
  s.lanes.push_back({{{60, 1.75}, {-60, 1.75}}, 3.5});
  s.lanes.push_back({{{1.75, -60}, {1.75, -3.5}}, 3.5});
  s.lanes.push_back({{{-1.75, -3.5}, {-1.75, -60}}, 3.5});
  s.stop_line_a = {0, -4.0};
  s.stop_line_b = {3.5, -4.0};
  s.junction = {{{0, 0}, 0}, 7, 7};
  if (occluders) {
    sim::BodySnapshot car;
    car.id = 100;
    car.role = sim::BodyRole::parked_car;
    car.box = {{{-6, -12}, std::numbers::pi / 2}, 4.5, 1.8};
    car.height = 1.5;
    s.occluders.push_back(car);
    sim::BodySnapshot b;
    b.id = 101;
    b.role = sim::BodyRole::building;
    b.box = {{{-20, -20}, 0}, 16, 16};
    b.height = 9;
    s.occluders.push_back(b);
  }
  s.ego_route = {{1.75, -40}, {1.75, -4}, {0, 1.75}, {-40, 1.75}};
  s.extent = 40;
  return s;
}

inline sim::Snapshot make_snapshot() {
  sim::Snapshot snap;
  snap.t = 6.3;
  snap.visibility = 0.42;
  sim::BodySnapshot ego;
  ego.id = 0;
  ego.role = sim::BodyRole::ego;
  ego.box = {{{1.75, -10}, std::numbers::pi / 2}, 4.5, 1.8};
  snap.vehicles.push_back(ego);
  sim::BodySnapshot rival;
  rival.id = 3;
  rival.role = sim::BodyRole::rival;
  rival.behavior = 1;
  rival.box = {{{-25, 1.75}, 0}, 4.5, 1.8};
  rival.perceived = true;
  snap.vehicles.push_back(rival);
  snap.rays.push_back({{1.75, -9}, {-30, 1.75}, true, {-12, -6}});
  snap.rays.push_back({{1.75, -9}, {30, -1.75}, false, {}});
  return snap;
}

}  // namespace efsim::test
