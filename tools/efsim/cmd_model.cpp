// efsim subcommands of the "model" group (see commands.h): export the prior
// (or a learned/filtered) model as .pomdp, solve any .pomdp (QMDP or
// point-based) into a pomdp-solve .alpha file, simulate an .alpha policy on a
// .pomdp, and summarize a .pomdp.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "planner/alpha_file.h"
#include "planner/atomic_file.h"
#include "planner/history_beliefs.h"
#include "planner/history_io.h"
#include "planner/model_file.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"
#include "planner/simulate.h"
#include "planner/solver_registry.h"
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
    std::string pomdp, out, solver = "qmdp", beliefs_from;
    double tolerance = 1e-4;
    bool verbose = false;
    planner::PointBasedOptions pb;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = group.add_subcommand(
      "solve",
      "Solve any .pomdp file and write its alpha vectors in pomdp-solve's .alpha format:\n"
      "--solver qmdp (value iteration on the underlying MDP, one vector per action) or pbvi\n"
      "(Perseus point-based value iteration over beliefs collected by simulating the model from\n"
      "its start belief with random actions, or QMDP's with --collect-epsilon < 1, plus beliefs\n"
      "replayed from recorded episodes with --beliefs-from; many vectors per action). Prints a summary\n"
      "(iterations, residual or last rise) to stderr.");
  cmd->add_option("--pomdp", o->pomdp, "Input .pomdp file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output .alpha file (written atomically)")->required();
  cmd->add_option("--solver", o->solver, "Solver: " + planner::solver_names())
      ->capture_default_str()
      ->check(CLI::IsMember([] {
        std::vector<std::string> n;
        for (const auto& s : planner::solvers()) n.push_back(s.name);
        return n;
      }()));
  cmd->add_option("--tolerance", o->tolerance, "qmdp: stop when the max-norm Bellman residual is below this")
      ->capture_default_str()
      ->check(positive_number());
  cmd->add_option("--relative-tolerance", o->pb.tolerance,
                  "pbvi: stop when no belief point's value rises by more than this x max|R(s,a)| in a stage "
                  "(nor in a backup of every point)")
      ->capture_default_str()
      ->check(positive_number());
  cmd->add_option("--belief-points", o->pb.belief_points, "pbvi: size of the belief set")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--collect-horizon", o->pb.collect_horizon,
                  "pbvi: steps per simulated collection episode before restarting at the start belief")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--collect-epsilon", o->pb.collect_epsilon,
                  "pbvi: probability that a collection step takes a uniformly random action instead of QMDP's "
                  "(1 = random actions only)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--beliefs-from", o->beliefs_from,
                  "pbvi: a folder of episode histories (efsim generate output, *.hist) whose MODIA DC beliefs, "
                  "replayed through this model, join the belief set (up to --recorded-points)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--recorded-points", o->pb.recorded_points,
                  "pbvi: at most this many belief points from --beliefs-from, an equal share per QMDP action")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--iterations", o->pb.max_iterations, "pbvi: Perseus stages at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", o->pb.seed, "pbvi: seed of the belief collection and backup order")
      ->capture_default_str()
      ->check(seed_number());
  cmd->add_flag("--verbose", o->verbose, "Say which sums were within 1e-5 of 1 and renormalized");
  cmd->callback([o] {
    planner::refuse_directory(o->out);  // before any work: nothing is left behind
    const Pomdp m = read_pomdp(o->pomdp, o->verbose);
    planner::SolverOptions so;
    so.qmdp_tolerance = o->tolerance;
    so.point_based = o->pb;
    if (!o->beliefs_from.empty()) {
      if (o->solver != "pbvi") throw std::runtime_error("--beliefs-from is a pbvi option (the solver is " + o->solver + ")");
      // Every *.hist in file-name order: the same files give the same set.
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(o->beliefs_from))
        if (e.path().extension() == ".hist") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw std::runtime_error(o->beliefs_from + ": no .hist files (efsim generate writes them)");
      std::vector<planner::EpisodeHistory> h;
      for (const auto& f : files) {
        auto part = planner::read_histories(f);
        h.insert(h.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
      }
      so.recorded_beliefs = planner::replay_dc_beliefs(m, h);
      std::fprintf(stderr, "%zu DC beliefs replayed from %zu episodes\n", so.recorded_beliefs.size(), h.size());
    }
    const planner::SolvedPolicy p = planner::solve_policy(o->solver, m, so);
    std::fprintf(stderr, "%s\n", p.summary.c_str());
    // Checked before writing: a failed run leaves no output file (SPEC §8).
    // QMDP's vectors are only right at its fixed point; a point-based set cut
    // short by --iterations is still a lower bound and a usable policy.
    if (!p.converged && o->solver == "qmdp")
      throw std::runtime_error(o->pomdp + ": QMDP did not converge (" + p.summary.substr(6) + ")");
    if (!p.converged)
      std::fprintf(stderr, "efsim: %s: %s stopped at --iterations before its tolerance; the vectors are a lower bound\n",
                   o->pomdp.c_str(), o->solver.c_str());
    planner::write_alpha_file(o->out, p.policy);
  });
}

void add_simulate(CLI::App& group) {
  struct Opts {
    std::string pomdp, alpha;
    int episodes = 1000, horizon = 100;
    std::uint64_t seed = 1;
    bool verbose = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = group.add_subcommand(
      "simulate",
      "Simulate a policy (.alpha: QMDP, pbvi or any pomdp-solve writer's) on a .pomdp: per\n"
      "episode a start state from the start belief, then the policy's action on the exact\n"
      "belief, sampled transitions and observations. Prints the mean discounted return with a\n"
      "95 % interval (mean +- 1.96 sd / sqrt(episodes)).");
  cmd->add_option("--pomdp", o->pomdp, "Input .pomdp file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--alpha", o->alpha, "Policy as a .alpha file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--episodes", o->episodes, "Episodes")->capture_default_str()->check(CLI::Range(1, 100000000));
  cmd->add_option("--horizon", o->horizon, "Steps per episode")->capture_default_str()->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", o->seed, "Seed of the simulation")->capture_default_str()->check(seed_number());
  cmd->add_flag("--verbose", o->verbose, "Say which sums were within 1e-5 of 1 and renormalized");
  cmd->callback([o] {
    const Pomdp m = read_pomdp(o->pomdp, o->verbose);
    const planner::AlphaPolicy p = planner::read_alpha_file(o->alpha, m.num_states(), m.num_actions());
    const planner::SimulationResult r = planner::simulate_policy(m, p, o->episodes, o->horizon, o->seed);
    std::printf("episodes: %d\nhorizon: %d\nvectors: %zu\nmean discounted return: %.6f\n"
                "95%% interval: [%.6f, %.6f] (+- %.6f)\nstddev: %.6f\n",
                r.episodes, o->horizon, p.num_vectors(), r.mean, r.mean - r.ci95, r.mean + r.ci95, r.ci95,
                r.stddev);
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
  add_simulate(*group);
  add_info(*group);
}

}  // namespace efsim::cli
