// Closed-loop episodes on the shipped T-intersection (moved from tests/worlds/world_test.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/episode.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

static const char* kMinimal = R"(<world name="m">
<junction x="0" y="0" length="7" width="7"/>
<stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>
<routes><route id="ego_left" role="ego"><point x="1.75" y="-40"/><point x="1.75" y="10"/></route>
<route id="r" role="rival" weight="0.5"><point x="-50" y="-1.75"/><point x="50" y="-1.75"/></route></routes>
<environments><density name="low" vehicles="5"/><behavior name="normal"/></environments>
</world>)";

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

TEST_CASE("an ego route that misses the stop line is an error naming the file and the route") {
  std::string xml = kMinimal;
  const std::string from = "x1=\"0\" y1=\"-6\" x2=\"3.5\"", to = "x1=\"10\" y1=\"-6\" x2=\"13.5\"";
  // A world file is refused at load time, with the line (issue 12 item 6) ...
  CHECK_THROWS_WITH_AS(worlds::parse_world(std::string(xml).replace(xml.find(from), from.size(), to), "m.xml"),
                       "m.xml:1: <ego> attribute 'route': ego route 'ego_left' does not cross the <stop_line> (line 3)",
                       std::runtime_error);
  // ... and a scenario changed after loading is still refused by the episode.
  auto sc = worlds::parse_world(xml, "m.xml");
  sc.stop_line_a.x += 10;
  sc.stop_line_b.x += 10;
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  CHECK_THROWS_WITH_AS(agents::run_episode(sc, agents::select_environment(sc, "no-low-normal"), 0, model, policy),
                       "m.xml: <ego> attribute 'route': ego route 'ego_left' does not cross the <stop_line>",
                       std::invalid_argument);
}
