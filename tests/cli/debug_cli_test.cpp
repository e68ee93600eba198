// End-to-end tests of `efsim trace` and `efsim explain`: the trace file
// (deterministic bytes, one line per step), explain's answers, and every
// error class with its exit status.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "tests/cli/cli_runner.h"

using namespace efsim::test;

namespace {
std::string world() { return std::string("'") + EFSIM_SOURCE_DIR + "/worlds/t_intersection.xml'"; }
std::string trace_args(const TempDir& d, const std::string& name, int seed) {
  return "trace --world " + world() + " --env no-high-aggressive --seed " + std::to_string(seed) + " --out '" +
         (d / name).string() + "'";
}
}  // namespace

TEST_CASE("debug: efsim trace writes the same bytes twice, one line per step") {
  TempDir d;
  const auto a = run_efsim(trace_args(d, "a.jsonl", 0));
  REQUIRE(a.status == 0);
  const auto b = run_efsim(trace_args(d, "b.jsonl", 0));
  REQUIRE(b.status == 0);
  const std::string ta = read_text(d / "a.jsonl"), tb = read_text(d / "b.jsonl");
  CHECK(ta == tb);
  const auto lines = std::count(ta.begin(), ta.end(), '\n');  // the header line, then one per step
  CHECK(lines > 20);
  CHECK(a.out.find("no-high-aggressive seed 0: " + std::to_string(lines - 1) + " planner steps, ") == 0);
  CHECK(ta.rfind("{\"efsim_trace\":2,\"world\":", 0) == 0);
  CHECK(ta.find("\n{\"t\":0.0,\"step\":0,\"ego\":{") == ta.find('\n'));
  CHECK_FALSE(std::filesystem::exists(d / "a.jsonl.tmp"));

  // explain at a time past the end: the last step, and says so.
  const auto late = run_efsim("explain --trace '" + (d / "a.jsonl").string() + "' --t 99");
  CHECK(late.status == 0);
  CHECK(late.out.find("note: t = 99.00 s is outside the episode (0.00 .. ") == 0);
  const auto early = run_efsim("explain --trace '" + (d / "a.jsonl").string() + "' --t 0");
  CHECK(early.status == 0);
  CHECK(early.out.find("t = 0.00 s (step 0): ") == 0);
  CHECK(early.out.find("decided by: the stop-sign rule") != std::string::npos);
}

TEST_CASE("debug: efsim explain --rival follows a DC, unknown rival exits 1") {
  TempDir d;
  REQUIRE(run_efsim(trace_args(d, "t.jsonl", 0)).status == 0);
  const std::string text = read_text(d / "t.jsonl");
  // The first DC's rival id, from the first line that has one.
  const auto pos = text.find("\"dcs\":[{\"rival\":");
  REQUIRE(pos != std::string::npos);
  const int rival = std::stoi(text.substr(pos + 16));
  const auto r = run_efsim("explain --trace '" + (d / "t.jsonl").string() + "' --rival " + std::to_string(rival));
  CHECK(r.status == 0);
  CHECK(r.out.find("rival " + std::to_string(rival) + ": a DC at ") == 0);
  const auto none = run_efsim("explain --trace '" + (d / "t.jsonl").string() + "' --rival 100000");
  CHECK(none.status == 1);
  CHECK(none.err.find("efsim: rival 100000: no DC in ") == 0);
}

TEST_CASE("debug: efsim explain errors: malformed line exits 1, bad usage exits 2") {
  TempDir d;
  const auto bad = d / "bad.jsonl";
  write_text(bad, "{\"t\":0}\n");
  auto r = run_efsim("explain --trace '" + bad.string() + "' --t 1");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + bad.string() + ":1: missing field 'step'\n");
  write_text(bad, "\n{not json\n");
  r = run_efsim("explain --trace '" + bad.string() + "' --t 1");
  CHECK(r.status == 1);
  CHECK(r.err.find("efsim: " + bad.string() + ":2: malformed JSON") == 0);
  r = run_efsim("explain --trace '" + (d / "missing.jsonl").string() + "' --t 1");
  CHECK(r.status == 1);
  CHECK(r.err.find("cannot open trace") != std::string::npos);

  CHECK(run_efsim("explain --trace '" + bad.string() + "'").status == 2);                     // neither --t nor --rival
  CHECK(run_efsim("explain --trace '" + bad.string() + "' --t 1 --rival 3").status == 2);     // both
  CHECK(run_efsim("explain --trace '" + bad.string() + "' --frobnicate").status == 2);        // unknown flag
  CHECK(run_efsim("trace --world " + world() + " --seed 0").status == 2);                      // --out missing
  r = run_efsim("trace --world " + world() + " --env no-low-nope --out '" + (d / "x.jsonl").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err.find("unknown environment") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "x.jsonl"));
}
