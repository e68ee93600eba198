// Issue 10: every writer whose output efsim reads back writes only what its
// reader accepts, on edge values (inf, huge, tiny, negative zero, empty sets,
// long ids), or refuses to write with a clear message (then nothing is
// written: the files go through planner::write_file_atomic).
// trace.csv / metrics.csv / episode.json (agents/episode_io.h) read by
// render/episode_plots.h; trial metrics (tools/experiment/trial_csv.h);
// trace.jsonl (tools/debug/trace.h). Model JSON, .hist and .pomdp:
// tests/planner/writer_roundtrip_test.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "agents/episode_io.h"
#include "render/episode_plots.h"
#include "tools/debug/trace.h"
#include "tools/experiment/trial_csv.h"

using namespace efsim;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

agents::EpisodeResult edge_result(double dt) {
  agents::EpisodeResult r;
  r.env = std::string(200, 'e');  // a long id
  r.seed = std::numeric_limits<std::uint64_t>::max();
  r.outcome = agents::Outcome::collision;
  r.metrics = {kInf, 0, 1e300, -0.0, 3600, 1, 10, 10, 0};
  const double values[] = {0, -0.0, kTiny, -kTiny, 1e300, -1e300, kInf, -kInf, 9999.99995};
  for (int k = 0; k < 9; ++k) {
    agents::TraceRow row;
    row.t = k * dt;
    row.x = values[k];
    row.y = values[8 - k];
    row.yaw = -0.0;
    row.speed = values[k % 4];
    row.accel = -values[k];
    row.visibility = k % 2 ? 1.0 : kTiny;
    row.nearest_rival_distance = k % 3 ? kInf : values[k];
    row.action = static_cast<planner::Action>(k % 3);
    row.ego_pos = static_cast<planner::Position>(k % 4);
    r.trace.push_back(row);
  }
  return r;
}
}  // namespace

TEST_CASE("writer round trip: trace.csv at the smallest allowed dt and edge values reads back") {
  for (double dt : {0.05, 0.001, 0.004, 1.0}) {
    CAPTURE(dt);
    const auto r = edge_result(dt);
    const std::string text = agents::trace_csv(r);
    CHECK(text.find("-0.0000,") == std::string::npos);  // no signed zero
    const auto back = render::parse_trace_csv(text, "trace.csv");
    REQUIRE(back.t.size() == r.trace.size());
    for (std::size_t k = 0; k < r.trace.size(); ++k) {
      CHECK(back.t[k] == doctest::Approx(r.trace[k].t).epsilon(1e-9));
      CHECK(back.action[k] == static_cast<int>(r.trace[k].action));
      CHECK(back.ego_pos[k] == static_cast<int>(r.trace[k].ego_pos));
      if (std::isinf(r.trace[k].x)) CHECK(back.x[k] == r.trace[k].x);
      if (std::isinf(r.trace[k].nearest_rival_distance)) CHECK(std::isinf(back.nearest_rival_distance[k]));
    }
  }
  // The shipped worlds' 0.05 s steps keep their two decimals (goldens unchanged).
  CHECK(agents::trace_csv(edge_result(0.05)).find("\n0.05,") != std::string::npos);
  auto r = edge_result(0.05);
  r.trace[3].speed = kNan;
  CHECK_THROWS_WITH_AS(agents::trace_csv(r), "trace.csv: cannot write speed = nan", std::invalid_argument);
}

TEST_CASE("writer round trip: metrics.csv and episode.json with edge values, nan refused by the writer") {
  auto r = edge_result(0.05);
  const std::string row = agents::metrics_csv_row(r);
  CHECK(row.find("-0.") == std::string::npos);
  CHECK(row.find(",inf,") != std::string::npos);  // min_distance with no rival
  const auto j = nlohmann::json::parse(agents::episode_json(r, "w.xml", "", agents::EgoPolicy::modia));
  CHECK(j["env"] == r.env);
  CHECK(j["seed"].get<std::uint64_t>() == r.seed);
  CHECK(j["metrics"]["min_distance"].is_null());  // documented: no rival ever seen
  CHECK(j["metrics"]["discomfort"].get<double>() == 1e300);
  r.metrics.min_ttc = kNan;
  CHECK_THROWS_WITH_AS(agents::metrics_csv_row(r), "metrics.csv: cannot write min_ttc = nan", std::invalid_argument);
  CHECK_THROWS_WITH_AS(agents::episode_json(r, "w.xml", "", agents::EgoPolicy::modia),
                       "episode.json: cannot write metrics.min_ttc = nan", std::invalid_argument);
  r.metrics.min_ttc = 1;
  r.metrics.total_time = kInf;
  CHECK_THROWS_WITH_AS(agents::episode_json(r, "w.xml", "", agents::EgoPolicy::modia),
                       "episode.json: cannot write metrics.total_time = inf", std::invalid_argument);
}

TEST_CASE("writer round trip: trial metrics (the experiment's cached stages) with edge values") {
  experiment::TrialMetrics m;
  m.outcome = "timeout";
  m.min_distance = kInf;
  m.collision_risk = kTiny;
  m.discomfort = -0.0;
  m.time_taken = 1e300;
  m.total_time = 0.1 + 0.2;  // not exact in 17 digits unless %.17g
  m.collisions = 0;
  m.min_ttc = -kInf;
  m.min_pet = 10;
  const std::string text = experiment::metrics_csv_fields(m);
  const auto back = experiment::parse_metrics_fields(experiment::split_csv_line(text), 0, "stage.csv", 2);
  CHECK(back.outcome == m.outcome);
  CHECK(back.min_distance == m.min_distance);
  CHECK(back.collision_risk == m.collision_risk);
  CHECK(std::signbit(back.discomfort));
  CHECK(back.time_taken == m.time_taken);
  CHECK(back.total_time == m.total_time);
  CHECK(back.min_ttc == m.min_ttc);
  m.min_pet = kNan;
  CHECK_THROWS_WITH_AS(experiment::metrics_csv_fields(m), "trial metrics: cannot write min_pet = nan", std::invalid_argument);
  m.min_pet = 1;
  m.outcome = "a,b";
  CHECK_THROWS_WITH_AS(experiment::metrics_csv_fields(m),
                       "trial metrics: cannot write the outcome 'a,b' (empty, or a comma or line break)", std::invalid_argument);
  // A collision count the int cannot hold is refused by the reader, not cast.
  CHECK_THROWS_WITH_AS(experiment::parse_metrics_fields(experiment::split_csv_line("goal,1e300,1,1,1,1,1,1,1"), 0, "s.csv", 3),
                       "s.csv:3: bad collision count '1e300' (want a whole number from 0 to 1e9)", std::runtime_error);
}

TEST_CASE("writer round trip: trace.jsonl with edge values, non-finite numbers refused by the writer") {
  debug::TraceStep s;
  s.step = std::numeric_limits<int>::max();
  s.t = 1e300;
  s.x = -0.0;
  s.y = kTiny;
  s.yaw = -1e-300;
  s.speed = 0;
  s.position = "before";
  s.visibility = 1;
  s.dropped = {std::numeric_limits<int>::max()};
  const std::string line = debug::trace_line(s);
  const auto back = debug::parse_trace(line + "\n", "t.jsonl");
  REQUIRE(back.size() == 1);
  CHECK(debug::trace_line(back[0]) == line);
  CHECK(back[0].y == kTiny);
  CHECK(std::signbit(back[0].x));
  // 1e999 reads as inf in nlohmann: refused by the reader as by the writer.
  std::string huge = line;
  huge.replace(huge.find("\"t\":") + 4, huge.find(',') - huge.find("\"t\":") - 4, "1e999");
  CHECK_THROWS_WITH_AS(debug::parse_trace(huge + "\n", "t.jsonl"), "t.jsonl:1: a number out of the double range (not finite)",
                       std::runtime_error);
  s.speed = kInf;
  CHECK_THROWS_WITH_AS(debug::trace_line(s), "trace: cannot write the non-finite number inf at 'ego.speed'", std::invalid_argument);
  s.speed = 0;
  debug::TraceHeader h;
  h.world = "w.xml";
  h.env = "e";
  h.policy = "modia";
  h.outcome = "goal";
  h.dt = kNan;
  CHECK_THROWS_WITH_AS(debug::trace_header_line(h), "trace: cannot write the non-finite number nan at 'dt'", std::invalid_argument);
}
