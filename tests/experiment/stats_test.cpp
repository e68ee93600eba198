// Hand-checked numbers for the experiment's statistics.
#include <doctest/doctest.h>

#include <vector>

#include "tools/experiment/stats.h"

using namespace efsim::experiment;

TEST_CASE("normalize_by_max divides by the largest value") {
  const std::vector<double> v{2, 4, 1, 0};
  const auto n = normalize_by_max(v);
  CHECK(n == std::vector<double>{0.5, 1.0, 0.25, 0.0});
  const std::vector<double> zeros{0, 0};
  CHECK(normalize_by_max(zeros) == zeros);
}

TEST_CASE("mean_std is the population standard deviation") {
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};  // textbook: mean 5, std 2
  const auto m = mean_std(v);
  CHECK(m.mean == doctest::Approx(5.0));
  CHECK(m.std == doctest::Approx(2.0));
  CHECK(m.n == 8);
}

TEST_CASE("bootstrap interval brackets the mean and is deterministic") {
  const std::vector<double> v{-3, -2.5, -2, -1.5, -1, -0.5};
  const auto a = bootstrap_mean_ci(v, 2000, 7);
  const auto b = bootstrap_mean_ci(v, 2000, 7);
  CHECK(a.lo == b.lo);
  CHECK(a.hi == b.hi);
  CHECK(a.lo < -1.75);
  CHECK(a.hi > -1.75);
  CHECK(a.hi < 0);  // every value is negative: the whole interval is below 0
  CHECK(lower_is_better_verdict(a) == "holds");
  CHECK(lower_is_better_verdict({0.1, 0.5}) == "does not hold");
  CHECK(lower_is_better_verdict({-0.1, 0.5}) == "undecided");
}

TEST_CASE("a constant sample has a zero-width interval") {
  const std::vector<double> v{1.5, 1.5, 1.5};
  const auto ci = bootstrap_mean_ci(v, 100, 1);
  CHECK(ci.lo == 1.5);
  CHECK(ci.hi == 1.5);
  CHECK_THROWS_WITH(bootstrap_mean_ci(std::vector<double>{}, 10, 1), "bootstrap of an empty sample");
}
