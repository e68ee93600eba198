// efsim subcommands of the "world" group: run (one episode -> episode.json +
// trace.csv) and generate (many episodes -> histories + metrics.csv).
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "agents/episode.h"
#include "agents/episode_io.h"
#include "planner/history_io.h"
#include "planner/alpha_file.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "planner/atomic_file.h"
#include "tools/efsim/commands.h"
#include "tools/efsim/solver_option.h"
#include "tools/experiment/files.h"
#include "tools/experiment/interrupt.h"
#include "tools/experiment/mpi_pool.h"
#include "tools/experiment/wire.h"
#include "worlds/world_file.h"

namespace efsim::cli {
namespace {

// Seeds per resume unit of `generate` (--batch): its memory is one batch's episodes.
constexpr long kGenerateBatch = 1000;

struct LoadedModel {
  planner::Pomdp pomdp;
  planner::AlphaPolicy policy;
  std::string label;  // "prior" or the path, then " (SOLVER)" unless qmdp
};

std::shared_ptr<LoadedModel> load_model(const std::string& path, const std::string& solver) {
  auto m = std::make_shared<LoadedModel>();
  m->pomdp = path.empty() ? planner::make_stop_uncontrolled() : planner::load_model_pomdp(path);
  m->policy = planner::solve_policy(solver, m->pomdp).policy;
  m->label = path.empty() ? "prior" : path;
  if (solver != "qmdp") m->label += " (" + solver + ")";  // qmdp: the labels of before, byte for byte
  return m;
}

struct RunArgs {
  std::string world = "worlds/t_intersection.xml", env = "no-low-normal", model, policy = "modia", out, solver;
  std::uint64_t seed = 0;
};

struct GenerateArgs {
  std::string world = "worlds/t_intersection.xml", env = "all", seeds = "0..100", model, policy = "modia", out, solver;
  std::string alpha;  // MODIA's policy from this .alpha file instead of a solve
  int jobs = 0;
  long batch = kGenerateBatch;
};

void run_command(const RunArgs& a) {
  const auto scenario = worlds::load_world(a.world);
  const auto env = agents::select_environment(scenario, a.env);
  const auto policy = agents::parse_ego_policy(a.policy);
  const auto model = load_model(a.model, chosen_solver(a.solver, scenario.modia.solver));
  agents::EpisodeOptions opt;
  opt.policy = policy;
  const auto r = agents::run_episode(scenario, env, a.seed, model->pomdp, model->policy, opt);
  std::filesystem::create_directories(a.out);
  const std::filesystem::path dir(a.out);
  agents::write_file_atomic(dir / "trace.csv", agents::trace_csv(r));
  agents::write_file_atomic(dir / "episode.json", agents::episode_json(r, a.world, model->label, policy));
  std::printf("%s seed %llu (%s): %s after %.2f s, min distance %.2f m, discomfort %.2f, time taken %.2f s\n",
              r.env.c_str(), static_cast<unsigned long long>(r.seed), agents::ego_policy_name(policy),
              agents::outcome_text(r).c_str(), r.metrics.total_time, r.metrics.min_distance, r.metrics.discomfort,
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
  for (std::size_t i = 0; i < out.size(); ++i) {
    agents::select_environment(sc, out[i]);  // validates (throws)
    for (std::size_t j = 0; j < i; ++j)
      if (out[j] == out[i])
        throw std::invalid_argument("--env: environment " + out[i] + " is listed twice (items " + std::to_string(j + 1) +
                                    " and " + std::to_string(i + 1) + ")");
  }
  return out;
}

// What generate keeps of an episode: its history, its metrics.csv row and outcome.
struct Generated {
  planner::EpisodeHistory history;
  std::string row;
  agents::Outcome outcome = agents::Outcome::timeout;
};

Generated generated(agents::EpisodeResult r) {
  return {std::move(r.history), agents::metrics_csv_row(r), r.outcome};
}

// MpiPool batch kind of generate: payload = environment index and seed range
// [lo, hi) of this run's lists (every rank parsed the same command line);
// result = the Generated as bytes.
constexpr int kGenerateBatchKind = 2;

std::string encode_generated(const Generated& g) {
  experiment::wire::Writer w;
  std::ostringstream hist;
  planner::write_histories(hist, std::span<const planner::EpisodeHistory>(&g.history, 1));
  w.str(hist.str());
  w.str(g.row);
  w.i64(static_cast<std::int64_t>(g.outcome));
  return w.take();
}

Generated decode_generated(const std::string& bytes) {
  experiment::wire::Reader r(bytes);
  Generated g;
  std::istringstream hist(r.str());
  auto h = planner::read_histories(hist, "generate result message");
  if (h.size() != 1) throw std::runtime_error("generate result message: expected one history");
  g.history = std::move(h.front());
  g.row = r.str();
  g.outcome = static_cast<agents::Outcome>(r.i64());
  return g;
}

void generate_command(const GenerateArgs& a) {
  const auto scenario = worlds::load_world(a.world);
  const auto envs = split_envs(scenario, a.env);
  const auto seeds = agents::parse_seed_range(a.seeds);
  const auto policy = agents::parse_ego_policy(a.policy);
  if (a.jobs < 0) throw std::invalid_argument("jobs: must be >= 0 (0 = all cores), got " + std::to_string(a.jobs));
  const std::string solver = a.alpha.empty() ? chosen_solver(a.solver, scenario.modia.solver) : "alpha";
  const auto model = a.alpha.empty() ? load_model(a.model, solver) : std::make_shared<LoadedModel>();
  if (!a.alpha.empty()) {  // e.g. `model solve --solver pbvi --beliefs-from DIR` (issue 11)
    model->pomdp = a.model.empty() ? planner::make_stop_uncontrolled() : planner::load_model_pomdp(a.model);
    model->policy = planner::read_alpha_file(a.alpha, model->pomdp.num_states(), model->pomdp.num_actions());
    model->label = (a.model.empty() ? std::string("prior") : a.model) + " (" + a.alpha + ")";
  }
  std::vector<agents::EnvSelection> selections;
  for (const auto& e : envs) selections.push_back(agents::select_environment(scenario, e));
  agents::EpisodeOptions opt;
  opt.policy = policy;

  // Under mpirun / srun: rank 0 runs this command and writes every file; the
  // other ranks only run the episodes of its batches (mpi_pool.h).
  const auto pool = experiment::MpiPool::join();
  if (pool) {
    if (a.jobs > 0) pool->set_threads(a.jobs);
    const std::map<int, experiment::MpiPool::Handler> handlers{
        {kGenerateBatchKind, [&](const std::string& payload) -> experiment::MpiPool::TaskFn {
           experiment::wire::Reader r(payload);
           const auto k = static_cast<std::size_t>(r.u64()), lo = static_cast<std::size_t>(r.u64());
           if (k >= selections.size() || lo > seeds.size()) throw std::runtime_error("generate batch message: bad range");
           return [&, k, lo](std::size_t i) {
             if (lo + i >= seeds.size()) throw std::out_of_range("generate batch: seed index out of range");
             return encode_generated(
                 generated(agents::run_episode(scenario, selections[k], seeds[lo + i], model->pomdp, model->policy, opt)));
           };
         }}};
    if (!pool->root()) {
      pool->serve(handlers);
      return;
    }
    pool->set_handlers(handlers);
  }

  // Resumable in batches of kGenerateBatch seeds, so memory stays bounded
  // however many seeds are asked for (issue 10: 0..999999 held one whole
  // environment, 702 MB after 40 s). Batch 0 of an environment goes to
  // OUT/<env>.hist, batch b > 0 to the shard OUT/<env>.partNNNNNN.hist (read
  // after it, in name order); each finished batch leaves its metrics rows in
  // OUT/.generate/<env>-<key>-<b>.csv, keyed by what the episodes depend on,
  // written last. A rerun skips batches whose pair is there; SIGINT/SIGTERM
  // stop at an episode boundary, keep the finished batches and exit 130.
  const std::filesystem::path dir(a.out);
  const std::filesystem::path parts = dir / ".generate";
  std::filesystem::create_directories(parts);
  planner::remove_stale_temporaries(dir);
  planner::remove_stale_temporaries(parts);
  std::string seeds_key;
  for (auto s : seeds) seeds_key += std::to_string(s) + ",";
  const std::string run_key = std::string(EFSIM_VERSION) + " " + experiment::build_id() + "\n" + experiment::read_file(a.world) + "\n" +
                              (a.model.empty() ? std::string("prior") : experiment::read_file(a.model)) + "\n" +
                              a.policy + "\n" + seeds_key + "\nbatch " + std::to_string(a.batch) +
                              (solver == "qmdp" ? std::string() : "\nsolver " + solver) +
                              (a.alpha.empty() ? std::string() : "\n" + experiment::read_file(a.alpha));
  const long total = static_cast<long>(envs.size() * seeds.size());
  const int jobs = a.jobs > 0 ? a.jobs : omp_get_num_procs();
  const bool progress = isatty(STDERR_FILENO);
  std::atomic<long> done{0};
  // metrics.csv is streamed to its temporary and renamed at the end.
  const auto metrics_path = dir / "metrics.csv";
  const auto metrics_tmp = planner::temporary_sibling(metrics_path);
  planner::refuse_directory(metrics_path);
  std::ofstream metrics(metrics_tmp, std::ios::binary | std::ios::trunc);
  if (!metrics) throw std::runtime_error(metrics_path.string() + ": cannot open for writing");
  struct RemoveTmp {
    std::filesystem::path p;
    bool keep = false;
    ~RemoveTmp() {
      std::error_code ec;
      if (!keep) std::filesystem::remove(p, ec);
    }
  } remove_tmp{metrics_tmp};
  metrics << agents::metrics_csv_header();
  std::size_t goals = 0, collisions = 0, reused = 0;
  const auto batch = static_cast<std::size_t>(a.batch);
  const std::size_t n_batches = (seeds.size() + batch - 1) / batch;
  experiment::InterruptGuard guard;
  auto shard = [&](const std::string& env, std::size_t b) {
    char name[32];
    std::snprintf(name, sizeof name, "part%06zu", b);
    return b == 0 ? planner::histories_path(dir, env) : planner::histories_path(dir, env, name);
  };
  for (std::size_t k = 0; k < envs.size(); ++k) {
    // Shards of an earlier, longer run would be read as this run's episodes.
    std::error_code ec;
    for (std::size_t b = n_batches;; ++b) {
      if (!std::filesystem::remove(shard(envs[k], b), ec)) break;
    }
    const std::string env_key = experiment::content_hash(run_key + envs[k]);
    for (std::size_t b = 0; b < n_batches; ++b) {
      const std::size_t lo = b * batch, hi = std::min(seeds.size(), lo + batch);
      const auto part = parts / (envs[k] + "-" + env_key +
                                 (b == 0 ? std::string() : "-" + std::to_string(b)) + ".csv");
      const auto hist_path = shard(envs[k], b);
      if (std::filesystem::exists(part) && std::filesystem::exists(hist_path)) {
        const std::string text = experiment::read_file(part);
        metrics << text;
        for (std::size_t at = text.find(",goal,"); at != std::string::npos; at = text.find(",goal,", at + 1)) ++goals;
        for (std::size_t at = text.find(",collision,"); at != std::string::npos; at = text.find(",collision,", at + 1))
          ++collisions;
        reused += hi - lo;
        done += static_cast<long>(hi - lo);
        continue;
      }
      const long n_seeds = static_cast<long>(hi - lo);
      std::vector<Generated> results(hi - lo);
      if (pool) {
        experiment::wire::Writer w;
        w.u64(k);
        w.u64(lo);
        const auto bytes = pool->map(kGenerateBatchKind, w.take(), hi - lo);
        for (std::size_t i = 0; i < bytes.size(); ++i) results[i] = decode_generated(bytes[i]);
        const long n = done += n_seeds;
        if (progress) std::fprintf(stderr, "\rgenerate: %ld/%ld episodes", n, total);
      } else {
        std::vector<std::string> errors(hi - lo);
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
        for (long i = 0; i < n_seeds; ++i) {
          if (experiment::interrupt_requested()) continue;
          try {
            results[i] = generated(
                agents::run_episode(scenario, selections[k], seeds[lo + i], model->pomdp, model->policy, opt));
          } catch (const std::exception& e) {
            errors[i] = e.what();
          }
          const long n = ++done;
          if (progress && (n % 10 == 0 || n == total)) {
#pragma omp critical(efsim_progress)
            std::fprintf(stderr, "\rgenerate: %ld/%ld episodes", n, total);
          }
        }
        for (const auto& e : errors)
          if (!e.empty()) throw std::runtime_error(e);
      }
      if (experiment::interrupt_requested()) {
        if (progress) std::fprintf(stderr, "\n");
        throw ExitError(130, "generate: interrupted after " + std::to_string(b) + " of " + std::to_string(n_batches) +
                                 " batches of " + envs[k] + "; rerun the same command to resume");
      }
      std::vector<planner::EpisodeHistory> hist;
      std::string env_rows;
      for (auto& r : results) {
        hist.push_back(std::move(r.history));
        env_rows += r.row;
        goals += r.outcome == agents::Outcome::goal;
        collisions += r.outcome == agents::Outcome::collision;
      }
      planner::write_histories(hist_path, hist);
      agents::write_file_atomic(part, env_rows);  // last: marks the batch done
      metrics << env_rows;
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  if (reused) std::fprintf(stderr, "generate: %zu episodes reused from an earlier run in %s\n", reused, a.out.c_str());
  metrics.close();
  if (!metrics) throw std::runtime_error(metrics_path.string() + ": write failed");
  planner::move_into_place(metrics_tmp, metrics_path);
  remove_tmp.keep = true;
  std::printf("generated %ld episodes (%zu environments x %zu seeds, %s, model %s): %zu goal, %zu collision -> %s\n",
              total, envs.size(), seeds.size(), agents::ego_policy_name(policy), model->label.c_str(), goals,
              collisions, a.out.c_str());
}

}  // namespace

void register_world_commands(CLI::App& app) {
  {
    auto args = std::make_shared<RunArgs>();
    auto* c = app.add_subcommand("run", "Run one closed-loop episode; write OUT/episode.json and OUT/trace.csv");
    auto* world = c->add_option("--world", args->world, "World file (XML, schema in worlds/README.md)")->capture_default_str();
    c->add_option("--env", args->env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")->capture_default_str();
    c->add_option("--seed", args->seed, "Episode seed (with --env fixes every random number)")->capture_default_str()->check(seed_number());
    c->add_option("--model", args->model, "Model file (JSON) for MODIA; default: the prior model");
    add_solver_option(c, args->solver);
    c->add_option("--policy", args->policy, "Ego policy: modia | always-go (ignores rivals, obeys the stop sign)")
        ->capture_default_str();
    c->add_option("--out", args->out, "Output folder (created)")->required();
    c->callback([args, world] {
      if (!world->count()) args->world = shipped_world_file("t_intersection.xml");
      run_command(*args);
    });
  }
  {
    auto args = std::make_shared<GenerateArgs>();
    auto* c = app.add_subcommand(
        "generate", "Run many episodes in parallel; write OUT/<env>.hist histories and OUT/metrics.csv");
    auto* world = c->add_option("--world", args->world, "World file (XML)")->capture_default_str();
    c->add_option("--env", args->env, "Environment name, comma list, or 'all' (every environment of the world: the shipped world's 18)")->capture_default_str();
    c->add_option("--seeds", args->seeds, "Seeds: A..B (inclusive) or A,B,C")->capture_default_str();
    c->add_option("--model", args->model, "Model file (JSON) for MODIA; default: the prior model");
    auto* solver_opt = add_solver_option(c, args->solver);
    c->add_option("--alpha", args->alpha,
                  "MODIA's policy from this .alpha file (e.g. efsim model solve --solver pbvi --beliefs-from DIR) "
                  "instead of solving the model")
        ->check(CLI::ExistingFile)
        ->excludes(solver_opt);
    c->add_option("--policy", args->policy, "Ego policy: modia | always-go")->capture_default_str();
    c->add_option("--jobs", args->jobs, "Parallel episodes (0 = all cores); outputs do not depend on it")
        ->capture_default_str()
        ->check(whole_number(0, " (0 = every core)"));
    c->add_option("--batch", args->batch,
                  "Seeds per resume unit: memory holds one batch; batch b > 0 goes to OUT/<env>.partNNNNNN.hist")
        ->capture_default_str()
        ->check(whole_number(1));
    c->add_option("--out", args->out, "Output folder (created)")->required();
    c->callback([args, world] {
      if (!world->count()) args->world = shipped_world_file("t_intersection.xml");
      generate_command(*args);
    });
  }
}

}  // namespace efsim::cli
