// QMDP values and the Bayes filter, checked against hand-computed numbers.
#include <doctest/doctest.h>

#include <cmath>

#include "planner/belief.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tests/planner/tiger_model.h"

using namespace efsim::planner;

namespace {
Pomdp tiger(double discount) { return efsim::test::tiger_model(discount); }

// Two states, one action: hand-checkable filter.
Pomdp two_state(std::vector<std::vector<double>> z) {
  Pomdp m;
  m.state_names = {"a", "b"};
  m.action_names = {"x"};
  m.observation_names = {"o0", "o1"};
  m.T = {SparseRows::from_dense({{0.9, 0.1}, {0.2, 0.8}})};
  m.Z = {SparseRows::from_dense(z)};
  m.R = {0, 0};
  m.validate();
  return m;
}
}  // namespace

TEST_CASE("core: QMDP on Tiger at 0.95 gives Q(tiger-left) = 189 / 90 / 200") {
  const QmdpPolicy p = solve_qmdp(tiger(0.95));
  REQUIRE(p.num_actions() == 3);
  CHECK(std::abs(p.alpha[0][0] - 189) < 1e-3);
  CHECK(std::abs(p.alpha[1][0] - 90) < 1e-3);
  CHECK(std::abs(p.alpha[2][0] - 200) < 1e-3);
  CHECK(std::abs(p.alpha[1][1] - 200) < 1e-3);
  CHECK(p.residual < 1e-4);
  CHECK(p.iterations > 0);
  const std::vector<double> half{0.5, 0.5};
  const auto v = p.values(half);
  CHECK(std::abs(v[0] - 189) < 1e-3);
  CHECK(std::abs(v[1] - 145) < 1e-3);
  CHECK(std::abs(v[2] - 145) < 1e-3);
  CHECK(p.action(half) == 0);  // listen
  CHECK(p.action(std::vector<double>{1, 0}) == 2);  // tiger left: open right
}

TEST_CASE("core: QMDP ties go to the lowest action, and sizes are checked") {
  QmdpPolicy p;
  p.alpha = {{1, 0}, {1, 0}, {0.5, 0.5}};
  CHECK(p.action(std::vector<double>{1, 0}) == 0);
  CHECK(p.action(std::vector<double>{0, 1}) == 2);
  CHECK_THROWS_AS(p.values(std::vector<double>{1}), std::invalid_argument);
}

TEST_CASE("core: QMDP of a single self-looping state is R / (1 - gamma)") {
  Pomdp m;
  m.state_names = {"s"};
  m.action_names = {"a", "b"};
  m.observation_names = {"o"};
  m.discount = 0.9;
  m.T = {SparseRows::from_dense({{1}}), SparseRows::from_dense({{1}})};
  m.Z = m.T;
  m.R = {1, 2};
  const QmdpPolicy p = solve_qmdp(m);
  CHECK(std::abs(p.alpha[1][0] - 20) < 1e-4);
  CHECK(std::abs(p.alpha[0][0] - 19) < 1e-4);  // 1 + 0.9 * 20
}

TEST_CASE("core: QMDP of the prior model converges and prefers go once after") {
  const Pomdp m = make_stop_uncontrolled();
  const QmdpPolicy p = solve_qmdp(m);
  CHECK(p.residual < 1e-4);
  // Ego after, nobody blocking: V = 3000 + 0.95 V for the absorbing go loop
  // of (after, after, no) ... blocking flips, so check the Bellman identity.
  const int s = StateTuple{Position::after, Position::after, false, Aggressiveness::normal, true}.index();
  double q = m.reward(s, 2);
  for (const auto& e : m.T[2].row(s)) {
    double best = -1e300;
    for (int a = 0; a < 3; ++a) best = std::max(best, p.alpha[a][e.col]);
    q += m.discount * e.p * best;
  }
  CHECK(std::abs(q - p.alpha[2][s]) < 1e-3);
  std::vector<double> b(192, 0.0);
  b[s] = 1;
  CHECK(p.action(b) == 2);
}

TEST_CASE("core: belief update by hand on a two-state model") {
  const Pomdp m = two_state({{0.7, 0.3}, {0.4, 0.6}});
  const BeliefUpdater u(m);
  const std::vector<double> b{0.5, 0.5};
  std::vector<double> out(2);
  u.predict(b, 0, out);
  CHECK(out[0] == doctest::Approx(0.55));
  CHECK(out[1] == doctest::Approx(0.45));
  const auto r = u.update(b, 0, 0, out);
  CHECK_FALSE(r.fallback);
  CHECK(out[0] == doctest::Approx(0.385 / 0.565));
  CHECK(out[1] == doctest::Approx(0.18 / 0.565));
  u.update(std::vector<double>{1, 0}, 0, 1, out);  // pred (0.9, 0.1), Z(o1) = (0.3, 0.6)
  CHECK(out[0] == doctest::Approx(0.27 / 0.33));
  CHECK(out[1] == doctest::Approx(0.06 / 0.33));
  CHECK(BeliefUpdater::uniform(4) == std::vector<double>(4, 0.25));
}

TEST_CASE("core: belief update with an impossible observation falls back to the prediction") {
  const Pomdp m = two_state({{1, 0}, {1, 0}});
  const BeliefUpdater u(m);
  std::vector<double> out(2);
  const auto r = u.update(std::vector<double>{0.5, 0.5}, 0, 1, out);
  CHECK(r.fallback);
  CHECK(out[0] == doctest::Approx(0.55));
  CHECK(out[1] == doctest::Approx(0.45));
  CHECK_FALSE(std::isnan(out[0]));
  CHECK_THROWS_AS(u.update(std::vector<double>{0.5, 0.5}, 0, 2, out), std::invalid_argument);
  CHECK_THROWS_AS(u.update(std::vector<double>{0.5, 0.5}, 1, 0, out), std::invalid_argument);
  CHECK_THROWS_AS(u.update(out, 0, 0, out), std::invalid_argument);
}

TEST_CASE("core: prior-model belief update matches the dense formula") {
  const Pomdp m = make_stop_uncontrolled();
  const BeliefUpdater u(m);
  std::vector<double> b = BeliefUpdater::uniform(192), out(192);
  const int o = StateTuple{Position::at, Position::before, false, Aggressiveness::normal, false}.index();
  u.update(b, 1, o, out);
  // Dense reference.
  std::vector<double> ref(192, 0.0);
  double norm = 0;
  for (int n = 0; n < 192; ++n) {
    double pred = 0;
    for (int s = 0; s < 192; ++s) pred += m.T[1].at(s, n) * b[s];
    ref[n] = m.Z[1].at(n, o) * pred;
    norm += ref[n];
  }
  double sum = 0;
  for (int n = 0; n < 192; ++n) {
    CHECK(out[n] == doctest::Approx(ref[n] / norm));
    sum += out[n];
  }
  CHECK(sum == doctest::Approx(1.0));
}
