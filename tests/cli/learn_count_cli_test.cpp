// efsim learn --count: belief (the default) counts the recorded DC states,
// observation the raw observations; a history without states is an error.
#include <doctest/doctest.h>

#include <string>

#include "planner/history_io.h"
#include "planner/model_file.h"
#include "tests/cli/cli_runner.h"

using namespace efsim::planner;
using efsim::test::TempDir;
using efsim::test::run_efsim;

namespace {
std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }
}  // namespace

TEST_CASE("learn --count: belief states vs raw observations, and a history without states") {
  TempDir dir;
  EpisodeHistory h;
  h.env = "no-low-normal";
  h.seed = 2;
  // Observation flickers 100 -> 132 (aggressiveness noise); the belief stays at 100.
  h.steps = {{Action::go, {{4, 100, 100}}}, {Action::go, {{4, 132, 100}}}, {Action::go, {{4, 100, 100}}}};
  const std::vector<EpisodeHistory> hs{h};
  write_histories(histories_path(dir.path, "no-low-normal"), hs);
  REQUIRE(run_efsim("learn --histories " + q(dir.path) + " --env no-low-normal --out " + q(dir / "b.json")).status == 0);
  const auto b = load_model((dir / "b.json").string());
  CHECK(b.counts.at(100, 2, 100) == 2);
  CHECK(b.counts.total() == 2);
  REQUIRE(run_efsim("learn --histories " + q(dir.path) + " --env no-low-normal --count observation --out " +
                    q(dir / "o.json"))
              .status == 0);
  const auto o = load_model((dir / "o.json").string());
  CHECK(o.counts.at(100, 2, 132) == 1);
  CHECK(o.counts.at(132, 2, 100) == 1);

  TempDir old;  // no states at all; the first record checked is step 1 (the lookup of t+1 comes first)
  h.steps = {{Action::go, {{4, 100}}}, {Action::go, {{4, 132}}}};
  const std::vector<EpisodeHistory> hs2{h};
  write_histories(histories_path(old.path, "no-low-normal"), hs2);
  const auto r = run_efsim("learn --histories " + q(old.path) + " --env no-low-normal --out " + q(old / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: history no-low-normal seed 2 step 1 rival 4: no belief state recorded (count observations "
                 "instead)\n");
  CHECK_FALSE(std::filesystem::exists(old / "m.json"));
  CHECK(run_efsim("learn --histories " + q(old.path) + " --env no-low-normal --count states --out " + q(old / "m.json"))
            .status == 2);
}
