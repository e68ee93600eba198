// Seeded exploration (agents/exploration.h): exact rate on a seeded stream,
// nothing before the stop-sign release, rate 0 changes nothing.
#include <doctest/doctest.h>

#include <stdexcept>

#include "agents/exploration.h"

using namespace efsim;
using planner::Action;

TEST_CASE("exploration: the rate on a seeded stream, only after the release") {
  agents::Explorer a({0.25}, 7, "no-low-normal"), b({0.25}, 7, "no-low-normal");
  int explored = 0, changed = 0, per_action[3] = {0, 0, 0};
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Action x = a.choose(Action::go, true);
    CHECK(x == b.choose(Action::go, true));  // same seed, same draws
    explored += a.explored();
    changed += x != Action::go;
    if (a.explored()) ++per_action[static_cast<int>(x)];
  }
  // Binomial(20000, 0.25): sd 61; 4 sd either way.
  CHECK(explored > 5000 - 245);
  CHECK(explored < 5000 + 245);
  // Uniform among the three actions: about 2/3 of explored steps change it.
  CHECK(changed == per_action[0] + per_action[1]);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(per_action[k] - explored / 3.0) < 4 * 37);
  // Before the release only stop is allowed: never explored.
  agents::Explorer c({1.0}, 7, "no-low-normal");
  for (int i = 0; i < 100; ++i) CHECK(c.choose(Action::stop, false) == Action::stop);
  CHECK_FALSE(c.explored());
  // Rate 1 after the release: every step explores.
  c.choose(Action::go, true);
  CHECK(c.explored());
  // Rate 0: the wanted action, always.
  agents::Explorer z({0.0}, 7, "no-low-normal");
  for (int i = 0; i < 100; ++i) CHECK(z.choose(Action::edge, true) == Action::edge);
  CHECK_THROWS_WITH_AS(agents::Explorer({1.5}, 0, "x"), "exploration rate 1.500000 outside [0, 1]",
                       std::invalid_argument);
}
