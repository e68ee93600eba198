// End-to-end tests of `efsim model solve --solver pbvi`, `efsim model
// simulate`, `--solver` on run and `<modia solver>` in a world file: outputs
// read back, errors by exit status and exact message.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "planner/alpha_file.h"
#include "tests/cli/cli_runner.h"
#include "tests/cli/tiger_pomdp.h"

using namespace efsim::test;

namespace {

double mean_of(const std::string& out) {
  const auto at = out.find("mean discounted return: ");
  REQUIRE(at != std::string::npos);
  return std::stod(out.substr(at + 24));
}
}  // namespace

TEST_CASE("cli: model solve --solver pbvi writes many vectors per action - simulate scores them") {
  TempDir tmp;
  write_text(tmp / "tiger.pomdp", kTigerPomdp);
  const std::string pomdp = "'" + (tmp / "tiger.pomdp").string() + "'";
  auto r = run_efsim("model solve --solver pbvi --pomdp " + pomdp + " --out '" + (tmp / "p.alpha").string() + "'");
  REQUIRE(r.status == 0);
  CHECK(r.err.rfind("PBVI (Perseus): ", 0) == 0);
  const auto p = efsim::planner::read_alpha_file((tmp / "p.alpha").string(), 2, 3);
  CHECK(p.num_vectors() > 3);
  CHECK(p.value(std::vector<double>{0.5, 0.5}) == doctest::Approx(19.37).epsilon(0.003));
  r = run_efsim("model solve --pomdp " + pomdp + " --out '" + (tmp / "q.alpha").string() + "'");
  REQUIRE(r.status == 0);
  r = run_efsim("model simulate --pomdp " + pomdp + " --alpha '" + (tmp / "p.alpha").string() +
                "' --episodes 2000 --horizon 100 --seed 5");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("95% interval: [") != std::string::npos);
  const double pbvi = mean_of(r.out);
  CHECK(std::abs(pbvi - 19.37) < 2.5);  // ± a few standard errors (sd ≈ 40, n = 2000)
  // Same seed, same bytes.
  CHECK(run_efsim("model simulate --pomdp " + pomdp + " --alpha '" + (tmp / "p.alpha").string() +
                  "' --episodes 2000 --horizon 100 --seed 5")
            .out == r.out);
}

TEST_CASE("cli: bad solver names and bad .alpha files fail with the exact message") {
  TempDir tmp;
  write_text(tmp / "tiger.pomdp", kTigerPomdp);
  const std::string pomdp = "'" + (tmp / "tiger.pomdp").string() + "'";
  auto r = run_efsim("model solve --solver sarsop --pomdp " + pomdp + " --out '" + (tmp / "x.alpha").string() + "'");
  CHECK(r.status != 0);
  CHECK(r.err.find("--solver: sarsop not in {qmdp,pbvi}") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(tmp / "x.alpha"));
  write_text(tmp / "bad.alpha", "0\n1 2 3\n");
  r = run_efsim("model simulate --pomdp " + pomdp + " --alpha '" + (tmp / "bad.alpha").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (tmp / "bad.alpha").string() + ":2: vector has 3 values, want 2 (one per state)\n");
}

TEST_CASE("cli: <modia solver> must name a registered solver") {
  TempDir tmp;
  std::string world = read_text(std::filesystem::path(EFSIM_SOURCE_DIR) / "worlds" / "t_intersection.xml");
  const auto at = world.find("<modia");
  REQUIRE(at != std::string::npos);
  world.insert(at + 6, " solver=\"sarsop\"");
  write_text(tmp / "w.xml", world);
  const auto r = run_efsim("run --world '" + (tmp / "w.xml").string() + "' --out '" + (tmp / "o").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err.find("<modia> attribute 'solver': unknown solver 'sarsop' (want qmdp|pbvi)") != std::string::npos);
}

TEST_CASE("cli: model solve --beliefs-from replays MODIA's DC beliefs - generate --alpha runs that policy") {
  TempDir tmp;
  const std::string d = tmp.path.string();
  auto r = run_efsim("generate --env no-low-normal --seeds 0..1 --jobs 1 --out '" + d + "/q'");
  REQUIRE(r.status == 0);
  r = run_efsim("model export --out '" + d + "/prior.pomdp'");
  REQUIRE(r.status == 0);
  const std::string solve = "model solve --solver pbvi --pomdp '" + d + "/prior.pomdp' --belief-points 20 --iterations 3 ";
  r = run_efsim(solve + "--beliefs-from '" + d + "/q' --recorded-points 6 --out '" + d + "/a.alpha'");
  REQUIRE(r.status == 0);
  CHECK(r.err.find(" DC beliefs replayed from 2 episodes\n") != std::string::npos);
  CHECK(r.err.find("PBVI (Perseus): 20 beliefs, 3 stages") != std::string::npos);
  // Deterministic: the same histories and seed give the same bytes.
  REQUIRE(run_efsim(solve + "--beliefs-from '" + d + "/q' --recorded-points 6 --out '" + d + "/b.alpha'").status == 0);
  CHECK(read_text(tmp / "a.alpha") == read_text(tmp / "b.alpha"));
  // --recorded-points 0 is the plain collection.
  REQUIRE(run_efsim(solve + "--beliefs-from '" + d + "/q' --recorded-points 0 --out '" + d + "/c.alpha'").status == 0);
  REQUIRE(run_efsim(solve + "--out '" + d + "/plain.alpha'").status == 0);
  CHECK(read_text(tmp / "c.alpha") == read_text(tmp / "plain.alpha"));
  // --collect-epsilon 1 is the default.
  REQUIRE(run_efsim(solve + "--collect-epsilon 1 --out '" + d + "/e1.alpha'").status == 0);
  CHECK(read_text(tmp / "e1.alpha") == read_text(tmp / "plain.alpha"));
  // generate --alpha: the same episodes for --jobs 1 and 2, labelled with the file.
  r = run_efsim("generate --env no-low-normal --seeds 0..1 --jobs 1 --alpha '" + d + "/a.alpha' --out '" + d + "/g1'");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("(" + d + "/a.alpha)") != std::string::npos);
  REQUIRE(run_efsim("generate --env no-low-normal --seeds 0..1 --jobs 2 --alpha '" + d + "/a.alpha' --out '" + d +
                    "/g2'")
              .status == 0);
  CHECK(read_text(tmp / "g1" / "metrics.csv") == read_text(tmp / "g2" / "metrics.csv"));
  CHECK(read_text(tmp / "g1" / "no-low-normal.hist") == read_text(tmp / "g2" / "no-low-normal.hist"));
}

TEST_CASE("cli: the belief-set options refuse bad values with the exact message") {
  TempDir tmp;
  write_text(tmp / "tiger.pomdp", kTigerPomdp);
  const std::string d = tmp.path.string();
  const std::string solve = "model solve --pomdp '" + d + "/tiger.pomdp' --out '" + d + "/x.alpha' ";
  auto r = run_efsim(solve + "--solver pbvi --collect-epsilon 2");
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --collect-epsilon: Value 2 not in range 0.000000 to 1.000000\nRun with --help for usage.\n");
  r = run_efsim(solve + "--solver pbvi --recorded-points -1");
  CHECK(r.status == 2);
  CHECK(r.err.find("--recorded-points: Value -1 not in range 0 to 1000000") != std::string::npos);
  std::filesystem::create_directories(tmp / "empty");
  r = run_efsim(solve + "--beliefs-from '" + d + "/empty'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: --beliefs-from is a pbvi option (the solver is qmdp)\n");
  r = run_efsim(solve + "--solver pbvi --beliefs-from '" + d + "/empty'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + d + "/empty: no .hist files (efsim generate writes them)\n");
  CHECK_FALSE(std::filesystem::exists(tmp / "x.alpha"));
  // generate takes a policy from a solver or from a file, not both.
  r = run_efsim("generate --env no-low-normal --seeds 0 --solver qmdp --alpha '" + d + "/tiger.pomdp' --out '" + d +
                "/g'");
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --solver excludes --alpha\nRun with --help for usage.\n");
}
