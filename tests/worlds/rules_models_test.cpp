// World-file errors of the traffic rules (<route rule stop_s_m>), the driver
// models (<behavior model ...>) and the rule settings of <traffic> (issue 12
// item 2, issue 11 item 6): exact messages with FILE:LINE.
#include <doctest/doctest.h>

#include <string>

#include "worlds/world_file.h"

using namespace efsim;

namespace {

const char* kBase = R"(<world name="m">
<junction x="0" y="0" length="7" width="7"/>
<stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>
<routes><route id="ego_left" role="ego"><point x="1.75" y="-40"/><point x="1.75" y="10"/></route>
<route id="r" role="rival" weight="0.5"><point x="-50" y="-1.75"/><point x="50" y="-1.75"/></route></routes>
<environments><density name="low" vehicles="5"/><behavior name="normal"/></environments>
</world>)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kBase;
  REQUIRE(s.find(from) != std::string::npos);
  return s.replace(s.find(from), from.size(), to);
}

std::string error_of(const std::string& xml) {
  try {
    worlds::parse_world(xml, "w.xml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const std::string kRival = "<route id=\"r\" role=\"rival\" weight=\"0.5\"";
const std::string kBehavior = "<behavior name=\"normal\"/>";

}  // namespace

TEST_CASE("world file: rule and stop_s_m on rival routes") {
  auto sc = worlds::parse_world(with(kRival, kRival + " rule=\"stop\" stop_s_m=\"44\""), "w.xml");
  CHECK(sc.rival_routes[0].rule == agents::RouteRule::stop);
  CHECK(sc.rival_routes[0].stop_s == 44);
  sc = worlds::parse_world(with(kRival, kRival + " rule=\"yield\" stop_s_m=\"10.5\""), "w.xml");
  CHECK(sc.rival_routes[0].rule == agents::RouteRule::yield);
  sc = worlds::parse_world(kBase, "w.xml");
  CHECK(sc.rival_routes[0].rule == agents::RouteRule::priority);
  CHECK(error_of(with(kRival, kRival + " rule=\"give_way\"")) ==
        "w.xml:5: <route> attribute 'rule': want priority, stop or yield, got 'give_way'");
  CHECK(error_of(with(kRival, kRival + " rule=\"stop\"")) == "w.xml:5: <route id='r'> rule=\"stop\": missing attribute 'stop_s_m'");
  CHECK(error_of(with(kRival, kRival + " rule=\"yield\"")) == "w.xml:5: <route id='r'> rule=\"yield\": missing attribute 'stop_s_m'");
  CHECK(error_of(with(kRival, kRival + " stop_s_m=\"40\"")) ==
        "w.xml:5: <route> attribute 'stop_s_m': only with rule=\"stop\" or rule=\"yield\"");
  CHECK(error_of(with(kRival, kRival + " rule=\"stop\" stop_s_m=\"100\"")) ==
        "w.xml:5: <route> attribute 'stop_s_m': must be < the route's length 100 m, got 100");
  CHECK(error_of(with(kRival, kRival + " rule=\"stop\" stop_s_m=\"0\"")) ==
        "w.xml:5: <route> attribute 'stop_s_m': must be > 0, got 0");
  CHECK(error_of(with(kRival, kRival + " rule=\"stop\" stop_s_m=\"x\"")) ==
        "w.xml:5: <route> attribute 'stop_s_m': not a number 'x'");
  CHECK(error_of(with("<route id=\"ego_left\" role=\"ego\"", "<route id=\"ego_left\" role=\"ego\" rule=\"stop\"")) ==
        "w.xml:4: <route role=\"ego\"> attribute 'rule': only rival routes have a rule (the ego's is its <stop_line>)");
}

TEST_CASE("world file: <behavior model> picks a registered driver model with its own parameters") {
  auto sc = worlds::parse_world(kBase, "w.xml");
  CHECK(sc.behaviors[0].model == "idm");
  CHECK(sc.behaviors[0].params.empty());
  CHECK(sc.behaviors[0].critical_gap_s == 4.0);
  CHECK(sc.behaviors[0].stop_time_s == 1.0);
  sc = worlds::parse_world(with(kBehavior, "<behavior name=\"normal\" model=\"krauss\"/>"), "w.xml");
  CHECK(sc.behaviors[0].model == "krauss");
  CHECK(sc.behaviors[0].params.at("sigma") == 0.5);  // the model's default
  sc = worlds::parse_world(
      with(kBehavior, "<behavior name=\"normal\" model=\"krauss\" sigma=\"0\" critical_gap_s=\"6\" stop_time_s=\"2\"/>"),
      "w.xml");
  CHECK(sc.behaviors[0].params.at("sigma") == 0);
  CHECK(sc.behaviors[0].critical_gap_s == 6);
  CHECK(sc.behaviors[0].stop_time_s == 2);
  CHECK(error_of(with(kBehavior, "<behavior name=\"normal\" model=\"gipps\"/>")) ==
        "w.xml:6: <behavior> attribute 'model': no driver model 'gipps' (known: idm, krauss)");
  CHECK(error_of(with(kBehavior, "<behavior name=\"normal\" model=\"krauss\" sigma=\"1.5\"/>")) ==
        "w.xml:6: <behavior> attribute 'sigma': must be a probability in [0,1], got 1.5");
  CHECK(error_of(with(kBehavior, "<behavior name=\"normal\" sigma=\"0.5\"/>")) ==
        "w.xml:6: unknown attribute 'sigma' on <behavior>");  // sigma is Krauss's, not IDM's
  CHECK(error_of(with(kBehavior, "<behavior name=\"normal\" critical_gap_s=\"-1\"/>")) ==
        "w.xml:6: <behavior> attribute 'critical_gap_s': must be >= 0, got -1");
  CHECK(error_of(with(kBehavior, "<behavior name=\"normal\" stop_time_s=\"61\"/>")) ==
        "w.xml:6: <behavior> attribute 'stop_time_s': must be <= 60, got 61");
}

TEST_CASE("world file: <traffic stop_speed_mps stop_window_m>") {
  const auto sc = worlds::parse_world(with("</environments>", "</environments><traffic stop_speed_mps=\"0.2\" stop_window_m=\"3\"/>"), "w.xml");
  CHECK(sc.traffic.stop_speed_mps == doctest::Approx(0.2));
  CHECK(sc.traffic.stop_window_m == 3);
  CHECK(error_of(with("</environments>", "</environments><traffic stop_speed_mps=\"0\"/>")) ==
        "w.xml:6: <traffic> attribute 'stop_speed_mps': must be > 0, got 0");
  CHECK(error_of(with("</environments>", "</environments><traffic stop_window_m=\"101\"/>")) ==
        "w.xml:6: <traffic> attribute 'stop_window_m': must be <= 100, got 101");
}
