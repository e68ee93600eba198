// Solid occluders end to end (issue 12 item 3): efsim run / trace / explain
// say what the ego hit (episode.json, the trace header); an ego start inside a parked car is exit 1, one line.
#include <doctest/doctest.h>

#include <string>

#include "tests/cli/cli_runner.h"

using namespace efsim::test;

namespace {

const std::string kCross = std::string(EFSIM_SOURCE_DIR) + "/tests/agents/worlds/cross_stop.xml";

// The cross world with extra occluders of visibility `vis`, written to dir/w.xml.
std::string world_with(const TempDir& dir, const std::string& file, const std::string& vis, const std::string& bodies) {
  std::string s = read_text(file);
  s.insert(s.find("<environments>"), "<occluders visibility=\"" + vis + "\">" + bodies + "</occluders>\n  ");
  const auto p = dir / "w.xml";
  write_text(p, s);
  return p.string();
}

}  // namespace

TEST_CASE("occluder cli: run into a parked car -> outcome collision with what was hit, in episode.json and the trace header") {
  TempDir d;
  const std::string w = world_with(d, kCross, "yes", "<parked_car x=\"-15\" y=\"1.75\" length=\"4.5\" width=\"1.8\" allow_on_route=\"true\"/>");
  const auto r = run_efsim("run --world '" + w + "' --env yes-none-normal --seed 0 --policy always-go --out '" +
                           (d / "run").string() + "'");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("yes-none-normal seed 0 (always-go): collision (ego 1 hit parked_car 0) after ") == 0);
  const std::string j = read_text(d / "run" / "episode.json");
  CHECK(j.find("\"collision\": {\n    \"vehicle\": \"ego\",\n    \"vehicle_id\": 1,\n    \"hit\": \"parked_car\",\n    \"hit_id\": 0\n  }") !=
        std::string::npos);
  const auto t = run_efsim("trace --world '" + w + "' --env yes-none-normal --seed 0 --policy always-go --out '" +
                           (d / "t.jsonl").string() + "'");
  REQUIRE(t.status == 0);
  CHECK(t.out.find("collision (ego 1 hit parked_car 0) after") != std::string::npos);
  CHECK(read_text(d / "t.jsonl").find("\"outcome\":\"collision\",\"collision\":\"ego 1 hit parked_car 0\"") != std::string::npos);
}

TEST_CASE("occluder cli: an ego start inside a parked car is refused, exit 1, one line") {
  TempDir d;
  const std::string w = world_with(d, std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", "no",
                                   "<parked_car x=\"1.75\" y=\"-19\" length=\"4.5\" width=\"1.8\" allow_on_route=\"true\"/>");
  const auto r = run_efsim("run --world '" + w + "' --env no-low-normal --seed 0 --out '" + (d / "run").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + w +
                     ": <ego>: the ego's start (route 'ego_left', start_before_line_m 10) overlaps the parked_car at "
                     "(1.75, -19) of visibility 'no'\n");
  CHECK(r.out.empty());
}
