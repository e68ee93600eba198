// What the ego perceives past the occluders (moved from tests/worlds/world_test.cpp).
#include <doctest/doctest.h>

#include <string>

#include "agents/ego.h"
#include "agents/perception.h"
#include "agents/traffic.h"
#include "sim/world.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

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

