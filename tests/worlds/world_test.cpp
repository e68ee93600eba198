// The world file loader (geometry, every bad-input class) and closed-loop
// episodes on the shipped T-intersection.
#include <doctest/doctest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "agents/episode.h"
#include "agents/perception.h"
#include "agents/traffic.h"
#include "sim/world.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

static std::string error_of(const std::string& xml) {
  try {
    worlds::parse_world(xml, "w.xml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

static const char* kMinimal = R"(<world name="m">
<junction x="0" y="0" length="7" width="7"/>
<stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>
<routes><route id="ego_left" role="ego"><point x="1.75" y="-40"/><point x="1.75" y="10"/></route>
<route id="r" role="rival" weight="0.5"><point x="-50" y="-1.75"/><point x="50" y="-1.75"/></route></routes>
<environments><density name="low" vehicles="5"/><behavior name="normal"/></environments>
</world>)";

TEST_CASE("the shipped world: junction, stop line, routes, presets") {
  const auto sc = worlds::load_world(kWorld);
  CHECK(sc.junction.length == doctest::Approx(7));
  CHECK(sc.stop_line_a.y == doctest::Approx(-6));
  CHECK(sc.stop_line_b.x == doctest::Approx(3.5));
  CHECK(sc.ego_route().id == "ego_left");
  CHECK(sc.rival_routes.size() == 4);
  CHECK(sc.densities.at(2).vehicles == 40);
  CHECK(sc.behaviors.at(2).speed_min_kmh == doctest::Approx(80));
  CHECK(agents::environment_names(sc).size() == 18);
  CHECK(agents::environment_names(sc)[1] == "no-low-normal");
  CHECK(sc.occluders.size() == 6);
  CHECK(sc.perception.visibility_threshold == doctest::Approx(0.4));
}

TEST_CASE("a minimal world loads with the documented defaults") {
  const auto sc = worlds::parse_world(kMinimal, "m.xml");
  CHECK(sc.episode.dt_s == doctest::Approx(0.05));
  CHECK(sc.perception.sensor_range_m == doctest::Approx(50));
  CHECK(sc.rival_routes[0].weight == doctest::Approx(0.5));
  CHECK(sc.rival_routes[0].width == doctest::Approx(2.8));  // worlds/README.md: route width (2.8)
}

TEST_CASE("bad world files name file, line, element and attribute") {
  std::string m = kMinimal;
  CHECK(error_of("<world><junction x=\"0\"</world>").find("w.xml:1: malformed XML") == 0);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = m;
    s.replace(s.find(from), from.size(), to);
    return error_of(s);
  };
  CHECK(with("<junction", "<bogus/><junction").find("w.xml:2: unknown element <bogus> in <world>") == 0);
  // Children of leaf elements are not silently ignored either.
  CHECK(with("width=\"7\"/>", "width=\"7\"><bogus/></junction>").find("w.xml:2: unknown element <bogus> in <junction>") == 0);
  CHECK(with("<point x=\"-50\" y=\"-1.75\"/>", "<point x=\"-50\" y=\"-1.75\"><arc/></point>").find("w.xml:5: unknown element <arc> in <point>") == 0);
  CHECK(with("length=\"7\"", "length=\"7\" colour=\"red\"").find("w.xml:2: unknown attribute 'colour' on <junction>") == 0);
  CHECK(with("length=\"7\"", "length=\"-7\"").find("w.xml:2: <junction> attribute 'length': must be > 0, got -7") == 0);
  CHECK(with("weight=\"0.5\"", "weight=\"1.5\"").find("w.xml:5: <route> attribute 'weight': must be a probability in [0,1], got 1.5") == 0);
  CHECK(with("<point x=\"-50\" y=\"-1.75\"/><point x=\"50\" y=\"-1.75\"/>", "").find("w.xml:5: <route id='r'>: empty route") == 0);
  CHECK(with("<point x=\"50\" y=\"-1.75\"/></route>", "<point x=\"-50\" y=\"-1.75\"/></route>").find("w.xml:5: <route id='r'>: empty route") == 0);
  CHECK(with("x1=\"0\"", "x1=\"nan\"").find("w.xml:3: <stop_line> attribute 'x1': NaN is not allowed") == 0);
  CHECK(with("x1=\"0\"", "x1=\"abc\"").find("not a number 'abc'") != std::string::npos);
  CHECK(with("vehicles=\"5\"", "vehicles=\"5.5\"").find("w.xml:6: <density> attribute 'vehicles': must be an integer, got 5.5") == 0);
}

TEST_CASE("unknown environments are rejected naming the bad part") {
  const auto sc = worlds::load_world(kWorld);
  CHECK_THROWS_WITH_AS(agents::select_environment(sc, "no-huge-normal"),
                       doctest::Contains("bad density 'huge'"), std::invalid_argument);
  CHECK(agents::select_environment(sc, "yes-high-aggressive").density.vehicles == 40);
}

namespace {
struct Recorder : agents::StepObserver {
  std::vector<double> visibility, front_s;
  std::vector<planner::Action> applied;
  std::vector<std::vector<int>> perceived;
  void on_step(const agents::StepView& v) override {
    visibility.push_back(v.snapshot->visibility);
    applied.push_back(v.applied);
    std::vector<int> ids;
    for (const auto& r : v.percept->rivals) ids.push_back(r.id);
    perceived.push_back(ids);
  }
};
}  // namespace

TEST_CASE("episodes: stop >= 1.5 s at the line, visibility rises while edging, determinism") {
  const auto sc = worlds::load_world(kWorld);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto env = agents::select_environment(sc, "no-low-normal");
  Recorder rec;
  const auto r = agents::run_episode(sc, env, 3, model, policy, {}, &rec);
  // The ego stands still at the stop line for at least the hold time.
  int longest = 0, run = 0;
  for (const auto& row : r.trace) {
    run = row.speed < 0.05 && row.ego_pos == planner::Position::at ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  CHECK(longest * sc.episode.dt_s >= 1.5 - 1e-9);
  // From standstill at the line to the first 'inside' the visibility grows.
  double at_line = -1, later = -1;
  for (const auto& row : r.trace) {
    if (row.ego_pos == planner::Position::at && row.speed < 0.05 && at_line < 0) at_line = row.visibility;
    if (row.ego_pos == planner::Position::inside && later < 0) later = row.visibility;
  }
  CHECK(at_line < 0.35);
  CHECK(later > at_line + 0.1);
  const auto again = agents::run_episode(sc, env, 3, model, policy);
  CHECK(again.metrics.min_distance == r.metrics.min_distance);
  CHECK(again.trace.size() == r.trace.size());
  CHECK(again.history.steps.size() == r.history.steps.size());
}

TEST_CASE("collision rate over 50 seeds in no-high-aggressive: always-go vs MODIA (prior)") {
  const auto sc = worlds::load_world(kWorld);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto env = agents::select_environment(sc, "no-high-aggressive");
  int go = 0, modia = 0;
  agents::EpisodeOptions always;
  always.policy = agents::EgoPolicy::always_go;
  for (int s = 0; s < 50; ++s) {
    go += agents::run_episode(sc, env, s, model, policy, always).outcome == agents::Outcome::collision;
    modia += agents::run_episode(sc, env, s, model, policy).outcome == agents::Outcome::collision;
  }
  std::printf("collisions over 50 seeds in no-high-aggressive: always-go %d, MODIA %d\n", go, modia);
  // Blind go into fast hidden traffic must be clearly more dangerous than MODIA.
  CHECK(go >= modia + 15);
}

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

TEST_CASE("from the stop line a parked car hides a rival in no-* that is perceived in yes-*") {
  const auto sc = worlds::load_world(kWorld);
  const auto env = agents::select_environment(sc, "no-low-normal");
  // perceived(vis, parked_only): is a rival on the eastbound lane at x = -20
  // (behind the parked cars at x = -14.75 / -9.25) perceived by the ego
  // standing at the stop line?
  auto perceived = [&](const std::string& vis, bool parked_only, double x) {
    sim::World world;
    for (const auto& o : sc.occluders)
      if (o.visibility == vis && (!parked_only || o.role == sim::BodyRole::parked_car))
        world.add_occluder(o.box, o.height, o.role);
    const sim::Polyline route(sc.ego_route().points);
    double line_s = 0;
    for (double s = 0; s < route.length(); s += 0.01)
      if (route.point_at(s).y >= -6) {
        line_s = s;
        break;
      }
    agents::Ego ego(sc.ego, sc.modia.stop_hold_s, route, line_s);
    const int ego_id = world.add_vehicle(ego.footprint(), sc.ego.height_m, sim::BodyRole::ego);
    for (int k = 0; k < 400 && !ego.released(); ++k) {
      ego.apply(planner::Action::stop, sc.episode.dt_s);
      world.set_pose(ego_id, ego.footprint().pose);
    }
    REQUIRE(ego.released());
    agents::Traffic traffic(sc, env.behavior, 0, world);
    traffic.add_rival(0, x + 100, 0, 6);  // route east_straight starts at x = -100
    agents::Perception perception(sc, world, traffic, ego, ego_id);
    REQUIRE(perception.ego_position(ego) == planner::Position::at);
    agents::Rng rng(7);
    const auto p = perception.sense(ego, rng, false);
    return !p.rivals.empty();
  };
  CHECK_FALSE(perceived("no", true, -20));   // the parked cars alone hide it
  CHECK_FALSE(perceived("no", false, -20));  // and with the buildings
  CHECK(perceived("yes", false, -20));       // open corners: seen, same place
  CHECK(perceived("no", false, -10));        // nearer the junction it is visible past the parked cars
}

TEST_CASE("an ego route that misses the stop line is an error naming the file and the route") {
  std::string xml = kMinimal;
  const std::string from = "x1=\"0\" y1=\"-6\" x2=\"3.5\"", to = "x1=\"10\" y1=\"-6\" x2=\"13.5\"";
  xml.replace(xml.find(from), from.size(), to);
  const auto sc = worlds::parse_world(xml, "m.xml");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  CHECK_THROWS_WITH_AS(agents::run_episode(sc, agents::select_environment(sc, "no-low-normal"), 0, model, policy),
                       "m.xml: <ego> attribute 'route': ego route 'ego_left' does not cross the <stop_line>",
                       std::invalid_argument);
}
