// <modia decision_period_s>: the planner acts every k simulation steps, the
// history records one step per planner step with the DC's most likely state,
// a period that is no multiple of dt is an error at its line; exploration's
// effect on a seeded run.
#include <doctest/doctest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "agents/episode.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "planner/transition_counts.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

TEST_CASE("decision period: one history step and one decision per 10 simulation steps") {
  auto sc = worlds::load_world(kWorld);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto env = agents::select_environment(sc, "no-med-normal");
  const auto every = agents::run_episode(sc, env, 4, model, policy);
  CHECK(every.history.steps.size() == every.trace.size());  // period 0: every step
  sc.modia.decision_period_s = 0.5;
  const auto r = agents::run_episode(sc, env, 4, model, policy);
  // ceil(steps / 10) planner steps.
  CHECK(r.history.steps.size() == (r.trace.size() + 9) / 10);
  // The applied action is held for the period once released (only the
  // stop-sign manoeuvre may switch go -> stop inside a period before it).
  bool any_state = false;
  for (std::size_t i = 0; i < r.history.steps.size(); ++i) {
    const auto& h = r.history.steps[i];
    CHECK(r.trace[i * 10].action == h.applied);
    for (const auto& o : h.observations) {
      CHECK(o.state >= 0);
      CHECK(o.state < planner::kNumStates);
      any_state = true;
    }
  }
  CHECK(any_state);
  // Counting beliefs uses the recorded states: the same pairs, one per consecutive observed planner step.
  planner::TransitionCounts by_obs, by_belief;
  planner::add_history(by_obs, r.history, planner::CountSource::observation);
  planner::add_history(by_belief, r.history, planner::CountSource::belief);
  CHECK(by_obs.total() == by_belief.total());
  CHECK(by_obs.total() > 0);
}

TEST_CASE("decision period must be a whole multiple of dt, reported at <modia>'s line") {
  std::string xml;
  {
    std::FILE* f = std::fopen(kWorld.c_str(), "rb");
    REQUIRE(f);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) xml.append(buf, n);
    std::fclose(f);
  }
  const std::string from = "decision_period_s=\"0\"";
  const auto at = xml.find(from);
  REQUIRE(at != std::string::npos);
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += xml[i] == '\n';
  std::string bad = xml;
  bad.replace(at, from.size(), "decision_period_s=\"0.12\"");
  try {
    worlds::parse_world(bad, "w.xml");
    FAIL("no error");
  } catch (const std::exception& e) {
    CHECK(std::string(e.what()) == "w.xml:" + std::to_string(line) +
                                       ": <modia> attribute 'decision_period_s': 0.120000 is not a whole multiple "
                                       "of <episode dt_s> 0.050000");
  }
  std::string good = xml;
  good.replace(at, from.size(), "decision_period_s=\"0.25\"");
  const auto sc = worlds::parse_world(good, "w.xml");
  CHECK(agents::decision_steps(sc.episode, sc.modia) == 5);
}

TEST_CASE("exploration on a seeded training run: edge appears, rate 0 is the unexplored run") {
  auto sc = worlds::load_world(kWorld);
  sc.modia.decision_period_s = 0.5;
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto env = agents::select_environment(sc, "yes-med-normal");
  int edges_plain = 0, edges_explored = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto plain = agents::run_episode(sc, env, seed, model, policy);
    agents::EpisodeOptions zero;
    zero.exploration.rate = 0;
    const auto same = agents::run_episode(sc, env, seed, model, policy, zero);
    CHECK(same.trace.size() == plain.trace.size());
    CHECK(same.metrics.discomfort == plain.metrics.discomfort);
    agents::EpisodeOptions o;
    o.exploration.rate = 0.5;
    const auto ex = agents::run_episode(sc, env, seed, model, policy, o);
    for (const auto& h : plain.history.steps) edges_plain += h.applied == planner::Action::edge;
    for (const auto& h : ex.history.steps) edges_explored += h.applied == planner::Action::edge;
  }
  CHECK(edges_explored > edges_plain + 5);
}
