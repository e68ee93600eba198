// What an episode records for learning (SPEC §3): per planner step t, the ego
// action a_t applied after step t's observations, and each perceived rival's
// observation o_t. Learning pairs a rival's records at consecutive steps t,
// t+1 (never across a gap) with a = a_t.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "planner/stop_uncontrolled.h"

namespace efsim::planner {

struct RivalObservation {
  int rival_id = -1;
  int observation = -1;  // StateTuple::index()
  // The rival's DC's most likely state right after this step's belief update
  // (argmax of the belief, ties to the lowest index); -1 when not recorded
  // (old history files, the always-go baseline). Learning can count these
  // instead of raw observations (CountSource::belief).
  int state = -1;
};

struct HistoryStep {
  Action applied = Action::stop;             // a_t: executed after this step's observations
  std::vector<RivalObservation> observations;  // o_t of every rival perceived at step t
};

struct EpisodeHistory {
  std::string env;         // e.g. "no-low-normal"
  std::uint64_t seed = 0;
  std::vector<HistoryStep> steps;  // consecutive planner steps
};

}  // namespace efsim::planner
