// Driver models behind one interface (issue 11 item 6): the registry, IDM as
// before, Krauss with its driver imperfection drawn from the engine passed in.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "agents/driver_model.h"
#include "agents/episode.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

using namespace efsim;

TEST_CASE("driver models: the registry lists idm first, then krauss, unknown names are refused") {
  REQUIRE(agents::driver_models().size() >= 2);
  CHECK(std::string(agents::driver_models()[0].name) == "idm");
  CHECK(agents::driver_model_names().rfind("idm, krauss", 0) == 0);
  REQUIRE(agents::find_driver_model("krauss") != nullptr);
  CHECK(agents::find_driver_model("gipps") == nullptr);
  agents::BehaviorPreset b;
  b.model = "gipps";
  CHECK_THROWS_WITH_AS(agents::make_driver_model(b), "no driver model 'gipps' (known: idm, krauss)",
                       std::invalid_argument);
}

TEST_CASE("driver models: the idm model is idm_acceleration, draws nothing") {
  agents::BehaviorPreset b;
  auto m = agents::make_driver_model(b);
  agents::Rng rng(3), untouched(3);
  for (double v : {0.0, 4.0, 10.0})
    for (const agents::Leader& l : {agents::Leader{}, agents::Leader{true, 12, 2}, agents::Leader{true, 0, 0}})
      CHECK(m->acceleration(v, 10, l, 0.05, rng) == agents::idm_acceleration(b, v, 10, l));
  CHECK(rng() == untouched());
}

TEST_CASE("driver models: Krauss - free road, safe stop behind a standing car, sigma from the engine") {
  agents::BehaviorPreset b;
  b.model = "krauss";
  b.accel_mps2 = 2.6;
  b.comfortable_braking_mps2 = 4.5;
  b.headway_s = 1.0;
  b.min_gap_m = 2.5;
  b.max_braking_mps2 = 9;
  b.params["sigma"] = 0;
  auto exact = agents::make_driver_model(b);
  agents::Rng rng(1), untouched(1);
  CHECK(exact->acceleration(0, 10, {}, 0.05, rng) == doctest::Approx(2.6));        // v + a dt
  CHECK(exact->acceleration(10, 10, {}, 0.05, rng) == doctest::Approx(0));          // at the desired speed
  CHECK(rng() == untouched());  // sigma 0 draws nothing
  // Approach a standing car 40 m ahead at 12 m/s: stops with the gap >= 0, close to min_gap.
  for (double sigma : {0.0, 0.5}) {
    b.params["sigma"] = sigma;
    auto m = agents::make_driver_model(b);
    double v = 12, gap = 40;
    for (int k = 0; k < 600; ++k) {
      const double a = m->acceleration(v, 12, {true, gap, 0}, 0.05, rng);
      CHECK(a >= -9 - 1e-9);
      const double v1 = std::max(0.0, v + a * 0.05);
      gap -= 0.5 * (v + v1) * 0.05;
      v = v1;
    }
    CHECK(v < 0.05);
    CHECK(gap > 0);
    CHECK(gap < 3.5);
  }
  // Dawdling: with sigma the speed on a free road stays at or below the exact model's, same seed same numbers.
  b.params["sigma"] = 0.5;
  auto d1 = agents::make_driver_model(b), d2 = agents::make_driver_model(b);
  agents::Rng r1(9), r2(9);
  double v1 = 0, v2 = 0, ve = 0;
  for (int k = 0; k < 100; ++k) {
    const double a1 = d1->acceleration(v1, 10, {}, 0.05, r1), a2 = d2->acceleration(v2, 10, {}, 0.05, r2);
    CHECK(a1 == a2);
    v1 += a1 * 0.05;
    v2 += a2 * 0.05;
    ve += exact->acceleration(ve, 10, {}, 0.05, rng) * 0.05;
    CHECK(v1 <= ve + 1e-9);
  }
  CHECK(v1 < ve);  // it did dawdle
  CHECK(v1 > 0.5 * ve);
}

TEST_CASE("driver models: <behavior model=\"krauss\"> runs an episode; same seed, same bytes; not the IDM's") {
  const auto sc = worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/tests/agents/worlds/cross_stop.xml");
  REQUIRE(sc.behaviors[1].model == "krauss");
  CHECK(sc.behaviors[1].params.at("sigma") == 0.5);
  CHECK(sc.behaviors[0].model == "idm");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  agents::EpisodeOptions o;
  o.policy = agents::EgoPolicy::always_go;
  const auto a = agents::run_episode(sc, agents::select_environment(sc, "yes-high-krauss"), 3, model, policy, o);
  const auto b = agents::run_episode(sc, agents::select_environment(sc, "yes-high-krauss"), 3, model, policy, o);
  REQUIRE(a.trace.size() == b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) CHECK(a.trace[i].nearest_rival_distance == b.trace[i].nearest_rival_distance);
  CHECK(a.metrics.min_distance == b.metrics.min_distance);
}
