// Rival traffic reacting to the ego (moved from tests/worlds/world_test.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "agents/traffic.h"
#include "sim/world.h"
#include "worlds/world_file.h"

using namespace efsim;

// A hand-made scene on the shipped world: rivals on the eastbound through
// lane (route east_straight, from x = -100), the ego's footprint standing in
// that lane at x = -40 (a car stopped in their path).

TEST_CASE("traffic: a rival stops short of the ego standing in its lane, the next one stops behind it") {
  const auto sc = worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml");
  const auto env = agents::select_environment(sc, "yes-low-normal");  // IDM s0 = 2 m, b = 2, max braking 6
  sim::World world;
  agents::Obstacle ego;
  ego.box.pose = {{-40, -1.75}, 0};
  ego.box.length = 4.5;
  ego.box.width = 1.8;
  ego.id = world.add_vehicle(ego.box, 1.5, sim::BodyRole::ego);
  agents::Traffic traffic(sc, env.behavior, 0, world);
  traffic.add_rival(0, 30, 6.5, 6.5);  // front rival: centre at x = -70, 27.75 m of gap to the ego
  traffic.add_rival(0, 18, 6.5, 6.5);  // follower 12 m behind it (7.5 m bumper to bumper)
  REQUIRE(traffic.routes()[0].pose_at(30).p.x == doctest::Approx(-70));
  agents::Rng rng(1);
  double min_acc_front = 0, min_acc_back = 0, min_gap_front = 1e9, min_gap_back = 1e9;
  for (int k = 0; k < 600; ++k) {  // 30 s
    traffic.step(k * 0.05, 0.05, rng, ego);
    REQUIRE(traffic.rivals().size() == 2);
    const auto& a = traffic.rivals()[0];
    const auto& b = traffic.rivals()[1];
    min_acc_front = std::min(min_acc_front, a.accel);
    min_acc_back = std::min(min_acc_back, b.accel);
    min_gap_front = std::min(min_gap_front, sim::gap(a.box, ego.box));
    min_gap_back = std::min(min_gap_back, sim::gap(b.box, a.box));
  }
  const auto& a = traffic.rivals()[0];
  const auto& b = traffic.rivals()[1];
  // Both come to a stop, without touching, and not far short of the obstacle
  // (IDM standstill gap s0 = 2 m).
  CHECK(a.speed < 0.05);
  CHECK(b.speed < 0.05);
  CHECK(min_gap_front > 0.5);
  CHECK(min_gap_back > 0.5);
  CHECK(sim::gap(a.box, ego.box) < 3.0);
  CHECK(sim::gap(b.box, a.box) < 3.0);
  // They had to brake for it: a free-road IDM never decelerates at v = v0.
  CHECK(min_acc_front < -1.0);
  CHECK(min_acc_back < -1.0);
  CHECK(min_acc_front >= -6.0 - 1e-9);  // never beyond the behavior's max braking
}

TEST_CASE("traffic: a rival yields to an ego pulling out into its lane only if it can still stop") {
  const auto sc = worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml");
  const auto env = agents::select_environment(sc, "yes-low-normal");
  const sim::Polyline ego_route(sc.ego_route().points);
  for (double gap : {37.75, 1.0}) {  // front this far before the zone at 6.5 m/s: stops in 3.5 m at 6 m/s^2, or cannot
    sim::World world;
    agents::Obstacle ego;
    ego.box.pose = {{1.75, -8.25}, 1.5707963};  // front bumper at the stop line (y = -6)
    ego.box.length = 4.5;
    ego.box.width = 1.8;
    ego.id = world.add_vehicle(ego.box, 1.5, sim::BodyRole::ego);
    ego.route_s = ego_route.project(ego.box.pose.p);
    ego.pulling_out = true;
    agents::Traffic traffic(sc, env.behavior, 0, world);
    traffic.set_ego_path(ego_route, 4.5, 1.8, ego.route_s + 2.25);
    const auto zone = traffic.conflict_zone(0);
    REQUIRE(zone.second > 0);
    // The eastbound lane's conflict zone starts before the junction box (box edge x = -3.5).
    CHECK(zone.second - 100 < -3.5 + 1e-9);
    traffic.add_rival(0, zone.second - 2.25 - gap, 6.5, 6.5);
    const int id = traffic.rivals()[0].id;
    agents::Rng rng(1);
    for (int k = 0; k < 400; ++k) traffic.step(k * 0.05, 0.05, rng, ego);
    // Gone through and off the map (a respawned rival is a new body).
    const bool passed = traffic.rivals().empty() || traffic.rivals()[0].id != id;
    if (gap > 10) {
      REQUIRE(!traffic.rivals().empty());
      CHECK(traffic.rivals()[0].speed < 0.05);
      CHECK(traffic.rivals()[0].s + 2.25 <= zone.second + 1e-6);  // front short of the zone
    } else {
      CHECK(passed);  // too close to stop: it carries on through the junction
    }
  }
}

