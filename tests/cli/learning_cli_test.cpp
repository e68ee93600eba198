// End to end: efsim learn on histories this test writes, then efsim filter.
#include <doctest/doctest.h>

#include <string>

#include "planner/history_io.h"
#include "planner/model_file.h"
#include "tests/cli/cli_runner.h"

using namespace efsim::planner;
using efsim::test::TempDir;
using efsim::test::run_efsim;
using efsim::test::write_text;

namespace {

// Rival 7 seen at steps 0..2, then unseen, then at 4: pairs (0,1), (1,2) only.
void write_env(const TempDir& dir, const std::string& env, int obs) {
  EpisodeHistory h;
  h.env = env;
  h.seed = 3;
  h.steps = {{Action::go, {{7, obs}}}, {Action::go, {{7, obs + 1}}}, {Action::edge, {{7, obs + 1}}},
             {Action::stop, {}}, {Action::go, {{7, obs}}}};
  const std::vector<EpisodeHistory> hs{h, h};
  write_histories(histories_path(dir.path, env), hs);
}

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace

TEST_CASE("learning cli: learn counts the histories and writes the learned model") {
  TempDir dir;
  write_env(dir, "no-low-cautious", 0);
  const auto r = run_efsim("learn --histories " + q(dir.path) + " --env no-low-cautious --count observation --prior-count 10 --out " +
                           q(dir / "m.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("environment no-low-cautious: 2 episodes, 10 steps, 4 transitions counted (2 distinct (s,a,s'))") !=
        std::string::npos);
  const auto m = load_model((dir / "m.json").string());
  CHECK(m.prior_count == 10);
  CHECK(m.counts.at(0, 2, 1) == 2);  // go between obs 0 and 1
  CHECK(m.counts.at(1, 2, 1) == 2);  // a_1 = go between obs 1 (t=1) and 1 (t=2)
  CHECK(m.counts.at(1, 1, 1) == 0);  // a_2 = edge leads into the gap: no pair
  CHECK(m.counts.total() == 4);
}

TEST_CASE("learning cli: filter prints the weight table and writes the filtered model") {
  TempDir dir;
  write_env(dir, "no-low-cautious", 0);
  write_env(dir, "no-low-aggressive", 10);
  write_env(dir, "yes-high-normal", 20);
  for (const char* env : {"no-low-cautious", "no-low-aggressive", "yes-high-normal"})
    REQUIRE(run_efsim("learn --histories " + q(dir.path) + " --env " + env + " --count observation --out " + q(dir / (std::string(env) + ".json")))
                .status == 0);
  const std::string models = " --models " + q(dir / "no-low-cautious.json") + " " + q(dir / "no-low-aggressive.json") +
                             " " + q(dir / "yes-high-normal.json");
  auto r = run_efsim("filter" + models + " --at no-low-normal --out " + q(dir / "f.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("method gaussian at no-low-normal (sigma 1, lengthscale 1)") != std::string::npos);
  CHECK(r.out.find("no-low-cautious") != std::string::npos);
  CHECK(r.out.find("0.413760") != std::string::npos);  // hand-computed, see learning_filter_test
  CHECK(r.out.find("0.172481") != std::string::npos);
  const auto f = load_model((dir / "f.json").string());
  CHECK(f.kind == ModelFile::Kind::filtered);
  CHECK(f.sources.at(2).weight == doctest::Approx(0.17248068623046983));

  r = run_efsim("filter" + models + " --at no-low-normal --kernel nearest --out " + q(dir / "n.json"));
  CHECK(r.status == 0);
  CHECK(load_model((dir / "n.json").string()).sources.at(0).weight == 1);

  r = run_efsim("filter" + models + " --at no-low-normal --fit --out " + q(dir / "fit.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("fitted lengthscale ") != std::string::npos);
  CHECK(r.out.find("0.05 ") != std::string::npos);  // first grid point of the curve
  CHECK(load_model((dir / "fit.json").string()).lengthscales.size() == 1);

  r = run_efsim("filter" + models + " --at no-low-normal --fit --per-axis --out " + q(dir / "fit3.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("fitted lengthscales visibility ") != std::string::npos);
  CHECK(load_model((dir / "fit3.json").string()).lengthscales.size() == 3);
}

TEST_CASE("learning cli: bad input exits 1 with the message, usage errors exit 2") {
  TempDir dir;
  write_env(dir, "no-low-cautious", 0);
  auto r = run_efsim("learn --histories " + q(dir.path) + " --env x --out " + q(dir / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("efsim: unknown environment 'x': want VIS-DENSITY-BEHAVIOR") == 0);
  r = run_efsim("learn --histories " + q(dir.path) + " --env yes-low-normal --out " + q(dir / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("no histories of environment 'yes-low-normal'") != std::string::npos);
  write_text(dir / "bad-low-normal.hist", "efsim-histories 1\nepisode no-med-normal 1 1\nfly\n");
  write_text(dir / "no-med-normal.hist", "efsim-histories 1\nepisode no-med-normal 1 1\nfly\n");
  r = run_efsim("learn --histories " + q(dir.path) + " --env no-med-normal --out " + q(dir / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("no-med-normal.hist:3: bad action 'fly'") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "m.json"));
  write_text(dir / "bad.json", "{\n \"kind\": \"learned\",\n \"format\": \"efsim-model\", \"counts\": [[0,0,0,-2]]\n}");
  r = run_efsim("filter --models " + q(dir / "bad.json") + " --at no-low-normal --out " + q(dir / "f.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("bad.json: ") != std::string::npos);
  write_text(dir / "bad2.json", "{ \"kind\": ");
  r = run_efsim("filter --models " + q(dir / "bad2.json") + " --at no-low-normal --out " + q(dir / "f.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("bad2.json:1: malformed JSON") != std::string::npos);
  REQUIRE(run_efsim("learn --histories " + q(dir.path) + " --env no-low-cautious --count observation --out " + q(dir / "m.json")).status == 0);
  r = run_efsim("filter --models " + q(dir / "m.json") + " --at no-low-nope --out " + q(dir / "f.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("efsim: unknown environment 'no-low-nope'") == 0);
  r = run_efsim("filter --models " + q(dir / "m.json") + " --at no-low-normal --kernel cubic --out " + q(dir / "f.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("unknown filter method 'cubic'") != std::string::npos);
  r = run_efsim("filter --models " + q(dir / "m.json") + " --at no-low-normal --bogus --out " + q(dir / "f.json"));
  CHECK(r.status == 2);
  r = run_efsim("learn --env no-low-normal --out " + q(dir / "m.json"));
  CHECK(r.status == 2);
}
