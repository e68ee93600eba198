// Perception labels and blocking derived from the route conflict areas
// (agents/route_conflicts.h, agents/perception.h), on the paper's T (left and
// right turn), the T rotated by 30°, a wide road and the four-way world.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "agents/perception.h"
#include "agents/route_conflicts.h"
#include "worlds/world_file.h"

using namespace efsim;
using planner::Position;

namespace {

const std::string kT = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
const std::string kFourWay = std::string(EFSIM_SOURCE_DIR) + "/worlds/four_way_stop.xml";

int route_index(const agents::Scenario& sc, const std::string& id) {
  for (std::size_t i = 0; i < sc.rival_routes.size(); ++i)
    if (sc.rival_routes[i].id == id) return static_cast<int>(i);
  FAIL("no rival route " << id);
  return -1;
}

// The ego's label with its centre at arc length s (what Perception computes).
Position ego_label(const agents::Scenario& sc, const agents::RouteConflicts& c, double s) {
  const double at_from = c.ego_line_s - 0.5 * sc.ego.length_m - sc.perception.ego_at_distance_m;
  return agents::position_label(s, at_from, agents::ego_region(c, sc.ego.length_m));
}
Position rival_label(const agents::Scenario& sc, const agents::RouteConflicts& c, int route, double s) {
  const auto region = agents::rival_region(c, route);
  return agents::position_label(s, region.enter - sc.perception.at_distance_m, region);
}
// Centre arc length of the ego with its front `past` metres past the stop line.
double front_past_line(const agents::Scenario& sc, const agents::RouteConflicts& c, double past) {
  return c.ego_line_s - 0.5 * sc.ego.length_m + past;
}
double go_mps(const agents::Scenario& sc) { return sc.ego.go_speed_kmh / 3.6; }

sim::Vec2 rot(sim::Vec2 p, double a) { return {p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a)}; }

}  // namespace

TEST_CASE("route conflicts: computed once when the world loads, recomputed for an edited scenario") {
  auto sc = worlds::load_world(kT);
  REQUIRE(sc.conflicts);
  CHECK(agents::route_conflicts(sc) == sc.conflicts);  // shared, not recomputed
  REQUIRE(sc.conflicts->has_ego);
  CHECK(sc.conflicts->with_ego.size() == sc.rival_routes.size());
  sc.ego.route = "ego_right";
  const auto other = agents::route_conflicts(sc);
  CHECK(other != sc.conflicts);
  CHECK(other->matches(sc));
  CHECK_FALSE(sc.conflicts->matches(sc));
}

TEST_CASE("route conflicts: the paper's left turn, a rival standing in the ego's turning path is blocking") {
  const auto sc = worlds::load_world(kT);
  const auto& c = *sc.conflicts;
  const double at_line = front_past_line(sc, c, 0);
  // West_straight runs x = 100 -> -100 at y = 1.75 (s = 100 - x). A rival
  // standing at x = -1 is where the ego's left turn crosses the westbound
  // lane, 7.75 m left of straight ahead: the old 2 m box in front never saw it.
  const int west = route_index(sc, "west_straight");
  REQUIRE(c.with_ego[west].any);
  CHECK(agents::blocking(c.with_ego[west], 101, 0, at_line, go_mps(sc)));
  // Standing 30 m upstream it waits: not blocking; at 8 m/s (the ego needs
  // (ego_exit - s) / 6.94 s to cross) it reaches the area first: blocking.
  CHECK_FALSE(agents::blocking(c.with_ego[west], 70, 0, at_line, go_mps(sc)));
  const double crossing = (c.with_ego[west].ego_exit - at_line) / go_mps(sc);
  const double to_area = c.with_ego[west].rival_enter - 70;
  CHECK(agents::blocking(c.with_ego[west], 70, 1.01 * to_area / crossing, at_line, go_mps(sc)));
  CHECK_FALSE(agents::blocking(c.with_ego[west], 70, 0.99 * to_area / crossing, at_line, go_mps(sc)));
  // Once the ego is past the area nothing there blocks it.
  CHECK_FALSE(agents::blocking(c.with_ego[west], 101, 0, c.with_ego[west].ego_exit + 0.1, go_mps(sc)));
  // The eastbound lane (y = -1.75, footprint to y = -0.85 - 1.8 = -2.65) is
  // the first conflict: the ego is inside once its front reaches y = -2.65,
  // 3.35 m past the line (the box edge was at 2.5 m), "at" before.
  CHECK(ego_label(sc, c, front_past_line(sc, c, -2)) == Position::before);
  CHECK(ego_label(sc, c, front_past_line(sc, c, -1)) == Position::at);
  CHECK(ego_label(sc, c, front_past_line(sc, c, 3.2)) == Position::at);
  CHECK(ego_label(sc, c, front_past_line(sc, c, 3.5)) == Position::inside);
  CHECK(agents::ego_region(c, sc.ego.length_m).enter == doctest::Approx(front_past_line(sc, c, 3.35)).epsilon(0.005));
  // After: past every conflict area and the junction box (unchanged here).
  CHECK(agents::ego_region(c, sc.ego.length_m).exit == doctest::Approx(c.ego_box.exit));
}

TEST_CASE("route conflicts: a right turn, the rival it merges in front of is blocking, labels follow its own path") {
  auto sc = worlds::load_world(kT);
  sc.ego.route = "ego_right";
  const auto cp = agents::route_conflicts(sc);
  const auto& c = *cp;
  REQUIRE(c.has_ego);
  const int east = route_index(sc, "east_straight");
  REQUIRE(c.with_ego[east].any);
  // A rival standing on the eastbound lane at x = 5 (s = 105) is in the
  // ego's turn, right of straight ahead.
  const double at_line = front_past_line(sc, c, 0);
  CHECK(agents::blocking(c.with_ego[east], 105, 0, at_line, go_mps(sc)));
  // One at x = 20, beyond where the ego has straightened out: car following, not blocking.
  CHECK_FALSE(agents::blocking(c.with_ego[east], 120, 0, at_line, go_mps(sc)));
  // The ego route's line is 0.75 m before its arc: just past it the ego is "at".
  CHECK(ego_label(sc, c, front_past_line(sc, c, 0.5)) == Position::at);
  CHECK(ego_label(sc, c, c.with_ego[east].ego_enter + 0.05) == Position::inside);
  // A rival's region is its conflict area joined with its box span.
  CHECK(rival_label(sc, c, east, agents::rival_region(c, east).enter - 11) == Position::before);
  CHECK(rival_label(sc, c, east, c.rival_box[east].enter - 1) == Position::at);
  CHECK(rival_label(sc, c, east, 105) == Position::inside);
}

TEST_CASE("route conflicts: the T rotated by 30° gives the same conflict areas") {
  const auto sc = worlds::load_world(kT);
  auto r = sc;
  const double a = 30 * 3.14159265358979 / 180;
  for (auto* routes : {&r.ego_routes, &r.rival_routes})
    for (auto& route : *routes)
      for (auto& p : route.points) p = rot(p, a);
  r.junction.pose.p = rot(r.junction.pose.p, a);
  r.junction.pose.yaw += a;
  r.stop_line_a = rot(r.stop_line_a, a);
  r.stop_line_b = rot(r.stop_line_b, a);
  const auto rc = agents::route_conflicts(r);
  REQUIRE(rc != sc.conflicts);
  const auto& c0 = *sc.conflicts;
  const auto& c1 = *rc;
  REQUIRE(c1.has_ego);
  CHECK(c1.ego_line_s == doctest::Approx(c0.ego_line_s));
  for (std::size_t i = 0; i < c0.with_ego.size(); ++i) {
    CAPTURE(sc.rival_routes[i].id);
    CHECK(c1.with_ego[i].any == c0.with_ego[i].any);
    if (!c0.with_ego[i].any) continue;
    // Sampled every 0.1 m: equal within two samples.
    CHECK(std::abs(c1.with_ego[i].ego_enter - c0.with_ego[i].ego_enter) <= 0.2);
    CHECK(std::abs(c1.with_ego[i].ego_exit - c0.with_ego[i].ego_exit) <= 0.2);
    CHECK(std::abs(c1.with_ego[i].rival_enter - c0.with_ego[i].rival_enter) <= 0.2);
    CHECK(std::abs(c1.with_ego[i].rival_exit - c0.with_ego[i].rival_exit) <= 0.2);
  }
  for (double past : {-1.0, 0.5, 3.2, 3.5, 12.0})
    CHECK(ego_label(r, c1, front_past_line(r, c1, past)) == ego_label(sc, c0, front_past_line(sc, c0, past)));
  const int west = route_index(sc, "west_straight");
  CHECK(agents::blocking(c1.with_ego[west], 101, 0, front_past_line(r, c1, 0), go_mps(r)));
}

TEST_CASE("route conflicts: a wide road, the labels follow the outer lane without retuning the box") {
  // The paper's T with a second eastbound lane outside (y = -5.25) and the
  // stop line moved back to y = -9.5; the 7 m junction box is left as it is
  // and does not reach the outer lane.
  auto sc = worlds::load_world(kT);
  agents::RouteDesc outer;
  outer.id = "east_outer";
  outer.points = {{-100, -5.25}, {100, -5.25}};
  sc.rival_routes.push_back(outer);
  sc.stop_line_a = {0, -9.5};
  sc.stop_line_b = {3.5, -9.5};
  const auto cp = agents::route_conflicts(sc);
  const auto& c = *cp;
  REQUIRE(c.has_ego);
  const int o = static_cast<int>(sc.rival_routes.size()) - 1;
  CHECK_FALSE(c.rival_box[o].crosses);
  REQUIRE(c.with_ego[o].any);
  // The ego (up x = 1.75 from y = -40) reaches the outer lane's footprint
  // (y >= -5.25 - 0.9 - 0.9) with its centre at y = -6.15 - 2.25 = -8.4.
  CHECK(c.with_ego[o].ego_enter == doctest::Approx(40 - 8.4).epsilon(0.005));
  CHECK(agents::ego_region(c, sc.ego.length_m).enter == doctest::Approx(40 - 8.4).epsilon(0.005));
  CHECK(ego_label(sc, c, front_past_line(sc, c, 1)) == Position::at);
  CHECK(ego_label(sc, c, front_past_line(sc, c, 3.5)) == Position::inside);  // front at y = -6
  // A rival standing in the outer lane in front of the ego: inside and blocking.
  CHECK(rival_label(sc, c, o, 101.75) == Position::inside);
  CHECK(agents::blocking(c.with_ego[o], 101.75, 0, front_past_line(sc, c, 0), go_mps(sc)));
  CHECK(rival_label(sc, c, o, 101.75 + 10) == Position::after);
}

TEST_CASE("route conflicts: the four-way world, the ego just past its stop line is at, not inside") {
  const auto sc = worlds::load_world(kFourWay);
  const auto& c = *sc.conflicts;
  REQUIRE(c.has_ego);
  // The line is at the junction shape's edge: the box began there, and the
  // box-based label was "inside" 2.25 m of creeping past it.
  CHECK(c.ego_box.enter <= front_past_line(sc, c, 0) + 0.1);
  CHECK(ego_label(sc, c, front_past_line(sc, c, 0.5)) == Position::at);
  CHECK(ego_label(sc, c, front_past_line(sc, c, 1.5)) == Position::at);
  const auto region = agents::ego_region(c, sc.ego.length_m);
  CHECK(region.enter > front_past_line(sc, c, 1.5));
  CHECK(ego_label(sc, c, region.enter + 0.05) == Position::inside);
  CHECK(ego_label(sc, c, region.exit + 0.05) == Position::after);
  // Every crossing route: a rival standing in the middle of its conflict
  // area blocks the ego at the line; one standing 20 m before it does not.
  int crossing = 0;
  for (std::size_t i = 0; i < c.with_ego.size(); ++i) {
    const auto& rc = c.with_ego[i];
    if (!rc.any) continue;
    ++crossing;
    CAPTURE(sc.rival_routes[i].id);
    CHECK(agents::blocking(rc, 0.5 * (rc.rival_enter + rc.rival_exit), 0, front_past_line(sc, c, 0), go_mps(sc)));
    CHECK_FALSE(agents::blocking(rc, rc.rival_enter - 20, 0, front_past_line(sc, c, 0), go_mps(sc)));
  }
  CHECK(crossing >= 4);
}
