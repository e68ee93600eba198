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
