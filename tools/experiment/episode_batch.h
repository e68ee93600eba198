// A batch of the experiment's episodes: every seed of one environment with
// one model, and who may run it. The protocol hands whole batches to a
// BatchRunner when it has one (the MPI ranks, mpi_episodes.h), else runs
// them on its own threads; either way result i belongs to seeds[i].
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/pomdp.h"
#include "planner/alpha_policy.h"
#include "tools/experiment/trial.h"

namespace efsim::experiment {

struct EpisodeBatch {
  std::string env;
  std::vector<std::uint64_t> seeds;
  const planner::Pomdp* model = nullptr;
  const planner::AlphaPolicy* policy = nullptr;  // any solver's vectors (qmdp, pbvi)
  double exploration = 0;
  bool record_beliefs = false;
};

// Runs every episode of a batch; returns them in seed order or throws.
using BatchRunner = std::function<std::vector<EpisodeRun>(const EpisodeBatch& batch)>;

}  // namespace efsim::experiment
