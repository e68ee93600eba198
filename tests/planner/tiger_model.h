// Tiger (Kaelbling, Littman & Cassandra 1998) as a Pomdp value, for the
// planner tests: listen / open-left / open-right, 0.85 accurate hearing.
// One copy for every planner test (tests/cli/tiger_pomdp.h is the same model
// as a .pomdp file for the CLI tests).
#pragma once
#include "planner/pomdp.h"

namespace efsim::test {

inline planner::Pomdp tiger_model(double discount = 0.95) {
  using planner::SparseRows;
  planner::Pomdp m;
  m.state_names = {"tiger-left", "tiger-right"};
  m.action_names = {"listen", "open-left", "open-right"};
  m.observation_names = {"obs-left", "obs-right"};
  m.discount = discount;
  const auto id = SparseRows::from_dense({{1, 0}, {0, 1}});
  const auto un = SparseRows::from_dense({{0.5, 0.5}, {0.5, 0.5}});
  m.T = {id, un, un};
  m.Z = {SparseRows::from_dense({{0.85, 0.15}, {0.15, 0.85}}), un, un};
  m.R = {-1, -100, 10, -1, 10, -100};
  m.validate();
  return m;
}

}  // namespace efsim::test
