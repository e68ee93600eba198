// Issue 10: physical ranges of world attributes, derived sizes, duplicates and
// case-sensitive names, each refused as FILE:LINE with the exact message. The
// inputs are the shipped world with one edit.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "worlds/world_file.h"

namespace {

std::string shipped() {
  std::ifstream in(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shipped world with the first `from` replaced by `to`, parsed as w.xml.
std::string err(const std::string& from, const std::string& to) {
  std::string text = shipped();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  try {
    efsim::worlds::parse_world(text, "w.xml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("world bounds: values that exhausted the machine are FILE:LINE errors") {
  CHECK(err("sample_spacing_m=\"2\"", "sample_spacing_m=\"1e-6\"") ==
        "w.xml:90: <perception> attribute 'sample_spacing_m': must be in [0.05,100], got 1e-6");
  CHECK(err("dt_s=\"0.05\"", "dt_s=\"1e-7\"") == "w.xml:103: <episode> attribute 'dt_s': must be in [0.001,1], got 1e-7");
  CHECK(err("dt_s=\"0.05\"", "dt_s=\"100\"") == "w.xml:103: <episode> attribute 'dt_s': must be in [0.001,1], got 100");
  CHECK(err("max_time_s=\"30\"", "max_time_s=\"1e12\"") ==
        "w.xml:103: <episode> attribute 'max_time_s': must be <= 3600, got 1e12");
  CHECK(err("dt_s=\"0.05\" max_time_s=\"30\"", "dt_s=\"0.001\" max_time_s=\"3600\"") ==
        "w.xml:103: <episode>: max_time_s / dt_s = 3600 / 0.001 = 3.6e+06 steps, more than the limit of 1e+06");
  CHECK(err("points=\"-100,-1.75 100,-1.75\"", "points=\"-1e300,-1.75 100,-1.75\"") ==
        "w.xml:9: <lane> attribute 'points': coordinates must be in [-10000,10000] m, got '-1e300,-1.75'");
  CHECK(err("<point x=\"1.75\" y=\"-40\"/>", "<point x=\"1.75\" y=\"-4e4\"/>") ==
        "w.xml:21: <point> attribute 'y': must be in [-10000,10000], got -4e4");
  // Long through lanes at a fine spacing: 2 x 20 km / 0.1 m sample points.
  CHECK(err("sample_spacing_m=\"2\"", "sample_spacing_m=\"0.05\"") == "no error");
  std::string big = shipped();
  big.replace(big.find("points=\"-100,-1.75 100,-1.75\""), 29, "points=\"-10000,-1.75 10000,-1.75\"");
  big.replace(big.find("points=\"100,1.75 -100,1.75\""), 27, "points=\"10000,1.75 -10000,1.75\"");
  big.replace(big.find("sample_spacing_m=\"2\""), 20, "sample_spacing_m=\"0.1\"");
  CHECK_THROWS_WITH_AS(efsim::worlds::parse_world(big, "w.xml"),
                       "w.xml:7: <world>: through lanes of 40000 m at <perception sample_spacing_m> 0.1 give 400000 "
                       "sample points, more than the limit of 100000",
                       std::runtime_error);
}

TEST_CASE("world bounds: yaw is in radians and says so") {
  CHECK(err("<junction x=\"0\" y=\"0\" yaw=\"0\"", "<junction x=\"0\" y=\"0\" yaw=\"90\"") ==
        "w.xml:15: <junction> attribute 'yaw': must be in [-6.28319,6.28319] (radians), got 90");
}

TEST_CASE("world duplicates: a second element or name is an error naming both lines") {
  CHECK(err("<stop_line", "<junction x=\"0\" y=\"0\" yaw=\"0\" length=\"7\" width=\"7\"/>\n<stop_line") ==
        "w.xml:16: second <junction> (the first is at line 15)");
  CHECK(err("<routes", "<stop_line x1=\"0\" y1=\"-6\" x2=\"3.5\" y2=\"-6\"/><routes") ==
        "w.xml:18: second <stop_line> (the first is at line 16)");
  CHECK(err("<perception", "<traffic/>\n<perception") == "w.xml:90: second <traffic> (the first is at line 86)");
  CHECK(err("<route id=\"ego_right\"", "<route id=\"ego_left\"") ==
        "w.xml:27: <route>: duplicate route id 'ego_left' (first at line 20)");
  CHECK(err("<density name=\"med\"", "<density name=\"low\"") ==
        "w.xml:73: <density>: duplicate density 'low' (first at line 72)");
  CHECK(err("<visibility name=\"yes\"", "<visibility name=\"no\"") ==
        "w.xml:71: <visibility>: duplicate visibility 'no' (first at line 70)");
  CHECK(err("<behavior name=\"normal\"", "<behavior name=\"cautious\"") ==
        "w.xml:78: <behavior>: duplicate behavior 'cautious' (first at line 75)");
  CHECK(err("<lane id=\"through_west\"", "<lane id=\"through_east\"") ==
        "w.xml:10: <lane>: duplicate lane id 'through_east' (first at line 9)");
}

TEST_CASE("world names: a case typo in an occluder visibility is an error") {
  CHECK(err("<occluders visibility=\"no\">", "<occluders visibility=\"No\">") ==
        "w.xml:60: <occluders> attribute 'visibility': no visibility 'No' (declared: no, yes; names are "
        "case-sensitive)");
}

TEST_CASE("world traffic: radius_m is gone (it was never used)") {
  CHECK(err("<traffic ", "<traffic radius_m=\"100\" ") == "w.xml:86: unknown attribute 'radius_m' on <traffic>");
}

TEST_CASE("world perception: the blocking box attributes are gone (blocking follows the route conflict areas)") {
  CHECK(err("ego_at_distance_m=\"1.5\"", "ego_at_distance_m=\"1.5\" blocking_width_m=\"2\"") ==
        "w.xml:90: unknown attribute 'blocking_width_m' on <perception>");
  CHECK(err("ego_at_distance_m=\"1.5\"", "ego_at_distance_m=\"1.5\" blocking_length_m=\"5\"") ==
        "w.xml:90: unknown attribute 'blocking_length_m' on <perception>");
  CHECK(err("ego_at_distance_m=\"1.5\"", "ego_at_distance_m=\"1.5\" blocking_speed_gain_s=\"1\"") ==
        "w.xml:90: unknown attribute 'blocking_speed_gain_s' on <perception>");
}
