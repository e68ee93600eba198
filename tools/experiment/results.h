// The experiment's result files from its evaluation trials: trials.csv,
// table1.csv, table1.md (our table beside the paper's) and summary.json (the
// paper's three claims tested on our data with paired bootstrap CIs).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "tools/experiment/config.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/stats.h"

namespace efsim::experiment {

// Fills the *_norm fields: each metric divided by its largest value over all
// evaluation trials of the same holdout (SPEC §6).
void normalize_trials(std::vector<TrialRow>& trials);

// One cell of the table: mean ± std of the normalized metrics.
struct CellSummary {
  std::string holdout;  // or "all" for the aggregate over holdouts
  std::string method;
  int effort = 0;
  std::size_t n = 0;
  MeanStd collision_risk, discomfort, time_taken;
  std::size_t goals = 0, collisions = 0, deadlocks = 0, timeouts = 0;
  double mean_total_time = 0;
  MeanStd min_ttc, min_pet;  // raw seconds (capped at 10; higher is safer), agents/conflict_metrics.h
};
std::vector<CellSummary> summarize_cells(const std::vector<TrialRow>& trials);

// The paper's Table I (CARLA) for the table's side-by-side columns.
struct PaperCell {
  const char* method;
  int effort;
  double risk, risk_sd, discomfort, discomfort_sd, time, time_sd;
};
const std::vector<PaperCell>& paper_table1();

// Writes the files into `out` atomically and returns their paths.
// `agreement` (may be empty) goes into summary.json's "agreement".
std::vector<std::filesystem::path> write_results(const ExperimentConfig& config,
                                                 const std::vector<TrialRow>& trials,
                                                 const std::filesystem::path& out,
                                                 const std::vector<AgreementRow>& agreement = {});

}  // namespace efsim::experiment
