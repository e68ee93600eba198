// The experiment protocol (SPEC §6, paper Table I, and beyond): training
// episodes on the prior model in every training environment, one learned
// model per environment, then at each held-out environment x* the Experience
// Filter and the baselines at each training effort E, each evaluated on the
// same trial seeds; finally the result files.
//
// Stages are cached under OUT/cache keyed by the content they depend on (the
// efsim version and build, the world file's bytes, the environment, the seeds, and for
// evaluation the model file's bytes), so a rerun after an interruption reuses
// every finished piece and gives byte-identical results.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "tools/experiment/config.h"
#include "tools/experiment/episode_batch.h"
#include "tools/experiment/trial.h"

namespace efsim::experiment {

struct RunOptions {
  std::filesystem::path out = "results";
  int jobs = 0;                  // 0: every core
  std::ostream* log = nullptr;   // progress and stage lines; nullptr: silent
  bool terminal = false;         // log is a terminal: redraw progress lines
  std::string build_id;          // part of every cache key: the running binary's hash
  BatchRunner batch;             // runs each stage's episode batches (MPI ranks); empty: this process's threads
};

struct StageTiming {
  std::string stage;
  double seconds = 0;
  std::size_t episodes_run = 0;     // episodes simulated in this run
  std::size_t episodes_cached = 0;  // reused from an earlier run
};

// One evaluation trial: a row of trials.csv.
struct TrialRow {
  std::string holdout, method;
  int effort = 0;  // 0 for explicit training (no E)
  std::uint64_t seed = 0;
  TrialMetrics raw;
  double collision_risk_norm = 0, discomfort_norm = 0, time_taken_norm = 0;
};

// What the learner counted over all training environments (run.json):
// transitions per action a (stop, edge, go) and how many start in a state
// with rival_blocking = yes.
struct TrainingMix {
  double transitions = 0;
  double per_action[3] = {0, 0, 0};
  double blocking_yes = 0;
};

// Action agreement of one (holdout, method, E) cell's greedy QMDP action
// with Explicit training's and the prior's: on the 192 point-mass beliefs,
// and on every DC belief visited in the prior's evaluation episodes of the
// holdout (agreement.csv, and pooled per method and E in summary.json).
struct AgreementRow {
  std::string holdout, method;
  int effort = 0;
  std::size_t states = 0, states_agree_explicit = 0, states_agree_prior = 0;
  std::size_t visited = 0, visited_agree_explicit = 0, visited_agree_prior = 0;
};

struct ExperimentResult {
  std::vector<TrialRow> trials;
  std::vector<AgreementRow> agreement;
  TrainingMix training_mix;
  std::vector<StageTiming> timings;
  std::vector<std::filesystem::path> files;  // every result file written
};

// Method names as they appear in the outputs.
inline constexpr const char* kExperienceFilter = "experience-filter";
inline constexpr const char* kExperienceFilterFitted = "experience-filter-fitted";
inline constexpr const char* kExperienceFilterCounts = "experience-filter-counts";  // coverage-aware (beyond the paper)
inline constexpr const char* kEntireDataset = "entire-dataset";
inline constexpr const char* kNearestNeighbour = "nearest-neighbour";
inline constexpr const char* kExplicitTraining = "explicit-training";
inline constexpr const char* kPrior = "prior";  // the prior model, no learning (issue 9)

// `world_text` is the world file's content (part of every cache key).
// Throws Interrupted (interrupt.h) when SIGINT/SIGTERM arrives.
ExperimentResult run_experiment(const ExperimentConfig& config, const EpisodeFn& episode,
                                const std::string& world_text, const RunOptions& options);

}  // namespace efsim::experiment
