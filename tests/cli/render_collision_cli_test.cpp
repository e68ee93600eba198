// efsim render --policy always-go into a collision: the colliding step is
// rendered (no "ended before" warning for its time), marked, and named in the
// header; the ego's label says what it does.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "render/colours.h"
#include "render/image.h"
#include "tools/experiment/episode_frames.h"
#include "tests/cli/cli_runner.h"

using efsim::test::run_efsim;
using efsim::test::TempDir;

TEST_CASE("render --policy always-go --at the collision time renders the colliding step, marked") {
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  TempDir tmp;
  // no-high-aggressive seed 4 under always-go collides at 6.9 s (the step
  // that starts at 6.85 s ends in contact).
  const auto r = run_efsim("render --world '" + world + "' --env no-high-aggressive --seed 4 --policy always-go "
                           "--at 6.9 --size 640x360 --out '" + tmp.path.string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.err.find("ended") == std::string::npos);
  const auto frame = tmp.path / "t006.85.png";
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
