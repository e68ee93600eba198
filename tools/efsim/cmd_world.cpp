// efsim subcommands of the "world" group: run (one episode -> episode.json +
// trace.csv) and generate (many episodes -> histories + metrics.csv).
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "agents/episode.h"
#include "agents/episode_io.h"
#include "planner/history_io.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "tools/efsim/commands.h"
#include "worlds/world_file.h"

namespace efsim::cli {
namespace {

struct LoadedModel {
  planner::Pomdp pomdp;
  planner::QmdpPolicy policy;
  std::string label;  // "prior" or the path
};

std::shared_ptr<LoadedModel> load_model(const std::string& path) {
  auto m = std::make_shared<LoadedModel>();
  m->pomdp = path.empty() ? planner::make_stop_uncontrolled() : planner::load_model_pomdp(path);
  m->policy = planner::solve_qmdp(m->pomdp);
  m->label = path.empty() ? "prior" : path;
  return m;
}

struct RunArgs {
  std::string world = "worlds/t_intersection.xml", env = "no-low-normal", model, policy = "modia", out;
  std::uint64_t seed = 0;
};

struct GenerateArgs {
  std::string world = "worlds/t_intersection.xml", env = "all", seeds = "0..100", model, policy = "modia", out;
  int jobs = 0;
};

void run_command(const RunArgs& a) {
  const auto scenario = worlds::load_world(a.world);
  const auto env = agents::select_environment(scenario, a.env);
  const auto policy = agents::parse_ego_policy(a.policy);
  const auto model = load_model(a.model);
  agents::EpisodeOptions opt;
  opt.policy = policy;
  const auto r = agents::run_episode(scenario, env, a.seed, model->pomdp, model->policy, opt);
  std::filesystem::create_directories(a.out);
  const std::filesystem::path dir(a.out);
  agents::write_file_atomic(dir / "trace.csv", agents::trace_csv(r));
  agents::write_file_atomic(dir / "episode.json", agents::episode_json(r, a.world, model->label, policy));
  std::printf("%s seed %llu (%s): %s after %.2f s, min distance %.2f m, discomfort %.2f, time taken %.2f s\n",
              r.env.c_str(), static_cast<unsigned long long>(r.seed), agents::ego_policy_name(policy),
              agents::outcome_name(r.outcome), r.metrics.total_time, r.metrics.min_distance, r.metrics.discomfort,
              r.metrics.time_taken);
}

std::vector<std::string> split_envs(const agents::Scenario& sc, const std::string& text) {
  if (text == "all") return agents::environment_names(sc);
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (const auto& e : out) agents::select_environment(sc, e);  // validates (throws)
  return out;
}

void generate_command(const GenerateArgs& a) {
  const auto scenario = worlds::load_world(a.world);
  const auto envs = split_envs(scenario, a.env);
  const auto seeds = agents::parse_seed_range(a.seeds);
  const auto policy = agents::parse_ego_policy(a.policy);
  if (a.jobs < 0) throw std::invalid_argument("jobs: must be >= 0 (0 = all cores), got " + std::to_string(a.jobs));
  const auto model = load_model(a.model);
  std::vector<agents::EnvSelection> selections;
  for (const auto& e : envs) selections.push_back(agents::select_environment(scenario, e));

  const long total = static_cast<long>(envs.size() * seeds.size());
  std::vector<agents::EpisodeResult> results(total);
  std::vector<std::string> errors(total);
  const int jobs = a.jobs > 0 ? a.jobs : omp_get_num_procs();
  const bool progress = isatty(STDERR_FILENO);
  std::atomic<long> done{0};
  agents::EpisodeOptions opt;
  opt.policy = policy;
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
  for (long i = 0; i < total; ++i) {
    const auto& env = selections[i / seeds.size()];
    try {
      results[i] = agents::run_episode(scenario, env, seeds[i % seeds.size()], model->pomdp, model->policy, opt);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    const long n = ++done;
    if (progress && (n % 10 == 0 || n == total)) {
#pragma omp critical(efsim_progress)
      std::fprintf(stderr, "\rgenerate: %ld/%ld episodes", n, total);
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error(e);

  std::filesystem::create_directories(a.out);
  const std::filesystem::path dir(a.out);
  std::size_t goals = 0, collisions = 0;
  for (std::size_t k = 0; k < envs.size(); ++k) {
    std::vector<planner::EpisodeHistory> hist;
    for (std::size_t j = 0; j < seeds.size(); ++j) hist.push_back(results[k * seeds.size() + j].history);
    planner::write_histories(planner::histories_path(dir, envs[k]), hist);
  }
  for (const auto& r : results) {
    goals += r.outcome == agents::Outcome::goal;
    collisions += r.outcome == agents::Outcome::collision;
  }
  agents::write_file_atomic(dir / "metrics.csv", agents::metrics_csv(results));
  std::printf("generated %ld episodes (%zu environments x %zu seeds, %s, model %s): %zu goal, %zu collision -> %s\n",
              total, envs.size(), seeds.size(), agents::ego_policy_name(policy), model->label.c_str(), goals,
              collisions, a.out.c_str());
}

}  // namespace

void register_world_commands(CLI::App& app) {
  {
    auto args = std::make_shared<RunArgs>();
    auto* c = app.add_subcommand("run", "Run one closed-loop episode; write OUT/episode.json and OUT/trace.csv");
    c->add_option("--world", args->world, "World file (XML, schema in worlds/README.md)")->capture_default_str();
    c->add_option("--env", args->env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")->capture_default_str();
    c->add_option("--seed", args->seed, "Episode seed (with --env fixes every random number)")->capture_default_str();
    c->add_option("--model", args->model, "Model file (JSON) for MODIA; default: the prior model");
    c->add_option("--policy", args->policy, "Ego policy: modia | always-go (ignores rivals, obeys the stop sign)")
        ->capture_default_str();
    c->add_option("--out", args->out, "Output folder (created)")->required();
    c->callback([args] { run_command(*args); });
  }
  {
    auto args = std::make_shared<GenerateArgs>();
    auto* c = app.add_subcommand(
        "generate", "Run many episodes in parallel; write OUT/<env>.hist histories and OUT/metrics.csv");
    c->add_option("--world", args->world, "World file (XML)")->capture_default_str();
    c->add_option("--env", args->env, "Environment name, comma list, or 'all' (the 18)")->capture_default_str();
    c->add_option("--seeds", args->seeds, "Seeds: A..B (inclusive) or A,B,C")->capture_default_str();
    c->add_option("--model", args->model, "Model file (JSON) for MODIA; default: the prior model");
    c->add_option("--policy", args->policy, "Ego policy: modia | always-go")->capture_default_str();
    c->add_option("--jobs", args->jobs, "Parallel episodes (0 = all cores); outputs do not depend on it")
        ->capture_default_str();
    c->add_option("--out", args->out, "Output folder (created)")->required();
    c->callback([args] { generate_command(*args); });
  }
}

}  // namespace efsim::cli
