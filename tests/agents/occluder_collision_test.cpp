// Solid occluders (issue 12 item 3): the ego and rivals collide with parked
// cars and buildings, the episode says what was hit; rivals brake for a
// parked truck in their lane; nothing is spawned inside an occluder.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "agents/episode.h"
#include "agents/episode_io.h"
#include "agents/episode_stepper.h"
#include "agents/traffic.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "sim/world.h"
#include "tests/cli/cli_runner.h"
#include "worlds/world_file.h"

using namespace efsim;

namespace {

const std::string kCross = std::string(EFSIM_SOURCE_DIR) + "/tests/agents/worlds/cross_stop.xml";
const std::string kT = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

// The world's text with extra occluders of visibility `vis` added.
agents::Scenario with_occluders(const std::string& file, const std::string& vis, const std::string& bodies) {
  std::string s = test::read_text(file);
  const std::string tag = "<environments>";
  s.insert(s.find(tag), "<occluders visibility=\"" + vis + "\">" + bodies + "</occluders>\n  ");
  return worlds::parse_world(s, "occ.xml");
}

agents::EpisodeOptions always_go() {
  agents::EpisodeOptions o;
  o.policy = agents::EgoPolicy::always_go;
  return o;
}

}  // namespace

TEST_CASE("occluders: the ego driving into a parked car on its route is a collision with it") {
  // Westbound lane after the left turn, 15 m past the junction: the ego's path.
  const auto sc = with_occluders(kCross, "yes", "<parked_car x=\"-15\" y=\"1.75\" length=\"4.5\" width=\"1.8\" allow_on_route=\"true\"/>");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto r = agents::run_episode(sc, agents::select_environment(sc, "yes-none-normal"), 0, model, policy, always_go());
  CHECK(r.outcome == agents::Outcome::collision);
  CHECK(r.metrics.collisions == 1);
  CHECK(r.collision.vehicle == "ego");
  CHECK(r.collision.hit == "parked_car");
  CHECK(r.collision.hit_id == 0);  // the only body of visibility yes
  CHECK(agents::outcome_text(r) == "collision (ego " + std::to_string(r.collision.vehicle_id) + " hit parked_car 0)");
  const std::string j = agents::episode_json(r, "occ.xml", "prior", agents::EgoPolicy::always_go);
  CHECK(j.find("\"outcome\": \"collision\",\n  \"collision\": {\n    \"vehicle\": \"ego\",\n    \"vehicle_id\": " +
               std::to_string(r.collision.vehicle_id) + ",\n    \"hit\": \"parked_car\",\n    \"hit_id\": 0\n  }") !=
        std::string::npos);
  // Without it (visibility no has only the buildings beside the stem), the goal.
  const auto free = agents::run_episode(sc, agents::select_environment(sc, "no-none-normal"), 0, model, policy, always_go());
  CHECK(free.outcome == agents::Outcome::goal);
  CHECK(agents::episode_json(free, "occ.xml", "prior", agents::EgoPolicy::always_go).find("\"collision\"") ==
        std::string::npos);
}

TEST_CASE("occluders: a building over the junction stops the episode as a collision with the building") {
  const auto sc = with_occluders(kCross, "yes", "<building x=\"0\" y=\"0\" length=\"6\" width=\"6\" allow_on_route=\"true\"/>");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto r = agents::run_episode(sc, agents::select_environment(sc, "yes-none-normal"), 1, model, policy, always_go());
  CHECK(r.outcome == agents::Outcome::collision);
  CHECK(r.collision.vehicle == "ego");
  CHECK(r.collision.hit == "building");
}

TEST_CASE("occluders: a parked car on the ego's start is refused, naming it") {
  // The ego's front starts 10 m before the line (y = -6): its centre at (1.75, -18.25).
  const auto sc = with_occluders(kT, "no", "<parked_car x=\"1.75\" y=\"-19\" length=\"4.5\" width=\"1.8\" allow_on_route=\"true\"/>");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  CHECK_THROWS_WITH_AS(agents::EpisodeStepper(sc, agents::select_environment(sc, "no-low-normal"), 0, model, policy),
                       "occ.xml: <ego>: the ego's start (route 'ego_left', start_before_line_m 10) overlaps the "
                       "parked_car at (1.75, -19) of visibility 'no'",
                       std::invalid_argument);
  // In the other visibility variant the car is absent: the episode runs.
  CHECK_NOTHROW(agents::EpisodeStepper(sc, agents::select_environment(sc, "yes-low-normal"), 0, model, policy));
}

TEST_CASE("occluders: rivals brake for a truck parked in their lane and never spawn inside it") {
  const auto sc = with_occluders(kCross, "yes", "<parked_car x=\"-40\" y=\"-1.75\" length=\"8\" width=\"2.5\" height=\"3\" allow_on_route=\"true\"/>");
  const auto env = agents::select_environment(sc, "yes-high-normal");
  sim::World world;
  const int truck = world.add_occluder(sc.occluders.back().box, 3, sim::BodyRole::parked_car);
  agents::Traffic tr(sc, env.behavior, 0, world);
  REQUIRE(tr.occluders().size() == 1);
  tr.add_rival(0, 20, 6.5, 6.5);  // eastbound at x = -80, 34 m from the truck's rear
  agents::Rng rng(2);
  agents::Obstacle none;
  double min_gap = 1e9;
  for (int k = 0; k < 600; ++k) {
    tr.step(k * 0.05, 0.05, rng, none);
    min_gap = std::min(min_gap, sim::gap(tr.rivals()[0].box, world.box(truck)));
  }
  CHECK(tr.rivals()[0].speed < 0.05);
  CHECK(min_gap > 0.5);
  CHECK(min_gap < 3.0);
  // Spawning: over many seeds, no rival starts inside the truck.
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    sim::World w2;
    w2.add_occluder(sc.occluders.back().box, 3, sim::BodyRole::parked_car);
    agents::Traffic t2(sc, env.behavior, env.density.vehicles, w2);
    agents::Rng r2(seed);
    t2.spawn_initial(r2, none);
    for (const auto& r : t2.rivals()) CHECK_FALSE(sim::overlaps(r.box, sc.occluders.back().box));
  }
}

TEST_CASE("occluders: a rival too fast to stop for a truck in its lane ends the episode, named") {
  const auto sc = with_occluders(kCross, "yes", "<parked_car x=\"-50\" y=\"-1.75\" length=\"8\" width=\"2.5\" height=\"3\" allow_on_route=\"true\"/>");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  int rival_hits = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto r = agents::run_episode(sc, agents::select_environment(sc, "yes-high-aggressive"), seed, model, policy, always_go());
    if (r.outcome != agents::Outcome::collision) continue;
    CHECK(!r.collision.vehicle.empty());
    if (r.collision.vehicle == "rival") {
      ++rival_hits;
      CHECK(r.collision.hit == "parked_car");
      CHECK(r.collision.hit_id == 0);  // the only body of visibility yes
    }
  }
  CHECK(rival_hits >= 1);
}
