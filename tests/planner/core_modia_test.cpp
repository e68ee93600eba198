// MODIA: arbitration (safest wins, no DC -> go, stop-sign rule), the DC
// lifecycle (create uniform, prediction-only when unseen, drop) and the
// deciding rival, on a 3-state model small enough to follow by hand.
#include <doctest/doctest.h>

#include "planner/modia.h"

using namespace efsim::planner;

namespace {
// State k "wants" action k: alpha_a(s) = 1 if a == s. Observations: noisy
// identity; T: each state moves one up with 0.5, state 2 absorbing.
struct Toy {
  Pomdp m;
  QmdpPolicy p;
  Toy() {
    m.state_names = {"s0", "s1", "s2"};
    m.observation_names = {"o0", "o1", "o2"};
    m.action_names = {"stop", "edge", "go"};
    const auto t = SparseRows::from_dense({{0.5, 0.5, 0}, {0, 0.5, 0.5}, {0, 0, 1}});
    const auto z = SparseRows::from_dense({{0.8, 0.1, 0.1}, {0.1, 0.8, 0.1}, {0.1, 0.1, 0.8}});
    m.T = {t, t, t};
    m.Z = {z, z, z};
    m.R.assign(9, 0.0);
    m.validate();
    p.alpha = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  }
};
}  // namespace

TEST_CASE("core: stop_sign_released needs the full hold") {
  CHECK_FALSE(stop_sign_released(1.49));
  CHECK(stop_sign_released(1.5));
  CHECK(stop_sign_released(0.5, 0.5));
  CHECK(std::string(reason_name(DecisionReason::no_dc)) == "no DC -> go");
}

TEST_CASE("core: MODIA with no DC goes, the stop-sign rule overrides") {
  Toy toy;
  Modia agent(toy.m, toy.p);
  auto d = agent.step(0.0, Action::stop, {}, true);
  CHECK(d.action == Action::go);
  CHECK(d.reason == DecisionReason::no_dc);
  CHECK(d.deciding_rival == -1);
  d = agent.step(0.1, Action::stop, {}, false);
  CHECK(d.action == Action::stop);
  CHECK(d.planned == Action::go);
  CHECK(d.reason == DecisionReason::stop_sign_rule);
}

TEST_CASE("core: MODIA executes the safest wish, the lowest rival id among equals decides") {
  Toy toy;
  Modia agent(toy.m, toy.p);
  // A new DC: uniform -> predict (1/6, 2/6, 3/6) -> times Z(o|s').
  // o2: (0.1/6, 0.2/6, 2.4/6) -> go; o1: (0.1, 1.6, 0.3)/6 -> edge.
  const std::vector<DcInput> obs{{7, 1}, {5, 2}, {3, 1}};
  auto d = agent.step(0.0, Action::stop, obs, true);
  REQUIRE(d.dcs.size() == 3);
  CHECK(d.dcs[0].rival_id == 3);
  CHECK(d.dcs[1].rival_id == 5);
  CHECK(d.dcs[2].rival_id == 7);
  CHECK(d.dcs[0].created);
  CHECK(d.dcs[0].observed);
  CHECK(d.dcs[0].observation == 1);
  CHECK(d.dcs[1].wanted == Action::go);
  CHECK(d.dcs[0].wanted == Action::edge);
  CHECK(d.dcs[2].wanted == Action::edge);
  CHECK(d.dcs[1].values[2] == doctest::Approx(2.4 / 2.7));
  CHECK(d.dcs[0].values[1] == doctest::Approx(1.6 / 2.0));
  CHECK(d.action == Action::edge);
  CHECK(d.planned == Action::edge);
  CHECK(d.reason == DecisionReason::decision_component);
  CHECK(d.deciding_rival == 3);
  // Same step under the stop-sign rule: stop, but the plan is kept.
  agent.reset();
  d = agent.step(0.0, Action::stop, obs, false);
  CHECK(d.action == Action::stop);
  CHECK(d.planned == Action::edge);
  CHECK(d.reason == DecisionReason::stop_sign_rule);
  CHECK(d.deciding_rival == 3);
  CHECK_THROWS_AS(agent.step(0.1, Action::stop, std::vector<DcInput>{{1, 0}, {1, 2}}, true),
                  std::invalid_argument);
  CHECK_THROWS_AS(agent.step(0.1, Action::stop, std::vector<DcInput>{{1, 3}}, true),
                  std::invalid_argument);
}

TEST_CASE("core: MODIA DC lifecycle: uniform start, prediction when unseen, drop after timeout") {
  Toy toy;
  Modia agent(toy.m, toy.p, ModiaConfig{1.0, 1.5});
  auto d = agent.step(0.0, Action::go, std::vector<DcInput>{{4, 0}}, true);
  // uniform -> (1/6, 2/6, 3/6) -> x (0.8, 0.1, 0.1) -> (0.8, 0.2, 0.3) / 1.3
  const auto& b = agent.components().at(4).belief;
  CHECK(b[0] == doctest::Approx(0.8 / 1.3));
  CHECK(b[1] == doctest::Approx(0.2 / 1.3));
  CHECK(b[2] == doctest::Approx(0.3 / 1.3));
  CHECK(d.action == Action::stop);
  CHECK(d.deciding_rival == 4);
  // Unseen at 0.5 s: prediction only.
  d = agent.step(0.5, Action::go, {}, true);
  REQUIRE(d.dcs.size() == 1);
  CHECK_FALSE(d.dcs[0].observed);
  CHECK_FALSE(d.dcs[0].created);
  CHECK(d.dcs[0].observation == -1);
  const auto& b2 = agent.components().at(4).belief;
  CHECK(b2[0] == doctest::Approx(0.4 / 1.3));
  CHECK(b2[1] == doctest::Approx(0.5 / 1.3));
  CHECK(b2[2] == doctest::Approx(0.4 / 1.3));
  CHECK(d.dcs[0].wanted == Action::edge);
  CHECK(d.dropped.empty());
  // Unseen for 0.9 s: still kept; at 1.0 s unseen: dropped, no DC -> go.
  d = agent.step(0.9, Action::go, {}, true);
  CHECK(d.dcs.size() == 1);
  d = agent.step(1.0, Action::go, {}, true);
  CHECK(d.dcs.empty());
  CHECK(d.dropped == std::vector<int>{4});
  CHECK(agent.components().empty());
  CHECK(d.action == Action::go);
  CHECK(d.reason == DecisionReason::no_dc);
  // Seen again: a fresh DC from uniform.
  d = agent.step(1.1, Action::go, std::vector<DcInput>{{4, 0}}, true);
  CHECK(d.dcs[0].created);
  CHECK(agent.components().at(4).belief[0] == doctest::Approx(0.8 / 1.3));
}
