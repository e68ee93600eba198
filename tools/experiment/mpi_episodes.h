// The experiment's episode batches over the ranks of an MPI job: the wire
// format of a batch (environment, seeds, the POMDP and its QMDP policy,
// exploration) and of an episode's result (metrics, history, beliefs), the
// handler every rank serves, and the root's BatchRunner. Every number
// travels as its bits (metrics as the cache's %.17g text), so a result is
// the same bytes whichever rank ran it.
#pragma once
#include <string>

#include "tools/experiment/episode_batch.h"
#include "tools/experiment/mpi_pool.h"

namespace efsim::experiment {

inline constexpr int kEpisodeBatchKind = 1;  // MpiPool batch kind of experiment episodes

// What each rank runs for a batch: `episode` per seed.
MpiPool::Handler episode_batch_handler(EpisodeFn episode);
// The root's runner: every batch through `pool` (which must outlive it).
BatchRunner mpi_batch_runner(MpiPool& pool);

std::string encode_batch(const EpisodeBatch& batch);
std::string encode_run(const EpisodeRun& run);
EpisodeRun decode_run(const std::string& bytes);

}  // namespace efsim::experiment
