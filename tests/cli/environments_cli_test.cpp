// Environments from the world file (issue 12 item 5): learn, filter and
// experiment on worlds whose environments are not the paper's 18 (visibility
// variants hedge/truck/open, densities of 3 and 10 vehicles), on the shipped
// four-way stop, and on a T junction imported from OpenDRIVE; and the errors
// when a model, a config or a name belongs to another world.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "planner/model_file.h"
#include "tests/cli/cli_runner.h"
#include "tests/cli/hedge_world.h"

using namespace efsim;
using namespace efsim::test;

namespace {

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

const std::string kPaperWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
const std::string kHedgeSpace =
    "visibility hedge|truck|open, density sparse|busy, behavior cautious|normal|aggressive";
const std::string kPaperSpace = "visibility no|yes, density low|med|high, behavior cautious|normal|aggressive";

// A tiny experiment (seconds): 3 training environments x 4 seeds, efforts 1
// and 2 at one holdout, 2 trials per cell.
std::string tiny_config(const TempDir& dir, const std::string& world, const std::string& envs,
                        const std::string& holdout) {
  const auto path = dir / "tiny.xml";
  write_text(path, "<experiment>\n  <world file='" + world + "'/>\n  <training environments='" + envs +
                       "' seeds='0..3'/>\n  <evaluation holdout='" + holdout +
                       "' efforts='1,2' trials='2'/>\n  <statistics bootstrap_samples='100'/>\n</experiment>\n");
  return path.string();
}

// Runs the tiny experiment and checks the table holds the holdout's rows.
void run_tiny(const TempDir& dir, const std::string& world, const std::string& envs, const std::string& holdout) {
  const auto cfg = tiny_config(dir, world, envs, holdout);
  const auto r = run_efsim("experiment --quiet --no-report --jobs 2 --config " + q(cfg) + " --out " + q(dir / "res"));
  REQUIRE_MESSAGE(r.status == 0, r.err);
  const auto table = read_text(dir / "res" / "table1.csv");
  CHECK(table.find(holdout + ",experience-filter,1,") != std::string::npos);
  CHECK(table.find(holdout + ",explicit-training,") != std::string::npos);
  const auto trials = read_text(dir / "res" / "trials.csv");
  CHECK(std::count(trials.begin(), trials.end(), '\n') == 1 + 8 * 2);  // (EF, entire, NN) x 2 + explicit + prior
  std::stringstream list(envs);
  for (std::string env; std::getline(list, env, ',');)
    CHECK_MESSAGE(std::filesystem::exists(dir / "res" / "models" / "learned" / (env + ".json")), env);
}

bool have_netconvert() { return std::system("command -v netconvert >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("environments cli: a world with its own visibility variants and densities learns and filters") {
  TempDir dir;
  const auto world = dir / "hedge.xml";
  write_text(world, hedge_world_text());
  // generate and `all` mean the world's 18.
  auto r = run_efsim("generate --world " + q(world) + " --env truck-busy-normal,hedge-sparse-aggressive --seeds 0..1 "
                     "--jobs 1 --out " + q(dir / "h"));
  REQUIRE_MESSAGE(r.status == 0, r.err);
  r = run_efsim("learn --world " + q(world) + " --histories " + q(dir / "h") + " --env truck-busy-normal --out " +
                q(dir / "a.json"));
  REQUIRE_MESSAGE(r.status == 0, r.err);
  r = run_efsim("learn --world " + q(world) + " --histories " + q(dir / "h") + " --env hedge-sparse-aggressive --out " +
                q(dir / "b.json"));
  REQUIRE_MESSAGE(r.status == 0, r.err);
  const auto a = planner::load_model((dir / "a.json").string());
  CHECK(a.space.describe() == kHedgeSpace);
  CHECK(a.coordinates == planner::EnvPoint{1, 10, 2});
  r = run_efsim("filter --world " + q(world) + " --models " + q(dir / "a.json") + " " + q(dir / "b.json") +
                " --at open-sparse-normal --out " + q(dir / "f.json"));
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.out.find("method gaussian at open-sparse-normal") == 0);
  CHECK(planner::load_model((dir / "f.json").string()).coordinates == planner::EnvPoint{2, 3, 2});

  // Errors: exit 1, one line, nothing written.
  r = run_efsim("learn --world " + q(world) + " --histories " + q(dir / "h") + " --env no-low-normal --out " +
                q(dir / "x.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, "
                 "DENSITY sparse|busy, BEHAVIOR cautious|normal|aggressive (bad part 'no')\n");
  r = run_efsim("filter --models " + q(dir / "a.json") + " --at no-low-normal --out " + q(dir / "x.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("efsim: unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open") == 0);
  r = run_efsim("filter --world " + q(kPaperWorld) + " --models " + q(dir / "a.json") + " --at no-low-normal --out " +
                q(dir / "x.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "a.json").string() + ": environments: learned in a world whose environments are " +
                     kHedgeSpace + ", not those of --world " + kPaperWorld + " (" + kPaperSpace + ")\n");
  // A paper-world model mixed with a hedge-world one.
  REQUIRE(run_efsim("generate --world " + q(kPaperWorld) + " --env no-low-normal --seeds 0 --jobs 1 --out " +
                    q(dir / "p")).status == 0);
  REQUIRE(run_efsim("learn --histories " + q(dir / "p") + " --env no-low-normal --out " + q(dir / "p.json")).status == 0);
  r = run_efsim("filter --models " + q(dir / "a.json") + " " + q(dir / "p.json") + " --at truck-busy-normal --out " +
                q(dir / "x.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "p.json").string() + ": environments: learned in a world whose environments are " +
                     kPaperSpace + ", but " + (dir / "a.json").string() + " in one whose are " + kHedgeSpace + "\n");
  CHECK(!std::filesystem::exists(dir / "x.json"));
  // A world whose values cannot make a space is refused by learn with FILE:LINE.
  write_text(dir / "bad.xml", replace_once(hedge_world_text(), "vehicles=\"10\"", "vehicles=\"3\""));
  r = run_efsim("learn --world " + q(dir / "bad.xml") + " --histories " + q(dir / "h") +
                " --env truck-busy-normal --out " + q(dir / "x.json"));
  CHECK(r.status == 1);
  CHECK(r.err.find("efsim: " + (dir / "bad.xml").string() + ":") == 0);
  CHECK(r.err.find(": <density> attribute 'vehicles': 3 is also density 'sparse'") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "x.json"));
}

TEST_CASE("environments cli: experiment on a world with its own environments, and its errors") {
  TempDir dir;
  write_text(dir / "hedge.xml", hedge_world_text());
  run_tiny(dir, "hedge.xml", "hedge-sparse-normal,truck-busy-aggressive,open-busy-cautious", "hedge-sparse-normal");
  CHECK(read_text(dir / "res" / "models" / "learned" / "truck-busy-aggressive.json").find("\"environments\"") !=
        std::string::npos);
  // --holdout is read in the world's environments.
  const auto cfg = (dir / "tiny.xml").string();
  auto r = run_efsim("experiment --quiet --no-report --config " + q(cfg) + " --holdout no-low-normal --out " +
                     q(dir / "res2"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, "
                 "DENSITY sparse|busy, BEHAVIOR cautious|normal|aggressive (bad part 'no')\n");
  // A config naming an environment the world lacks: FILE:LINE, nothing run.
  tiny_config(dir, "hedge.xml", "hedge-sparse-normal,no-low-normal", "hedge-sparse-normal");
  r = run_efsim("experiment --quiet --no-report --config " + q(cfg) + " --out " + q(dir / "res3"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + cfg + ":3: <training>: attribute 'environments': unknown environment 'no-low-normal': want "
                 "VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, DENSITY sparse|busy, BEHAVIOR "
                 "cautious|normal|aggressive (bad part 'no') in world " + (dir / "hedge.xml").string() + "\n");
  CHECK(!std::filesystem::exists(dir / "res3"));
}

TEST_CASE("environments cli: experiment on the shipped four-way stop") {
  TempDir dir;
  run_tiny(dir, std::string(EFSIM_SOURCE_DIR) + "/worlds/four_way_stop.xml",
           "no-low-normal,yes-high-aggressive,no-high-cautious", "no-low-normal");
}

TEST_CASE("environments cli: experiment on a T junction imported from OpenDRIVE") {
  if (!have_netconvert()) {
    MESSAGE("netconvert not found (Debian package 'sumo'): imported-world experiment skipped");
    return;
  }
  TempDir dir;
  // The T of tests/cli/import_cli_test.cpp: the stem from the south stops.
  write_text(dir / "j.nod.xml",
             "<nodes>\n<node id=\"C\" x=\"100\" y=\"100\" type=\"priority_stop\"/>\n<node id=\"S\" x=\"100\" y=\"0\"/>"
             "<node id=\"E\" x=\"200\" y=\"100\"/><node id=\"W\" x=\"0\" y=\"100\"/>\n</nodes>\n");
  std::string edges = "<edges>\n";
  for (const auto& [n, prio] : {std::pair<std::string, int>{"S", 1}, {"E", 2}, {"W", 2}}) {
    edges += "<edge id=\"" + n + "2C\" from=\"" + n + "\" to=\"C\" numLanes=\"1\" priority=\"" + std::to_string(prio) + "\"/>\n";
    edges += "<edge id=\"C2" + n + "\" from=\"C\" to=\"" + n + "\" numLanes=\"1\" priority=\"" + std::to_string(prio) + "\"/>\n";
  }
  write_text(dir / "j.edg.xml", edges + "</edges>\n");
  const std::string cmd = "cd " + q(dir.path) +
                          " && SUMO_HOME=/usr/share/sumo netconvert --node-files j.nod.xml --edge-files j.edg.xml "
                          "--no-turnarounds true --no-warnings true --opendrive-output j.xodr >netconvert.log 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto imp = run_efsim("import --opendrive " + q(dir / "j.xodr") + " --template " + q(kPaperWorld) + " --out " +
                             q(dir / "t.xml"));
  REQUIRE_MESSAGE(imp.status == 0, imp.err);
  run_tiny(dir, "t.xml", "no-low-normal,yes-high-aggressive,no-high-cautious", "no-low-normal");
}
