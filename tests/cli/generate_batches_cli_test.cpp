// Issue 10: `generate` keeps memory bounded (batches of --batch seeds, each a
// resume unit) and stops cleanly on SIGINT with exit 130, resumable.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_runner.h"

using namespace efsim::test;
namespace fs = std::filesystem;

namespace {
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

bool has_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("generate batches: shards per batch, resumed batch by batch, identical to one batch") {
  TempDir dir;
  const std::string base = "generate --world " + q(kWorld) + " --env no-low-normal --seeds 0..24 --jobs 2 ";
  auto r = run_efsim(base + "--batch 10 --out " + q(dir / "b"));
  REQUIRE(r.status == 0);
  CHECK(fs::exists(dir / "b/no-low-normal.hist"));
  CHECK(fs::exists(dir / "b/no-low-normal.part000001.hist"));
  CHECK(fs::exists(dir / "b/no-low-normal.part000002.hist"));
  CHECK(!fs::exists(dir / "b/no-low-normal.part000003.hist"));
  const std::string metrics = read_text(dir / "b/metrics.csv");
  // Lose the last batch (as an interrupted run would): the rerun redoes only it.
  for (const auto& e : fs::directory_iterator(dir / "b/.generate"))
    if (e.path().filename().string().ends_with("-2.csv")) fs::remove(e.path());
  r = run_efsim(base + "--batch 10 --out " + q(dir / "b"));
  REQUIRE(r.status == 0);
  CHECK(r.err.find("generate: 20 episodes reused from an earlier run") != std::string::npos);
  CHECK(read_text(dir / "b/metrics.csv") == metrics);
  // One batch holding every seed: the same episodes (shards concatenated in name order).
  r = run_efsim(base + "--out " + q(dir / "one"));
  REQUIRE(r.status == 0);
  CHECK(read_text(dir / "one/metrics.csv") == metrics);
  const std::string one = read_text(dir / "one/no-low-normal.hist");
  const std::string magic = "efsim-histories 1\n";
  std::string joined = read_text(dir / "b/no-low-normal.hist");
  for (const char* s : {"b/no-low-normal.part000001.hist", "b/no-low-normal.part000002.hist"})
    joined += read_text(dir / s).substr(magic.size());
  CHECK(joined == one);
  // A shorter rerun in the same folder removes the shards it no longer has.
  r = run_efsim("generate --world " + q(kWorld) + " --env no-low-normal --seeds 0..4 --batch 10 --out " + q(dir / "b"));
  REQUIRE(r.status == 0);
  CHECK(!fs::exists(dir / "b/no-low-normal.part000001.hist"));
  CHECK(!has_temporaries(dir.path));
}

TEST_CASE("generate batches: SIGINT stops at an episode boundary with exit 130 and no debris") {
  TempDir dir;
  const std::string cmd = std::string("'") + EFSIM_BINARY + "' generate --world " + q(kWorld) +
                          " --env no-low-normal --seeds 0..999999 --batch 1000 --jobs 2 --out " + q(dir / "g") +
                          " 2>" + q(dir / "err") + " & pid=$!\n" +
                          // A background job of a non-interactive sh starts with SIGINT
                          // ignored until efsim installs its handler, so one early SIGINT
                          // can be lost on a loaded machine (the run then goes on for a
                          // million seeds): send it every second until efsim says it
                          // stopped, and kill it after 120 s so the test fails instead
                          // of hanging.
                          "i=0\nwhile [ $i -lt 120 ]; do sleep 1; grep -q 'interrupted after' " + q(dir / "err") +
                          " && break; kill -INT $pid 2>/dev/null; i=$((i+1)); done\n"
                          "[ $i -ge 120 ] && kill -KILL $pid\nwait $pid";
  write_text(dir / "run.sh", cmd + "\n");
  const int raw = std::system(("sh " + q(dir / "run.sh")).c_str());
  REQUIRE(WIFEXITED(raw));
  CHECK(WEXITSTATUS(raw) == 130);
  const std::string err = read_text(dir / "err");
  CHECK(err.rfind("efsim: generate: interrupted after ", 0) == 0);
  CHECK(err.find(" of 1000 batches of no-low-normal; rerun the same command to resume\n") != std::string::npos);
  CHECK(!fs::exists(dir / "g/metrics.csv"));
  CHECK(!has_temporaries(dir / "g"));
}
