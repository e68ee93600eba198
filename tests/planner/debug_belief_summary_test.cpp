// Belief summaries on a hand-made 2x3 space (index = a + 2*b), every number
// worked out by hand; then the same views of the stop-uncontrolled space.
#include <doctest/doctest.h>

#include <stdexcept>
#include <vector>

#include "planner/belief_summary.h"
#include "planner/stop_uncontrolled.h"

using namespace efsim::planner;

namespace {
FactoredSpace small_space() { return FactoredSpace({{"A", {"x", "y"}}, {"B", {"p", "q", "r"}}}); }
// States: 0 x-p, 1 y-p, 2 x-q, 3 y-q, 4 x-r, 5 y-r.
const std::vector<double> kBelief{0.1, 0.2, 0.3, 0.1, 0.2, 0.1};
}  // namespace

TEST_CASE("debug: marginals of a hand-made belief") {
  const auto m = marginals(small_space(), kBelief);
  REQUIRE(m.size() == 2);
  CHECK(m[0].factor == "A");
  REQUIRE(m[0].values.size() == 2);
  CHECK(m[0].values[0].first == "x");
  CHECK(m[0].values[0].second == doctest::Approx(0.6).epsilon(1e-12));  // 0.1 + 0.3 + 0.2
  CHECK(m[0].values[1].second == doctest::Approx(0.4).epsilon(1e-12));  // 0.2 + 0.1 + 0.1
  CHECK(m[1].factor == "B");
  CHECK(m[1].values[0].second == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(m[1].values[1].second == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(m[1].values[2].second == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(m[1].leading().first == "q");

  // Not normalized: the same marginals.
  std::vector<double> twice;
  for (double p : kBelief) twice.push_back(2 * p);
  const auto m2 = marginals(small_space(), twice);
  CHECK(m2[0].values[0].second == doctest::Approx(0.6).epsilon(1e-12));
  CHECK(m2[1].values[2].second == doctest::Approx(0.3).epsilon(1e-12));
}

TEST_CASE("debug: top-k states, ties to the lower index") {
  const auto top = top_states(small_space(), kBelief, 3);
  REQUIRE(top.size() == 3);
  CHECK(top[0].index == 2);
  CHECK(top[0].name == "x-q");
  CHECK(top[0].p == doctest::Approx(0.3));
  CHECK(top[1].index == 1);  // 0.2, tied with state 4
  CHECK(top[1].name == "y-p");
  CHECK(top[2].index == 4);
  CHECK(top[2].name == "x-r");
  CHECK(top_states(small_space(), kBelief, 10).size() == 6);
  // Uniform: the first k states.
  const std::vector<double> uni(6, 1.0);
  const auto tu = top_states(small_space(), uni, 2);
  CHECK(tu[0].index == 0);
  CHECK(tu[1].index == 1);
  CHECK(tu[0].p == doctest::Approx(1.0 / 6));
}

TEST_CASE("debug: leading belief text and observation tuples") {
  CHECK(leading_belief_text(small_space(), kBelief) == "A=x 0.60, B=q 0.40");
  CHECK(leading_belief_text(small_space(), kBelief, {"B"}, {"b"}) == "b=q 0.40");
  const std::vector<double> uni(6, 1.0);
  CHECK(leading_belief_text(small_space(), uni) == "A=x 0.50, B=p 0.33");  // ties -> first value
  CHECK_THROWS_WITH_AS(leading_belief_text(small_space(), kBelief, {"C"}),
                       doctest::Contains("unknown factor 'C'"), std::invalid_argument);

  const auto tv = tuple_values(small_space(), 5);
  REQUIRE(tv.size() == 2);
  CHECK(tv[0] == std::pair<std::string, std::string>{"A", "y"});
  CHECK(tv[1] == std::pair<std::string, std::string>{"B", "r"});
  CHECK_THROWS_AS(tuple_values(small_space(), 6), std::out_of_range);

  // The SPEC's space: index = ego + 4 rival + 16 blk + 32 aggr + 96 los.
  const auto& sp = stop_uncontrolled_space();
  const auto ov = tuple_values(sp, 1 + 4 * 2 + 16 * 0 + 32 * 2 + 96 * 1);
  CHECK(ov[0].second == "at");
  CHECK(ov[1].second == "inside");
  CHECK(ov[2].first == "rival_blocking");
  CHECK(ov[2].second == "yes");
  CHECK(ov[3].second == "aggressive");
  CHECK(ov[4].second == "no");
}

TEST_CASE("debug: bad beliefs are refused, naming the problem") {
  CHECK_THROWS_WITH_AS(marginals(small_space(), std::vector<double>{0.5, 0.5}),
                       doctest::Contains("does not match the space"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(marginals(small_space(), std::vector<double>(6, 0.0)),
                       doctest::Contains("total probability is zero"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(top_states(small_space(), std::vector<double>{0.5, -0.1, 0.2, 0.2, 0.1, 0.1}),
                       doctest::Contains("entry 1"), std::invalid_argument);
}
