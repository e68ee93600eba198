// efsim subcommands of the "model" group (see commands.h): export the prior
// (or a learned/filtered) model as .pomdp, solve any .pomdp with QMDP into a
// pomdp-solve .alpha file, and summarize a .pomdp.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "planner/alpha_file.h"
#include "planner/atomic_file.h"
#include "planner/model_file.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/efsim/commands.h"

namespace efsim::cli {

namespace {

using planner::Pomdp;

std::size_t nonzeros(const std::vector<planner::SparseRows>& m) {
  std::size_t n = 0;
  for (const auto& rows : m) n += rows.entries.size();
  return n;
}

void add_export(CLI::App& group) {
  struct Opts {
    std::string model, params, out;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = group.add_subcommand(
      "export",
      "Write the stop-uncontrolled model as a Cassandra .pomdp file: the SPEC prior (optionally\n"
      "with parameters from --params) or a learned/filtered model file (--model).");
  auto* model = cmd->add_option("--model", o->model,
                                "Learned or filtered model file (JSON, efsim-model) to export instead "
                                "of the prior")
                    ->check(CLI::ExistingFile);
  cmd->add_option("--params", o->params,
                  "JSON object of prior parameters (keys: " +
                      planner::param_names(planner::kStopUncontrolledParams) +
                      "); missing keys keep the SPEC defaults")
      ->check(CLI::ExistingFile)
      ->excludes(model);
  cmd->add_option("--out", o->out, "Output .pomdp file (written atomically)")->required();
  cmd->callback([o] {
    planner::refuse_directory(o->out);
    Pomdp m;
    if (!o->model.empty()) m = planner::load_model_pomdp(o->model);
    else if (!o->params.empty()) m = planner::make_stop_uncontrolled(planner::load_params_file(o->params));
    else m = planner::make_stop_uncontrolled();
    planner::write_pomdp_file(o->out, m);
    std::cerr << "wrote " << o->out << " (" << m.num_states() << " states, " << m.num_actions()
              << " actions, " << m.num_observations() << " observations)\n";
  });
}

// Reads a .pomdp; with `verbose`, prints the reader's renormalization notes
// ("FILE:LINE: ...; renormalized") to stderr.
Pomdp read_pomdp(const std::string& path, bool verbose) {
  std::vector<std::string> notes;
  Pomdp m = planner::read_pomdp_file(path, &notes);
  if (verbose)
    for (const auto& n : notes) std::fprintf(stderr, "efsim: %s\n", n.c_str());
  return m;
}

void add_solve(CLI::App& group) {
  struct Opts {
    std::string pomdp, out;
    double tolerance = 1e-4;
    bool verbose = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = group.add_subcommand(
      "solve",
      "Solve any .pomdp file with QMDP (value iteration on the underlying MDP) and write one\n"
      "alpha vector per action in pomdp-solve's .alpha format. Prints iterations and the final\n"
      "Bellman residual to stderr.");
  cmd->add_option("--pomdp", o->pomdp, "Input .pomdp file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output .alpha file (written atomically)")->required();
  cmd->add_option("--tolerance", o->tolerance, "Stop when the max-norm Bellman residual is below this")
      ->capture_default_str()
      ->check(positive_number());
  cmd->add_flag("--verbose", o->verbose, "Say which sums were within 1e-5 of 1 and renormalized");
  cmd->callback([o] {
    planner::refuse_directory(o->out);  // before any work: nothing is left behind
    const Pomdp m = read_pomdp(o->pomdp, o->verbose);
    const planner::QmdpPolicy p = planner::solve_qmdp(m, o->tolerance);
    std::fprintf(stderr, "QMDP: %d iterations, residual %.3g\n", p.iterations, p.residual);
    // Checked before writing: a failed run leaves no output file (SPEC §8).
    if (!(p.residual < o->tolerance))
      throw std::runtime_error(o->pomdp + ": QMDP did not converge (residual " +
                               std::to_string(p.residual) + ")");
    planner::write_alpha_file(o->out, p);
  });
}

void add_info(CLI::App& group) {
  auto path = std::make_shared<std::string>();
  auto verbose = std::make_shared<bool>(false);
  CLI::App* cmd = group.add_subcommand(
      "info",
      "Summarize a .pomdp file: sizes, nonzeros of T and Z, discount, and the QMDP action and\n"
      "values at its start belief (uniform when the file gives none).");
  cmd->add_option("--pomdp", *path, "Input .pomdp file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--verbose", *verbose, "Say which sums were within 1e-5 of 1 and renormalized");
  cmd->callback([path, verbose] {
    const Pomdp m = read_pomdp(*path, *verbose);
    const planner::QmdpPolicy p = planner::solve_qmdp(m);
    std::vector<double> b = m.start;
    if (b.empty()) b.assign(m.num_states(), 1.0 / static_cast<double>(m.num_states()));
    const auto values = p.values(b);
    const int a = p.action(b);
    std::printf("states: %zu\nactions: %zu\nobservations: %zu\n", m.num_states(), m.num_actions(),
                m.num_observations());
    std::printf("T nonzeros: %zu\nZ nonzeros: %zu\ndiscount: %.17g\n", nonzeros(m.T), nonzeros(m.Z),
                m.discount);
    std::printf("start: %s\n", m.start.empty() ? "uniform" : "given");
    std::printf("QMDP: %d iterations, residual %.3g\n", p.iterations, p.residual);
    std::printf("QMDP action at start: %s\n", m.action_names[static_cast<std::size_t>(a)].c_str());
    for (std::size_t k = 0; k < values.size(); ++k)
      std::printf("value %s: %.6f\n", m.action_names[k].c_str(), values[k]);
  });
}

}  // namespace

void register_model_commands(CLI::App& app) {
  CLI::App* group = app.add_subcommand("model", "Export, solve and inspect POMDP models (.pomdp, .alpha)");
  group->require_subcommand(1);
  add_export(*group);
  add_solve(*group);
  add_info(*group);
}

}  // namespace efsim::cli
