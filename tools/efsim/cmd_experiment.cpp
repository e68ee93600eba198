// efsim experiment: the paper's Table I end to end (training, learning,
// Experience Filter and baselines, evaluation, statistics), resumable.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "planner/atomic_file.h"
#include "planner/environment.h"
#include "tools/efsim/commands.h"
#include "tools/efsim/solver_option.h"
#include "tools/experiment/config.h"
#include "tools/experiment/episode_source.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/files.h"
#include "tools/experiment/episode_frames.h"
#include "tools/experiment/interrupt.h"
#include "tools/experiment/mpi_episodes.h"
#include "tools/experiment/mpi_pool.h"
#include "agents/episode.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "render/report.h"
#include "render/video.h"
#include "tools/debug/trace_run.h"
#include "tools/debug/view_data.h"
#include "worlds/world_file.h"

namespace efsim::cli {
namespace fs = std::filesystem;

namespace {

// The shipped protocol (shipped_world_file: ./worlds, else the installed
// data folder next to the executable, else the source tree).
std::string default_config() { return shipped_world_file("table1.xml"); }

// The report's sample-episode pictures: top-down frames every 2 s with the
// route and each decision component's badge.
render::EpisodeSnapshots snapshots_of(std::shared_ptr<const agents::Scenario> scenario) {
  return [scenario](const std::string& env, std::uint64_t seed, const fs::path& model_file, const fs::path& video) {
    const auto pomdp = planner::load_model_pomdp(model_file.string());
    const auto policy = planner::solve_qmdp(pomdp);
    render::FrameOptions o;
    // Native size in the contact sheet (no down-scaling), so text stays legible.
    o.width = 640;
    o.height = 360;
    o.text_size = 12;
    o.overlays = render::parse_overlays("route,dcs");
    o.header = env + "   seed " + std::to_string(seed) + "   model " + model_file.filename().string();
    experiment::FrameCapture capture({}, 2.0, o);
    // The whole episode as a video too (real time, H.264 or MPEG-4 Part 2).
    std::unique_ptr<render::VideoWriter> writer;
    if (!video.empty()) {
      writer = std::make_unique<render::VideoWriter>(video, o.width, o.height);
      capture.set_video(writer.get());
    }
    agents::EpisodeOptions eo;
    eo.record_rays = true;  // the hidden road points
    const auto selection = agents::select_environment(*scenario, env);
    // A first run tells how the episode ends, so its last frame says so.
    const auto ending = agents::run_episode(*scenario, selection, seed, pomdp, policy, eo);
    capture.set_end(scenario->episode.dt_s, static_cast<int>(ending.trace.size()) - 1,
                    experiment::episode_outcome_text(ending));
    const auto result = agents::run_episode(*scenario, selection, seed, pomdp, policy, eo, &capture);
    if (writer) writer->finish();
    render::SampleEpisode sample;
    sample.goal_reached = result.outcome == agents::Outcome::goal;
    for (const auto& row : result.trace) {
      sample.trace.t.push_back(row.t);
      sample.trace.speed.push_back(row.speed);
      sample.trace.visibility.push_back(row.visibility);
      sample.trace.ego_pos.push_back(static_cast<int>(row.ego_pos));
      sample.trace.action.push_back(static_cast<int>(row.action));
    }
    for (std::size_t i = 0; i < capture.frames().size(); ++i)
      sample.frames.emplace_back(capture.captions()[i], capture.frames()[i]);
    return sample;
  };
}

// The report's link per sample episode: the same run (env, seed, model) as
// snapshots_of, traced and turned into an efsim view page.
render::EpisodeViewer viewer_of(const std::string& world_file) {
  return [world_file](const std::string& env, std::uint64_t seed, const fs::path& model_file) {
    debug::TraceRunArgs a;
    a.world = world_file;
    a.env = env;
    a.seed = seed;
    a.model = model_file.string();
    return debug::view_page({{model_file.stem().string(), env + " seed " + std::to_string(seed), debug::run_traced(a).trace}});
  };
}

struct Opts {
  std::string config, out = "results", holdout, kernel, solver;
  int jobs = 0, trials = 0;
  bool per_axis = false, quiet = false, no_report = false;
};

void run(const Opts& o) {
  using namespace experiment;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::string config_path = o.config.empty() ? default_config() : o.config;
  ExperimentConfig config = load_experiment_config(config_path);
  if (!o.holdout.empty()) {
    if (o.holdout == "all") config.holdouts = config.training_envs;
    else config.holdouts = {config.environments.parse(o.holdout)};
  }
  if (o.trials > 0) config.trials = o.trials;
  if (o.kernel == "fitted") config.kernel = KernelChoice::fitted;
  if (o.kernel == "fixed") config.kernel = KernelChoice::fixed;
  if (o.per_axis) config.per_axis_fit = true;
  if (o.per_axis && config.kernel != KernelChoice::fitted)
    throw std::invalid_argument("--per-axis: only with --kernel fitted (or lengthscale=\"fitted\" in the config)");
  if (!o.holdout.empty()) check_holdouts(config, "--holdout", config_path + ": <evaluation>: attribute 'efforts'");
  check_world_file(config);

  const std::string world_text = read_file(config.world_file);
  agents::Scenario parsed = worlds::parse_world(world_text, config.world_file.string());
  if (config.decision_period_s >= 0) {
    // <world decision_period_s> of the config replaces the world's <modia> value.
    parsed.modia.decision_period_s = config.decision_period_s;
    try {
      agents::decision_steps(parsed.episode, parsed.modia);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(config_path + ": <world> " + e.what());
    }
  }
  auto scenario = std::make_shared<const agents::Scenario>(std::move(parsed));
  config.solver = chosen_solver(o.solver, scenario->modia.solver);
  const EpisodeFn episodes = simulator_episodes(scenario);

  // Under mpirun / srun: rank 0 runs the protocol and writes every file; the
  // other ranks only run its episode batches (tools/experiment/mpi_pool.h).
  const auto pool = MpiPool::join();
  if (pool) {
    if (o.jobs > 0) pool->set_threads(o.jobs);
    const std::map<int, MpiPool::Handler> handlers{{kEpisodeBatchKind, episode_batch_handler(episodes)}};
    if (!pool->root()) {
      pool->serve(handlers);
      return;
    }
    pool->set_handlers(handlers);
  }
  config.planner_step_s = agents::decision_steps(scenario->episode, scenario->modia) * scenario->episode.dt_s;

  RunOptions ro;
  ro.out = o.out;
  ro.jobs = o.jobs;
  ro.log = o.quiet ? nullptr : &std::cerr;
  ro.terminal = !o.quiet && ::isatty(STDERR_FILENO);
  ro.build_id = build_id();
  if (pool) ro.batch = mpi_batch_runner(*pool);
  if (ro.log)
    std::cerr << "efsim experiment: " << config_path << " -> " << o.out << " ("
              << config.training_envs.size() << " training environments x " << config.training_seeds.size()
              << " seeds, " << config.holdouts.size() << " holdout(s), " << config.trials
              << " trials per cell)\n";
  ExperimentResult result;
  {
    InterruptGuard guard;
    try {
      result = run_experiment(config, episodes, world_text, ro);
    } catch (const Interrupted& e) {
      throw ExitError(130, e.what());
    }
  }
  if (pool) {
    pool->finish();  // the workers are done: the report is rank 0's alone
    if (ro.log) {
      std::cerr << "[mpi] " << pool->size() << " ranks; seconds each rank ran episodes:";
      for (double s : pool->busy_seconds()) {
        char b[32];
        std::snprintf(b, sizeof b, " %.2f", s);
        std::cerr << b;
      }
      std::cerr << "\n";
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // run.json: what ran and how long each stage took (not part of the
  // deterministic results, so it lives beside them).
  nlohmann::ordered_json run;
  run["efsim_version"] = EFSIM_VERSION;
  run["config"] = config_path;
  run["config_hash"] = content_hash(config.text);
  run["world"] = config.world_file.string();
  run["world_hash"] = content_hash(world_text);
  run["holdout_override"] = o.holdout;
  run["trials"] = config.trials;
  run["kernel"] = config.kernel == KernelChoice::fitted ? "fitted" : "fixed";
  run["jobs"] = o.jobs;
  run["mpi_ranks"] = pool ? pool->size() : 1;
  run["decision_period_s"] = scenario->modia.decision_period_s;
  if (config.solver != "qmdp") run["solver"] = config.solver;  // qmdp: run.json as before
  run["count"] = planner::count_source_name(config.count);
  run["exploration"] = config.exploration;
  run["prior_step_s"] = config.prior_step_s;
  run["planner_step_s"] = config.planner_step_s;
  {
    // What the learner counted: the action mix and the blocking mix of the training data.
    const auto& m = result.training_mix;
    const double n = m.transitions > 0 ? m.transitions : 1;
    nlohmann::ordered_json mix;
    mix["transitions"] = m.transitions;
    mix["action_share"] = {{"stop", m.per_action[0] / n}, {"edge", m.per_action[1] / n}, {"go", m.per_action[2] / n}};
    mix["blocking_yes_share"] = m.blocking_yes / n;
    run["training_data"] = mix;
  }
  run["wall_seconds"] = wall;
  for (const auto& t : result.timings)
    run["stages"].push_back({{"stage", t.stage},
                             {"seconds", t.seconds},
                             {"episodes_run", t.episodes_run},
                             {"episodes_cached", t.episodes_cached}});
  write_file_atomic(fs::path(o.out) / "run.json", run.dump(2) + "\n");

  fs::path report;
  if (!o.no_report) {
    render::ReportOptions rep;
    rep.results = o.out;
    rep.html = fs::path(o.out) / "report.html";
    rep.snapshots = snapshots_of(scenario);
    rep.viewer = viewer_of(config.world_file.string());
    rep.snapshot_seed = config.first_trial_seed;
    report = render::write_report(rep).front();
  }
  std::cout << "efsim experiment: done in " << std::fixed;
  std::cout.precision(1);
  std::cout << wall << " s";
  for (const auto& t : result.timings) std::cout << "; " << t.stage << " " << t.seconds << " s";
  std::cout << "\n  table:   " << (fs::path(o.out) / "table1.md").string() << "\n"
            << "  trials:  " << (fs::path(o.out) / "trials.csv").string() << "\n"
            << "  claims:  " << (fs::path(o.out) / "summary.json").string() << "\n"
            << "  models:  " << (fs::path(o.out) / "models").string() << "/\n";
  if (!report.empty()) std::cout << "  report:  " << report.string() << "\n";
  if (config.holdouts.size() == 1)
    std::cout << "  every holdout: efsim experiment --holdout all --trials 30 (its results: README, \"Results on this "
                 "machine\")\n";
}

struct ReportOpts {
  std::string results, out, world;
  std::uint64_t seed = 0;
};

void run_report(const ReportOpts& o) {
  render::ReportOptions rep;
  rep.results = o.results;
  rep.html = o.out.empty() ? fs::path(o.results) / "report.html" : fs::path(o.out);
  planner::refuse_directory(rep.html);  // before any work: nothing is left behind
  if (!o.world.empty()) {
    rep.snapshots = snapshots_of(std::make_shared<const agents::Scenario>(worlds::load_world(o.world)));
    rep.viewer = viewer_of(o.world);
  }
  rep.snapshot_seed = o.seed;
  const auto files = render::write_report(rep);
  for (const auto& f : files) std::cout << f.string() << "\n";
}

}  // namespace

void register_experiment_commands(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Run the paper's experiment (Table I) end to end: training episodes in every environment on\n"
      "the prior model, one learned model per environment, the Experience Filter and its baselines\n"
      "at the held-out environment for each training effort, evaluation trials, and the result\n"
      "files (table1.md/.csv, trials.csv, summary.json, models/). Resumable: rerunning the same\n"
      "command after an interruption reuses every finished stage (cached under OUT/cache, keyed by\n"
      "content) and gives identical results.");
  cmd->add_option("--config", o->config,
                  "Experiment config (XML); default worlds/table1.xml, the paper's protocol");
  cmd->add_option("--out", o->out, "Results folder")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Parallel episodes; 0 = every core")->capture_default_str()->check(whole_number(0, " (0 = every core)"));
  cmd->add_option("--holdout", o->holdout,
                  "Override the held-out environment: VIS-DENSITY-BEHAVIOR, or 'all' for every training\n"
                  "environment in turn (the world's environments: the 18 by default), each against the other training environments");
  cmd->add_option("--trials", o->trials, "Override the trials per cell (seeds first_seed..first_seed+N-1)")
      ->check(whole_number(1));
  cmd->add_option("--kernel", o->kernel,
                  "fixed: the gaussian kernel with the config's lengthscale (paper: 1); fitted: also report\n"
                  "the filter with the lengthscale fitted by leave-one-environment-out likelihood")
      ->check(CLI::IsMember({"fixed", "fitted"}));
  cmd->add_flag("--per-axis", o->per_axis, "With --kernel fitted: fit one lengthscale per axis");
  add_solver_option(cmd, o->solver);
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_flag("--no-report", o->no_report, "Skip the HTML report (OUT/report.html)");
  cmd->callback([o] { run(*o); });

  auto r = std::make_shared<ReportOpts>();
  CLI::App* rep = app.add_subcommand(
      "report",
      "Write one offline HTML page from an experiment's results folder: the results table and\n"
      "verdicts, charts of each metric against training effort per method with error bars, policy\n"
      "maps of the prior, Experience Filter and explicitly trained models, and (with --world)\n"
      "snapshots of a sample episode per method. Pictures go in a folder beside the page.");
  rep->add_option("--results", r->results, "The folder efsim experiment wrote")->required()->check(CLI::ExistingDirectory);
  rep->add_option("--out", r->out, "The page to write; default RESULTS/report.html");
  rep->add_option("--world", r->world, "World file for the sample-episode snapshots (omit: no snapshots)")
      ->check(CLI::ExistingFile);
  rep->add_option("--seed", r->seed, "Seed of the sample episode")->capture_default_str()->check(seed_number());
  rep->callback([r] { run_report(*r); });
}

}  // namespace efsim::cli
