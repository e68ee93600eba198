// The experiment protocol as data (SPEC §6), read from a documented XML config
// file (worlds/table1.xml holds the paper's settings; every attribute has the
// paper's value as its default).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/environment.h"
#include "planner/transition_counts.h"

namespace efsim::experiment {

enum class EntireVariant { pooled, mean };  // paper's wording vs public code
enum class KernelChoice { fixed, fitted };  // ℓ from the config, or fitted by LOO likelihood

struct ExperimentConfig {
  std::filesystem::path world_file;              // resolved relative to the config file
  // <world decision_period_s>: replaces the world file's <modia
  // decision_period_s> for every episode of the run; < 0 keeps the world's.
  double decision_period_s = -1;
  std::string world_origin;                      // "FILE:LINE: <world>: attribute 'file'", for messages
  bool world_relative = false;                   // the config gave a relative path
  std::string training_at;                       // "<training> at line N", for messages
  // The world's environments (its <environments>): every environment below
  // is a position in this space, and "all" means all of it.
  planner::EnvironmentSpace environments = planner::EnvironmentSpace::paper();
  std::vector<planner::Environment> training_envs;  // default all of `environments` (the paper: 18)
  std::vector<std::uint64_t> training_seeds;     // default 0..100
  double prior_count = 2000;
  // <training count>: what a history step counts as the rival's state
  // (the paper's public code and SPEC §3: the raw observation).
  planner::CountSource count = planner::CountSource::observation;
  // <training exploration>: ε of the training episodes' seeded exploration
  // (agents/exploration.h); 0 = none (the paper).
  double exploration = 0;
  // MODIA's solver for every model of the run (planner/solver_registry.h:
  // qmdp | pbvi); "" = qmdp. `efsim experiment` sets it from --solver or the
  // world's <modia solver>.
  std::string solver;
  // <training prior_step_s>: the time step (s) the prior's transition
  // parameters describe; the prior is converted to the planner's step
  // (planner::rescale_transitions, factor planner_step_s / prior_step_s).
  // 0 = they describe the planner's step, whatever it is (the paper).
  double prior_step_s = 0;
  // Not read from the file: the planner's step in s (the decision period, or
  // the world's dt when that is 0), set by the caller from the world.
  double planner_step_s = 0;
  std::vector<planner::Environment> holdouts;    // default {no-low-normal}
  std::vector<int> efforts{3, 6, 9, 12, 15};
  int trials = 15;
  std::uint64_t first_trial_seed = 0;            // trials use seeds first..first+trials-1
  double sigma = 1, lengthscale = 1;             // gaussian kernel
  KernelChoice kernel = KernelChoice::fixed;
  bool per_axis_fit = false;
  // <experience_filter coverage_aware>: also evaluate the coverage-aware
  // filter (planner FilterMethod::gaussian_counts) as method
  // experience-filter-counts; beyond the paper.
  bool coverage_aware = false;
  EntireVariant entire = EntireVariant::pooled;
  int bootstrap_samples = 10000;
  std::uint64_t bootstrap_seed = 2023;
  double confidence = 0.95;
  std::string text;                              // the config file's bytes (stage keys hash it)
};

// Throws std::runtime_error "FILE:LINE: message" for malformed XML, unknown
// elements/attributes, out-of-range values and environments the world lacks.
// The environment names are read in the world's space: the world file the
// config names is loaded first (a missing or bad one is an error here).
ExperimentConfig load_experiment_config(const std::filesystem::path& path);
// The same from the config's text; `path` names it in messages and anchors
// the relative world path.
ExperimentConfig parse_experiment_config(const std::string& text, const std::filesystem::path& path);
// The same with the environments given (the world file is not read).
ExperimentConfig parse_experiment_config(const std::string& text, const std::filesystem::path& path,
                                         const planner::EnvironmentSpace& environments);

// Every holdout among the training environments, every effort at most the
// training environments besides the holdout; throws std::runtime_error
// "WHERE: ..." (the config's FILE:LINE, or the overriding flag). Run by
// load_experiment_config and again after command-line overrides.
void check_holdouts(const ExperimentConfig& c, const std::string& holdout_where, const std::string& efforts_where);
// Throws "FILE:LINE: <world>: attribute 'file': no file 'PATH' (a relative
// path is relative to the config file)" when the world file is missing.
void check_world_file(const ExperimentConfig& c);

// "0..100" or "0,3,7" (also mixed: "0..4,9"); throws "bad seed range '…'".
std::vector<std::uint64_t> parse_seed_list(const std::string& text);

}  // namespace efsim::experiment
