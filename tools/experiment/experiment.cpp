#include "tools/experiment/experiment.h"

#include "planner/solver_registry.h"

#include <omp.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "planner/environment.h"
#include "planner/experience_filter.h"
#include "planner/history_io.h"
#include "planner/kernel_fit.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "planner/prior_rescale.h"
#include "planner/transition_counts.h"
#include "tools/experiment/files.h"
#include "tools/experiment/interrupt.h"
#include "tools/experiment/progress.h"
#include "tools/experiment/results.h"
#include "tools/experiment/trial_csv.h"

namespace efsim::experiment {
namespace fs = std::filesystem;
using planner::Environment;
using planner::ModelFile;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (auto x : seeds) s += std::to_string(x) + ",";
  return s;
}

void log_line(const RunOptions& o, const std::string& line) {
  if (o.log) *o.log << line << "\n" << std::flush;
}

int thread_count(const RunOptions& o) { return o.jobs > 0 ? o.jobs : omp_get_num_procs(); }

// Runs fn(i) for i in [0, n) on `jobs` threads; stops early (and rethrows)
// on an exception or an interrupt. Results are written by index, so the
// order of outputs never depends on the thread count.
template <class Fn>
void parallel_for(std::size_t n, int jobs, Progress& progress, Fn&& fn) {
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1) num_threads(jobs)
  for (std::size_t i = 0; i < n; ++i) {
    bool skip = false;
#pragma omp critical(efsim_experiment_error)
    skip = error != nullptr || interrupt_requested();
    if (skip) continue;
    try {
      fn(i);
      progress.add();
    } catch (...) {
#pragma omp critical(efsim_experiment_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  throw_if_interrupted();
}

// One batch of episodes: through options.batch when set (the MPI ranks),
// else on this process's threads. Result i is seeds[i]'s, either way.
std::vector<EpisodeRun> run_batch(const EpisodeBatch& b, const EpisodeFn& episode, const RunOptions& o, int jobs,
                                  Progress& progress) {
  if (o.batch) {
    auto runs = o.batch(b);
    progress.add(runs.size());
    throw_if_interrupted();
    return runs;
  }
  std::vector<EpisodeRun> runs(b.seeds.size());
  parallel_for(b.seeds.size(), jobs, progress, [&](std::size_t i) {
    runs[i] = episode(b.env, b.seeds[i], *b.model, *b.policy, b.exploration, b.record_beliefs);
  });
  return runs;
}

struct Solved {
  planner::Pomdp pomdp;
  planner::AlphaPolicy policy;
};

Solved solve(planner::Pomdp pomdp, const std::string& solver) {
  Solved s{std::move(pomdp), {}};
  s.policy = planner::solve_policy(solver, s.pomdp).policy;
  return s;
}

std::string metrics_file_text(const std::vector<std::uint64_t>& seeds, const std::vector<TrialMetrics>& m) {
  std::string text = "seed," + metrics_csv_columns() + "\n";
  for (std::size_t i = 0; i < seeds.size(); ++i)
    text += std::to_string(seeds[i]) + "," + metrics_csv_fields(m[i]) + "\n";
  return text;
}

std::vector<TrialMetrics> read_metrics_file(const fs::path& path, const std::vector<std::uint64_t>& seeds) {
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);  // header
  std::vector<TrialMetrics> out;
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    const auto f = split_csv_line(line);
    if (f.empty() || out.size() >= seeds.size() || f[0] != std::to_string(seeds[out.size()]))
      throw std::runtime_error(path.string() + ":" + std::to_string(n) + ": cached trial does not match its seed list");
    out.push_back(parse_metrics_fields(f, 1, path.string(), n));
  }
  if (out.size() != seeds.size()) throw std::runtime_error(path.string() + ": cached stage is incomplete");
  return out;
}

// The greedy action at each point-mass belief (one per state).
std::vector<int> greedy_actions(const planner::BeliefPolicy& policy) {
  std::vector<int> out(planner::kNumStates);
  std::vector<double> b(planner::kNumStates, 0.0);
  for (int s = 0; s < planner::kNumStates; ++s) {
    b[static_cast<std::size_t>(s)] = 1;
    out[static_cast<std::size_t>(s)] = policy.action(b);
    b[static_cast<std::size_t>(s)] = 0;
  }
  return out;
}

struct Cell {
  std::string method;
  int effort = 0;
  ModelFile model;
};

}  // namespace

ExperimentResult run_experiment(const ExperimentConfig& config, const EpisodeFn& episode,
                                const std::string& world_text, const RunOptions& options) {
  ExperimentResult result;
  const int jobs = thread_count(options);
  // The build is part of the key: a rebuilt efsim may simulate differently.
  const std::string version = std::string(EFSIM_VERSION) + " " + options.build_id;
  // The world's bytes plus what the config changes about the episodes.
  const std::string solver = config.solver.empty() ? "qmdp" : config.solver;
  // qmdp adds nothing, so the caches of before stay valid.
  const std::string world_key =
      content_hash(world_text + "\ndecision_period_s=" + format_double(config.decision_period_s) +
                   (solver == "qmdp" ? std::string() : "\nsolver=" + solver));
  // The prior model: the SPEC's numbers, converted to the planner's step when
  // the config says which step they describe (issue 9, item 1).
  planner::StopUncontrolledParams prior_params;
  if (config.prior_step_s > 0) {
    if (!(config.planner_step_s > 0))
      throw std::invalid_argument("<training prior_step_s>: the planner's step is unknown (planner_step_s not set)");
    prior_params = planner::rescale_transitions(prior_params, config.planner_step_s / config.prior_step_s);
  }
  // Training episodes run MODIA on the prior, so its parameters are part of their key.
  const std::string explore_key = "\nexploration=" + format_double(config.exploration) +
                                  (config.prior_step_s > 0 ? "\nprior=" + nlohmann::json(prior_params).dump() : "");
  const fs::path cache = options.out / "cache";
  for (const char* sub : {"training", "evaluation"}) {
    fs::create_directories(cache / sub);
    remove_stale_temporaries(cache / sub);
  }
  fs::create_directories(options.out / "models" / "learned");
  remove_stale_temporaries(options.out);
  remove_stale_temporaries(options.out / "models" / "learned");

  for (const auto& h : config.holdouts)
    for (int e : config.efforts) {
      const auto others = std::count_if(config.training_envs.begin(), config.training_envs.end(),
                                        [&](const Environment& x) { return !(x == h); });
      if (e > others)
        throw std::invalid_argument("training effort " + std::to_string(e) + " needs " + std::to_string(e) +
                                    " training environments besides the holdout " +
                                    config.environments.name(h) + ", have " + std::to_string(others));
    }

  // --- Stage 1: training episodes on the prior model ------------------------
  const Solved prior = solve(planner::make_stop_uncontrolled(prior_params), solver);
  std::map<std::string, ModelFile> learned;
  {
    const auto t0 = Clock::now();
    StageTiming timing{"training", 0, 0, 0};
    std::vector<std::pair<Environment, std::string>> todo;  // (env, key)
    for (const auto& env : config.training_envs) {
      const std::string name = config.environments.name(env);
      const std::string key = content_hash(version + "\ntraining\n" + world_key + "\n" + name + "\n" +
                                           seeds_text(config.training_seeds) + explore_key);
      todo.emplace_back(env, key);
    }
    std::size_t to_run = 0;
    for (const auto& [env, key] : todo)
      if (!fs::exists(cache / "training" / (config.environments.name(env) + "-" + key + ".hist")))
        to_run += config.training_seeds.size();
    Progress progress(options.log, options.terminal, "training", to_run, "episodes");
    for (const auto& [env, key] : todo) {
      const std::string name = config.environments.name(env);
      const fs::path hist = cache / "training" / (name + "-" + key + ".hist");
      const fs::path metrics = cache / "training" / (name + "-" + key + ".csv");
      std::vector<planner::EpisodeHistory> histories;
      if (fs::exists(hist) && fs::exists(metrics)) {
        histories = planner::read_histories(hist);
        timing.episodes_cached += histories.size();
      } else {
        const auto& seeds = config.training_seeds;
        auto runs = run_batch({name, seeds, &prior.pomdp, &prior.policy, config.exploration, false}, episode,
                              options, jobs, progress);
        std::vector<TrialMetrics> m;
        for (auto& r : runs) {
          m.push_back(r.metrics);
          histories.push_back(std::move(r.history));
        }
        // Metrics first, histories last: the .hist file marks the stage done.
        write_file_atomic(metrics, metrics_file_text(seeds, m));
        planner::write_histories(hist, histories);
        timing.episodes_run += seeds.size();
      }
      planner::TransitionCounts counts;
      planner::count_histories(counts, histories, config.count);
      for (const auto& [k, v] : counts.entries()) {
        result.training_mix.transitions += v;
        result.training_mix.per_action[k.a] += v;
        if (planner::StateTuple::from_index(k.s).blocking)
          result.training_mix.blocking_yes += v;
      }
      learned.emplace(name, ModelFile::learned(config.environments, name, counts, config.prior_count, prior_params));
    }
    progress.finish();
    timing.seconds = seconds_since(t0);
    result.timings.push_back(timing);
  }

  // --- Stage 2: one learned model per environment ---------------------------
  {
    const auto t0 = Clock::now();
    for (const auto& [name, model] : learned) {
      const fs::path p = options.out / "models" / "learned" / (name + ".json");
      planner::save_model(p.string(), model);
      result.files.push_back(p);
    }
    result.timings.push_back({"learning", seconds_since(t0), 0, 0});
    log_line(options, "[learning] " + std::to_string(learned.size()) + " models in models/learned/");
  }

  // --- Stage 3: evaluation at each held-out environment ---------------------
  {
    const auto t0 = Clock::now();
    StageTiming timing{"evaluation", 0, 0, 0};
    std::vector<std::uint64_t> trial_seeds;
    for (int i = 0; i < config.trials; ++i) trial_seeds.push_back(config.first_trial_seed + static_cast<std::uint64_t>(i));

    struct Job {
      std::string holdout;
      Cell cell;
      std::string key;
    };
    std::vector<Job> jobs_list;
    std::string fits_csv = "holdout,effort,lengthscales,log_likelihood,skipped_entries\n";
    for (const auto& h : config.holdouts) {
      const std::string hname = config.environments.name(h);
      std::vector<Environment> candidates;
      for (const auto& e : config.training_envs)
        if (!(e == h)) candidates.push_back(e);
      std::vector<Cell> cells;
      for (int e : config.efforts) {
        const auto chosen = config.environments.farthest(h, candidates, e);
        std::vector<ModelFile> sources;
        for (const auto& c : chosen) sources.push_back(learned.at(config.environments.name(c)));
        planner::FilterOptions ef;
        ef.sigma = config.sigma;
        ef.lengthscales = {config.lengthscale};
        cells.push_back({kExperienceFilter, e, planner::experience_filter(sources, hname, ef).model});
        if (config.coverage_aware) {
          planner::FilterOptions cov = ef;
          cov.method = planner::FilterMethod::gaussian_counts;
          cells.push_back({kExperienceFilterCounts, e, planner::experience_filter(sources, hname, cov).model});
        }
        if (config.kernel == KernelChoice::fitted) {
          // Leave-one-out needs two environments; with one the filter is that
          // environment's model whatever ℓ is, so the config's ℓ stands.
          planner::FilterOptions fitted = ef;
          std::string ls = "not fitted (E < 2)", ll;
          std::string skipped;
          if (sources.size() >= 2) {
            planner::KernelFitOptions fo;
            fo.per_axis = config.per_axis_fit;
            const auto fit = planner::fit_lengthscale(sources, config.environments.coordinates(h), fo);
            fitted.lengthscales = fit.lengthscales;
            ls.clear();
            for (double l : fit.lengthscales) ls += (ls.empty() ? "" : " ") + format_double(l);
            ll = format_double(fit.log_likelihood);
            skipped = std::to_string(fit.skipped_entries);
          }
          fits_csv += hname + "," + std::to_string(e) + "," + ls + "," + ll + "," + skipped + "\n";
          cells.push_back({kExperienceFilterFitted, e, planner::experience_filter(sources, hname, fitted).model});
        }
        planner::FilterOptions entire;
        entire.method = config.entire == EntireVariant::pooled ? planner::FilterMethod::entire_pooled
                                                               : planner::FilterMethod::entire_mean;
        cells.push_back({kEntireDataset, e, planner::experience_filter(sources, hname, entire).model});
        planner::FilterOptions nn;
        nn.method = planner::FilterMethod::nearest;
        cells.push_back({kNearestNeighbour, e, planner::experience_filter(sources, hname, nn).model});
      }
      const auto own = learned.find(hname);
      if (own == learned.end())
        throw std::invalid_argument("explicit training at " + hname +
                                    " needs it among the training environments");
      cells.push_back({kExplicitTraining, 0, own->second});
      // The prior with no data: its posterior mean is the prior T exactly.
      cells.push_back({kPrior, 0, ModelFile::learned(config.environments, hname, planner::TransitionCounts{}, config.prior_count, prior_params)});
      fs::create_directories(options.out / "models" / hname);
      fs::create_directories(cache / "evaluation" / hname);
      remove_stale_temporaries(options.out / "models" / hname);
      remove_stale_temporaries(cache / "evaluation" / hname);
      for (auto& cell : cells) {
        const std::string text = planner::model_to_json_text(cell.model);
        const std::string cell_name = cell.method + (cell.effort ? "-E" + std::to_string(cell.effort) : "");
        const fs::path mp = options.out / "models" / hname / (cell_name + ".json");
        write_file_atomic(mp, text);
        result.files.push_back(mp);
        const std::string key = content_hash(version + "\nevaluation\n" + world_key + "\n" + hname + "\n" +
                                             seeds_text(trial_seeds) + "\n" + text);
        jobs_list.push_back({hname, std::move(cell), cell_name + "-" + key});
      }
    }
    if (config.kernel == KernelChoice::fitted) {
      write_file_atomic(options.out / "kernel_fits.csv", fits_csv);
      result.files.push_back(options.out / "kernel_fits.csv");
    }
    // Every cell's model is solved once (in parallel); every (cell, seed)
    // episode not cached runs in one parallel loop, so 2 threads never idle at
    // the end of a 15- or 30-seed cell, and the prior's evaluation episodes
    // record the DC beliefs the agreement needs (no second run of them unless
    // the prior's cell came from the cache). A cell's cache file is written
    // when its last episode ends, so an interrupt keeps every finished cell.
    const std::size_t n_jobs = jobs_list.size(), n_seeds = trial_seeds.size();
    std::vector<std::optional<Solved>> solved(n_jobs);
    {
      Progress quiet(nullptr, false, "solve", 0, "models");
      parallel_for(n_jobs, jobs, quiet, [&](std::size_t j) { solved[j].emplace(solve(planner::to_pomdp(jobs_list[j].cell.model), solver)); });
    }
    const auto cache_file = [&](const Job& j) { return cache / "evaluation" / j.holdout / (j.key + ".csv"); };
    std::vector<std::vector<TrialMetrics>> metrics(n_jobs);
    std::vector<char> cached(n_jobs, 0);
    std::vector<std::pair<std::size_t, std::size_t>> tasks;  // (job, seed index)
    for (std::size_t j = 0; j < n_jobs; ++j) {
      if (fs::exists(cache_file(jobs_list[j]))) {
        metrics[j] = read_metrics_file(cache_file(jobs_list[j]), trial_seeds);
        timing.episodes_cached += metrics[j].size();
        cached[j] = 1;
        continue;
      }
      metrics[j].resize(n_seeds);
      for (std::size_t i = 0; i < n_seeds; ++i) tasks.emplace_back(j, i);
    }
    // Beliefs visited in the prior's episodes: [job][seed] -> every DC belief after each planner step.
    std::vector<std::vector<std::vector<std::vector<double>>>> beliefs(n_jobs);
    for (std::size_t j = 0; j < n_jobs; ++j)
      if (jobs_list[j].cell.method == kPrior) {
        beliefs[j].resize(n_seeds);
        if (cached[j])
          for (std::size_t i = 0; i < n_seeds; ++i) tasks.emplace_back(j, i);  // rerun to record the beliefs
      }
    {
      Progress progress(options.log, options.terminal, "evaluation", tasks.size(), "episodes");
      std::vector<std::size_t> remaining(n_jobs, 0);
      for (const auto& [j, i] : tasks) remaining[j] += cached[j] ? 0 : 1;
      const auto take = [&](std::size_t j, std::size_t i, EpisodeRun run) {
        const bool record = jobs_list[j].cell.method == kPrior;
        if (record) beliefs[j][i] = std::move(run.beliefs);
        if (cached[j]) return;
        metrics[j][i] = run.metrics;
        bool last = false;
#pragma omp critical(efsim_experiment_cells)
        last = --remaining[j] == 0;
        if (last) write_file_atomic(cache_file(jobs_list[j]), metrics_file_text(trial_seeds, metrics[j]));
      };
      if (options.batch) {
        // Under MPI: one batch per cell, its seeds spread over the ranks
        // (tools/experiment/mpi_pool.h); results come back in seed order.
        for (std::size_t j = 0; j < n_jobs; ++j) {
          std::vector<std::size_t> idx;
          for (const auto& [tj, ti] : tasks)
            if (tj == j) idx.push_back(ti);
          if (idx.empty()) continue;
          EpisodeBatch b{jobs_list[j].holdout, {}, &solved[j]->pomdp, &solved[j]->policy, 0.0,
                         jobs_list[j].cell.method == kPrior};
          for (auto i : idx) b.seeds.push_back(trial_seeds[i]);
          auto runs = run_batch(b, episode, options, jobs, progress);
          for (std::size_t k = 0; k < idx.size(); ++k) take(j, idx[k], std::move(runs[k]));
        }
      } else {
        parallel_for(tasks.size(), jobs, progress, [&](std::size_t t) {
          const auto [j, i] = tasks[t];
          const Solved& m = *solved[j];
          take(j, i, episode(jobs_list[j].holdout, trial_seeds[i], m.pomdp, m.policy, 0.0,
                             jobs_list[j].cell.method == kPrior));
        });
      }
      progress.finish();
      for (std::size_t j = 0; j < n_jobs; ++j)
        if (!cached[j]) timing.episodes_run += n_seeds;
    }
    for (std::size_t j = 0; j < n_jobs; ++j)
      for (std::size_t i = 0; i < n_seeds; ++i)
        result.trials.push_back({jobs_list[j].holdout, jobs_list[j].cell.method, jobs_list[j].cell.effort,
                                 trial_seeds[i], metrics[j][i], 0, 0, 0});
    // Agreement: the share of the 192 states (point-mass beliefs) and of the
    // beliefs visited in the prior's episodes on which a cell's greedy QMDP
    // action equals Explicit training's and the prior's.
    std::string agree =
        "holdout,method,effort,agree_explicit,agree_prior,beliefs_visited,agree_explicit_visited,agree_prior_visited\n";
    for (const auto& h : config.holdouts) {
      const std::string hname = config.environments.name(h);
      std::optional<std::size_t> ex, pr;
      for (std::size_t j = 0; j < n_jobs; ++j) {
        if (jobs_list[j].holdout != hname) continue;
        if (jobs_list[j].cell.method == kExplicitTraining) ex = j;
        if (jobs_list[j].cell.method == kPrior) pr = j;
      }
      if (!ex || !pr) continue;
      std::vector<const std::vector<double>*> visited;
      for (const auto& per_seed : beliefs[*pr])
        for (const auto& b : per_seed) visited.push_back(&b);
      const auto greedy_of = [&](std::size_t j) {
        std::vector<int> g = greedy_actions(solved[j]->policy);
        for (const auto* b : visited) g.push_back(solved[j]->policy.action(*b));
        return g;  // 192 states, then the visited beliefs
      };
      const std::vector<int> gex = greedy_of(*ex), gpr = greedy_of(*pr);
      const std::size_t S = planner::kNumStates;
      for (std::size_t j = 0; j < n_jobs; ++j) {
        if (jobs_list[j].holdout != hname) continue;
        const std::vector<int> g = greedy_of(j);
        AgreementRow row{hname, jobs_list[j].cell.method, jobs_list[j].cell.effort, S, 0, 0, visited.size(), 0, 0};
        for (std::size_t k = 0; k < g.size(); ++k) {
          const std::size_t e = g[k] == gex[k], p = g[k] == gpr[k];
          (k < S ? row.states_agree_explicit : row.visited_agree_explicit) += e;
          (k < S ? row.states_agree_prior : row.visited_agree_prior) += p;
        }
        const double nv = static_cast<double>(row.visited);
        // No visited belief (no DC ever): the shares are undefined, left empty.
        agree += hname + "," + row.method + "," + std::to_string(row.effort) + "," +
                 format_double(row.states_agree_explicit / static_cast<double>(S)) + "," +
                 format_double(row.states_agree_prior / static_cast<double>(S)) + "," + std::to_string(row.visited) +
                 "," + (row.visited ? format_double(row.visited_agree_explicit / nv) : "") + "," +
                 (row.visited ? format_double(row.visited_agree_prior / nv) : "") + "\n";
        result.agreement.push_back(std::move(row));
      }
    }
    write_file_atomic(options.out / "agreement.csv", agree);
    result.files.push_back(options.out / "agreement.csv");
    timing.seconds = seconds_since(t0);
    result.timings.push_back(timing);
  }

  // --- Stage 4: normalization, tables, verdicts -----------------------------
  {
    const auto t0 = Clock::now();
    normalize_trials(result.trials);
    const auto written = write_results(config, result.trials, options.out, result.agreement);
    result.files.insert(result.files.end(), written.begin(), written.end());
    result.timings.push_back({"results", seconds_since(t0), 0, 0});
  }
  return result;
}

}  // namespace efsim::experiment
