// The conflict metrics reach episode.json and metrics.csv (their values are
// tested on hand-placed vehicles in tests/agents/conflict_metrics_test.cpp).
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.h"

using efsim::test::TempDir;
using efsim::test::run_efsim;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("run and generate: min_ttc, min_pet and conflict_rivals in episode.json and metrics.csv") {
  TempDir d;
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  REQUIRE(run_efsim("run --world '" + world + "' --env no-med-normal --seed 1 --out '" + (d / "ep").string() + "'")
              .status == 0);
  const auto j = nlohmann::json::parse(slurp(d / "ep" / "episode.json"));
  const auto& m = j["metrics"];
  REQUIRE(m.contains("min_ttc"));
  CHECK(m["min_ttc"].get<double>() >= 0);
  CHECK(m["min_ttc"].get<double>() <= 10);
  CHECK(m["min_pet"].get<double>() >= 0);
  CHECK(m["min_pet"].get<double>() <= 10);
  CHECK(m["conflict_rivals"].get<int>() >= 0);
  REQUIRE(run_efsim("generate --world '" + world + "' --env no-low-normal --seeds 0..1 --jobs 1 --out '" +
                    (d / "gen").string() + "'")
              .status == 0);
  const std::string csv = slurp(d / "gen" / "metrics.csv");
  CHECK(csv.substr(0, csv.find('\n')) ==
        "env,seed,outcome,min_distance,collision_risk,discomfort,time_taken,total_time,collisions,min_ttc,min_pet,"
        "conflict_rivals");
}
