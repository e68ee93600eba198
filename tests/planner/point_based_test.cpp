// The policy interface, the α-vector policy, the Perseus solver, the solver
// registry and policy simulation, on Tiger built in code (its optimal value
// at the uniform belief, γ = 0.95, is 19.371: exact value iteration on a
// 20001-point belief grid gives 19.37137, matching the literature's 19.37)
// and on the stop-uncontrolled prior.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "planner/alpha_file.h"
#include "planner/constant_policy.h"
#include "planner/modia.h"
#include "planner/point_based.h"
#include "planner/qmdp.h"
#include "planner/simulate.h"
#include "planner/solver_registry.h"
#include "planner/stop_uncontrolled.h"
#include "tests/planner/tiger_model.h"

using namespace efsim::planner;

namespace {
Pomdp tiger() { return efsim::test::tiger_model(); }
const std::vector<double> kHalf{0.5, 0.5};
constexpr double kTigerOptimal = 19.3714;
}  // namespace

TEST_CASE("policy: AlphaPolicy takes the max over each action's vectors, -inf without one") {
  AlphaPolicy p;
  p.alpha = {{1, 0}, {0, 1}, {0.6, 0.6}};
  p.vector_action = {0, 0, 2};
  p.action_count = 4;
  CHECK(p.num_actions() == 4);
  const auto v = p.values(std::vector<double>{0.5, 0.5});
  CHECK(v[0] == 0.5);
  CHECK(v[1] == -std::numeric_limits<double>::infinity());
  CHECK(v[2] == doctest::Approx(0.6));
  CHECK(p.action(std::vector<double>{0.5, 0.5}) == 2);
  CHECK(p.action(std::vector<double>{0.9, 0.1}) == 0);
  CHECK(p.value(std::vector<double>{0.1, 0.9}) == doctest::Approx(0.9));
  CHECK_THROWS_WITH_AS(p.values(std::vector<double>{1}), "belief has 1 entries, policy has 2 states",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(p.check(2, 3), "policy has 4 actions, model has 3", std::invalid_argument);
  p.vector_action[1] = 7;
  CHECK_THROWS_WITH_AS(p.check(2, 4), "policy: vector 1 has action 7, model has 4 actions", std::invalid_argument);
}

TEST_CASE("policy: ConstantPolicy wants one action and no belief - MODIA keeps no DC for it") {
  const ConstantPolicy go = always_go_policy();
  CHECK(go.num_actions() == 3);
  CHECK_FALSE(go.needs_belief());
  CHECK(go.action({}) == 2);
  CHECK(go.values({}) == std::vector<double>{0, 0, 1});
  CHECK_THROWS_WITH_AS(ConstantPolicy(3, 3), "constant policy: action 3 out of range (3 actions)",
                       std::invalid_argument);
  const Pomdp m = make_stop_uncontrolled();
  Modia modia(m, go);
  const std::vector<DcInput> in{{4, 0}, {9, 5}};
  const ModiaDecision held = modia.step(0.0, Action::stop, in, false);
  CHECK(held.action == Action::stop);
  CHECK(held.planned == Action::go);
  CHECK(held.reason == DecisionReason::stop_sign_rule);
  const ModiaDecision d = modia.step(0.05, Action::stop, in, true);
  CHECK(d.action == Action::go);
  CHECK(d.reason == DecisionReason::no_dc);
  CHECK(d.dcs.empty());
  CHECK(modia.components().empty());
}

TEST_CASE("policy: MODIA refuses a policy of another size") {
  const Pomdp m = make_stop_uncontrolled();
  const ConstantPolicy four(4, 1);
  CHECK_THROWS_WITH_AS(Modia(m, four), "MODIA: the policy does not match the model's sizes", std::invalid_argument);
  const QmdpPolicy tq = solve_qmdp(tiger());  // 3 actions, 2 states
  CHECK_THROWS_WITH_AS(Modia(m, tq), "MODIA: the policy does not match the model's sizes", std::invalid_argument);
}

TEST_CASE("pbvi: Tiger reaches the optimal value from below, with several listen vectors") {
  const Pomdp m = tiger();
  const PointBasedPolicy p = solve_point_based(m);
  CHECK(p.tolerance == doctest::Approx(1e-3));  // 1e-5 × max|R| = 1e-5 × 100
  CHECK(p.improvement <= p.tolerance);
  CHECK(p.iterations > 1);
  CHECK(p.beliefs[0] == kHalf);  // the start belief is point 0
  const double v = p.value(kHalf);
  CHECK(v <= kTigerOptimal + 1e-3);  // a lower bound
  CHECK(v >= kTigerOptimal - 0.05);
  CHECK(p.action(kHalf) == 0);                              // listen
  CHECK(p.action(std::vector<double>{0.99, 0.01}) == 2);    // sure it is left: open right
  int listen = 0;
  for (std::size_t k = 0; k < p.num_vectors(); ++k) listen += p.action_of(k) == 0;
  CHECK(listen >= 2);
  // QMDP's value is an upper bound: 189 at the uniform belief.
  const QmdpPolicy q = solve_qmdp(m);
  CHECK(v <= q.value(kHalf));
}

TEST_CASE("pbvi: the same seed gives the same vectors - options are checked") {
  const Pomdp m = tiger();
  PointBasedOptions o;
  o.belief_points = 50;
  const PointBasedPolicy a = solve_point_based(m, o), b = solve_point_based(m, o);
  CHECK(a.alpha == b.alpha);
  CHECK(a.vector_action == b.vector_action);
  o.belief_points = 0;
  CHECK_THROWS_WITH_AS(solve_point_based(m, o), "point-based solver: belief_points must be in [1, 1000000]",
                       std::invalid_argument);
  o = {};
  o.tolerance = 0;
  CHECK_THROWS_WITH_AS(solve_point_based(m, o), "point-based solver: tolerance must be > 0", std::invalid_argument);
  Pomdp undiscounted = m;
  undiscounted.discount = 1;
  CHECK_THROWS_WITH_AS(solve_point_based(undiscounted),
                       "point-based solver: needs a discount < 1 (the model's is 1.000000)", std::invalid_argument);
}

TEST_CASE("simulate: Tiger's returns match the values the policies promise - bad arguments are refused") {
  const Pomdp m = tiger();
  const QmdpPolicy q = solve_qmdp(m);
  const SolvedPolicy p = solve_policy("pbvi", m);
  const SimulationResult rp = simulate_policy(m, p.policy, 4000, 150, 7);
  CHECK(std::abs(rp.mean - kTigerOptimal) < 2 * rp.ci95 + 0.1);  // the value it promises
  const SimulationResult rq = simulate_policy(m, q, 4000, 150, 7);
  CHECK(rq.mean < 189);  // QMDP's promise is an upper bound it cannot keep
  CHECK(rq.mean <= rp.mean + 2 * (rp.ci95 + rq.ci95));
  // Same seed, same numbers.
  CHECK(simulate_policy(m, q, 50, 20, 3).mean == simulate_policy(m, q, 50, 20, 3).mean);
  CHECK_THROWS_WITH_AS(simulate_policy(m, q, 0, 10, 1), "simulate: episodes must be >= 1", std::invalid_argument);
  CHECK_THROWS_WITH_AS(simulate_policy(m, ConstantPolicy(4, 0), 1, 1, 1), "simulate: the policy has 4 actions, the model 3",
                       std::invalid_argument);
}

TEST_CASE("registry: solvers by name") {
  CHECK(solver_names() == "qmdp|pbvi");
  CHECK(std::string(find_solver("pbvi").name) == "pbvi");
  CHECK_THROWS_WITH_AS(find_solver("sarsop"), "unknown solver 'sarsop' (want qmdp|pbvi)", std::invalid_argument);
  const SolvedPolicy q = solve_policy("qmdp", tiger());
  CHECK(q.converged);
  CHECK(q.policy.num_vectors() == 3);
  CHECK(q.summary.rfind("QMDP: ", 0) == 0);
}

TEST_CASE("alpha file: many vectors per action round trip - bad lines name FILE:LINE") {
  const SolvedPolicy p = solve_policy("pbvi", tiger());
  const AlphaPolicy back = parse_alpha(alpha_to_text(p.policy), "t.alpha", 2, 3);
  CHECK(back.alpha == p.policy.alpha);
  CHECK(back.vector_action == p.policy.vector_action);
  CHECK_THROWS_WITH_AS(parse_alpha("0\n1 2 3\n", "x.alpha", 2, 3),
                       "x.alpha:2: vector has 3 values, want 2 (one per state)", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_alpha("\n5\n1 2\n", "x.alpha", 2, 3),
                       "x.alpha:2: action 5 out of range (the model has 3 actions)", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_alpha("0 1\n", "x.alpha", 2, 3),
                       "x.alpha:1: want an action index on its own line, got '0 1'", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_alpha("0\n1 nan\n", "x.alpha", 2, 3),
                       "x.alpha:2: value 2 'nan' is not a finite number", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_alpha("1\n", "x.alpha", 2, 3), "x.alpha:1: the last vector's values are missing",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_alpha("\n\n", "x.alpha", 2, 3), "x.alpha: no alpha vectors", std::runtime_error);
}

TEST_CASE("pbvi: on the stop-uncontrolled prior the point-based value never exceeds QMDP's") {
  const Pomdp m = make_stop_uncontrolled();
  const QmdpPolicy q = solve_qmdp(m);
  const SolvedPolicy p = solve_policy("pbvi", m);
  CHECK(p.converged);
  CHECK(p.policy.num_vectors() > 3);
  std::vector<double> u(m.num_states(), 1.0 / static_cast<double>(m.num_states()));
  CHECK(p.policy.value(u) <= q.value(u) + 1e-6);
  const PointBasedPolicy raw = solve_point_based(m);
  // QMDP's vectors are within residual·γ/(1-γ) of its fixed point.
  const double slack = q.residual * m.discount / (1 - m.discount);
  for (const auto& b : raw.beliefs) CHECK(raw.value(b) <= q.value(b) + slack);
}
