// The point-based solver's belief set (issue 11): the QMDP-guided collection
// (collect_epsilon), recorded beliefs (recorded_points) and their replay
// from episode histories (planner/history_beliefs.h), each option's exact
// effect and its bad-value error. Tiger is built in code.
#include <doctest/doctest.h>

#include <cmath>

#include "planner/belief.h"
#include "planner/history_beliefs.h"
#include "planner/point_based.h"
#include "planner/stop_uncontrolled.h"
#include "tests/planner/tiger_model.h"

using namespace efsim::planner;

namespace {
Pomdp tiger() { return efsim::test::tiger_model(); }

// k net left-listens from the uniform belief: P(left) = 1 / (1 + (0.15/0.85)^k);
// 99 when p_left is no such belief.
int listen_chain_k(double p_left) {
  for (int k = -40; k <= 40; ++k)
    if (std::abs(p_left - 1 / (1 + std::pow(0.15 / 0.85, k))) < 1e-9) return k;
  return 99;
}
}  // namespace

TEST_CASE("pbvi beliefs: collect_epsilon 1 is the default random collection, 0 follows QMDP only") {
  const Pomdp m = tiger();
  PointBasedOptions o;
  CHECK(o.collect_epsilon == 1);
  o.belief_points = 30;
  o.collect_epsilon = 1;
  const PointBasedPolicy one = solve_point_based(m, o);
  const PointBasedOptions defaults_30 = [] {
    PointBasedOptions d;
    d.belief_points = 30;
    return d;
  }();
  CHECK(solve_point_based(m, defaults_30).beliefs == one.beliefs);
  // QMDP on Tiger listens until two net listens agree (Q(open) 196.7 > 189
  // = Q(listen) at P = 0.97), then opens, back to the uniform belief: with
  // ε = 0 every point is within 2 net listens of uniform (5 beliefs at most).
  // Random actions listen on past that.
  o.collect_epsilon = 0;
  const PointBasedPolicy zero = solve_point_based(m, o);
  CHECK(zero.beliefs.size() <= 5);
  for (const auto& b : zero.beliefs) CHECK(std::abs(listen_chain_k(b[0])) <= 2);
  int far = 0;
  for (const auto& b : one.beliefs) {
    CHECK(listen_chain_k(b[0]) != 99);
    if (std::abs(listen_chain_k(b[0])) > 2) ++far;
  }
  CHECK(far > 0);
  o.collect_epsilon = 1.5;
  CHECK_THROWS_WITH_AS(solve_point_based(m, o), "point-based solver: collect_epsilon must be in [0, 1]",
                       std::invalid_argument);
  o.collect_epsilon = -0.1;
  CHECK_THROWS_WITH_AS(solve_point_based(m, o), "point-based solver: collect_epsilon must be in [0, 1]",
                       std::invalid_argument);
}

TEST_CASE("pbvi beliefs: recorded beliefs join right after the start belief, stratified by QMDP action") {
  const Pomdp m = tiger();
  PointBasedOptions o;
  o.belief_points = 20;
  // QMDP listens at the first two, opens right at the third (sure of left).
  const std::vector<std::vector<double>> rec{{0.3, 0.7}, {0.6, 0.4}, {0.999, 0.001}};
  o.recorded_points = 3;
  const PointBasedPolicy p = solve_point_based(m, o, rec);
  REQUIRE(p.beliefs.size() >= 4);
  CHECK(p.beliefs[0] == std::vector<double>{0.5, 0.5});
  // One per action's stratum: listen gets one of its two (evenly spaced: the
  // first), open-right its one; open-left has none.
  CHECK(p.beliefs[1] == rec[0]);
  CHECK(p.beliefs[2] == rec[2]);
  CHECK(p.beliefs[3] != rec[1]);
  o.recorded_points = 0;
  PointBasedOptions plain = o;
  CHECK(solve_point_based(m, o, rec).beliefs == solve_point_based(m, plain).beliefs);
  // A recorded belief within min_distance of one already in is skipped.
  o.recorded_points = 3;
  const std::vector<std::vector<double>> dup{{0.5, 0.5}, {0.5, 0.5}};
  CHECK(solve_point_based(m, o, dup).beliefs == solve_point_based(m, plain).beliefs);
  o.recorded_points = -1;
  CHECK_THROWS_WITH_AS(solve_point_based(m, o, rec), "point-based solver: recorded_points must be in [0, 1000000]",
                       std::invalid_argument);
  o.recorded_points = 3;
  const std::vector<std::vector<double>> bad{{0.5, 0.6}};
  CHECK_THROWS_WITH_AS(solve_point_based(m, o, bad),
                       "point-based solver: recorded belief 0 is not a distribution over the model's 2 states",
                       std::invalid_argument);
  const std::vector<std::vector<double>> short_b{{1.0}};
  CHECK_THROWS_WITH_AS(solve_point_based(m, o, short_b),
                       "point-based solver: recorded belief 0 is not a distribution over the model's 2 states",
                       std::invalid_argument);
}

TEST_CASE("history beliefs: MODIA's DC updates replayed, a gap restarts from uniform") {
  const Pomdp m = make_stop_uncontrolled();
  const BeliefUpdater up(m);
  EpisodeHistory h;
  h.env = "no-low-normal";
  h.seed = 4;
  const int o0 = StateTuple{Position::before, Position::at, false, Aggressiveness::normal, false}.index();
  const int o1 = StateTuple{Position::at, Position::at, false, Aggressiveness::normal, true}.index();
  h.steps.resize(4);
  h.steps[0] = {Action::go, {{7, o0, -1}}};
  h.steps[1] = {Action::edge, {{7, o1, -1}, {9, o0, -1}}};
  h.steps[2] = {Action::stop, {}};
  h.steps[3] = {Action::go, {{7, o1, -1}}};
  const auto got = replay_dc_beliefs(m, std::vector<EpisodeHistory>{h});
  REQUIRE(got.size() == 4);
  std::vector<double> b = BeliefUpdater::uniform(m.num_states()), n(m.num_states());
  up.update(b, static_cast<int>(Action::stop), o0, n);  // before the first step: stop
  CHECK(got[0] == n);
  std::vector<double> b7 = n;
  up.update(b7, static_cast<int>(Action::go), o1, n);  // step 1 uses step 0's applied action
  CHECK(got[1] == n);
  up.update(BeliefUpdater::uniform(m.num_states()), static_cast<int>(Action::go), o0, n);  // rival 9 is new
  CHECK(got[2] == n);
  up.update(BeliefUpdater::uniform(m.num_states()), static_cast<int>(Action::stop), o1, n);  // after the gap
  CHECK(got[3] == n);
  h.steps[3].observations[0].observation = 192;
  CHECK_THROWS_WITH_AS(replay_dc_beliefs(m, std::vector<EpisodeHistory>{h}),
                       "no-low-normal seed 4 step 3: observation 192 is not one of the model's 192",
                       std::invalid_argument);
}
