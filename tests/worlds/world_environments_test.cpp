// The environments a world file declares are its EnvironmentSpace (axes,
// values, coordinates for the filter); values that cannot name an
// environment or share a coordinate are refused with FILE:LINE.
#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "agents/scenario.h"
#include "tests/cli/hedge_world.h"
#include "worlds/world_file.h"

using namespace efsim;

namespace {

std::string error_of(const std::string& xml) {
  try {
    worlds::parse_world(xml, "w.xml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

int line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

}  // namespace

TEST_CASE("world environments: the shipped worlds give the paper's 18") {
  for (const char* w : {"t_intersection.xml", "four_way_stop.xml"}) {
    const auto sc = worlds::load_world(std::string(EFSIM_SOURCE_DIR) + "/worlds/" + w);
    CHECK_MESSAGE(agents::environment_space(sc) == planner::EnvironmentSpace::paper(), w);
  }
}

TEST_CASE("world environments: a world's own visibility variants and densities") {
  const auto sc = worlds::parse_world(test::hedge_world_text(), "hedge.xml");
  const auto space = agents::environment_space(sc);
  CHECK(space.describe() == "visibility hedge|truck|open, density sparse|busy, behavior cautious|normal|aggressive");
  CHECK(space.size() == 18);
  CHECK(space.coordinates(space.parse("truck-busy-aggressive")) == planner::EnvPoint{1, 10, 3});
  CHECK(space.coordinates(space.parse("open-sparse-cautious")) == planner::EnvPoint{2, 3, 1});
  // The names are environment_names' (run, generate) in the same order.
  const auto names = agents::environment_names(sc);
  REQUIRE(names.size() == 18);
  for (std::size_t i = 0; i < names.size(); ++i) CHECK(space.name(space.all()[i]) == names[i]);
}

TEST_CASE("world environments: bad values name FILE:LINE and the attribute") {
  const std::string base = test::hedge_world_text();
  {
    const auto t = test::replace_once(base, "<density name=\"busy\" vehicles=\"10\"/>", "<density name=\"busy\" vehicles=\"3\"/>");
    CHECK(error_of(t) == "w.xml:" + std::to_string(line_of(t, "<density name=\"busy\"")) +
                             ": <density> attribute 'vehicles': 3 is also density 'sparse' (line " +
                             std::to_string(line_of(t, "<density name=\"sparse\"")) +
                             "): the vehicle count is the density's coordinate, so each density needs its own");
  }
  {
    const auto t = test::replace_once(base, "<visibility name=\"open\"/>", "<visibility name=\"half-open\"/>");
    CHECK(error_of(t) == "w.xml:" + std::to_string(line_of(t, "half-open")) +
                             ": <visibility> attribute 'name': 'half-open' cannot name an environment part (want no "
                             "'-', ',' or blanks, and not \"all\")");
  }
  {
    const auto t = test::replace_once(base, "<behavior name=\"normal\"", "<behavior name=\"all\"");
    CHECK(error_of(t) == "w.xml:" + std::to_string(line_of(t, "<behavior name=\"all\"")) +
                             ": <behavior> attribute 'name': 'all' cannot name an environment part (want no "
                             "'-', ',' or blanks, and not \"all\")");
  }
  {
    const auto t = test::replace_once(base, "<visibility name=\"open\"/>", "<visibility name=\"hedge\"/>");
    CHECK(error_of(t).find(": <visibility>: duplicate visibility 'hedge' (first at line ") != std::string::npos);
  }
}
