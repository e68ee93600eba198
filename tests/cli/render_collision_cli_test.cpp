// efsim render --policy always-go into a collision: the colliding step is
// rendered (no "ended before" warning for its time), marked, and named in the
// header; the ego's label says what it does.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "render/colours.h"
#include "render/image.h"
#include "agents/episode.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/experiment/episode_frames.h"
#include "worlds/world_file.h"
#include "tests/cli/cli_runner.h"

using efsim::test::run_efsim;
using efsim::test::TempDir;

TEST_CASE("render --policy always-go --at the collision time renders the colliding step, marked") {
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  TempDir tmp;
  // no-high-aggressive seed 4 under always-go collides at 6.9 s (the step
  // that starts at 6.85 s ends in contact): its frame carries 6.90 s.
  const auto r = run_efsim("render --world '" + world + "' --env no-high-aggressive --seed 4 --policy always-go "
                           "--at 6.9 --size 640x360 --out '" + tmp.path.string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.err.find("ended") == std::string::npos);
  CHECK_FALSE(std::filesystem::exists(tmp.path / "t006.85.png"));
  const auto frame = tmp.path / "t006.90.png";
  REQUIRE(std::filesystem::exists(frame));
  // The marker: a black centre in a white disc: black pixels with white 3 px
  // away on all four sides (a hidden road point's white ring is 1 px thin,
  // so it does not match).
  const auto markers = [](const efsim::render::Image& img) {
    using efsim::render::colours::collision;
    using efsim::render::colours::text;
    int n = 0;
    for (int y = 3; y + 3 < img.height; ++y)
      for (int x = 3; x + 3 < img.width; ++x)
        n += img.at(x, y) == collision && img.at(x + 3, y) == text && img.at(x - 3, y) == text &&
             img.at(x, y + 3) == text && img.at(x, y - 3) == text;
    return n;
  };
  CHECK(markers(efsim::render::read_png(frame)) > 0);
  // The same episode under MODIA does not collide: no marker.
  const auto calm = run_efsim("render --world '" + world + "' --env no-high-aggressive --seed 4 "
                              "--at 6.85 --size 640x360 --out '" + (tmp.path / "m").string() + "'");
  REQUIRE_MESSAGE(calm.status == 0, calm.err);
  CHECK(markers(efsim::render::read_png(tmp.path / "m" / "t006.85.png")) == 0);
  CHECK(run_efsim("render --world '" + world + "' --env no-high-aggressive --seed 4 --policy bogus --at 1 "
                  "--out '" + (tmp.path / "x").string() + "'")
            .status == 2);
}

TEST_CASE("the ego's label: the applied action and what the ego is doing") {
  using efsim::experiment::ego_activity;
  using efsim::planner::Action;
  CHECK(ego_activity(Action::go, 5.0, -2.8, false) == "go (braking for the line)");
  CHECK(ego_activity(Action::go, 5.0, -2.8, true) == "go (braking)");
  CHECK(ego_activity(Action::stop, 0.0, 0.0, false) == "stop (holding at the line)");
  CHECK(ego_activity(Action::stop, 0.0, 0.0, true) == "stop (stopped)");
  CHECK(ego_activity(Action::go, 3.0, 1.5, true) == "go (accelerating)");
  CHECK(ego_activity(Action::edge, 2.0, 0.1, true) == "edge (cruising)");
}

namespace {
// The captions FrameCapture gives an episode run with set_end from a first run.
std::vector<std::string> captions_of(const std::string& env, std::uint64_t seed, const char* policy,
                                     std::vector<double> times, double* end = nullptr, double every = 0) {
  const auto scenario = efsim::worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml");
  const auto selection = efsim::agents::select_environment(scenario, env);
  const auto pomdp = efsim::planner::make_stop_uncontrolled(efsim::planner::StopUncontrolledParams{});
  const auto policy_q = efsim::planner::solve_qmdp(pomdp);
  efsim::agents::EpisodeOptions eo;
  eo.policy = efsim::agents::parse_ego_policy(policy);
  efsim::render::FrameOptions o;
  o.width = 320;
  o.height = 180;
  o.text_size = 9;
  efsim::experiment::FrameCapture capture(std::move(times), every, o);
  const auto first = efsim::agents::run_episode(scenario, selection, seed, pomdp, policy_q, eo);
  capture.set_end(scenario.episode.dt_s, static_cast<int>(first.trace.size()) - 1,
                  efsim::experiment::episode_outcome_text(first));
  const auto r = efsim::agents::run_episode(scenario, selection, seed, pomdp, policy_q, eo, &capture);
  if (end) *end = r.metrics.total_time;
  return capture.captions();
}
}  // namespace

TEST_CASE("frames carry the time of the world they show, and the last names the outcome whatever it is") {
  double end = 0;
  // The colliding step: 6.90 s, the contact time (as trace.csv and episode.json).
  auto c = captions_of("no-high-aggressive", 4, "always-go", {6.0}, &end);
  CHECK(end == doctest::Approx(6.9));
  REQUIRE(c.size() == 2);
  CHECK(c[0].rfind("t = 6.00 s", 0) == 0);
  CHECK(c[1].rfind("t = 6.90 s", 0) == 0);
  CHECK(c[1].find("COLLISION") != std::string::npos);
  // A goal: asked for its last step, that frame names it.
  c = captions_of("no-med-normal", 3, "modia", {1.0, 15.2}, &end);
  CHECK(end == doctest::Approx(15.2));
  REQUIRE(c.size() == 2);
  char goal[64];
  std::snprintf(goal, sizeof goal, "outcome: goal at %.2f s", end);
  CHECK(c[1].find(goal) != std::string::npos);
  CHECK(c[0].find("outcome") == std::string::npos);
  // Every 5 s: 0.05, 5.00, 10.00, 15.00 and the last step, which names the outcome.
  c = captions_of("no-med-normal", 3, "modia", {}, &end, 5.0);
  REQUIRE(c.size() == 5);
  CHECK(c[1].rfind("t = 5.00 s", 0) == 0);
  CHECK(c[4].find(goal) != std::string::npos);
  CHECK(efsim::experiment::episode_outcome_text(efsim::agents::EpisodeResult{}) == "outcome: timeout at 0.00 s");
}
