// Transition counts: consecutive pairs only, the action between the observations.
#include <doctest/doctest.h>

#include <stdexcept>

#include "planner/transition_counts.h"

using namespace efsim::planner;

namespace {

// Rival 1 is seen at steps 0,1,2; rival 2 at 0, 2, 3 (unseen at step 1: a gap).
EpisodeHistory gap_history() {
  EpisodeHistory h;
  h.env = "no-low-normal";
  h.steps = {{Action::stop, {{1, 10}, {2, 20}}},
             {Action::edge, {{1, 11}}},
             {Action::go, {{1, 12}, {2, 22}}},
             {Action::stop, {{2, 23}}}};
  return h;
}

}  // namespace

TEST_CASE("learning: counts pair consecutive observations with the action between them, never across a gap") {
  TransitionCounts m;
  CHECK(add_history(m, gap_history()) == 3);
  CHECK(m.size() == 3);
  CHECK(m.total() == 3);
  CHECK(m.at(10, 0, 11) == 1);  // o_0 -> o_1 under a_0 = stop
  CHECK(m.at(11, 1, 12) == 1);  // o_1 -> o_2 under a_1 = edge
  CHECK(m.at(22, 2, 23) == 1);  // rival 2: o_2 -> o_3 under a_2 = go
  // The public code's off-by-one (action before o_t) would have given these:
  CHECK(m.at(11, 0, 12) == 0);
  CHECK(m.at(22, 1, 23) == 0);
  // No pair spans rival 2's gap at step 1 (20 at t=0, 22 at t=2), under any action.
  for (int a = 0; a < 3; ++a) CHECK(m.at(20, a, 22) == 0);
  CHECK(m.row_total(10, 0) == 1);
  CHECK(m.row_total(10, 1) == 0);
}

TEST_CASE("learning: count summaries and merging add up") {
  TransitionCounts m;
  const std::vector<EpisodeHistory> hs{gap_history(), gap_history()};
  const auto s = count_histories(m, hs);
  CHECK(s.episodes == 2);
  CHECK(s.steps == 8);
  CHECK(s.transitions == 6);
  CHECK(m.at(10, 0, 11) == 2);
  TransitionCounts other;
  other.add(10, 0, 11, 0.5);
  other.add(5, 2, 6, 3);
  m.merge(other);
  CHECK(m.at(10, 0, 11) == 2.5);
  CHECK(m.at(5, 2, 6) == 3);
  CHECK(m.size() == 4);
  // Deterministic (s, a, s') order.
  auto it = m.entries().begin();
  CHECK(it->first == TransitionKey{5, 2, 6});
}

TEST_CASE("learning: counts reject out-of-range indices and negative counts naming the field") {
  TransitionCounts m;
  CHECK_THROWS_WITH_AS(m.add(192, 0, 0), "counts: s = 192 out of range 0..191", std::invalid_argument);
  CHECK_THROWS_WITH_AS(m.add(0, 3, 0), "counts: a = 3 out of range 0..2", std::invalid_argument);
  CHECK_THROWS_WITH_AS(m.add(0, 0, -1), "counts: s' = -1 out of range 0..191", std::invalid_argument);
  CHECK_THROWS_AS(m.add(0, 0, 0, -1), std::invalid_argument);
  CHECK(m.empty());
}
