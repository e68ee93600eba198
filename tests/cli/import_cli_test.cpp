// efsim import end to end: the test writes SUMO node/edge files, builds the
// .net.xml and .xodr fixtures with netconvert (skipped with a message when
// netconvert is absent), imports them and runs an episode on the result.
#include <doctest/doctest.h>

#include <cstdlib>

#include "tests/cli/cli_runner.h"
#include "worlds/world_file.h"

using namespace efsim;
using namespace efsim::test;

namespace {

bool have_netconvert() { return std::system("command -v netconvert >/dev/null 2>&1") == 0; }

// A T junction (the stem from the south stops) or a four-arm two-way stop,
// junction at (100,100), one 3.2 m lane each way.
void write_sources(const TempDir& d, bool four_arm) {
  std::string nodes = "<nodes>\n<node id=\"C\" x=\"100\" y=\"100\" type=\"priority_stop\"/>\n"
                      "<node id=\"S\" x=\"100\" y=\"0\"/><node id=\"E\" x=\"200\" y=\"100\"/><node id=\"W\" x=\"0\" y=\"100\"/>\n";
  std::string edges = "<edges>\n";
  auto arm = [&](const std::string& n, int prio) {
    edges += "<edge id=\"" + n + "2C\" from=\"" + n + "\" to=\"C\" numLanes=\"1\" priority=\"" + std::to_string(prio) + "\"/>\n";
    edges += "<edge id=\"C2" + n + "\" from=\"C\" to=\"" + n + "\" numLanes=\"1\" priority=\"" + std::to_string(prio) + "\"/>\n";
  };
  arm("S", 1), arm("E", 2), arm("W", 2);
  if (four_arm) {
    nodes += "<node id=\"N\" x=\"100\" y=\"200\"/>\n";
    arm("N", 1);
  }
  write_text(d / "j.nod.xml", nodes + "</nodes>\n");
  write_text(d / "j.edg.xml", edges + "</edges>\n");
}

int netconvert(const TempDir& d, const std::string& out_args) {
  const std::string cmd = "cd '" + d.path.string() +
                          "' && SUMO_HOME=/usr/share/sumo netconvert --node-files j.nod.xml --edge-files j.edg.xml "
                          "--no-turnarounds true --no-warnings true " +
                          out_args + " >netconvert.log 2>&1";
  return std::system(cmd.c_str());
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

const std::string kTemplate = std::string(" --template '") + EFSIM_SOURCE_DIR + "/worlds/t_intersection.xml'";

}  // namespace

TEST_CASE("import --net: a SUMO T junction becomes a world that loads and runs") {
  if (!have_netconvert()) {
    MESSAGE("netconvert not found (Debian package 'sumo'): import tests skipped");
    return;
  }
  TempDir d;
  write_sources(d, false);
  REQUIRE(netconvert(d, "-o j.net.xml") == 0);
  const auto r = run_efsim("import --net '" + (d / "j.net.xml").string() + "'" + kTemplate + " --out '" +
                           (d / "t.xml").string() + "'");
  REQUIRE(r.status == 0);
  CHECK(r.err == "");
  const auto sc = worlds::load_world((d / "t.xml").string());
  // The junction is the origin; the ego comes up the stem (x = +1.6) and stops at the lane's end.
  CHECK(sc.stop_line_a.y == doctest::Approx(sc.stop_line_b.y));
  CHECK(sc.stop_line_a.y < -3);
  CHECK(sc.ego_route().points.front().x == doctest::Approx(1.6));
  CHECK(sc.ego_route().points.back().x < -20);  // turned left (westward)
  // From the east and west arms (the stem is the ego's): 2 + 2 links, the left turn from the east yields.
  CHECK(sc.rival_routes.size() == 4);
  const auto text = read_text(d / "t.xml");
  CHECK(count(text, "rule=\"yield\"") == 1);
  CHECK(count(text, "rule=\"stop\"") == 0);
  CHECK(sc.densities.size() == 3);  // from the template
  const auto run = run_efsim("run --world '" + (d / "t.xml").string() + "' --env no-low-normal --seed 0 --out '" +
                             (d / "ep").string() + "'");
  CHECK(run.status == 0);
  CHECK(read_text(d / "ep" / "episode.json").find("\"outcome\"") != std::string::npos);
}

TEST_CASE("import --opendrive: a four-arm two-way stop from .xodr, rivals of the minor arm stop") {
  if (!have_netconvert()) {
    MESSAGE("netconvert not found (Debian package 'sumo'): import tests skipped");
    return;
  }
  TempDir d;
  write_sources(d, true);
  REQUIRE(netconvert(d, "--opendrive-output j.xodr") == 0);
  write_text(d / "o.poly.xml", R"(<additional>
<poly id="house" type="building" shape="106,54 146,54 146,94 106,94"/>
<poly id="car" type="parked_car" shape="107,95 111.5,95 111.5,96.8 107,96.8"/>
<poly id="far" type="building" shape="900,900 910,900 910,910"/>
</additional>
)");
  const auto r = run_efsim("import --opendrive '" + (d / "j.xodr").string() + "' --type-map '" + EFSIM_SOURCE_DIR +
                           "/worlds/opendrive.typ.xml'" + kTemplate + " --poly '" + (d / "o.poly.xml").string() +
                           "' --out '" + (d / "x.xml").string() + "'");
  REQUIRE(r.status == 0);
  const auto sc = worlds::load_world((d / "x.xml").string());
  CHECK(sc.rival_routes.size() == 9);  // three arms x three links
  const auto text = read_text(d / "x.xml");
  CHECK(count(text, "rule=\"stop\"") == 3);   // the minor arm opposite the ego
  CHECK(count(text, "rule=\"yield\"") == 2);  // left turns from the major road
  CHECK(count(text, "stop_s_m=\"92.787\"") == 5);  // each at its lane's end
  REQUIRE(sc.occluders.size() == 2);  // the far polygon is beyond --radius
  CHECK(sc.occluders[0].role == sim::BodyRole::building);
  CHECK(sc.occluders[0].box.length == doctest::Approx(40));
  CHECK(sc.occluders[1].role == sim::BodyRole::parked_car);
  CHECK(sc.occluders[1].box.pose.p.x == doctest::Approx(9.25));
}

TEST_CASE("import: bad input -> exit status and one line") {
  TempDir d;
  auto r = run_efsim("import --out '" + (d / "w.xml").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: import: give exactly one of --net and --opendrive\n");
  r = run_efsim("import --net '" + (d / "none.net.xml").string() + "' --out '" + (d / "w.xml").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (d / "none.net.xml").string() + ":0: cannot open net file\n");
  write_text(d / "j.xodr", "<OpenDRIVE/>");
  // PATH without netconvert: the message names the Debian package.
  r = run_efsim_env("PATH=/nonexistent", "import --opendrive '" + (d / "j.xodr").string() + "' --out '" +
                                             (d / "w.xml").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err ==
        "efsim: import --opendrive needs SUMO's netconvert, not found on PATH: install the Debian package 'sumo' "
        "(apt-get install sumo sumo-tools)\n");
  CHECK(!std::filesystem::exists(d / "w.xml"));
  r = run_efsim("import --net x --minor-rule halt --out y");
  CHECK(r.status == 2);
  if (!have_netconvert()) return;
  write_sources(d, false);
  REQUIRE(netconvert(d, "-o j.net.xml") == 0);
  r = run_efsim("import --net '" + (d / "j.net.xml").string() + "' --ego-from nowhere" + kTemplate + " --out '" +
                (d / "w.xml").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (d / "j.net.xml").string() + ":0: --ego-from 'nowhere': no edge or lane of that id\n");
  r = run_efsim("import --net '" + (d / "j.net.xml").string() + "' --ego-from E2C --ego-to C2E" + kTemplate +
                " --out '" + (d / "w.xml").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (d / "j.net.xml").string() + ":0: no connection from 'E2C' to 'C2E'\n");
  CHECK(!std::filesystem::exists(d / "w.xml"));
}
