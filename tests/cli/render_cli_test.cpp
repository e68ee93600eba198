// End-to-end tests of efsim render, policy-map and plot.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "planner/belief_summary.h"
#include "planner/stop_uncontrolled.h"
#include "render/colours.h"
#include "render/image.h"
#include "tools/experiment/episode_frames.h"
#include "tests/cli/cli_runner.h"

using efsim::test::read_text;
using efsim::test::run_efsim;
using efsim::test::TempDir;
using efsim::test::write_text;

namespace {

const std::string kHeader = "t,x,y,yaw,speed,accel,ego_pos,action,visibility,num_dcs,nearest_rival_distance\n";

std::string good_trace() {
  return kHeader +
         "0.00,1.75,-30,1.5708,5.0,0.0,before,go,0.10,0,inf\n"
         "0.05,1.75,-29.75,1.5708,5.0,-1.0,before,go,0.12,1,25.5\n"
         "0.10,1.75,-29.5,1.5708,4.9,-2.0,at,stop,0.30,1,24.0\n"
         "0.15,1.75,-29.3,1.5708,4.0,0.5,2,edge,0.50,1,23.0\n"
         "0.20,1.75,-29.1,1.5708,4.1,0.5,after,2,0.90,0,\n";
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("policy-map --prior writes PNG, SVG and PDF and a CSV with a row per cell") {
  TempDir tmp;
  const auto r = run_efsim("policy-map --prior --resolution 20 --los no --aggr normal --out '" +
                           (tmp / "pm").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  // One panel: (58 + 240 + 16 + 86) x (34 + 170 + 52) points at 2 px per point.
  const auto img = efsim::render::read_png(tmp / "pm" / "policy_map.png");
  CHECK(img.width == 800);
  CHECK(img.height == 512);
  CHECK(read_text(tmp / "pm" / "policy_map.svg").find("<svg") != std::string::npos);
  CHECK(read_text(tmp / "pm" / "policy_map.pdf").rfind("%PDF", 0) == 0);
  const auto csv = read_text(tmp / "pm" / "policy_map.csv");
  CHECK(count_lines(csv) == 1 + 20 * 20);
  CHECK(r.out.find("stop ") != std::string::npos);
}

TEST_CASE("policy-map refuses bad input") {
  TempDir tmp;
  const std::string out = " --out '" + (tmp / "pm").string() + "'";
  CHECK(run_efsim("policy-map" + out).status == 2);  // neither --prior nor --model
  CHECK(run_efsim("policy-map --prior --aggr wild" + out).status == 2);
  CHECK(run_efsim("policy-map --prior --los maybe" + out).status == 2);
  CHECK(run_efsim("policy-map --prior --resolution 1" + out).status == 2);
  CHECK(run_efsim("policy-map --prior --bogus" + out).status == 2);
  CHECK(run_efsim("policy-map --model '" + (tmp / "none.json").string() + "'" + out).status == 2);
  write_text(tmp / "bad.json", "{\n  \"format\": \"efsim-model\",\n  oops\n}\n");
  const auto r = run_efsim("policy-map --model '" + (tmp / "bad.json").string() + "'" + out);
  CHECK(r.status == 1);
  CHECK(r.err.find("bad.json:3") != std::string::npos);
  CHECK(!std::filesystem::exists(tmp / "pm" / "policy_map.png"));
}

TEST_CASE("plot writes the four episode profiles") {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "ep");
  write_text(tmp / "ep" / "trace.csv", good_trace());
  write_text(tmp / "ep" / "episode.json", R"({"env":"no-low-normal","seed":7,"outcome":"goal"})");
  const auto r = run_efsim("plot --episode '" + (tmp / "ep").string() + "' --out '" +
                           (tmp / "plots").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  for (const char* f : {"speed_profile.svg", "time_profile.svg", "visibility_profile.svg",
                        "action_timeline.svg"}) {
    const auto svg = read_text(tmp / "plots" / f);
    CHECK_MESSAGE(svg.rfind("<svg", 0) == 0, f);
    CHECK(svg.find("seed 7") != std::string::npos);
  }
  // 5 steps: stop, edge and go segments in the timeline (go appears twice).
  const auto tl = read_text(tmp / "plots" / "action_timeline.svg");
  CHECK(tl.find("<title>go 0.00-0.10 s</title>") != std::string::npos);
  CHECK(tl.find("<title>stop 0.10-0.15 s</title>") != std::string::npos);
  CHECK(tl.find("<title>go 0.20-0.25 s</title>") != std::string::npos);
  // Speed 5 m/s is plotted as 18 km/h: the time-profile has categorical ticks.
  CHECK(read_text(tmp / "plots" / "time_profile.svg").find(">inside</text>") != std::string::npos);
}

TEST_CASE("plot validates trace.csv with file and line") {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "ep");
  const std::string args = "plot --episode '" + (tmp / "ep").string() + "' --out '" + (tmp / "p").string() + "'";
  struct Case {
    std::string csv, message;
  };
  const Case cases[] = {
      {"t,x,y,yaw,speed,accel,ego_pos,action,num_dcs,nearest_rival_distance\n0,0,0,0,0,0,at,go,0,1\n",
       "trace.csv:1: missing column 'visibility'"},
      {kHeader + "0,0,0,0,1,0,at,go,0.5,0,1\n0.05,0,0,0,fast,0,at,go,0.5,0,1\n",
       "trace.csv:3: column 'speed': not a number: 'fast'"},
      {kHeader + "0,0,0,0,1,0,near,go,0.5,0,1\n", "trace.csv:2: column 'ego_pos': unknown value 'near'"},
      {kHeader + "0,0,0,0,1,0,at,fly,0.5,0,1\n", "trace.csv:2: column 'action': unknown value 'fly'"},
      {kHeader + "0,0,0,0,1,0,at,go,0.5\n", "trace.csv:2: expected 11 fields, got 9"},
      {kHeader + "0.1,0,0,0,1,0,at,go,0.5,0,1\n0.1,0,0,0,1,0,at,go,0.5,0,1\n", "trace.csv:3: column 't': time must increase"},
      {kHeader, "trace.csv:1: no data rows"},
  };
  for (const auto& c : cases) {
    write_text(tmp / "ep" / "trace.csv", c.csv);
    const auto r = run_efsim(args);
    CHECK(r.status == 1);
    CHECK_MESSAGE(r.err.find(c.message) != std::string::npos, r.err);
  }
  std::filesystem::remove(tmp / "ep" / "trace.csv");
  const auto r = run_efsim(args);
  CHECK(r.status == 1);
  CHECK(r.err.find("trace.csv: cannot open") != std::string::npos);
  CHECK(run_efsim("plot --episode '" + (tmp / "missing").string() + "' --out x").status == 2);
}

TEST_CASE("render writes one PNG per requested time and a contact sheet") {
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  TempDir tmp;
  const auto r = run_efsim("render --world '" + world + "' --env no-low-normal --seed 3 --at 0,1.5 "
                           "--size 320x180 --overlays rays,route,dcs --out '" + (tmp / "f").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  // A frame shows the world after its step: the first 0.05 s.
  for (const char* f : {"t000.05.png", "t001.50.png"}) {
    const auto img = efsim::render::read_png(tmp / "f" / f);
    CHECK(img.width == 320);
    CHECK(img.height == 180);
  }
  CHECK(std::filesystem::exists(tmp / "f" / "contact_sheet.png"));
  const std::string base = "render --world '" + world + "' --env no-low-normal --seed 3 --out '" + (tmp / "g").string() + "'";
  CHECK(run_efsim(base).status == 2);                        // neither --at nor --every
  CHECK(run_efsim(base + " --at 1 --every 2").status == 2);  // both
  CHECK(run_efsim(base + " --at 1 --view side").status == 2);
  auto bad = run_efsim(base + " --at 1 --size 12by5");
  CHECK(bad.status == 1);
  CHECK(bad.err.find("--size: want WIDTHxHEIGHT") != std::string::npos);
  bad = run_efsim(base + " --at 1 --overlays rays,sky");
  CHECK(bad.status == 1);
  CHECK(bad.err.find("unknown overlay 'sky'") != std::string::npos);
  CHECK(run_efsim(base + " --at 1 --extent 0").status == 2);
  CHECK(run_efsim(base + " --at 1 --extent wide").status == 2);
  CHECK(run_efsim(base + " --at 1 --max-badges 0").status == 2);
  bad = run_efsim(base + " --at 1,x");
  CHECK(bad.status == 1);
  CHECK(bad.err.find("--at: not a time in seconds: 'x'") != std::string::npos);
}

TEST_CASE("render --extent frames the junction: a smaller extent shows it larger") {
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  TempDir tmp;
  // t = 5 s: the ego waits at the stop line, inside both frames, so both are
  // centred across on the junction. The dark junction outline (7 m box,
  // 0.3 m lines: 7.3 m outside) spans 7.3 * H / (2 E) pixels, H the scene
  // area's height (the image minus the header and legend strips, the same
  // for both), so 20 m shows it 1.5 times as large as 30 m.
  const double extents[2] = {30, 20};
  double spans[2][2] = {};
  for (int k = 0; k < 2; ++k) {
    const double extent = extents[k];
    const auto dir = tmp / ("e" + std::to_string(static_cast<int>(extent)));
    const auto r = run_efsim("render --world '" + world + "' --env no-med-normal --seed 3 --at 5 --size 640x360 "
                             "--extent " + std::to_string(extent) + " --out '" + dir.string() + "'");
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const auto img = efsim::render::read_png(dir / "t005.00.png");
    // The scene area: the rows whose first pixel is not the strips' panel colour.
    int top = 0, bottom = img.height;
    while (top < img.height && img.at(0, top) == efsim::render::colours::panel) ++top;
    while (bottom > top && img.at(0, bottom - 1) == efsim::render::colours::panel) --bottom;
    int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
    // Left of the scale bar (bottom right), whose antialiased label has greys too.
    for (int y = top; y < bottom; ++y)
      for (int x = 0; x < img.width * 3 / 4; ++x)
        if (img.at(x, y) == efsim::render::colours::junction)
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    const double span = 7.3 * (bottom - top) / (2 * extent);
    CAPTURE(extent);
    CAPTURE(top);
    CAPTURE(bottom);
    CHECK(x1 - x0 + 1 == doctest::Approx(span).epsilon(2.0 / span));
    CHECK(y1 - y0 + 1 == doctest::Approx(span).epsilon(2.0 / span));
    CHECK((x0 + x1 + 1) / 2.0 == doctest::Approx(320).epsilon(1.5 / 320));
    spans[k][0] = x1 - x0 + 1;
    spans[k][1] = y1 - y0 + 1;
  }
  CHECK(spans[1][0] / spans[0][0] == doctest::Approx(1.5).epsilon(0.08));
}

TEST_CASE("badge belief text: leading rival_pos, blocking and line of sight, two decimals") {
  const auto& space = efsim::planner::stop_uncontrolled_space();
  std::vector<double> b(space.size(), 0.0);
  // Two states: rival at/blocking yes/los no (0.7) and inside/no/no (0.3).
  efsim::planner::StateTuple s1, s2;
  s1.ego = efsim::planner::Position::at;
  s1.rival = efsim::planner::Position::at;
  s1.blocking = true;
  s1.clear_line_of_sight = false;
  s2 = s1;
  s2.rival = efsim::planner::Position::inside;
  s2.blocking = false;
  b[static_cast<std::size_t>(s1.index())] = 0.7;
  b[static_cast<std::size_t>(s2.index())] = 0.3;
  CHECK(efsim::experiment::badge_belief_text(efsim::planner::marginals(space, b)) ==
        "rv=at .70 blk=yes .70 los=no 1.0");
  CHECK(efsim::experiment::badge_belief_text({}) == "");
}
