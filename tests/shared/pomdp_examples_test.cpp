// The real .pomdp files in ../shared/pomdp-examples (not copied into the
// project): Tiger's known QMDP values and Hallway's sizes and solution.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "planner/belief.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"

using namespace efsim::planner;

namespace {
std::string example(const char* name) {
  return (std::filesystem::path(EFSIM_SHARED_DIR) / "pomdp-examples" / name).string();
}
}  // namespace

TEST_CASE("shared: Tiger.pomdp reads and its QMDP at 0.95 is 189 / 90 / 200") {
  Pomdp m = read_pomdp_file(example("Tiger.pomdp"));
  CHECK(m.num_states() == 2);
  CHECK(m.action_names == std::vector<std::string>{"listen", "open-left", "open-right"});
  CHECK(m.T[0].at(0, 0) == 1);
  CHECK(m.T[1].at(0, 1) == 0.5);
  CHECK(m.Z[0].at(0, 0) == 0.85);
  CHECK(m.reward(0, 1) == -100);
  CHECK(m.reward(1, 1) == 10);
  CHECK(m.reward(0, 0) == -1);
  m.discount = 0.95;  // the check is stated at 0.95 whatever the file says
  const QmdpPolicy p = solve_qmdp(m);
  CHECK(std::abs(p.alpha[0][0] - 189) < 1e-3);
  CHECK(std::abs(p.alpha[1][0] - 90) < 1e-3);
  CHECK(std::abs(p.alpha[2][0] - 200) < 1e-3);
  CHECK(p.action(std::vector<double>{0.5, 0.5}) == 0);  // listen
}

TEST_CASE("shared: Tiger.pomdp write -> read round trips identically") {
  const Pomdp m = read_pomdp_file(example("Tiger.pomdp"));
  const Pomdp back = parse_pomdp(pomdp_to_text(m), "tiger-copy.pomdp");
  CHECK(back.state_names == m.state_names);
  CHECK(back.discount == m.discount);
  CHECK(back.R == m.R);
  CHECK(pomdp_to_text(back) == pomdp_to_text(m));
}

TEST_CASE("shared: Hallway.pomdp loads, solves and filters") {
  const Pomdp m = read_pomdp_file(example("Hallway.pomdp"));
  CHECK(m.num_states() == 60);
  CHECK(m.num_actions() == 5);
  CHECK(m.num_observations() == 21);
  CHECK(m.discount == 0.95);
  REQUIRE(m.start.size() == 60);
  CHECK(m.start[0] == 0.017865);
  CHECK(m.start[59] == 0);
  CHECK(m.T[1].at(0, 5) == 0.05);
  CHECK(m.Z[0].at(10, 16) == 1.0);
  // R(s,a,s') = 1 for s' in 56..59: R(s,a) = Σ_{s'≥56} T(s'|s,a).
  for (std::size_t s = 0; s < 60; ++s)
    for (std::size_t a = 0; a < 5; ++a) {
      double want = 0;
      for (int n = 56; n < 60; ++n) want += m.T[a].at(s, n);
      CHECK(m.reward(s, a) == doctest::Approx(want));
    }
  const QmdpPolicy p = solve_qmdp(m);
  CHECK(p.residual < 1e-4);
  // Bellman identity at a few states: Q(s,a) = R + γ Σ T max Q.
  for (std::size_t s : {0u, 17u, 56u})
    for (std::size_t a = 0; a < 5; ++a) {
      double q = m.reward(s, a);
      for (const auto& e : m.T[a].row(s)) {
        double best = -1e300;
        for (std::size_t b = 0; b < 5; ++b) best = std::max(best, p.alpha[b][e.col]);
        q += m.discount * e.p * best;
      }
      CHECK(std::abs(q - p.alpha[a][s]) < 1e-3);
    }
  const BeliefUpdater u(m);
  std::vector<double> out(60);
  const auto r = u.update(m.start, 0, 0, out);
  CHECK_FALSE(r.fallback);
  double sum = 0;
  for (double v : out) sum += v;
  CHECK(sum == doctest::Approx(1.0));
}
