// Traffic rules for rivals (issue 12 item 2) on a hand-made cross junction
// (tests/agents/worlds/cross_stop.xml): stop-controlled rivals never enter
// the junction without stopping, all-way stops give one conflicting rival
// the box at a time, yield rivals wait only for a short gap.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <string>

#include "agents/perception.h"
#include "agents/traffic.h"
#include "sim/world.h"
#include "tests/cli/cli_runner.h"
#include "worlds/world_file.h"

using namespace efsim;

namespace {

const std::string kCross = std::string(EFSIM_SOURCE_DIR) + "/tests/agents/worlds/cross_stop.xml";

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto at = s.find(a);
  REQUIRE(at != std::string::npos);
  return s.replace(at, a.size(), b);
}

// Rivals crossing their route's stop line, and how many had stopped at it
// first (speed <= 0.1 m/s with the front within 2 m before the line),
// judged from the outside, step by step.
struct LineWatch {
  int crossings = 0, without_stop = 0;
  std::map<int, bool> stopped;    // rival id -> seen stopped at its line
  std::map<int, double> front;    // rival id -> last front arc length
  void see(const agents::Traffic& tr, const agents::Scenario& sc, int route) {
    const double stop_s = sc.rival_routes[route].stop_s;
    for (const auto& r : tr.rivals()) {
      if (r.route != route) continue;
      const double f = r.s + 0.5 * r.box.length;
      const auto prev = front.find(r.id);
      if (f <= stop_s && f >= stop_s - 2.0 && r.speed <= 0.1) stopped[r.id] = true;
      if (prev != front.end() && prev->second < stop_s && f >= stop_s) {
        ++crossings;
        if (!stopped[r.id]) {
          ++without_stop;
          MESSAGE("rival " << r.id << " crossed its line without stopping at " << r.speed << " m/s, stopped flag "
                            << r.rule.stopped << " committed " << r.rule.committed << " front was " << prev->second);
        }
      }
      front[r.id] = f;
    }
  }
};

LineWatch run_traffic(const agents::Scenario& sc, const std::string& env_name, int steps, std::uint64_t seed) {
  const auto env = agents::select_environment(sc, env_name);
  sim::World world;
  agents::Traffic tr(sc, env.behavior, env.density.vehicles, world);
  agents::Rng rng(seed);
  agents::Obstacle none;  // no ego
  tr.spawn_initial(rng, none);
  LineWatch w;
  for (int k = 0; k < steps; ++k) {
    tr.step(k * 0.05, 0.05, rng, none);
    w.see(tr, sc, 2);
  }
  return w;
}

}  // namespace

TEST_CASE("rules: the world file reads rule and stop_s_m per route, priority is the default") {
  const auto sc = worlds::load_world(kCross);
  REQUIRE(sc.rival_routes.size() == 3);
  CHECK(sc.rival_routes[0].rule == agents::RouteRule::priority);
  CHECK(sc.rival_routes[1].rule == agents::RouteRule::priority);
  CHECK(sc.rival_routes[1].stop_s == -1);
  CHECK(sc.rival_routes[2].rule == agents::RouteRule::stop);
  CHECK(sc.rival_routes[2].stop_s == 94);
  CHECK(std::string(agents::route_rule_name(sc.rival_routes[2].rule)) == "stop");
  sim::World world;
  agents::Traffic tr(sc, sc.behaviors[0], 0, world);
  CHECK(tr.rules().any());
  CHECK(tr.rules().conflicting(0, 2));  // through road x north arm
  CHECK(tr.rules().conflicting(1, 2));
  CHECK(tr.rules().conflicting(2, 0));
  CHECK_FALSE(tr.rules().conflicting(0, 1));  // parallel lanes, opposite ways
}

TEST_CASE("rules: two-way stop - rivals of the stop-controlled arm never enter the junction without stopping") {
  const auto sc = worlds::load_world(kCross);
  int crossings = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const LineWatch w = run_traffic(sc, "yes-high-normal", 1600, seed);  // 80 s each
    CHECK(w.without_stop == 0);
    crossings += w.crossings;
  }
  CHECK(crossings >= 5);  // they do go, after stopping
  // The same traffic with the north arm's rule removed runs the line: the watch can fail.
  const auto free = worlds::parse_world(
      replace(test::read_text(kCross), "rule=\"stop\" stop_s_m=\"94\"", "rule=\"priority\""), "free.xml");
  auto sc2 = free;
  sc2.rival_routes[2].stop_s = 94;  // where the watch looks
  const LineWatch w = run_traffic(sc2, "yes-high-normal", 1600, 1);
  CHECK(w.crossings >= 3);
  CHECK(w.without_stop >= 1);
}

TEST_CASE("rules: a Krauss driver on a stop arm stops too") {
  const auto sc = worlds::load_world(kCross);
  const LineWatch w = run_traffic(sc, "yes-high-krauss", 1600, 4);
  CHECK(w.crossings >= 2);
  CHECK(w.without_stop == 0);
}

TEST_CASE("rules: all-way stop - every arm stops, one conflicting rival in the box at a time, no lock-up") {
  std::string text = test::read_text(kCross);
  text = replace(text, "weight=\"0.3\" rule=\"priority\"", "weight=\"0.3\" rule=\"stop\" stop_s_m=\"94\"");
  text = replace(text, "<route id=\"west_straight\" role=\"rival\" weight=\"0.3\"",
                 "<route id=\"west_straight\" role=\"rival\" weight=\"0.3\" rule=\"stop\" stop_s_m=\"94\"");
  const auto sc = worlds::parse_world(text, "allway.xml");
  const auto env = agents::select_environment(sc, "yes-high-normal");
  sim::World world;
  agents::Traffic tr(sc, env.behavior, env.density.vehicles, world);
  agents::Rng rng(5);
  agents::Obstacle none;
  tr.spawn_initial(rng, none);
  std::vector<agents::JunctionSpan> spans;
  for (const auto& p : tr.routes()) spans.push_back(agents::junction_span(p, sc.junction, 4.5, 1.8));
  LineWatch w[3];
  int both_inside = 0, overlaps = 0;
  for (int k = 0; k < 2400; ++k) {  // 120 s
    tr.step(k * 0.05, 0.05, rng, none);
    for (int route = 0; route < 3; ++route) {
      const double stop_s = sc.rival_routes[route].stop_s;
      for (const auto& r : tr.rivals()) {
        if (r.route != route) continue;
        const double f = r.s + 0.5 * r.box.length;
        if (f <= stop_s && f >= stop_s - 2.0 && r.speed <= 0.1) w[route].stopped[r.id] = true;
        const auto prev = w[route].front.find(r.id);
        if (prev != w[route].front.end() && prev->second < stop_s && f >= stop_s) {
          ++w[route].crossings;
          if (!w[route].stopped[r.id]) ++w[route].without_stop;
        }
        w[route].front[r.id] = f;
      }
    }
    if (k * 0.05 < 15) continue;  // the initial placement may start rivals inside the box
    const auto& rv = tr.rivals();
    for (std::size_t a = 0; a < rv.size(); ++a)
      for (std::size_t b = a + 1; b < rv.size(); ++b) {
        const bool ia = rv[a].s >= spans[rv[a].route].enter && rv[a].s <= spans[rv[a].route].exit;
        const bool ib = rv[b].s >= spans[rv[b].route].enter && rv[b].s <= spans[rv[b].route].exit;
        if (ia && ib && tr.rules().conflicting(rv[a].route, rv[b].route)) ++both_inside;
        if (sim::overlaps(rv[a].box, rv[b].box)) ++overlaps;
      }
  }
  int total = 0;
  for (const auto& x : w) {
    CHECK(x.without_stop == 0);
    total += x.crossings;
  }
  CHECK(total >= 10);  // first come, first served keeps it moving
  CHECK(both_inside == 0);
  CHECK(overlaps == 0);
}

TEST_CASE("rules: a yield rival waits for a priority car that is close, and does not stop for a clear road") {
  const auto sc = worlds::parse_world(
      replace(test::read_text(kCross), "rule=\"stop\" stop_s_m=\"94\"", "rule=\"yield\" stop_s_m=\"94\""), "yield.xml");
  const auto env = agents::select_environment(sc, "yes-low-normal");  // critical gap 4 s
  for (bool traffic : {false, true}) {
    sim::World world;
    agents::Traffic tr(sc, env.behavior, 0, world);
    tr.add_rival(2, 75, 6.5, 6.5);                // north arm: front 16.75 m before its line
    if (traffic) tr.add_rival(0, 75, 6.5, 6.5);  // eastbound, 21.25 m from the box
    agents::Rng rng(1);
    agents::Obstacle none;
    double min_speed = 1e9, east_left_at = -1, north_entered_at = -1;
    for (int k = 0; k < 400; ++k) {
      tr.step(k * 0.05, 0.05, rng, none);
      for (const auto& r : tr.rivals()) {
        if (r.route == 2) {
          min_speed = std::min(min_speed, r.speed);
          if (north_entered_at < 0 && r.s + 0.5 * r.box.length >= 94) north_entered_at = k * 0.05;
        }
        if (r.route == 0 && east_left_at < 0 && r.box.pose.p.x - 0.5 * r.box.length > 3.5) east_left_at = k * 0.05;
      }
    }
    REQUIRE(north_entered_at > 0);
    if (traffic) {
      CHECK(min_speed < 3.0);                          // it slowed down for it (to a stop if need be)
      CHECK(north_entered_at >= east_left_at - 0.5);  // entering only once the priority car has left the box
    } else {
      CHECK(min_speed > 5.0);  // never slowed down
    }
  }
}
