// Load-time sanity of a world's geometry (issue 12 item 6): each error with
// its exact FILE:LINE message.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "worlds/world_file.h"

using namespace efsim;

static std::string error_of(const std::string& xml) {
  try {
    worlds::parse_world(xml, "w.xml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A T junction as in the paper's world: lanes, a 7 m box, the stop line 2.5 m before it.
static std::string world(const std::string& ego_points, const std::string& occluders = "",
                         const std::string& rival_attrs = "") {
  return R"(<world name="s">
<lanes>
<lane id="east" width="3.5" through="true" points="-100,-1.75 100,-1.75"/>
<lane id="stem" width="3.5" points="1.75,-100 1.75,-3.5"/>
</lanes>
<junction x="0" y="0" length="7" width="7"/>
<stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>
<routes>
<route id="ego_left" role="ego">)" +
         ego_points + R"(</route>
<route id="r" role="rival")" +
         rival_attrs + R"(><point x="-50" y="-1.75"/><point x="50" y="-1.75"/></route>
</routes>
)" + occluders +
         R"(<environments><density name="low" vehicles="5"/><behavior name="normal"/></environments>
</world>)";
}

static const std::string kEgoOk = R"(<point x="1.75" y="-40"/><point x="1.75" y="3"/>)";

TEST_CASE("a sane world loads, the shipped worlds pass the checks") {
  CHECK(error_of(world(kEgoOk)) == "");
  CHECK_NOTHROW(worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml"));
  const auto fw = worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/four_way_stop.xml");
  CHECK(fw.rival_routes.size() == 9);
  CHECK(fw.occluders.size() == 8);
}

TEST_CASE("a route off every lane is an error with its line") {
  // x = 8 is 4.5 m east of the stem lane's edge (1.75 + 1.75 + 0.5 slack = 4 m from its centre allowed).
  CHECK(error_of(world(R"(<point x="8" y="-40"/><point x="1.75" y="3"/>)")) ==
        "w.xml:9: <route id='ego_left'>: point (8.00,-40.00) is 4.50 m outside every lane and outside the "
        "<junction> (routes must lie on lanes)");
}

TEST_CASE("the ego route must cross the stop line") {
  const auto xml = world(R"(<point x="1.75" y="-40"/><point x="1.75" y="-10"/>)") ;
  const std::string with_ego = xml.substr(0, xml.rfind("</world>")) + "<ego route=\"ego_left\"/>\n</world>";
  CHECK(error_of(with_ego) ==
        "w.xml:13: <ego> attribute 'route': ego route 'ego_left' does not cross the <stop_line> (line 7)");
  // Without <ego> the default route is checked, reported at <world>.
  CHECK(error_of(xml) == "w.xml:1: <ego> attribute 'route': ego route 'ego_left' does not cross the <stop_line> (line 7)");
}

TEST_CASE("an occluder on a route is an error naming the route") {
  CHECK(error_of(world(kEgoOk, R"(<occluders visibility="no">
<parked_car x="20" y="-1.75" yaw="0" length="4.5" width="1.8"/>
</occluders>
)")) == "w.xml:13: <parked_car>: sits on route 'r' (a vehicle on it overlaps the occluder at s = 65.50 m; line 10)");
  CHECK(error_of(world(kEgoOk, R"(<occluders visibility="no">
<building x="1.75" y="-25" length="5" width="5"/>
</occluders>
)")) == "w.xml:13: <building>: sits on route 'ego_left' (a vehicle on it overlaps the occluder at s = 10.25 m; line 9)");
  // On purpose (a truck parked in the lane): allowed when it says so.
  CHECK(error_of(world(kEgoOk, R"(<occluders visibility="no">
<parked_car x="20" y="-1.75" yaw="0" length="4.5" width="1.8" allow_on_route="true"/>
</occluders>
)")) == "");
  CHECK(error_of(world(kEgoOk, R"(<occluders visibility="no">
<parked_car x="20" y="-1.75" yaw="0" length="4.5" width="1.8" allow_on_route="maybe"/>
</occluders>
)")) == "w.xml:13: <parked_car> attribute 'allow_on_route': want true or false, got 'maybe'");
  // Beside the road: fine.
  CHECK(error_of(world(kEgoOk, R"(<occluders visibility="no">
<parked_car x="9.25" y="-4.6" yaw="0" length="4.5" width="1.8"/>
</occluders>
)")) == "");
}

TEST_CASE("route rule attributes (the importer's output) load") {
  // The attribute's behaviour and its error messages belong to the traffic
  // rules (agents/traffic_rules, issue 12 item 2); here only that they load.
  CHECK(error_of(world(kEgoOk, "", R"( rule="stop" stop_s_m="40")")) == "");
  CHECK(error_of(world(kEgoOk, "", R"( rule="yield" stop_s_m="41.5")")) == "");
  CHECK(error_of(world(kEgoOk, "", R"( rule="priority")")) == "");
}
