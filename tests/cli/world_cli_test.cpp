// efsim run / generate end to end: files, determinism, job-count
// independence and the exit status of bad input.
#include <doctest/doctest.h>

#include <algorithm>

#include "tests/cli/cli_runner.h"

using namespace efsim::test;

static const std::string kW = std::string("--world '") + EFSIM_SOURCE_DIR + "/worlds/t_intersection.xml'";

TEST_CASE("run writes episode.json and trace.csv, the same seed gives the same bytes") {
  TempDir a, b;
  const auto r1 = run_efsim("run " + kW + " --env no-low-normal --seed 7 --out '" + a.path.string() + "'");
  const auto r2 = run_efsim("run " + kW + " --env no-low-normal --seed 7 --out '" + b.path.string() + "'");
  REQUIRE(r1.status == 0);
  REQUIRE(r2.status == 0);
  const auto j = read_text(a / "episode.json");
  CHECK(j.find("\"collision_risk\"") != std::string::npos);
  CHECK(j.find("\"model\": \"prior\"") != std::string::npos);
  CHECK(read_text(a / "trace.csv").rfind("t,x,y,yaw,speed,accel,ego_pos,action,visibility,num_dcs,nearest_rival_distance\n", 0) == 0);
  CHECK(read_text(a / "trace.csv") == read_text(b / "trace.csv"));
  CHECK(j == read_text(b / "episode.json"));
}

TEST_CASE("generate: --jobs 1 and --jobs 2 give identical metrics and histories") {
  TempDir a, b;
  const std::string args = "generate " + kW + " --env no-med-normal,yes-low-aggressive --seeds 0..5";
  REQUIRE(run_efsim(args + " --jobs 1 --out '" + a.path.string() + "'").status == 0);
  REQUIRE(run_efsim(args + " --jobs 2 --out '" + b.path.string() + "'").status == 0);
  const auto m = read_text(a / "metrics.csv");
  CHECK(m == read_text(b / "metrics.csv"));
  CHECK(std::count(m.begin(), m.end(), '\n') == 13);
  CHECK(read_text(a / "no-med-normal.hist") == read_text(b / "no-med-normal.hist"));
  CHECK(read_text(a / "yes-low-aggressive.hist").rfind("efsim-histories 1\n", 0) == 0);
}

TEST_CASE("generate resumes: finished environments are reused, the output is the same") {
  TempDir a, b;
  const std::string args = "generate " + kW + " --env no-med-normal,yes-low-aggressive --seeds 0..3 --jobs 2";
  REQUIRE(run_efsim(args + " --out '" + a.path.string() + "'").status == 0);
  // A run "killed" after its first environment: only that environment's files.
  REQUIRE(run_efsim("generate " + kW + " --env no-med-normal --seeds 0..3 --out '" + b.path.string() + "'").status == 0);
  std::filesystem::remove(b / "metrics.csv");
  const auto resumed = run_efsim(args + " --out '" + b.path.string() + "'");
  REQUIRE(resumed.status == 0);
  CHECK(resumed.err.find("generate: 4 episodes reused from an earlier run") != std::string::npos);
  CHECK(read_text(a / "metrics.csv") == read_text(b / "metrics.csv"));
  CHECK(read_text(a / "yes-low-aggressive.hist") == read_text(b / "yes-low-aggressive.hist"));
  // Other seeds are other content: nothing is reused.
  const auto other = run_efsim("generate " + kW + " --env no-med-normal --seeds 0..4 --out '" + b.path.string() + "'");
  REQUIRE(other.status == 0);
  CHECK(other.err.find("reused") == std::string::npos);
}

TEST_CASE("bad input: seed range, environment, world file -> exit 1 with one line") {
  TempDir d;
  const auto r = run_efsim("generate " + kW + " --seeds 5..1 --out '" + d.path.string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: bad seed range '5..1': the last seed is below the first\n");
  const auto e = run_efsim("run " + kW + " --env no-huge-normal --out '" + d.path.string() + "'");
  CHECK(e.status == 1);
  CHECK(e.err.find("efsim: unknown environment 'no-huge-normal'") == 0);
  write_text(d / "bad.xml", "<world>\n<junction x=\"0\" y=\"0\" length=\"-7\" width=\"7\"/>\n</world>\n");
  const auto w = run_efsim("run --world '" + (d / "bad.xml").string() + "' --out '" + d.path.string() + "'");
  CHECK(w.status == 1);
  CHECK(w.err.find("bad.xml:2: <junction> attribute 'length': must be > 0, got -7") != std::string::npos);
  write_text(d / "mal.xml", "<world>\n<junction\n");
  CHECK(run_efsim("run --world '" + (d / "mal.xml").string() + "' --out '" + d.path.string() + "'").status == 1);
  CHECK(run_efsim("run " + kW + " --policy sometimes --out '" + d.path.string() + "'").status == 1);
}

TEST_CASE("bad input: a world with the old blocking box attribute -> exit 1, nothing written") {
  TempDir d;
  std::string xml = read_text(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml");
  const std::string from = "ego_at_distance_m=\"1.5\"";
  xml.replace(xml.find(from), from.size(), from + " blocking_length_m=\"5\"");
  write_text(d / "old.xml", xml);
  const auto r = run_efsim("run --world '" + (d / "old.xml").string() + "' --env no-low-normal --out '" +
                           (d / "ep").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (d / "old.xml").string() + ":90: unknown attribute 'blocking_length_m' on <perception>\n");
  CHECK_FALSE(std::filesystem::exists(d / "ep"));
}
