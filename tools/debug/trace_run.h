// One traced episode: load the world, pick the environment, load (or build)
// the model, solve it (--solver) and run the episode with a TraceRecorder — the same
// library calls as `efsim run`, so a trace shows exactly that run (sight rays
// are recorded for the trace; that changes no number of the run).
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
  std::string solver;           // qmdp | pbvi (planner/solver_registry.h); "" = the world's <modia solver>
};

struct TracedEpisode {
  agents::EpisodeResult result;
  Trace trace;                   // header (version 2) and steps
  std::vector<TraceStep> steps;  // = trace.steps
  std::string jsonl;             // the trace file's bytes: header line, then one line per step
};

// The version-2 header of an episode of `scenario` in `env` run with `args`.
TraceHeader trace_header(const agents::Scenario& scenario, const agents::EnvSelection& env, const TraceRunArgs& args,
                         const agents::EpisodeResult& result);

TracedEpisode run_traced(const TraceRunArgs& args);

}  // namespace efsim::debug
