// Environment names, coordinates, normalization and the farthest-E rule.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "planner/environment.h"

using namespace efsim::planner;

TEST_CASE("learning: environment names parse, format and code coordinates as the public code") {
  const auto e = parse_environment("no-low-normal");
  CHECK(e.visibility == Visibility::no);
  CHECK(e.density == Density::low);
  CHECK(e.behavior == Behavior::normal);
  CHECK(environment_name(e) == "no-low-normal");
  const auto x = coordinates(parse_environment("yes-high-aggressive"));
  CHECK(x[0] == 1);
  CHECK(x[1] == 40);
  CHECK(x[2] == 3);
  CHECK(coordinates(parse_environment("no-med-cautious")) == EnvPoint{0, 15, 1});
}

TEST_CASE("learning: all_environments has the 18 in vis, density, behavior order") {
  const auto& all = all_environments();
  REQUIRE(all.size() == 18);
  CHECK(environment_name(all[0]) == "no-low-cautious");
  CHECK(environment_name(all[1]) == "no-low-normal");
  CHECK(environment_name(all[3]) == "no-med-cautious");
  CHECK(environment_name(all[9]) == "yes-low-cautious");
  CHECK(environment_name(all[17]) == "yes-high-aggressive");
  for (int i = 0; i < 18; ++i) CHECK(environment_order(all[i]) == i);
}

TEST_CASE("learning: a bad environment name names the bad part") {
  auto message = [](const std::string& name) {
    try {
      parse_environment(name);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message("x").find("unknown environment 'x': want VIS-DENSITY-BEHAVIOR") == 0);
  CHECK(message("maybe-low-normal").find("bad part 'maybe'") != std::string::npos);
  CHECK(message("no-lots-normal").find("bad part 'lots'") != std::string::npos);
  CHECK(message("no-low-wild").find("bad part 'wild'") != std::string::npos);
  CHECK(message("no-low-normal-x").find("bad part 'no-low-normal-x'") != std::string::npos);
}

TEST_CASE("learning: min-max normalization over the 18 points, zero range maps to 0") {
  std::vector<EnvPoint> pts;
  for (const auto& e : all_environments()) pts.push_back(coordinates(e));
  const auto n = AxisNormalization::fit(pts);
  const auto x = n.apply(coordinates(parse_environment("no-low-normal")));
  CHECK(x[0] == 0);
  CHECK(x[1] == 0);
  CHECK(x[2] == doctest::Approx(0.5));
  CHECK(n.apply(coordinates(parse_environment("yes-med-aggressive")))[1] == doctest::Approx(10.0 / 35));
  const std::vector<EnvPoint> flat{{0, 5, 1}, {0, 15, 1}};
  const auto f = AxisNormalization::fit(flat);
  const auto y = f.apply({1, 10, 1});
  CHECK(y[0] == 0);
  CHECK(y[1] == doctest::Approx(0.5));
  CHECK(y[2] == 0);
}

TEST_CASE("learning: farthest environments from no-low-normal, ties by all_environments order") {
  const auto target = parse_environment("no-low-normal");
  std::vector<Environment> candidates;
  for (const auto& e : all_environments())
    if (!(e == target)) candidates.push_back(e);
  // Reverse the candidates: the tie-break must not depend on input order.
  std::vector<Environment> reversed(candidates.rbegin(), candidates.rend());
  // Normalized distances² from (0,0,0.5): yes-high-cautious and yes-high-aggressive
  // 1+1+0.25 = 2.25 (a tie), yes-high-normal 2, yes-med-cautious/aggressive
  // 1 + (10/35)² + 0.25 = 1.3316 (a tie).
  for (const auto* c : {&candidates, &reversed}) {
    const auto far = farthest_environments(target, *c, 5);
    REQUIRE(far.size() == 5);
    CHECK(environment_name(far[0]) == "yes-high-cautious");
    CHECK(environment_name(far[1]) == "yes-high-aggressive");
    CHECK(environment_name(far[2]) == "yes-high-normal");
    CHECK(environment_name(far[3]) == "yes-med-cautious");
    CHECK(environment_name(far[4]) == "yes-med-aggressive");
  }
  CHECK(farthest_environments(target, candidates, 17).size() == 17);
  CHECK_THROWS_WITH_AS(farthest_environments(target, candidates, 18),
                       "farthest_environments: E = 18 but 17 candidates", std::invalid_argument);
}
