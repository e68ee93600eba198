// Offline POMDP solvers by name. Each solver lives in its own file and
// defines one SolveFn; the registry (solver_registry.cpp, EFSIM_SOLVERS) is
// one line per solver. Every solver returns an AlphaPolicy, so its result
// drives MODIA, writes as .alpha and simulates (planner/simulate.h) alike.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "planner/alpha_policy.h"
#include "planner/point_based.h"
#include "planner/pomdp.h"

namespace efsim::planner {

// Every solver's parameters, declared once (defaults and ranges in the
// structs; `efsim model solve --help` prints them).
struct SolverOptions {
  double qmdp_tolerance = 1e-4;  // (0, inf) QMDP: stop when the max-norm Bellman residual is below this
  int qmdp_max_iterations = 100000;  // [1, inf) QMDP sweeps at most
  PointBasedOptions point_based;  // pbvi (planner/point_based.h)
  // pbvi: beliefs an agent actually had, for the belief set (planner/point_based.h
  // `recorded`; planner/history_beliefs.h replays them from histories). Empty: none.
  std::vector<std::vector<double>> recorded_beliefs;
};

struct SolvedPolicy {
  AlphaPolicy policy;
  bool converged = true;  // false: stopped at the iteration cap above its tolerance
  std::string summary;    // one line for stderr, e.g. "QMDP: 312 iterations, residual 9.1e-05"
};

using SolveFn = SolvedPolicy (*)(const Pomdp&, const SolverOptions&);

struct SolverInfo {
  const char* name;  // --solver / <modia solver=...>
  const char* doc;   // one line for --help
  SolveFn solve;
};

std::span<const SolverInfo> solvers();
std::string solver_names();  // "qmdp|pbvi"
// Throws std::invalid_argument "unknown solver 'x' (want qmdp|pbvi)".
const SolverInfo& find_solver(const std::string& name);
// find_solver(name).solve(pomdp, options).
SolvedPolicy solve_policy(const std::string& name, const Pomdp& pomdp, const SolverOptions& options = {});

}  // namespace efsim::planner
