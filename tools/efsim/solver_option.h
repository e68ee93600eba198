// --solver on run, generate, trace, explain and experiment: which offline
// solver (planner/solver_registry.h) turns the model into MODIA's policy.
// Empty (the default) means the world file's <modia solver>, itself qmdp
// unless set.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "planner/solver_registry.h"

namespace efsim::cli {

inline CLI::Option* add_solver_option(CLI::App* c, std::string& solver) {
  std::vector<std::string> names;
  for (const auto& s : planner::solvers()) names.push_back(s.name);
  return c->add_option("--solver", solver,
                       "Solver of MODIA's policy: " + planner::solver_names() +
                           " (default: the world's <modia solver>, qmdp unless set)")
      ->check(CLI::IsMember(names));
}

// The flag when given, else the world's choice.
inline std::string chosen_solver(const std::string& flag, const std::string& world_solver) {
  return flag.empty() ? world_solver : flag;
}

}  // namespace efsim::cli
