// Environment selection from a scenario (moved from tests/worlds/world_test.cpp).
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "agents/scenario.h"
#include "worlds/world_file.h"

using namespace efsim;

static const std::string kWorld = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";

TEST_CASE("unknown environments are rejected naming the bad part") {
  const auto sc = worlds::load_world(kWorld);
  CHECK_THROWS_WITH_AS(agents::select_environment(sc, "no-huge-normal"),
                       doctest::Contains("bad density 'huge'"), std::invalid_argument);
  CHECK(agents::select_environment(sc, "yes-high-aggressive").density.vehicles == 40);
}

