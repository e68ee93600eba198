// planner::rescale_transitions (issue 9, item 1): prior transition numbers
// given for one time step, re-expressed exactly for a planner step f times as
// long; the T built from them is the f-step chain of each factor.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "planner/prior_rescale.h"

using namespace efsim::planner;

namespace {
double T(const Pomdp& m, Action a, const StateTuple& s, const StateTuple& n) {
  for (const auto& e : m.T[static_cast<std::size_t>(a)].row(static_cast<std::size_t>(s.index())))
    if (static_cast<int>(e.col) == n.index()) return e.p;
  return 0;
}
}  // namespace

TEST_CASE("prior rescale: a 0.5 s prior on a 0.05 s planner, exact per factor") {
  const StopUncontrolledParams p;  // SPEC: 0.8, 0.95, 0.2, 0, 0.2
  const auto q = rescale_transitions(p, 0.1);
  CHECK(q.pos_stays == doctest::Approx(std::pow(0.8, 0.1)).epsilon(1e-15));       // 0.97794
  CHECK(q.pos_stays_edge == doctest::Approx(std::pow(0.95, 0.1)).epsilon(1e-15));  // 0.99488
  CHECK(q.blocking_changes == doctest::Approx((1 - std::pow(0.6, 0.1)) / 2).epsilon(1e-15));  // 0.02521
  CHECK(q.clr_line_of_sight_changes == doctest::Approx(1 - std::pow(0.8, 0.1)).epsilon(1e-15));  // 0.02207
  CHECK(q.aggressiveness_changes == 0);
  // Observation and reward parameters are untouched.
  CHECK(q.obs_p_rival_pos == p.obs_p_rival_pos);
  CHECK(q.reward_crash == p.reward_crash);
  CHECK(q.discount == p.discount);
  // Factor 1 is the identity; 10 steps of the converted chain give the original back.
  const auto one = rescale_transitions(p, 1.0);
  CHECK(one.pos_stays == doctest::Approx(p.pos_stays).epsilon(1e-15));
  CHECK(one.blocking_changes == doctest::Approx(p.blocking_changes).epsilon(1e-15));
  const auto back = rescale_transitions(q, 10.0);
  CHECK(back.pos_stays == doctest::Approx(0.8).epsilon(1e-12));
  CHECK(back.blocking_changes == doctest::Approx(0.2).epsilon(1e-12));
  CHECK(back.clr_line_of_sight_changes == doctest::Approx(0.2).epsilon(1e-12));
}

TEST_CASE("prior rescale: factor 2 is the two-step chain of blocking, sight and aggressiveness") {
  StopUncontrolledParams p;
  p.aggressiveness_changes = 0.1;
  const auto q = rescale_transitions(p, 2.0);
  // Blocking flips in two steps when exactly one of them flips.
  CHECK(q.blocking_changes == doctest::Approx(2 * 0.2 * 0.8).epsilon(1e-14));
  // Sight clears (one way) unless it stays blocked twice.
  CHECK(q.clr_line_of_sight_changes == doctest::Approx(1 - 0.8 * 0.8).epsilon(1e-14));
  CHECK(q.pos_stays == doctest::Approx(0.64).epsilon(1e-14));
  // Aggressiveness: the model's normalized 3-state row (stay (1-c)/(1+3c)),
  // squared, equals the converted model's row.
  const Pomdp m1 = make_stop_uncontrolled(p), m2 = make_stop_uncontrolled(q);
  StateTuple s;  // ego and rival after (they stay), stop: only blocking and aggressiveness move
  s.ego = Position::after;
  s.rival = Position::after;
  const auto stay = [&](const Pomdp& m) {  // P(aggressiveness stays), blocking summed out
    double x = 0;
    for (bool b : {false, true}) {
      StateTuple n = s;
      n.blocking = b;
      x += T(m, Action::stop, s, n);
    }
    return x;
  };
  const double q1 = (1 - 0.1) / (1 + 3 * 0.1);
  CHECK(stay(m1) == doctest::Approx(q1).epsilon(1e-12));
  // Two steps: stay twice, or leave to either other value and come back.
  CHECK(stay(m2) == doctest::Approx(q1 * q1 + 2 * ((1 - q1) / 2) * ((1 - q1) / 2)).epsilon(1e-12));
}

TEST_CASE("prior rescale: bad factors and alternating chains are refused naming the field") {
  const StopUncontrolledParams p;
  CHECK_THROWS_WITH_AS(rescale_transitions(p, 0), "rescale_transitions: factor 0.000000 is not > 0",
                       std::invalid_argument);
  StopUncontrolledParams flip;
  flip.blocking_changes = 0.7;
  CHECK_THROWS_WITH_AS(rescale_transitions(flip, 0.5),
                       "rescale_transitions: blocking_changes: the chain alternates (eigenvalue -0.400000 < 0), no "
                       "rate for a non-integer number of steps",
                       std::invalid_argument);
  // A whole number of steps of an alternating chain is fine: two flips of 0.7.
  CHECK(rescale_transitions(flip, 2).blocking_changes == doctest::Approx(2 * 0.7 * 0.3).epsilon(1e-14));
}
