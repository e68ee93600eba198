// The synthetic T-intersection scene shared by the render and video
// benchmarks (lanes, stop line, junction box, eight parked cars and two
// buildings hiding the through road), so both time the same picture.
#pragma once
#include "sim/snapshot.h"

namespace efsim::bench {

inline sim::StaticScene scene() {
  sim::StaticScene s;
  s.lanes.push_back({{{-60, -1.75}, {60, -1.75}}, 3.5});
  s.lanes.push_back({{{60, 1.75}, {-60, 1.75}}, 3.5});
  s.lanes.push_back({{{1.75, -60}, {1.75, -3.5}}, 3.5});
  s.lanes.push_back({{{-1.75, -3.5}, {-1.75, -60}}, 3.5});
  s.stop_line_a = {0, -4};
  s.stop_line_b = {3.5, -4};
  s.junction = {{{0, 0}, 0}, 7, 7};
  for (int k = 0; k < 8; ++k) {
    sim::BodySnapshot car;
    car.role = sim::BodyRole::parked_car;
    car.box = {{{-8.0 - 6 * k, -5.5}, 0}, 4.5, 1.8};
    s.occluders.push_back(car);
  }
  for (double x : {-20.0, 20.0}) {
    sim::BodySnapshot b;
    b.role = sim::BodyRole::building;
    b.box = {{{x, -18}, 0}, 20, 16};
    b.height = 10;
    s.occluders.push_back(b);
  }
  s.ego_route = {{1.75, -40}, {1.75, -4}, {0, 1.75}, {-40, 1.75}};
  s.extent = 50;
  return s;
}

}  // namespace efsim::bench
