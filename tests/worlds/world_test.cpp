// The world file loader (geometry, every bad-input class). Episodes, traffic
// and perception on the shipped world are in tests/agents/.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "agents/scenario.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

static std::string error_of(const std::string& xml) {
  try {
    worlds::parse_world(xml, "w.xml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

static const char* kMinimal = R"(<world name="m">
<junction x="0" y="0" length="7" width="7"/>
<stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>
<routes><route id="ego_left" role="ego"><point x="1.75" y="-40"/><point x="1.75" y="10"/></route>
<route id="r" role="rival" weight="0.5"><point x="-50" y="-1.75"/><point x="50" y="-1.75"/></route></routes>
<environments><density name="low" vehicles="5"/><behavior name="normal"/></environments>
</world>)";

TEST_CASE("the shipped world: junction, stop line, routes, presets") {
  const auto sc = worlds::load_world(kWorld);
  CHECK(sc.junction.length == doctest::Approx(7));
  CHECK(sc.stop_line_a.y == doctest::Approx(-6));
  CHECK(sc.stop_line_b.x == doctest::Approx(3.5));
  CHECK(sc.ego_route().id == "ego_left");
  CHECK(sc.rival_routes.size() == 4);
  CHECK(sc.densities.at(2).vehicles == 40);
  CHECK(sc.behaviors.at(2).speed_min_kmh == doctest::Approx(80));
  CHECK(agents::environment_names(sc).size() == 18);
  CHECK(agents::environment_names(sc)[1] == "no-low-normal");
  CHECK(sc.occluders.size() == 6);
  CHECK(sc.perception.visibility_threshold == doctest::Approx(0.4));
}

TEST_CASE("a minimal world loads with the documented defaults") {
  const auto sc = worlds::parse_world(kMinimal, "m.xml");
  CHECK(sc.episode.dt_s == doctest::Approx(0.05));
  CHECK(sc.perception.sensor_range_m == doctest::Approx(50));
  CHECK(sc.rival_routes[0].weight == doctest::Approx(0.5));
  CHECK(sc.rival_routes[0].width == doctest::Approx(2.8));  // worlds/README.md: route width (2.8)
}

TEST_CASE("bad world files name file, line, element and attribute") {
  std::string m = kMinimal;
  CHECK(error_of("<world><junction x=\"0\"</world>").find("w.xml:1: malformed XML") == 0);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = m;
    s.replace(s.find(from), from.size(), to);
    return error_of(s);
  };
  CHECK(with("<junction", "<bogus/><junction").find("w.xml:2: unknown element <bogus> in <world>") == 0);
  // Children of leaf elements are not silently ignored either.
  CHECK(with("width=\"7\"/>", "width=\"7\"><bogus/></junction>").find("w.xml:2: unknown element <bogus> in <junction>") == 0);
  CHECK(with("<point x=\"-50\" y=\"-1.75\"/>", "<point x=\"-50\" y=\"-1.75\"><arc/></point>").find("w.xml:5: unknown element <arc> in <point>") == 0);
  CHECK(with("length=\"7\"", "length=\"7\" colour=\"red\"").find("w.xml:2: unknown attribute 'colour' on <junction>") == 0);
  CHECK(with("length=\"7\"", "length=\"-7\"").find("w.xml:2: <junction> attribute 'length': must be > 0, got -7") == 0);
  CHECK(with("weight=\"0.5\"", "weight=\"1.5\"").find("w.xml:5: <route> attribute 'weight': must be a probability in [0,1], got 1.5") == 0);
  CHECK(with("<point x=\"-50\" y=\"-1.75\"/><point x=\"50\" y=\"-1.75\"/>", "").find("w.xml:5: <route id='r'>: empty route") == 0);
  CHECK(with("<point x=\"50\" y=\"-1.75\"/></route>", "<point x=\"-50\" y=\"-1.75\"/></route>").find("w.xml:5: <route id='r'>: empty route") == 0);
  CHECK(with("x1=\"0\"", "x1=\"nan\"").find("w.xml:3: <stop_line> attribute 'x1': NaN is not allowed") == 0);
  CHECK(with("x1=\"0\"", "x1=\"abc\"").find("not a number 'abc'") != std::string::npos);
  CHECK(with("vehicles=\"5\"", "vehicles=\"5.5\"").find("w.xml:6: <density> attribute 'vehicles': must be an integer, got 5.5") == 0);
}
