// One traced episode: load the world, pick the environment, load (or build)
// the model, solve QMDP and run the episode with a TraceRecorder — the same
// library calls as `efsim run`, so a trace shows exactly that run.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "agents/episode.h"
#include "tools/debug/trace.h"

namespace efsim::debug {

struct TraceRunArgs {
  std::string world = "worlds/t_intersection.xml";
  std::string env = "no-low-normal";
  std::uint64_t seed = 0;
  std::string model;            // model file (JSON); empty = the prior model
  std::string policy = "modia"; // modia | always-go
};

struct TracedEpisode {
  agents::EpisodeResult result;
  std::vector<TraceStep> steps;
  std::string jsonl;  // the trace file's bytes
};

TracedEpisode run_traced(const TraceRunArgs& args);

}  // namespace efsim::debug
