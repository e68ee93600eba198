// What a history counts (planner/transition_counts.h CountSource): raw
// observations or the DC belief's most likely state, on a hand-made history;
// the optional :STATE field of history files.
#include <doctest/doctest.h>

#include <sstream>
#include <stdexcept>

#include "planner/history_io.h"
#include "planner/transition_counts.h"

using namespace efsim::planner;

TEST_CASE("counting observations vs belief states on a hand-made history") {
  EpisodeHistory h;
  h.env = "no-low-normal";
  h.seed = 3;
  // Rival 5: observations 100 -> 132 -> 100 (aggressiveness noise: +32 is
  // one aggressiveness level), belief state stays 100 throughout.
  h.steps.push_back({Action::go, {{5, 100, 100}}});
  h.steps.push_back({Action::go, {{5, 132, 100}}});
  h.steps.push_back({Action::stop, {{5, 100, 100}}});
  TransitionCounts obs, bel;
  CHECK(add_history(obs, h, CountSource::observation) == 2);
  CHECK(add_history(bel, h, CountSource::belief) == 2);
  CHECK(obs.at(100, 2, 132) == 1);
  CHECK(obs.at(132, 2, 100) == 1);
  CHECK(bel.at(100, 2, 100) == 2);  // both go steps: the belief did not follow the noise
  CHECK(bel.size() == 1);
  CHECK(parse_count_source("belief") == CountSource::belief);
  CHECK(std::string(count_source_name(CountSource::observation)) == "observation");
  CHECK_THROWS_WITH_AS(parse_count_source("state"), "count source 'state': want observation or belief",
                       std::invalid_argument);
  // A history without belief states cannot be counted by belief.
  h.steps[1].observations[0].state = -1;
  TransitionCounts none;
  CHECK_THROWS_WITH_AS(add_history(none, h, CountSource::belief),
                       "history no-low-normal seed 3 step 1 rival 5: no belief state recorded (count observations "
                       "instead)",
                       std::invalid_argument);
}

TEST_CASE("history files: RIVAL:OBS:STATE round trip, old RIVAL:OBS still reads, bad state rejected") {
  EpisodeHistory h;
  h.env = "yes-low-cautious";
  h.seed = 1;
  h.steps.push_back({Action::edge, {{2, 7, 9}, {4, 11, -1}}});
  std::vector<EpisodeHistory> v{h};
  std::ostringstream out;
  write_histories(out, v);
  CHECK(out.str() == "efsim-histories 1\nepisode yes-low-cautious 1 1\nedge 2:7:9 4:11\n");
  std::istringstream in(out.str());
  const auto back = read_histories(in, "h.hist");
  REQUIRE(back.size() == 1);
  CHECK(back[0].steps[0].observations[0].state == 9);
  CHECK(back[0].steps[0].observations[1].state == -1);
  std::istringstream bad("efsim-histories 1\nepisode e 0 1\ngo 2:7:192\n");
  CHECK_THROWS_WITH(read_histories(bad, "h.hist"), "h.hist:3: state 192 out of range 0..191 in '2:7:192'");
}
