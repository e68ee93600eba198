// End-to-end tests of `efsim view`: a page from an episode run here, from a
// trace, and from two traces; every bad input with its message and exit
// status, and no page left behind when it fails.
#include <doctest/doctest.h>

#include <string>

#include "tests/cli/cli_runner.h"

using namespace efsim::test;

namespace {
std::string world() { return std::string("'") + EFSIM_SOURCE_DIR + "/worlds/t_intersection.xml'"; }
std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }
}  // namespace

TEST_CASE("view: an episode run here and its trace give the same page, and two traces compare") {
  TempDir d;
  const auto direct = run_efsim("view --world " + world() + " --env no-low-aggressive --seed 8 --out " + q(d / "a.html"));
  REQUIRE_MESSAGE(direct.status == 0, direct.err);
  CHECK(direct.out.rfind((d / "a.html").string() + ": 1 run, 143 planner steps, ", 0) == 0);
  REQUIRE(run_efsim("trace --world " + world() + " --env no-low-aggressive --seed 8 --out " + q(d / "t.jsonl")).status == 0);
  const auto from_trace = run_efsim("view --trace " + q(d / "t.jsonl") + " --label ep8 --out " + q(d / "b.html"));
  REQUIRE_MESSAGE(from_trace.status == 0, from_trace.err);
  const std::string a = read_text(d / "a.html"), b = read_text(d / "b.html");
  CHECK(a.rfind("<!doctype html>", 0) == 0);
  CHECK(a.find("\"outcome\":\"collision\"") != std::string::npos);
  // The same episode; only the label and the source name differ.
  CHECK(b.find("\"label\":\"ep8\"") != std::string::npos);
  CHECK(a.find("\"explain\":[") != std::string::npos);
  CHECK(a.substr(a.find("\"explain\":["), 2000) == b.substr(b.find("\"explain\":["), 2000));
  CHECK_FALSE(std::filesystem::exists(d / "a.html.tmp"));
  // Same inputs, same bytes.
  REQUIRE(run_efsim("view --trace " + q(d / "t.jsonl") + " --label ep8 --out " + q(d / "b2.html")).status == 0);
  CHECK(read_text(d / "b2.html") == b);

  REQUIRE(run_efsim("trace --world " + world() + " --env no-low-aggressive --seed 8 --policy always-go --out " + q(d / "g.jsonl")).status == 0);
  const auto cmp = run_efsim("view --trace " + q(d / "t.jsonl") + " --trace " + q(d / "g.jsonl") +
                             " --label prior --label always-go --out " + q(d / "cmp.html"));
  REQUIRE_MESSAGE(cmp.status == 0, cmp.err);
  CHECK(cmp.out.find(": 2 runs, ") != std::string::npos);
  CHECK(read_text(d / "cmp.html").find("\"first_diff\":") != std::string::npos);
}

TEST_CASE("view: bad inputs name the problem, exit 1 or 2, and write nothing") {
  TempDir d;
  REQUIRE(run_efsim("trace --world " + world() + " --env no-low-normal --seed 1 --out " + q(d / "t.jsonl")).status == 0);
  const std::string t = q(d / "t.jsonl");
  auto r = run_efsim("view --trace " + t + " --trace " + t + " --trace " + t + " --out " + q(d / "x.html"));
  CHECK(r.status == 2);
  CHECK(r.err.find("give at most two traces (got 3)") != std::string::npos);
  r = run_efsim("view --trace " + t + " --label a --label b --out " + q(d / "x.html"));
  CHECK(r.status == 2);
  CHECK(r.err.find("2 labels for 1 run") != std::string::npos);
  r = run_efsim("view --trace " + t + " --seed 3 --out " + q(d / "x.html"));
  CHECK(r.status == 2);
  CHECK(r.err.find("excludes") != std::string::npos);
  CHECK(run_efsim("view --trace " + t).status == 2);  // --out missing
  r = run_efsim("view --trace " + q(d / "none.jsonl") + " --out " + q(d / "x.html"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (d / "none.jsonl").string() + ": cannot open trace\n");
  // A version-1 trace (no header, no truth): explain reads it, view says why it cannot.
  const std::string text = read_text(d / "t.jsonl");
  std::string v1;
  for (std::size_t at = text.find('\n') + 1; at < text.size();) {
    const auto end = text.find('\n', at);
    std::string line = text.substr(at, end - at);
    line = line.substr(0, line.find(",\"rivals\":")) + "}";
    v1 += line + "\n";
    at = end + 1;
  }
  write_text(d / "old.jsonl", v1);
  CHECK(run_efsim("explain --trace " + q(d / "old.jsonl") + " --t 1").status == 0);
  r = run_efsim("view --trace " + q(d / "old.jsonl") + " --out " + q(d / "x.html"));
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (d / "old.jsonl").string() +
                     ": a version-1 trace (no header line with the world geometry): write it again with this efsim's "
                     "'efsim trace' to view it\n");
  r = run_efsim("view --world " + world() + " --env no-low-nope --out " + q(d / "x.html"));
  CHECK(r.status == 1);
  CHECK(r.err.find("no-low-nope") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "x.html"));
  CHECK_FALSE(std::filesystem::exists(d / "x.html.tmp"));
}
