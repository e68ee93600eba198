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

TEST_CASE("environment space: the paper's is the 18 of the free functions") {
  const auto paper = EnvironmentSpace::paper();
  CHECK(paper.size() == 18);
  CHECK(paper.all() == all_environments());
  CHECK(paper.coordinates(paper.parse("yes-high-aggressive")) == EnvPoint{1, 40, 3});
  CHECK(paper.describe() == "visibility no|yes, density low|med|high, behavior cautious|normal|aggressive");
}

TEST_CASE("environment space: a world's own axes, coordinates by the paper's coding") {
  const auto s = EnvironmentSpace::from_world({"hedge", "truck", "open"}, {{"sparse", 3}, {"busy", 10}},
                                              {"calm", "wild"});
  CHECK(s.size() == 12);
  const auto all = s.all();
  REQUIRE(all.size() == 12);
  CHECK(s.name(all[0]) == "hedge-sparse-calm");
  CHECK(s.name(all[1]) == "hedge-sparse-wild");
  CHECK(s.name(all[11]) == "open-busy-wild");
  for (int i = 0; i < 12; ++i) CHECK(s.order(all[static_cast<std::size_t>(i)]) == i);
  // Visibility by position from 0, density = vehicles, behavior by position from 1.
  CHECK(s.coordinates(s.parse("truck-busy-wild")) == EnvPoint{1, 10, 2});
  CHECK(s.coordinates(s.parse("open-sparse-calm")) == EnvPoint{2, 3, 1});
  CHECK_THROWS_WITH_AS(s.parse("no-low-normal"),
                       "unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, "
                       "DENSITY sparse|busy, BEHAVIOR calm|wild (bad part 'no')",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(s.parse("hedge-low-calm"),
                       "unknown environment 'hedge-low-calm': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, "
                       "DENSITY sparse|busy, BEHAVIOR calm|wild (bad part 'low')",
                       std::invalid_argument);
  // Farthest from hedge-sparse-calm (normalized (0,0,0)): open-busy-wild (1,1,1) first.
  std::vector<Environment> others;
  for (const auto& e : all)
    if (!(e == s.parse("hedge-sparse-calm"))) others.push_back(e);
  const auto far = s.farthest(s.parse("hedge-sparse-calm"), others, 4);
  REQUIRE(far.size() == 4);
  CHECK(s.name(far[0]) == "open-busy-wild");   // 1 + 1 + 1
  CHECK(s.name(far[1]) == "truck-busy-wild");  // 0.25 + 1 + 1
  // Then two at distance² 2, in all() order.
  CHECK(s.name(far[2]) == "hedge-busy-wild");
  CHECK(s.name(far[3]) == "open-sparse-wild");
  // The paper's free functions never read another space.
  CHECK_THROWS_AS(parse_environment("hedge-sparse-calm"), std::invalid_argument);
}

TEST_CASE("environment space: values that cannot make names or coordinates are refused") {
  const auto error = [](const std::vector<std::string>& vis, const std::vector<std::pair<std::string, int>>& dens,
                        const std::vector<std::string>& beh) {
    try {
      EnvironmentSpace::from_world(vis, dens, beh);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error({}, {{"low", 5}}, {"normal"}) == "visibility: no value declared");
  CHECK(error({"no"}, {}, {"normal"}) == "density: no value declared");
  CHECK(error({"no"}, {{"low", 5}}, {}) == "behavior: no value declared");
  CHECK(error({"no", "no"}, {{"low", 5}}, {"normal"}) == "visibility 'no': declared twice");
  CHECK(error({"half-open"}, {{"low", 5}}, {"normal"}) ==
        "visibility 'half-open': a name has no '-', ',' or blanks (it is a part of VIS-DENSITY-BEHAVIOR)");
  CHECK(error({"no"}, {{"low", 5}, {"few", 5}}, {"normal"}) ==
        "density 'few': coordinate 5 is another value's too (the filter could not tell them apart)");
  CHECK(error({"no"}, {{"all", 5}}, {"normal"}) == "density 'all': \"all\" means every environment, it cannot be a value");
  CHECK(error({"no"}, {{"low", 5}}, {""}) == "behavior: empty name");
}
