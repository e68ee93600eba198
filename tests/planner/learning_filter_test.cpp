// Experience Filter weights and mixtures on hand examples; the baselines.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "planner/experience_filter.h"

using namespace efsim::planner;

namespace {

constexpr int kGo = 2;

// A = no-low-cautious, B = no-low-aggressive, C = yes-high-normal; target no-low-normal.
// Normalized over sources ∪ {target}: A (0,0,0), B (0,0,1), C (1,1,0.5), x* (0,0,0.5);
// squared distances 0.25, 0.25, 2.
std::vector<ModelFile> three_sources() {
  TransitionCounts a, b, c;
  a.add(0, kGo, 1, 4);
  b.add(0, kGo, 0, 4);
  c.add(0, kGo, 4, 8);
  return {ModelFile::learned("no-low-cautious", a, 2), ModelFile::learned("no-low-aggressive", b, 2),
          ModelFile::learned("yes-high-normal", c, 2)};
}

}  // namespace

TEST_CASE("learning: gaussian weights and mixture on a three-environment hand example") {
  const auto src = three_sources();
  const auto r = experience_filter(src, "no-low-normal", {});
  // exp(-0.125), exp(-0.125), exp(-1) normalized.
  REQUIRE(r.weights.size() == 3);
  CHECK(r.weights[0] == doctest::Approx(0.41375965688476507));
  CHECK(r.weights[1] == doctest::Approx(0.41375965688476507));
  CHECK(r.weights[2] == doctest::Approx(0.17248068623046983));
  // T_A(1|0,go) = (2·0.128 + 4)/6, T_B = 0.256/6, T_C = 0.256/10.
  const double expect = 0.41375965688476507 * (4.256 / 6) + 0.41375965688476507 * (0.256 / 6) +
                        0.17248068623046983 * (0.256 / 10);
  CHECK(r.model.T[kGo].at(0, 1) == doctest::Approx(expect));
  double sum = 0;
  for (const auto& e : r.model.T[kGo].row(0)) sum += e.p;
  CHECK(sum == doctest::Approx(1).epsilon(1e-12));
  CHECK(r.model.env == "no-low-normal");
  CHECK(r.model.sources[2].name == "yes-high-normal");
  FilterOptions narrow;
  narrow.lengthscales = {0.5};  // exponents -0.5, -0.5, -4
  const auto n = experience_filter(src, "no-low-normal", narrow);
  CHECK(n.weights[2] == doctest::Approx(0.014874112078410105));
  FilterOptions axis;
  axis.lengthscales = {1, 1, 100};  // behavior almost ignored: A, B, x* coincide on the rest
  const auto w = experience_filter(src, "no-low-normal", axis).weights;
  CHECK(w[0] == doctest::Approx(w[1]));
  CHECK(w[2] == doctest::Approx(std::exp(-1.0) / (2 + std::exp(-1.0))).epsilon(1e-4));
}

TEST_CASE("learning: nearest and inverse distance, exact matches and ties") {
  auto src = three_sources();
  FilterOptions nn{FilterMethod::nearest};
  auto r = experience_filter(src, "no-low-normal", nn);
  CHECK(r.weights == std::vector<double>{1, 0, 0});  // A and B tie: the first wins
  CHECK(r.model.T[kGo].at(0, 1) == doctest::Approx(4.256 / 6));
  FilterOptions idw{FilterMethod::inverse_distance};
  r = experience_filter(src, "no-low-normal", idw);
  CHECK(r.weights[0] == doctest::Approx(0.42488944758883257));  // 1/0.5, 1/0.5, 1/√2 normalized
  CHECK(r.weights[2] == doctest::Approx(0.15022110482233483));
  // Exact match takes all the weight, for both kernels.
  r = experience_filter(src, "no-low-aggressive", idw);
  CHECK(r.weights == std::vector<double>{0, 1, 0});
  r = experience_filter(src, "yes-high-normal", nn);
  CHECK(r.weights == std::vector<double>{0, 0, 1});
  // explicit = the target's own model.
  r = experience_filter(src, "yes-high-normal", {FilterMethod::explicit_training});
  CHECK(r.weights == std::vector<double>{0, 0, 1});
  CHECK(r.model.T[kGo].at(0, 4) == doctest::Approx((0.256 + 8) / 10));
  CHECK_THROWS_WITH_AS(experience_filter(src, "yes-low-normal", {FilterMethod::explicit_training}),
                       "explicit: no source model of environment 'yes-low-normal'", std::invalid_argument);
}

TEST_CASE("learning: entire-pooled and entire-mean differ as the hand example says") {
  TransitionCounts a, b;
  a.add(0, kGo, 1, 4);  // only source 1 saw row (0, go)
  b.add(5, 0, 5, 4);
  const std::vector<ModelFile> src{ModelFile::learned("no-low-cautious", a, 2),
                                   ModelFile::learned("yes-high-normal", b, 2)};
  const auto pooled = experience_filter(src, "no-low-normal", {FilterMethod::entire_pooled});
  const auto mean = experience_filter(src, "no-low-normal", {FilterMethod::entire_mean});
  // Pooled: one posterior with prior_count 2 over both sources' counts: (0.256 + 4)/6.
  CHECK(pooled.model.T[kGo].at(0, 1) == doctest::Approx(4.256 / 6));
  // Mean: ((0.256 + 4)/6 + 0.128)/2 — the unvisited source drags it to the prior.
  CHECK(mean.model.T[kGo].at(0, 1) == doctest::Approx((4.256 / 6 + 0.128) / 2));
  CHECK(pooled.weights == std::vector<double>{0.5, 0.5});  // shares of the pooled counts
  CHECK(mean.weights == std::vector<double>{0.5, 0.5});
  CHECK(pooled.model.method == "entire-pooled");
  CHECK(mean.model.method == "entire-mean");
}

TEST_CASE("learning: filter input errors") {
  CHECK_THROWS_WITH_AS(parse_filter_method("cubic"), doctest::Contains("unknown filter method 'cubic'"),
                       std::invalid_argument);
  CHECK(parse_filter_method("inverse-distance") == FilterMethod::inverse_distance);
  auto src = three_sources();
  src[1].params.pos_stays = 0.7;
  CHECK_THROWS_WITH_AS(experience_filter(src, "no-low-normal", {}),
                       doctest::Contains("source 'no-low-aggressive' has params different"), std::invalid_argument);
  const std::vector<ModelFile> none;
  CHECK_THROWS_AS(experience_filter(none, "no-low-normal", {}), std::invalid_argument);
  FilterOptions bad;
  bad.lengthscales = {0};
  CHECK_THROWS_WITH_AS(experience_filter(three_sources(), "no-low-normal", bad),
                       doctest::Contains("lengthscale: 0"), std::invalid_argument);
  FilterOptions zero_sigma;  // every weight would be 0 and the mixture 0/0
  zero_sigma.sigma = 0;
  CHECK_THROWS_WITH_AS(experience_filter(three_sources(), "no-low-normal", zero_sigma),
                       doctest::Contains("sigma: 0"), std::invalid_argument);
}
