// Rival driver model, labels and seed ranges with hand-computed values.
#include <doctest/doctest.h>

#include "agents/driver_model.h"
#include "agents/episode_io.h"
#include "agents/perception.h"

using namespace efsim;

TEST_CASE("IDM: free road accelerates, a stopped car ahead makes the rival brake") {
  agents::BehaviorPreset b;  // a = 1.5, b = 2, T = 1.5, s0 = 2, delta 4
  CHECK(agents::idm_acceleration(b, 0, 10, {}) == doctest::Approx(1.5));
  // v = v0: free-road term 0.
  CHECK(agents::idm_acceleration(b, 10, 10, {}) == doctest::Approx(0));
  // Stopped car 20 m ahead at 10 m/s: s* = 2 + 15 + 10*10/(2*sqrt(3)) = 45.87; a = 1.5(1-1-(45.87/20)^2) -> clamped -6.
  CHECK(agents::idm_acceleration(b, 10, 10, {true, 20, 0}) == doctest::Approx(-6));
  // Ego/anything overlapping (gap 0): full braking.
  CHECK(agents::idm_acceleration(b, 5, 10, {true, 0, 0}) == doctest::Approx(-6));
  // Far leader: mild braking only. s* = 2 + 15 + 0 = 17, gap 100 -> 1.5*(1-1-0.0289) = -0.04335
  CHECK(agents::idm_acceleration(b, 10, 10, {true, 100, 10}) == doctest::Approx(-0.04335));
}

TEST_CASE("position labels and aggressiveness thresholds") {
  agents::JunctionSpan span{true, 50, 60};
  CHECK(agents::position_label(30, 40, span) == planner::Position::before);
  CHECK(agents::position_label(45, 40, span) == planner::Position::at);
  CHECK(agents::position_label(55, 40, span) == planner::Position::inside);
  CHECK(agents::position_label(61, 40, span) == planner::Position::after);
  agents::PerceptionSettings p;
  CHECK(agents::aggressiveness_label(15 / 3.6, p) == planner::Aggressiveness::cautious);
  CHECK(agents::aggressiveness_label(20 / 3.6, p) == planner::Aggressiveness::normal);
  CHECK(agents::aggressiveness_label(30 / 3.6, p) == planner::Aggressiveness::aggressive);
  // Blocking: a conflict area from rival s 40 to 50, ego s 10 to 20; ego at
  // s 6, going 5 m/s: crossing time (20 - 6) / 5 = 2.8 s.
  const agents::RouteConflict c{true, 10, 20, 40, 50};
  CHECK(agents::blocking(c, 45, 0, 6, 5));           // occupies it
  CHECK(agents::blocking(c, 30, 3.6, 6, 5));         // 10 m away at 3.6 m/s: there in 2.78 s < 2.8 s
  CHECK_FALSE(agents::blocking(c, 30, 3.5, 6, 5));   // 2.86 s: the ego is through first
  CHECK_FALSE(agents::blocking(c, 30, 0, 6, 5));     // waits before it
  CHECK_FALSE(agents::blocking(c, 51, 0, 6, 5));     // past it
  CHECK_FALSE(agents::blocking(c, 45, 0, 21, 5));    // the ego has crossed it
  CHECK_FALSE(agents::blocking({}, 45, 0, 6, 5));    // the routes never cross
}

TEST_CASE("seed ranges") {
  CHECK(agents::parse_seed_range("0..3") == std::vector<std::uint64_t>{0, 1, 2, 3});
  CHECK(agents::parse_seed_range("7,2,9") == std::vector<std::uint64_t>{7, 2, 9});
  CHECK(agents::parse_seed_range("5") == std::vector<std::uint64_t>{5});
  for (const char* bad : {"", "3..1", "a..b", "1,,2", "-1", "1..", "0..5x"})
    CHECK_THROWS_WITH_AS(agents::parse_seed_range(bad), doctest::Contains("bad seed range"), std::invalid_argument);
}

