// The model file (JSON): a learned or filtered transition model over the
// stop-uncontrolled problem, plus the prior parameters that give Z and R.
//
// learned:  {"format":"efsim-model","version":1,"kind":"learned","env":"no-low-normal",
//            "coordinates":[0,5,2],"prior_count":2000,"params":{...},
//            "counts":[[s,a,s',m],...]}
//   T(s'|s,a) = (prior_count·T_prior(s'|s,a) + m[s,a,s']) / (prior_count + Σ m[s,a,·]),
//   the posterior mean of Dirichlet(α + m) with α = prior_count·T_prior(·|s,a).
// filtered: {"format":"efsim-model","version":1,"kind":"filtered","env":"no-low-normal",
//            "coordinates":[0,5,2],"method":"gaussian","sigma":1,"lengthscales":[1],
//            "sources":[{"name":"yes-high-aggressive","weight":0.2},...],
//            "params":{...},"T":[[s,a,[[s',p],...]],...]}
//   T lists every (s,a) row, sparsely (zero entries omitted).
// Coordinates are raw (SPEC §4 coding), not normalized.
// A model of a world whose environments are not the paper's 18 also records
// its space, so it is never read against another world's axes:
//   "environments":{"visibility":[["no",0],["hedge",1]],"density":[["low",3],...],
//                   "behavior":[["cautious",1],...]}
// (absent: the paper's space, so the paper's model files are as before).
#pragma once
#include <string>
#include <vector>

#include "planner/environment.h"
#include "planner/pomdp.h"
#include "planner/stop_uncontrolled.h"
#include "planner/transition_counts.h"

namespace efsim::planner {

struct SourceWeight {
  std::string name;
  double weight = 0;
  bool operator==(const SourceWeight&) const = default;
};

struct ModelFile {
  enum class Kind { learned, filtered };
  Kind kind = Kind::learned;
  std::string env;                // learned: the data's env; filtered: the target env
  EnvPoint coordinates{0, 0, 0};  // raw coordinates of env
  EnvironmentSpace space = EnvironmentSpace::paper();  // the world's axes env is named in
  StopUncontrolledParams params;  // the prior: T_prior (learned) and Z, R (both kinds)

  // kind == learned
  double prior_count = 2000;
  TransitionCounts counts;

  // kind == filtered
  std::string method;                // gaussian|nearest|inverse-distance|entire-pooled|entire-mean|explicit
  double sigma = 1;                  // gaussian only
  std::vector<double> lengthscales;  // gaussian only: 1 (global) or 3 (per axis), normalized units
  std::vector<SourceWeight> sources;
  std::vector<SparseRows> T;         // T[a].row(s)

  // In the paper's space; throws std::invalid_argument for an env not in it.
  static ModelFile learned(const std::string& env, const TransitionCounts& counts,
                           double prior_count = 2000, const StopUncontrolledParams& params = {});
  // In `space` (a world's environments).
  static ModelFile learned(const EnvironmentSpace& space, const std::string& env, const TransitionCounts& counts,
                           double prior_count = 2000, const StopUncontrolledParams& params = {});
};

// Field-by-field equality of the prior parameters (sources of a filter must agree).
bool same_params(const StopUncontrolledParams& a, const StopUncontrolledParams& b);

// The model's transition table T[a].row(s): for learned, the posterior mean
// (needs the prior model; pass it to avoid rebuilding it), for filtered, T.
std::vector<SparseRows> transition_table(const ModelFile& model);
std::vector<SparseRows> posterior_mean(const TransitionCounts& counts, double prior_count,
                                       const std::vector<SparseRows>& prior_T);

// QMDP-ready POMDP: the model's T with Z, R, discount from its params.
Pomdp to_pomdp(const ModelFile& model);

std::string model_to_json_text(const ModelFile& model);  // byte-identical for the same model
// Parses and validates (SPEC §8). Throws std::runtime_error "NAME:LINE: message"
// for malformed JSON and std::invalid_argument "NAME: field: message" for an
// unknown key, negative counts, probabilities outside [0,1], rows not summing
// to 1 (1e-9), NaN, s/a/s' out of range.
ModelFile model_from_json_text(const std::string& text, const std::string& source_name);

// A JSON object of StopUncontrolledParams fields (missing keys keep the SPEC
// default; unknown keys, non-numbers and invalid values are errors naming them).
StopUncontrolledParams load_params_file(const std::string& path);
StopUncontrolledParams params_from_json_text(const std::string& text, const std::string& source_name);

void save_model(const std::string& path, const ModelFile& model);  // atomic: tmp + rename
ModelFile load_model(const std::string& path);
Pomdp load_model_pomdp(const std::string& path);  // load_model + to_pomdp

}  // namespace efsim::planner
