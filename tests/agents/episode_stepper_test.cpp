// EpisodeStepper: run_episode is its loop, so driving it by hand gives the
// same episode; an external agent replaces decide(); misuse is refused.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "agents/episode_io.h"
#include "agents/episode_stepper.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

TEST_CASE("stepper: observe/decide/advance by hand reproduces run_episode byte for byte") {
  const auto sc = worlds::load_world(kWorld);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  for (const char* name : {"no-high-aggressive", "yes-low-normal"}) {
    const auto env = agents::select_environment(sc, name);
    for (auto p : {agents::EgoPolicy::modia, agents::EgoPolicy::always_go}) {
      agents::EpisodeOptions o;
      o.policy = p;
      const auto ref = agents::run_episode(sc, env, 2, model, policy, o);
      agents::EpisodeStepper st(sc, env, 2, model, policy, o);
      int steps = 0;
      while (!st.done()) {
        const auto& percept = st.observe();
        CHECK(&st.observe() == &percept);  // sensing happens once per step
        const auto action = st.decide().action;
        CHECK(st.decide().action == action);  // MODIA steps once per step
        st.advance(action);
        ++steps;
      }
      CHECK(steps == static_cast<int>(ref.trace.size()));
      CHECK(st.step_index() == steps);
      const auto got = st.take_result();
      CHECK(agents::trace_csv(got) == agents::trace_csv(ref));
      CHECK(agents::episode_json(got, "w", "m", p) == agents::episode_json(ref, "w", "m", p));
      CHECK(got.history.steps.size() == ref.history.steps.size());
    }
  }
}

TEST_CASE("stepper: an always-stop agent halts at the line and never enters the junction") {
  const auto sc = worlds::load_world(kWorld);
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  agents::EpisodeStepper st(sc, agents::select_environment(sc, "no-low-normal"), 0, model, policy);
  while (!st.done()) {
    CHECK(st.observe().ego_position != planner::Position::inside);
    st.advance(planner::Action::stop);
  }
  const auto& r = st.result();
  CHECK((r.outcome == agents::Outcome::deadlock || r.outcome == agents::Outcome::timeout));
  CHECK(r.trace.back().speed < 0.05);
  CHECK(r.trace.back().ego_pos == planner::Position::at);
  CHECK(r.trace.back().num_dcs == 0);  // MODIA was never consulted
  CHECK_THROWS_WITH_AS(st.advance(planner::Action::go), "episode: advance() after the episode ended", std::logic_error);
  CHECK_THROWS_WITH_AS(st.observe(), "episode: observe() after the episode ended", std::logic_error);
}
