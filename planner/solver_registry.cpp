// The solver registry. A new solver: one file defining its SolveFn, plus
// one EFSIM_SOLVERS line here.
#include "planner/solver_registry.h"

#include <stdexcept>

namespace efsim::planner {

// X(name, function, doc), one line per solver, each ending in a backslash so
// a new solver is one added line; `function` is defined in the solver's own file.
#define EFSIM_SOLVERS(X)                                                                                \
  X("qmdp", solve_qmdp_entry, "QMDP: value iteration on the underlying MDP, one vector per action")  \
  X("pbvi", solve_point_based_entry, "Perseus point-based value iteration, many vectors per action") \
  /* end of EFSIM_SOLVERS */

#define EFSIM_DECLARE(name, fn, doc) SolvedPolicy fn(const Pomdp&, const SolverOptions&);
EFSIM_SOLVERS(EFSIM_DECLARE)
#undef EFSIM_DECLARE

namespace {
#define EFSIM_ENTRY(name, fn, doc) SolverInfo{name, doc, &fn},
constexpr SolverInfo kSolvers[] = {EFSIM_SOLVERS(EFSIM_ENTRY)};
#undef EFSIM_ENTRY
}  // namespace

std::span<const SolverInfo> solvers() { return kSolvers; }

std::string solver_names() {
  std::string out;
  for (const SolverInfo& s : kSolvers) out += (out.empty() ? "" : "|") + std::string(s.name);
  return out;
}

const SolverInfo& find_solver(const std::string& name) {
  for (const SolverInfo& s : kSolvers)
    if (name == s.name) return s;
  throw std::invalid_argument("unknown solver '" + name + "' (want " + solver_names() + ")");
}

SolvedPolicy solve_policy(const std::string& name, const Pomdp& pomdp, const SolverOptions& options) {
  return find_solver(name).solve(pomdp, options);
}

}  // namespace efsim::planner
