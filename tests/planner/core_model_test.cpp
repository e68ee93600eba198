// Factored indexing and the prior stop-uncontrolled model against SPEC §1,
// entry by entry for chosen states (values computed by hand from the rules).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "planner/stop_uncontrolled.h"

using namespace efsim::planner;

namespace {
int idx(Position e, Position r, bool blk, Aggressiveness ag, bool los) {
  return StateTuple{e, r, blk, ag, los}.index();
}
const Pomdp& prior() {
  static const Pomdp m = make_stop_uncontrolled();
  return m;
}
constexpr auto before = Position::before, at = Position::at, inside = Position::inside,
               after = Position::after;
constexpr auto normal = Aggressiveness::normal;
}  // namespace

TEST_CASE("core: index <-> tuple follows ego + 4 rival + 16 blk + 32 aggr + 96 los") {
  const FactoredSpace& sp = stop_uncontrolled_space();
  CHECK(sp.size() == 192);
  CHECK(sp.index({1, 0, 1, 1, 0}) == 49);
  CHECK(sp.name(49) == "at-before-no-normal-yes");
  CHECK(sp.tuple(191) == std::vector<int>{3, 3, 1, 2, 1});
  CHECK(sp.value(49, 3) == 1);
  CHECK(idx(at, before, false, normal, true) == 49);
  CHECK(StateTuple::from_index(49) == StateTuple{at, before, false, normal, true});
  CHECK(StateTuple::from_index(2 + 4 * 3 + 0 + 32 * 2 + 96) ==
        StateTuple{inside, after, true, Aggressiveness::aggressive, false});
  for (int s = 0; s < 192; ++s) CHECK(StateTuple::from_index(s).index() == s);
  CHECK_THROWS_AS(sp.index({4, 0, 0, 0, 0}), std::out_of_range);
  CHECK_THROWS_AS(sp.index({0, 0, 0}), std::out_of_range);
  CHECK_THROWS_AS(StateTuple::from_index(192), std::out_of_range);
  CHECK_THROWS_AS(FactoredSpace(std::vector<Factor>{Factor{"x", {}}}), std::invalid_argument);
  CHECK(prior().state_names[49] == "at-before-no-normal-yes");
  CHECK(prior().action_names == std::vector<std::string>{"stop", "edge", "go"});
  CHECK(parse_action("edge") == Action::edge);
  CHECK_THROWS_WITH_AS(parse_action("run"), "unknown action 'run' (want stop, edge or go)",
                       std::invalid_argument);
}

TEST_CASE("core: prior T under go from ego at, rival before, blocking, clear") {
  const Pomdp& m = prior();
  const int s = idx(at, before, true, normal, true);
  const auto& T = m.T[2];
  CHECK(T.at(s, s) == doctest::Approx(0.8 * 0.8 * 0.8));
  CHECK(T.at(s, idx(inside, at, false, normal, true)) == doctest::Approx(0.2 * 0.2 * 0.2));
  CHECK(T.at(s, idx(inside, before, true, normal, true)) == doctest::Approx(0.2 * 0.8 * 0.8));
  CHECK(T.at(s, idx(at, before, true, normal, false)) == 0);  // yes -> no never at the line
  CHECK(T.at(s, idx(after, before, true, normal, true)) == 0);  // no jumps
  CHECK(T.at(s, idx(at, before, true, Aggressiveness::aggressive, true)) == 0);
  CHECK(T.row(s).size() == 8);
}

TEST_CASE("core: prior T for line of sight, stop and the absorbing after") {
  const Pomdp& m = prior();
  const int occl = idx(at, before, true, normal, false);
  // edge at the line: no -> yes with 0.2; ego stays with 0.95.
  CHECK(m.T[1].at(occl, idx(at, before, true, normal, true)) == doctest::Approx(0.95 * 0.8 * 0.8 * 0.2));
  CHECK(m.T[1].at(occl, occl) == doctest::Approx(0.95 * 0.8 * 0.8 * 0.8));
  CHECK(m.T[1].at(occl, idx(inside, at, false, normal, false)) == doctest::Approx(0.05 * 0.2 * 0.2 * 0.8));
  // stop: ego stays, sight stays occluded.
  CHECK(m.T[0].at(occl, occl) == doctest::Approx(0.64));
  CHECK(m.T[0].at(occl, idx(at, before, true, normal, true)) == 0);
  CHECK(m.T[0].at(occl, idx(inside, before, true, normal, false)) == 0);
  // away from the line sight never changes, even under go.
  const int far = idx(before, before, false, normal, false);
  CHECK(m.T[2].at(far, idx(before, before, false, normal, true)) == 0);
  CHECK(m.T[2].at(far, far) == doctest::Approx(0.8 * 0.8 * 0.8));
  // after is absorbing for both cars.
  const int done = idx(after, after, false, normal, true);
  CHECK(m.T[2].at(done, done) == doctest::Approx(0.8));
  CHECK(m.T[2].at(done, idx(after, after, true, normal, true)) == doctest::Approx(0.2));
}

TEST_CASE("core: prior Z is the normalized product of per-factor accuracies") {
  const Pomdp& m = prior();
  const int s = idx(at, inside, false, normal, true);
  const double same = 0.75 * 0.75 * 0.9 * 0.55 * 0.55;
  CHECK(m.Z[0].at(s, s) == doctest::Approx(same));
  CHECK(m.Z[2].at(s, s) == doctest::Approx(same));
  CHECK(m.Z[1].at(s, idx(before, inside, false, normal, true)) ==
        doctest::Approx(0.25 / 3 * 0.75 * 0.9 * 0.55 * 0.55));
  CHECK(m.Z[1].at(s, idx(at, inside, false, Aggressiveness::cautious, false)) ==
        doctest::Approx(0.75 * 0.75 * 0.9 * 0.225 * 0.45));
  CHECK(m.Z[0].row(s).size() == 192);
}

TEST_CASE("core: prior R follows the SPEC's rules in order") {
  const Pomdp& m = prior();
  CHECK(m.reward(idx(before, before, false, normal, true), 0) == -100);
  CHECK(m.reward(idx(before, before, false, normal, true), 1) == -1);
  CHECK(m.reward(idx(before, before, false, normal, true), 2) == 0);
  CHECK(m.reward(idx(after, before, false, normal, true), 2) == 3000);
  CHECK(m.reward(idx(after, before, true, normal, true), 2) == 2900);  // goal, then blocking
  CHECK(m.reward(idx(after, before, false, normal, true), 1) == -1);
  CHECK(m.reward(idx(inside, inside, true, normal, true), 0) == -20000);
  CHECK(m.reward(idx(inside, inside, true, normal, true), 2) == -20100);
  CHECK(m.reward(idx(inside, inside, true, normal, false), 1) == -20050);
  CHECK(m.reward(idx(inside, inside, false, normal, true), 2) == 0);  // not blocking: no crash
  CHECK(m.reward(idx(before, before, false, normal, false), 1) == 49);
  CHECK(m.reward(idx(at, after, true, normal, false), 1) == -51);
}

TEST_CASE("core: params validate, and JSON round trips and rejects unknown keys") {
  StopUncontrolledParams p;
  p.pos_stays = 1.5;
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("params: pos_stays: "), std::invalid_argument);
  p = {};
  p.discount = 1.0;
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("params: discount"), std::invalid_argument);
  p = {};
  p.pos_stays_edge = 0.9;
  p.reward_goal = 1234;
  nlohmann::json j = p;
  CHECK(j["pos_stays_edge"] == 0.9);
  CHECK(j.size() == 18);
  const StopUncontrolledParams q = j.get<StopUncontrolledParams>();
  CHECK(q.pos_stays_edge == 0.9);
  CHECK(q.reward_goal == 1234);
  CHECK(nlohmann::json::parse(R"({"blocking_changes":0.3})").get<StopUncontrolledParams>().blocking_changes == 0.3);
  CHECK_THROWS_WITH_AS(nlohmann::json::parse(R"({"pos_stay":0.3})").get<StopUncontrolledParams>(),
                       "params: unknown key 'pos_stay'", std::invalid_argument);
  CHECK_THROWS_WITH_AS(nlohmann::json::parse(R"({"pos_stays":"x"})").get<StopUncontrolledParams>(),
                       "params: pos_stays: want a number", std::invalid_argument);
  CHECK_THROWS_WITH_AS(nlohmann::json::parse(R"({"obs_p_blocking":-0.1})").get<StopUncontrolledParams>(),
                       doctest::Contains("params: obs_p_blocking: "), std::invalid_argument);
}

TEST_CASE("core: Pomdp::validate names the bad row") {
  Pomdp m = make_stop_uncontrolled();
  m.T[2].entries[m.T[2].row_start[17]].p -= 0.1;
  CHECK_THROWS_WITH_AS(m.validate(),
                       "T: action 2 (go), state 17 (at-before-no-cautious-yes): row sums to 0.9 (want 1)",
                       std::invalid_argument);
  m = make_stop_uncontrolled();
  m.Z[0].entries[0].p = -0.5;
  CHECK_THROWS_WITH_AS(m.validate(), doctest::Contains("Z: action 0 (stop), state 0 (before-before-yes-cautious-yes): probability -0.5"),
                       std::invalid_argument);
  m = make_stop_uncontrolled();
  m.R[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(m.validate(), "R: action 2 (go), state 1 (at-before-yes-cautious-yes): reward is not finite",
                       std::invalid_argument);
  m = make_stop_uncontrolled();
  m.R.pop_back();
  CHECK_THROWS_WITH_AS(m.validate(), "R: has 575 values, want 576", std::invalid_argument);
  m = make_stop_uncontrolled();
  m.T.pop_back();
  CHECK_THROWS_WITH_AS(m.validate(), "T: has 2 action matrices, want 3", std::invalid_argument);
  m = make_stop_uncontrolled();
  m.start.assign(192, 0.0);
  CHECK_THROWS_WITH_AS(m.validate(), "start: sums to 0 (want 1)", std::invalid_argument);
}
