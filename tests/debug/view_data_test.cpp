// The data an efsim view page embeds matches the trace it came from (steps,
// rivals, beliefs, explain's texts), the page inlines exactly that data, and
// the version-2 trace fields (header, rivals' truth, eye, sight) are
// consistent with the run and read back byte for byte.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/debug/explain.h"
#include "tools/debug/trace.h"
#include "tools/debug/trace_run.h"
#include "tools/debug/view_data.h"
#include "worlds/world_file.h"

using namespace efsim;
using namespace efsim::debug;
using nlohmann::json;

namespace {
TraceRunArgs run_args(const std::string& env, std::uint64_t seed) {
  TraceRunArgs a;
  a.world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  a.env = env;
  a.seed = seed;
  return a;
}
const TracedEpisode& dense() {  // many rivals and DCs
  static const TracedEpisode t = run_traced(run_args("no-high-aggressive", 0));
  return t;
}
}  // namespace

TEST_CASE("debug: the viewer's data matches the trace step by step (ego, rivals, DCs, explain)") {
  const auto& traced = dense();
  const auto& steps = traced.trace.steps;
  REQUIRE(steps.size() > 20);
  const json d = view_run_data({"lbl", "mem", traced.trace});
  REQUIRE(d["n"].get<std::size_t>() == steps.size());
  CHECK(d["label"] == "lbl");
  CHECK(d["meta"]["env"] == "no-high-aggressive");
  CHECK(d["meta"]["outcome"] == agents::outcome_name(traced.result.outcome));
  std::size_t rivals_seen = 0, dc_rows = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto& s = steps[i];
    CAPTURE(i);
    CHECK(d["t"][i].get<double>() == doctest::Approx(s.t).epsilon(1e-9));
    CHECK(std::abs(d["ego"][4 * i].get<double>() - s.x) <= 0.005 + 1e-9);
    CHECK(std::abs(d["ego"][4 * i + 1].get<double>() - s.y) <= 0.005 + 1e-9);
    CHECK(std::abs(d["ego"][4 * i + 3].get<double>() - s.speed) <= 0.005 + 1e-9);
    CHECK(d["applied"].get<std::string>()[i] == planner::action_name(s.applied)[0]);
    CHECK(d["posnames"][d["pos"][i].get<int>()] == s.position);
    const int dec = d["dec"][i].get<int>();
    if (s.decided_by.reason == planner::DecisionReason::decision_component) CHECK(dec == s.decided_by.rival);
    else CHECK(dec == (s.decided_by.reason == planner::DecisionReason::stop_sign_rule ? -2 : -1));
    CHECK(d["sight"][i] == s.sight);
    const auto& rs = d["rivals"][i];
    REQUIRE(rs.size() == 6 * s.rivals.size());
    for (std::size_t k = 0; k < s.rivals.size(); ++k) {
      CHECK(rs[6 * k].get<int>() == s.rivals[k].id);
      CHECK(std::abs(rs[6 * k + 1].get<double>() - s.rivals[k].x) <= 0.005 + 1e-9);
      CHECK(std::abs(rs[6 * k + 2].get<double>() - s.rivals[k].y) <= 0.005 + 1e-9);
      CHECK(std::abs(rs[6 * k + 4].get<double>() - s.rivals[k].speed) <= 0.005 + 1e-9);
      CHECK(rs[6 * k + 5].get<int>() == (s.rivals[k].perceived ? 1 : 0));
      CHECK(d["rinfo"][std::to_string(s.rivals[k].id)][2] == s.rivals[k].behavior);
      ++rivals_seen;
    }
    // explain --t's text for this very step.
    CHECK(d["explain"][i].get<std::string>() == explain_at(steps, s.t));
    for (const auto& dc : s.dcs) {
      const auto& j = d["dcs"][std::to_string(dc.rival)];
      const auto& st = j["steps"];
      const auto it = std::find(st.begin(), st.end(), json(i));
      REQUIRE(it != st.end());
      const std::size_t k = static_cast<std::size_t>(it - st.begin());
      CHECK(j["perc"].get<std::string>()[k] == (dc.perceived ? '1' : '0'));
      CHECK(j["want"].get<std::string>()[k] == planner::action_name(dc.wanted)[0]);
      for (int a = 0; a < 3; ++a)
        CHECK(std::abs(j["vals"][3 * k + a].get<double>() - dc.values[a]) <= 0.005 + 1e-9);
      for (const auto& m : dc.marginals)
        for (std::size_t v = 0; v < m.values.size(); ++v)
          CHECK(std::abs(j["marg"][m.factor][k][v].get<int>() * 0.001 - m.values[v].second) <= 0.0005 + 1e-12);
      if (dc.observation) {
        REQUIRE(j["obs"][k].size() == dc.observation->size());
        for (std::size_t q = 0; q < dc.observation->size(); ++q) CHECK(j["obs"][k][q] == (*dc.observation)[q].second);
      } else {
        CHECK(j["obs"][k].is_null());
      }
      ++dc_rows;
    }
  }
  CHECK(rivals_seen > 100);
  CHECK(dc_rows > 50);
  // Every DC's row count is its number of steps, and explain --rival's table per DC.
  for (const auto& [id, j] : d["dcs"].items()) {
    CHECK(j["want"].get<std::string>().size() == j["steps"].size());
    CHECK(d["explain_rival"][id].get<std::string>() == explain_rival(steps, std::stoi(id), "mem"));
  }
}

TEST_CASE("debug: a version-2 trace's truth agrees with the run (perceived rivals, sight flags, outcome)") {
  const auto& traced = dense();
  const auto& h = *traced.trace.header;
  CHECK(h.version == 2);
  CHECK(h.env == "no-high-aggressive");
  CHECK(h.outcome == agents::outcome_name(traced.result.outcome));
  CHECK(h.total_time == doctest::Approx(traced.result.metrics.total_time));
  CHECK(h.geometry.sight_samples.size() > 10);
  CHECK(h.geometry.lanes.size() >= 3);
  CHECK(h.geometry.ego_length > 3);
  for (const auto& s : traced.trace.steps) {
    CAPTURE(s.step);
    REQUIRE(s.has_truth);
    REQUIRE(s.sight.size() == h.geometry.sight_samples.size());
    // visibility is the visible fraction of the samples: the flags say which.
    const double ones = static_cast<double>(std::count(s.sight.begin(), s.sight.end(), '1'));
    CHECK(ones / static_cast<double>(s.sight.size()) == doctest::Approx(s.visibility).epsilon(1e-12));
    // A DC perceived this step <=> its rival is perceived in the truth.
    for (const auto& dc : s.dcs) {
      const auto r = std::find_if(s.rivals.begin(), s.rivals.end(), [&](const RivalTruth& t) { return t.id == dc.rival; });
      if (dc.perceived) {
        REQUIRE(r != s.rivals.end());
        CHECK(r->perceived);
      }
    }
    for (const auto& r : s.rivals) CHECK(r.behavior == "aggressive");
    CHECK(std::is_sorted(s.rivals.begin(), s.rivals.end(), [](const auto& a, const auto& b) { return a.id < b.id; }));
  }
  // Reading the file back reproduces its bytes, header included.
  const Trace back = parse_trace_file(traced.jsonl, "mem");
  REQUIRE(back.header);
  CHECK(trace_text(back) == traced.jsonl);
  CHECK(traced.jsonl.rfind("{\"efsim_trace\":2,", 0) == 0);
}

TEST_CASE("debug: recording the trace's sight rays changes nothing of the run") {
  const auto a = run_args("no-high-aggressive", 0);
  const auto scenario = worlds::load_world(a.world);
  const auto env = agents::select_environment(scenario, a.env);
  const auto pomdp = planner::make_stop_uncontrolled();
  const auto plain = agents::run_episode(scenario, env, 0, pomdp, planner::solve_qmdp(pomdp));
  const auto& traced = dense().result;
  REQUIRE(plain.trace.size() == traced.trace.size());
  for (std::size_t i = 0; i < plain.trace.size(); ++i) {
    CHECK(plain.trace[i].x == traced.trace[i].x);
    CHECK(plain.trace[i].y == traced.trace[i].y);
    CHECK(plain.trace[i].action == traced.trace[i].action);
  }
  CHECK(plain.outcome == traced.outcome);
}

TEST_CASE("debug: a version-1 trace still parses and explains, but cannot be viewed") {
  Trace v1 = dense().trace;
  v1.header.reset();
  for (auto& s : v1.steps) s.has_truth = false;
  const std::string text = trace_text(v1);
  CHECK(text.find("\"rivals\"") == std::string::npos);
  const auto steps = parse_trace(text, "old.jsonl");
  REQUIRE(steps.size() == v1.steps.size());
  CHECK(explain_at(steps, 3.0) == explain_at(dense().trace.steps, 3.0));
  CHECK_THROWS_WITH_AS(view_run_data({"", "old.jsonl", parse_trace_file(text, "old.jsonl")}),
                       "old.jsonl: a version-1 trace (no header line with the world geometry): write it again with "
                       "this efsim's 'efsim trace' to view it",
                       std::invalid_argument);
}

TEST_CASE("debug: malformed version-2 traces name the line and the field") {
  const std::string& text = dense().jsonl;
  const auto nl = text.find('\n');
  const std::string header = text.substr(0, nl), first = text.substr(nl + 1, text.find('\n', nl + 1) - nl - 1);
  CHECK_THROWS_WITH_AS(parse_trace_file(first + "\n" + header + "\n", "t.jsonl"),
                       "t.jsonl:2: a trace header must be the first line", std::runtime_error);
  std::string v3 = header;
  v3.replace(0, 16, "{\"efsim_trace\":3");
  CHECK_THROWS_WITH_AS(parse_trace_file(v3 + "\n" + first + "\n", "t.jsonl"),
                       "t.jsonl:1: trace version 3 is not supported (this efsim reads 1 and 2)", std::runtime_error);
  json step = json::parse(first);
  step.erase("rivals");
  step.erase("eye");
  step.erase("sight");
  CHECK_THROWS_WITH_AS(parse_trace_file(header + "\n" + step.dump() + "\n", "t.jsonl"),
                       "t.jsonl:2: missing field 'rivals' (required by the version-2 header)", std::runtime_error);
  json short_sight = json::parse(first);
  short_sight["sight"] = "01";
  CHECK_THROWS_WITH_AS(parse_trace_file(header + "\n" + short_sight.dump() + "\n", "t.jsonl"),
                       doctest::Contains("t.jsonl:2: field 'sight' has 2 flags, the header "), std::runtime_error);
  json bad_sight = json::parse(first);
  bad_sight["sight"] = "0x1";
  CHECK_THROWS_WITH_AS(parse_trace_file(bad_sight.dump() + "\n", "t.jsonl"),
                       "t.jsonl:1: field 'sight' holds a character other than 0 and 1", std::runtime_error);
  json no_speed = json::parse(first);
  if (!no_speed["rivals"].empty()) {
    no_speed["rivals"][0].erase("speed");
    CHECK_THROWS_WITH_AS(parse_trace_file(no_speed.dump() + "\n", "t.jsonl"),
                         "t.jsonl:1: missing field 'rivals[0].speed'", std::runtime_error);
  }
  json h = json::parse(header);
  h["geometry"]["occluders"][0]["role"] = "tree";
  CHECK_THROWS_WITH_AS(parse_trace_file(h.dump() + "\n" + first + "\n", "t.jsonl"),
                       "t.jsonl:1: field 'geometry.occluders[0].role': unknown role 'tree' (want parked_car or building)",
                       std::runtime_error);
  json h2 = json::parse(header);
  h2["geometry"].erase("sight_samples");
  CHECK_THROWS_WITH_AS(parse_trace_file(h2.dump() + "\n" + first + "\n", "t.jsonl"),
                       "t.jsonl:1: missing field 'geometry.sight_samples'", std::runtime_error);
}

TEST_CASE("debug: first differing action and the stop-line crossing") {
  Trace a = dense().trace;
  Trace b = a;
  CHECK(first_differing_step(a, b) == -1);
  b.steps[7].applied = b.steps[7].applied == planner::Action::go ? planner::Action::stop : planner::Action::go;
  CHECK(first_differing_step(a, b) == 7);
  Trace c = a;
  c.steps.resize(5);
  CHECK(first_differing_step(a, c) == 5);
  CHECK(first_differing_step(c, a) == 5);
  // The crossing: the first step whose front bumper is past the line, found by hand here.
  const auto& g = a.header->geometry;
  int by_hand = -1;
  for (std::size_t i = 0; i < a.steps.size() && by_hand < 0; ++i) {
    const auto& s = a.steps[i];
    const sim::Vec2 front{s.x + std::cos(s.yaw) * g.ego_length / 2, s.y + std::sin(s.yaw) * g.ego_length / 2};
    const double side0 = (g.stop_line_b - g.stop_line_a).cross(g.ego_route.front() - g.stop_line_a);
    if ((g.stop_line_b - g.stop_line_a).cross(front - g.stop_line_a) * side0 < 0) by_hand = static_cast<int>(i);
  }
  CHECK(line_crossing_step(a) == by_hand);
  if (by_hand >= 0) {
    CHECK(a.steps[static_cast<std::size_t>(by_hand)].released);  // the ego pulls out only once released
    CHECK(a.steps[static_cast<std::size_t>(by_hand) - 1].position != "after");
  }
}

TEST_CASE("debug: the page inlines exactly the data, with no marker left and nothing to fetch") {
  const std::vector<ViewRun> runs{{"a", "a.jsonl", dense().trace}, {"b", "b.jsonl", run_traced(run_args("no-high-aggressive", 1)).trace}};
  const std::string page = view_page(runs);
  CHECK(page.find("/*EFSIM_") == std::string::npos);
  const std::string open = "<script id=\"efsim-data\" type=\"application/json\">";
  const auto at = page.find(open);
  REQUIRE(at != std::string::npos);
  const auto end = page.find("</script>", at);
  const json embedded = json::parse(page.substr(at + open.size(), end - at - open.size()));
  CHECK(embedded == view_data(runs));
  CHECK(embedded["first_diff"].get<int>() == first_differing_step(runs[0].trace, runs[1].trace));
  // Offline: no URL the browser would fetch.
  CHECK(page.find("src=") == std::string::npos);
  CHECK(page.find("href=") == std::string::npos);
  CHECK(page.find("http") == std::string::npos);
  CHECK_THROWS_WITH_AS(view_data({}), "view: give one or two traces (got 0)", std::invalid_argument);
  CHECK_THROWS_WITH_AS(view_data({runs[0], runs[0], runs[1]}), "view: give one or two traces (got 3)", std::invalid_argument);
}

TEST_CASE("debug: the stop-sign hold is the stand-still at the line just before the release") {
  const auto& t = dense().trace;
  const auto scenario = worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml");
  CHECK(t.header->stop_hold_s == scenario.modia.stop_hold_s);
  const auto hold = stop_hold_steps(t);
  REQUIRE(hold);
  const auto [first, last] = *hold;
  CHECK(last - first + 1 == static_cast<int>(std::lround(scenario.modia.stop_hold_s / t.header->dt)));
  CHECK_FALSE(t.steps[static_cast<std::size_t>(last)].released);
  CHECK(t.steps[static_cast<std::size_t>(last) + 1].released);
  for (int i = first; i <= last; ++i) {
    CAPTURE(i);
    CHECK(t.steps[static_cast<std::size_t>(i)].speed < scenario.ego.stopped_speed_mps);  // standing
    CHECK(t.steps[static_cast<std::size_t>(i)].decided_by.reason == planner::DecisionReason::stop_sign_rule);
  }
  // The step before the hold was still moving (or the hold started the episode).
  if (first > 0) CHECK(t.steps[static_cast<std::size_t>(first) - 1].speed >= scenario.ego.stopped_speed_mps);
  const json d = view_run_data({"", "mem", t});
  CHECK(d["marks"]["hold"] == json::array({first, last}));
  Trace never = t;
  for (auto& s : never.steps) s.released = false;
  CHECK_FALSE(stop_hold_steps(never));
}
