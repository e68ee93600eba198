// The world file loader (geometry, every bad-input class) and closed-loop
// episodes on the shipped T-intersection.
#include <doctest/doctest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "agents/episode.h"
#include "agents/perception.h"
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
  CHECK(with("length=\"7\"", "length=\"7\" colour=\"red\"").find("w.xml:2: unknown attribute 'colour' on <junction>") == 0);
  CHECK(with("length=\"7\"", "length=\"-7\"").find("w.xml:2: <junction> attribute 'length': must be > 0, got -7") == 0);
  CHECK(with("weight=\"0.5\"", "weight=\"1.5\"").find("w.xml:5: <route> attribute 'weight': must be a probability in [0,1], got 1.5") == 0);
  CHECK(with("<point x=\"-50\" y=\"-1.75\"/><point x=\"50\" y=\"-1.75\"/>", "").find("w.xml:5: <route id='r'>: empty route") == 0);
  CHECK(with("x1=\"0\"", "x1=\"nan\"").find("w.xml:3: <stop_line> attribute 'x1': NaN is not allowed") == 0);
  CHECK(with("x1=\"0\"", "x1=\"abc\"").find("not a number 'abc'") != std::string::npos);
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

TEST_CASE("collision rate over 50 seeds in no-high-aggressive: always-go vs MODIA (prior)" *
          doctest::may_fail()) {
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
  CHECK(go >= modia + 10);
}
