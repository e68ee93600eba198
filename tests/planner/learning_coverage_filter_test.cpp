// The coverage-aware filter (FilterMethod::gaussian_counts) on two hand-made
// sources: counts mixed per row with the kernel weights; a source with no
// data in a row contributes nothing there (the paper's filter averages its
// prior into that row).
#include <doctest/doctest.h>

#include <filesystem>

#include "planner/experience_filter.h"
#include "planner/model_file.h"
#include "planner/stop_uncontrolled.h"

using namespace efsim::planner;

namespace {
double T(const ModelFile& m, int a, int s, int next) {
  for (const auto& e : m.T[static_cast<std::size_t>(a)].row(static_cast<std::size_t>(s)))
    if (static_cast<int>(e.col) == next) return e.p;
  return 0;
}
}  // namespace

TEST_CASE("coverage-aware filter: counts mixed per row, no data in a row, no say there") {
  // Two sources symmetric about the target no-med-normal (coordinates (0,15,2)):
  // no-low-normal (0,5,2) and no-high-normal (0,40,2) are not equidistant, so
  // use no-med-cautious (0,15,1) and no-med-aggressive (0,15,3): equal weights 1/2.
  TransitionCounts a, b;
  // Row (s=100, go): source a has 100 counts of 100->101; b has none in that row.
  a.add(100, 2, 101, 100);
  // Row (s=5, stop): both have data: a 40 x 5->5, b 60 x 5->6.
  a.add(5, 0, 5, 40);
  b.add(5, 0, 6, 60);
  const double c = 10;
  const std::vector<ModelFile> src{ModelFile::learned("no-med-cautious", a, c), ModelFile::learned("no-med-aggressive", b, c)};
  FilterOptions o;
  o.method = FilterMethod::gaussian_counts;
  const auto r = experience_filter(src, "no-med-normal", o);
  CHECK(r.weights[0] == doctest::Approx(0.5));
  CHECK(r.weights[1] == doctest::Approx(0.5));
  CHECK(r.model.method == "gaussian-counts");
  const auto prior = make_stop_uncontrolled().T;
  const auto prior_p = [&](int act, int s, int next) {
    for (const auto& e : prior[static_cast<std::size_t>(act)].row(static_cast<std::size_t>(s)))
      if (static_cast<int>(e.col) == next) return e.p;
    return 0.0;
  };
  // Row (100, go): m = 0.5*100 = 50 -> T(101) = (10*p0 + 50)/(10 + 50); b adds nothing.
  CHECK(T(r.model, 2, 100, 101) == doctest::Approx((c * prior_p(2, 100, 101) + 50) / (c + 50)));
  // The paper's filter: the mean of the posterior means, b's being the prior there.
  FilterOptions paper;
  const auto p = experience_filter(src, "no-med-normal", paper);
  const double a_mean = (c * prior_p(2, 100, 101) + 100) / (c + 100);
  CHECK(T(p.model, 2, 100, 101) == doctest::Approx(0.5 * a_mean + 0.5 * prior_p(2, 100, 101)));
  // Row (5, stop): m = 20 x 5->5 + 30 x 5->6 over c = 10 of prior.
  CHECK(T(r.model, 0, 5, 5) == doctest::Approx((c * prior_p(0, 5, 5) + 20) / (c + 50)));
  CHECK(T(r.model, 0, 5, 6) == doctest::Approx((c * prior_p(0, 5, 6) + 30) / (c + 50)));
  // A row nobody has data in is the prior.
  CHECK(T(r.model, 1, 40, 40) == doctest::Approx(prior_p(1, 40, 40)));
  // The written model loads back.
  const auto path = std::filesystem::temp_directory_path() / "efsim-coverage-filter-test.json";
  save_model(path.string(), r.model);
  const auto back = load_model(path.string());
  std::filesystem::remove(path);
  CHECK(back.method == "gaussian-counts");
  CHECK(T(back, 2, 100, 101) == doctest::Approx(T(r.model, 2, 100, 101)));
  CHECK(parse_filter_method("gaussian-counts") == FilterMethod::gaussian_counts);
}
