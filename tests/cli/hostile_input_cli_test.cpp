// Issue 10, end to end: each bad input exits with the exact status and message
// and leaves nothing behind (no *.tmp-PID, no empty output folder).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "planner/history_io.h"
#include "planner/model_file.h"
#include "tests/cli/cli_runner.h"

using namespace efsim::test;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

// Every file under `dir` (recursively), as names relative to it, sorted.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

const char* kTiger = "discount: 0.95\nvalues: reward\nstates: 2\nactions: 1\nobservations: 2\n"
                     "T: 0 identity\nO: 0 uniform\nR: 0 : 0 : * : * 1\n";

void write_hist(const fs::path& dir, const std::string& env) {
  efsim::planner::EpisodeHistory h;
  h.env = env;
  h.seed = 1;
  h.steps = {{efsim::planner::Action::go, {{7, 3}}}, {efsim::planner::Action::go, {{7, 4}}}};
  const std::vector<efsim::planner::EpisodeHistory> hs{h};
  efsim::planner::write_histories(efsim::planner::histories_path(dir, env), hs);
}

}  // namespace

TEST_CASE("hostile cli: --out naming an existing directory leaves nothing behind") {
  TempDir dir;
  write_text(dir / "t.pomdp", kTiger);
  write_hist(dir.path, "no-low-normal");
  // The hand-made history has no belief states: count its observations.
  const auto learned = run_efsim("learn --histories " + q(dir.path) + " --env no-low-normal --count observation --out " +
                                 q(dir / "m.json"));
  REQUIRE(learned.status == 0);
  fs::create_directories(dir / "taken");
  const std::string taken = (dir / "taken").string();
  const std::vector<std::string> before = listing(dir.path);
  struct Case {
    std::string args;
  };
  for (const std::string& args :
       {"model export --out " + q(taken), "model solve --pomdp " + q(dir / "t.pomdp") + " --out " + q(taken),
        "learn --histories " + q(dir.path) + " --env no-low-normal --out " + q(taken),
        "filter --models " + q(dir / "m.json") + " --at no-low-cautious --out " + q(taken),
        "trace --world " + q(kWorld) + " --env no-low-normal --seed 1 --out " + q(taken),
        "report --results " + q(dir.path) + " --out " + q(taken)}) {
    CAPTURE(args);
    const auto r = run_efsim(args);
    CHECK(r.status == 1);
    CHECK(r.err == "efsim: " + taken + ": is a directory (want a file name)\n");
    CHECK(listing(dir.path) == before);
  }
}

TEST_CASE("hostile cli: render --at after the episode's end leaves no folder") {
  TempDir dir;
  const auto r = run_efsim("render --world " + q(kWorld) + " --env no-low-normal --seed 1 --at 1000 --out " +
                           q(dir / "frames"));
  CHECK(r.status == 1);
  CHECK(r.err.find("efsim: render: no frame was captured\n") != std::string::npos);
  CHECK(!fs::exists(dir / "frames"));
}

TEST_CASE("hostile cli: seeds are whole numbers, refused otherwise") {
  TempDir dir;
  for (const char* cmd : {"run", "trace"}) {
    CAPTURE(cmd);
    auto r = run_efsim(std::string(cmd) + " --seed -1 --out " + q(dir / "x"));
    CHECK(r.status == 2);
    CHECK(r.err ==
          "efsim: --seed: a seed is a whole number from 0 to 18446744073709551615, got '-1'\nRun with --help for usage.\n");
    r = run_efsim(std::string(cmd) + " --seed 99999999999999999999 --out " + q(dir / "x"));
    CHECK(r.status == 2);
    CHECK(r.err == "efsim: --seed: a seed is a whole number from 0 to 18446744073709551615, got "
                   "'99999999999999999999'\nRun with --help for usage.\n");
  }
  auto r = run_efsim("render --seed -1 --at 1 --out " + q(dir / "x"));
  CHECK(r.status == 2);
  CHECK(r.err.rfind("efsim: --seed: a seed is a whole number", 0) == 0);
  CHECK(listing(dir.path).empty());
}

TEST_CASE("hostile cli: generate refuses repeated environments and seeds, and says the seed limit") {
  TempDir dir;
  auto r = run_efsim("generate --world " + q(kWorld) + " --env no-low-normal,no-low-normal --seeds 0..1 --out " +
                     q(dir / "g"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: --env: environment no-low-normal is listed twice (items 1 and 2)\n");
  r = run_efsim("generate --world " + q(kWorld) + " --env no-low-normal --seeds 1,1,1 --out " + q(dir / "g"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: bad seed range '1,1,1': seed 1 is listed twice (items 1 and 2)\n");
  r = run_efsim("generate --world " + q(kWorld) + " --env no-low-normal --seeds 0..100000000 --out " + q(dir / "g"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: bad seed range '0..100000000': 100000000 + 1 seeds, more than the limit of 10000000\n");
  r = run_efsim("generate --world " + q(kWorld) + " --env no-low-normal --seeds -1 --out " + q(dir / "g"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: bad seed range '-1': '-1' is not a seed (a whole number from 0 to 18446744073709551615)\n");
  CHECK(listing(dir.path).empty());
}

TEST_CASE("hostile cli: ranges in words, not DBL_MAX") {
  TempDir dir;
  write_text(dir / "t.pomdp", kTiger);
  auto r = run_efsim("model solve --pomdp " + q(dir / "t.pomdp") + " --tolerance 0 --out " + q(dir / "a.alpha"));
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --tolerance: must be a number > 0, got '0'\nRun with --help for usage.\n");
  r = run_efsim("render --seed 1 --every 0 --out " + q(dir / "f"));
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --every: must be a number > 0, got '0'\nRun with --help for usage.\n");
  r = run_efsim("experiment --jobs -1 --out " + q(dir / "e"));
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --jobs: must be a whole number >= 0 (0 = every core), got '-1'\nRun with --help for usage.\n");
  r = run_efsim("generate --env no-low-normal --seeds 0 --jobs -1 --out " + q(dir / "g"));  // as experiment's
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --jobs: must be a whole number >= 0 (0 = every core), got '-1'\nRun with --help for usage.\n");
  r = run_efsim("experiment --trials 0 --out " + q(dir / "e"));
  CHECK(r.status == 2);
  CHECK(r.err == "efsim: --trials: must be a whole number >= 1, got '0'\nRun with --help for usage.\n");
  CHECK(listing(dir.path) == std::vector<std::string>{"t.pomdp"});
}

TEST_CASE("hostile cli: model solve accepts sums within 1e-5 and says so with --verbose") {
  TempDir dir;
  // As in TagAvoid.pomdp of the SARSOP distribution: the start sums to 0.99999946.
  write_text(dir / "start.pomdp", std::string(kTiger) + "start: 0.49999973 0.49999973\n");
  auto r = run_efsim("model solve --verbose --pomdp " + q(dir / "start.pomdp") + " --out " + q(dir / "a.alpha"));
  CHECK(r.status == 0);
  CHECK(r.err.rfind("efsim: " + (dir / "start.pomdp").string() + ":9: start: sums to 0.99999946; renormalized\n", 0) == 0);
  r = run_efsim("model solve --pomdp " + q(dir / "start.pomdp") + " --out " + q(dir / "b.alpha"));
  CHECK(r.status == 0);
  CHECK(r.err.find("renormalized") == std::string::npos);
  write_text(dir / "reset.pomdp", std::string(kTiger) + "T: 0 : 1 reset\n");
  r = run_efsim("model solve --pomdp " + q(dir / "reset.pomdp") + " --out " + q(dir / "c.alpha"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "reset.pomdp").string() +
                     ":9: T: 'reset' (return to the start belief) is not supported\n");
  CHECK(!fs::exists(dir / "c.alpha"));
}

TEST_CASE("hostile cli: learn refuses what its reader would refuse, and empty histories") {
  TempDir dir;
  write_hist(dir.path, "no-low-normal");
  auto r = run_efsim("learn --histories " + q(dir.path) + " --env no-low-normal --prior-count inf --out " +
                     q(dir / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: --prior-count: must be a number > 0 and <= 1e12, got inf\n");
  write_text(dir / "no-low-cautious.hist", "efsim-histories 1\n");
  r = run_efsim("learn --histories " + q(dir.path) + " --env no-low-cautious --out " + q(dir / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + dir.path.string() +
                     ": the histories of environment no-low-cautious hold no episodes (a file with only its first "
                     "line?)\n");
  write_text(dir / "no-low-aggressive.hist", "efsim-histories 1\nepisode no-low-aggressive 1 1\ngo 3:4 5:6 3:7\n");
  r = run_efsim("learn --histories " + q(dir.path) + " --env no-low-aggressive --out " + q(dir / "m.json"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "no-low-aggressive.hist").string() +
                     ":3: rival 3 appears twice in one step ('3:4' and '3:7')\n");
  CHECK(!fs::exists(dir / "m.json"));
}

TEST_CASE("hostile cli: --params with an overflowing number names the file") {
  TempDir dir;
  write_text(dir / "p.json", "{\"discount\": 1e999}");
  const auto r = run_efsim("model export --params " + q(dir / "p.json") + " --out " + q(dir / "m.pomdp"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "p.json").string() +
                     ": malformed JSON: a number is out of the range of a double (at most about 1.8e308)\n");
  CHECK(!fs::exists(dir / "m.pomdp"));
}

TEST_CASE("hostile cli: explain --t must be a time") {
  TempDir dir;
  write_text(dir / "t.jsonl", "{}\n");
  const auto r = run_efsim("explain --trace " + q(dir / "t.jsonl") + " --t nan");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: --t: must be a time in seconds >= 0, got nan\n");
}

TEST_CASE("hostile cli: run --world naming a directory") {
  TempDir dir;
  const auto r = run_efsim("run --world " + q(dir.path) + " --out " + q(dir / "o"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + dir.path.string() + ":0: is a directory, not a world file\n");
  CHECK(!fs::exists(dir / "o"));
}

TEST_CASE("hostile cli: experiment config checked before any work") {
  TempDir dir;
  const auto run = [&](const std::string& body) {
    write_text(dir / "c.xml", "<experiment>\n<world file='" + kWorld + "'/>\n" + body + "</experiment>\n");
    return run_efsim("experiment --quiet --config " + q(dir / "c.xml") + " --out " + q(dir / "out"));
  };
  auto r = run("<training environments='no-low-normal,no-low-cautious'/>\n<evaluation efforts='1,3'/>\n");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "c.xml").string() +
                     ":4: <evaluation>: attribute 'efforts': effort 3 needs 3 training environments besides the "
                     "holdout no-low-normal, but <training> at line 3 gives 1\n");
  r = run("<training environments='no-low-normal,no-low-cautious'/>\n<evaluation holdout='yes-low-normal' efforts='1'/>\n");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "c.xml").string() +
                     ":4: <evaluation>: attribute 'holdout': yes-low-normal is not among the training environments "
                     "of <training> at line 3\n");
  r = run("<evaluation efforts=''/>\n");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "c.xml").string() +
                     ":3: <evaluation>: attribute 'efforts': empty list (want efforts in 1..17, e.g. \"1,4,17\")\n");
  r = run("<training seeds='1,1,2'/>\n");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "c.xml").string() +
                     ":3: <training>: attribute 'seeds': bad seed range '1,1,2': seed 1 is listed twice (items 1 and 2)\n");
  write_text(dir / "copy.xml", "<experiment>\n<world file='t_intersection.xml'/>\n</experiment>\n");
  r = run_efsim("experiment --quiet --config " + q(dir / "copy.xml") + " --out " + q(dir / "out"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "copy.xml").string() + ":2: <world>: attribute 'file': no file '" +
                     (dir / "t_intersection.xml").string() + "' (a relative path is relative to the config file)\n");
  write_text(dir / "two.xml", "<experiment>\n<world file='" + kWorld +
                                 "'/>\n<training environments='no-low-normal,no-low-cautious'/>\n"
                                 "<evaluation efforts='1'/>\n</experiment>\n");
  r = run_efsim("experiment --quiet --config " + q(dir / "two.xml") + " --holdout yes-low-normal --out " +
                q(dir / "out"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: --holdout: yes-low-normal is not among the training environments of <training> at line 3\n");
  r = run_efsim("experiment --quiet --per-axis --out " + q(dir / "out"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: --per-axis: only with --kernel fitted (or lengthscale=\"fitted\" in the config)\n");
  CHECK(!fs::exists(dir / "out"));
}
