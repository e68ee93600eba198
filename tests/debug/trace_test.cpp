// The planner trace on a seeded episode (probabilities consistent at every
// step, decisions named by MODIA's rule, a blocking rival makes its DC want
// stop, same run -> same bytes, read back -> same bytes) and on a direct
// two-rival scene built by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/modia.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/debug/explain.h"
#include "tools/debug/trace.h"
#include "tools/debug/trace_run.h"

using namespace efsim;
using namespace efsim::debug;
using planner::Action;

namespace {
TraceRunArgs dense_aggressive(std::uint64_t seed) {
  TraceRunArgs a;
  a.world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  a.env = "no-high-aggressive";
  a.seed = seed;
  return a;
}
const planner::FactorMarginal& marginal(const DcTrace& d, const std::string& f) {
  for (const auto& m : d.marginals)
    if (m.factor == f) return m;
  throw std::runtime_error("no factor " + f);
}
double prob(const planner::FactorMarginal& m, const std::string& v) {
  for (const auto& [name, p] : m.values)
    if (name == v) return p;
  throw std::runtime_error("no value " + v);
}
}  // namespace

TEST_CASE("debug: a seeded episode's trace has consistent probabilities at every step") {
  const auto traced = run_traced(dense_aggressive(0));
  REQUIRE(traced.steps.size() == traced.result.trace.size());
  const auto& space = planner::stop_uncontrolled_space();
  int dc_steps = 0;
  for (const auto& s : traced.steps) {
    for (const auto& d : s.dcs) {
      ++dc_steps;
      REQUIRE(d.marginals.size() == 5);
      for (std::size_t k = 0; k < 5; ++k) {
        CHECK(d.marginals[k].factor == space.factor(k).name);
        double sum = 0;
        for (const auto& [v, p] : d.marginals[k].values) sum += p;
        CHECK(std::abs(sum - 1.0) <= 1e-12);
      }
      REQUIRE(d.top.size() == 3);
      for (std::size_t i = 0; i < 3; ++i) {
        CHECK(d.top[i].p <= 1.0);
        CHECK(d.top[i].p > 0.0);
        if (i) CHECK(d.top[i].p <= d.top[i - 1].p);
        // A joint state is no more likely than any of its factor values.
        const auto tuple = space.tuple(d.top[i].index);
        for (std::size_t k = 0; k < 5; ++k)
          CHECK(d.top[i].p <= d.marginals[k].values[static_cast<std::size_t>(tuple[k])].second + 1e-12);
      }
      CHECK(d.perceived == d.observation.has_value());
    }
  }
  CHECK(dc_steps > 100);  // the dense scene keeps several DCs alive
}

TEST_CASE("debug: the deciding DC wants the applied action and is the safest") {
  const auto traced = run_traced(dense_aggressive(0));
  int decided = 0, stops = 0;
  for (const auto& s : traced.steps) {
    if (s.decided_by.reason != planner::DecisionReason::decision_component) continue;
    ++decided;
    const auto it = std::find_if(s.dcs.begin(), s.dcs.end(), [&](const DcTrace& d) { return d.rival == s.decided_by.rival; });
    REQUIRE(it != s.dcs.end());
    CHECK(it->wanted == s.applied);
    for (const auto& d : s.dcs) {
      CHECK(static_cast<int>(d.wanted) >= static_cast<int>(s.applied));  // nobody wanted anything safer
      if (d.wanted == s.applied) CHECK(d.rival >= s.decided_by.rival);   // lowest rival id among equals
    }
    if (s.applied == Action::stop) {
      ++stops;
      // explain names the same DC.
      const std::string text = explain_at(traced.steps, s.t);
      CHECK(text.find("decided by: the DC of rival " + std::to_string(s.decided_by.rival) + " ") != std::string::npos);
    }
  }
  CHECK(decided > 20);
  CHECK(stops > 0);
}

TEST_CASE("debug: a DC that sees a blocking rival in the junction, the ego at the line, wants stop") {
  int checked = 0;
  for (std::uint64_t seed : {0u, 1u}) {
    const auto traced = run_traced(dense_aggressive(seed));
    for (const auto& s : traced.steps) {
      for (const auto& d : s.dcs) {
        if (!d.observation) continue;
        const auto& o = *d.observation;
        // ego_pos = at, rival_pos = inside, rival_blocking = yes: going risks the crash.
        if (o[0].second != "at" || o[1].second != "inside" || o[2].second != "yes") continue;
        if (prob(marginal(d, "rival_blocking"), "yes") <= 0.8) continue;   // ... and the DC believes it
        ++checked;
        CHECK(d.wanted == Action::stop);
        CHECK(d.values[0] > d.values[2]);
      }
    }
  }
  CHECK(checked > 0);
}

TEST_CASE("debug: same seed, same trace bytes, reading it back reproduces them") {
  const auto a = run_traced(dense_aggressive(1));
  const auto b = run_traced(dense_aggressive(1));
  CHECK(a.jsonl == b.jsonl);
  CHECK(a.jsonl.size() > 1000);
  const auto back = parse_trace_file(a.jsonl, "mem");  // header line + one line per step
  CHECK(back.steps.size() == a.steps.size());
  CHECK(trace_text(back) == a.jsonl);
  CHECK(run_traced(dense_aggressive(2)).jsonl != a.jsonl);
}

TEST_CASE("debug: a hand-built scene: the blocker's DC decides stop") {
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  planner::Modia modia(model, policy);
  planner::StateTuple blocker;  // ego at the line, rival inside the junction, blocking, normal, clear sight
  blocker.ego = planner::Position::at;
  blocker.rival = planner::Position::inside;
  blocker.blocking = true;
  blocker.aggressiveness = planner::Aggressiveness::normal;
  blocker.clear_line_of_sight = true;
  planner::StateTuple gone = blocker;  // a rival that has left, not blocking
  gone.rival = planner::Position::after;
  gone.blocking = false;
  REQUIRE(blocker.index() == 1 + 4 * 2 + 16 * 0 + 32 * 1 + 96 * 0);
  const std::vector<planner::DcInput> in{{4, gone.index()}, {9, blocker.index()}};
  planner::ModiaDecision dec;
  for (int k = 0; k < 3; ++k) dec = modia.step(0.05 * k, Action::stop, in, true);

  sim::Snapshot snap;
  snap.visibility = 0.75;
  sim::BodySnapshot ego;
  ego.box.pose.p = {1.5, -2.0};
  ego.speed = 0.0;
  snap.vehicles.push_back(ego);
  agents::StepView v;
  v.step = 2;
  v.t = 0.1;
  v.snapshot = &snap;
  v.ego_position = planner::Position::at;
  v.decision = &dec;
  v.components = &modia.components();
  v.released = true;
  v.applied = dec.action;

  const TraceStep s = trace_step(v);
  REQUIRE(s.dcs.size() == 2);
  CHECK(s.dcs[0].rival == 4);
  CHECK(s.dcs[0].wanted == Action::go);
  CHECK(s.dcs[1].rival == 9);
  CHECK(s.dcs[1].wanted == Action::stop);
  CHECK(s.dcs[1].values[0] > s.dcs[1].values[1]);
  CHECK(s.dcs[1].values[0] > s.dcs[1].values[2]);
  CHECK(s.applied == Action::stop);
  CHECK(s.decided_by == DecidedBy{planner::DecisionReason::decision_component, 9});
  CHECK(s.position == "at");
  CHECK(s.visibility == 0.75);
  // Three observations of blocking = yes (p 0.9 each, flip 0.2): the DC is sure.
  CHECK(prob(marginal(s.dcs[1], "rival_blocking"), "yes") > 0.9);
  CHECK(s.dcs[1].observation->at(2) == std::pair<std::string, std::string>{"rival_blocking", "yes"});
  const std::string line = trace_line(s);
  CHECK(line.rfind("{\"t\":0.1,\"step\":2,\"ego\":{\"x\":1.5,\"y\":-2.0,", 0) == 0);
  CHECK(line.find("\"decided_by\":{\"dc\":9}") != std::string::npos);

  // A decision that names another DC than MODIA's rule is refused.
  dec.deciding_rival = 4;
  CHECK_THROWS_WITH_AS(trace_step(v), doctest::Contains("MODIA's deciding rival 4 is not the safest DC wanting stop"),
                       std::invalid_argument);
}
