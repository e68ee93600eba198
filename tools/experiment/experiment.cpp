#include "tools/experiment/experiment.h"

#include "planner/solver_registry.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "planner/environment.h"
#include "planner/experience_filter.h"
#include "planner/history_io.h"
#include "planner/kernel_fit.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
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
  const std::string explore_key = "\nexploration=" + format_double(config.exploration);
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
                                    planner::environment_name(h) + ", have " + std::to_string(others));
    }

  // --- Stage 1: training episodes on the prior model ------------------------
  const planner::StopUncontrolledParams prior_params;
  const Solved prior = solve(planner::make_stop_uncontrolled(prior_params), solver);
  std::map<std::string, ModelFile> learned;
  {
    const auto t0 = Clock::now();
    StageTiming timing{"training", 0, 0, 0};
    std::vector<std::pair<Environment, std::string>> todo;  // (env, key)
    for (const auto& env : config.training_envs) {
      const std::string name = planner::environment_name(env);
      const std::string key = content_hash(version + "\ntraining\n" + world_key + "\n" + name + "\n" +
                                           seeds_text(config.training_seeds) + explore_key);
      todo.emplace_back(env, key);
    }
    std::size_t to_run = 0;
    for (const auto& [env, key] : todo)
      if (!fs::exists(cache / "training" / (planner::environment_name(env) + "-" + key + ".hist")))
        to_run += config.training_seeds.size();
    Progress progress(options.log, options.terminal, "training", to_run, "episodes");
    for (const auto& [env, key] : todo) {
      const std::string name = planner::environment_name(env);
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
      learned.emplace(name, ModelFile::learned(name, counts, config.prior_count, prior_params));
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
      const std::string hname = planner::environment_name(h);
      std::vector<Environment> candidates;
      for (const auto& e : config.training_envs)
        if (!(e == h)) candidates.push_back(e);
      std::vector<Cell> cells;
      for (int e : config.efforts) {
        const auto chosen = planner::farthest_environments(h, candidates, e);
        std::vector<ModelFile> sources;
        for (const auto& c : chosen) sources.push_back(learned.at(planner::environment_name(c)));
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
            const auto fit = planner::fit_lengthscale(sources, planner::coordinates(h), fo);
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
      cells.push_back({kPrior, 0, ModelFile::learned(hname, planner::TransitionCounts{}, config.prior_count, prior_params)});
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
    std::size_t to_run = 0;
    for (const auto& j : jobs_list)
      if (!fs::exists(cache / "evaluation" / j.holdout / (j.key + ".csv"))) to_run += trial_seeds.size();
    Progress progress(options.log, options.terminal, "evaluation", to_run, "episodes");
    // Greedy QMDP action per state (point-mass belief) of every cell's model,
    // for the action agreement of each method with Explicit and the prior.
    std::map<std::pair<std::string, std::string>, std::vector<int>> greedy;  // (holdout, cell) -> actions
    std::map<std::pair<std::string, std::string>, planner::AlphaPolicy> policies;  // (holdout, cell) -> policy
    for (const auto& j : jobs_list) {
      const fs::path p = cache / "evaluation" / j.holdout / (j.key + ".csv");
      std::vector<TrialMetrics> metrics;
      if (fs::exists(p)) {
        metrics = read_metrics_file(p, trial_seeds);
        timing.episodes_cached += metrics.size();
        const Solved solved = solve(planner::to_pomdp(j.cell.model), solver);
        greedy[{j.holdout, j.key}] = greedy_actions(solved.policy);
        policies[{j.holdout, j.key}] = solved.policy;
      } else {
        const Solved model = solve(planner::to_pomdp(j.cell.model), solver);
        greedy[{j.holdout, j.key}] = greedy_actions(model.policy);
        policies[{j.holdout, j.key}] = model.policy;
        for (auto& r : run_batch({j.holdout, trial_seeds, &model.pomdp, &model.policy, 0.0, false}, episode, options,
                                 jobs, progress))
          metrics.push_back(std::move(r.metrics));
        write_file_atomic(p, metrics_file_text(trial_seeds, metrics));
        timing.episodes_run += metrics.size();
      }
      for (std::size_t i = 0; i < metrics.size(); ++i)
        result.trials.push_back({j.holdout, j.cell.method, j.cell.effort, trial_seeds[i], metrics[i], 0, 0, 0});
    }
    progress.finish();
    // agreement.csv: the share of the 192 states (point-mass beliefs) on which
    // a cell's greedy QMDP action equals Explicit training's and the prior's.
    // The *_visited columns: the same on every DC belief visited in the
    // prior's evaluation episodes of that holdout (rerun to record them).
    std::string agree =
        "holdout,method,effort,agree_explicit,agree_prior,beliefs_visited,agree_explicit_visited,agree_prior_visited\n";
    for (const auto& h : config.holdouts) {
      const std::string hname = planner::environment_name(h);
      const std::vector<int>* ex = nullptr;
      const std::vector<int>* pr = nullptr;
      const planner::AlphaPolicy* ex_policy = nullptr;
      const planner::AlphaPolicy* pr_policy = nullptr;
      const Job* prior_job = nullptr;
      for (const auto& j : jobs_list) {
        if (j.holdout != hname) continue;
        if (j.cell.method == kExplicitTraining) ex = &greedy.at({j.holdout, j.key}), ex_policy = &policies.at({j.holdout, j.key});
        if (j.cell.method == kPrior) pr = &greedy.at({j.holdout, j.key}), pr_policy = &policies.at({j.holdout, j.key}), prior_job = &j;
      }
      std::vector<std::vector<double>> visited;
      if (prior_job) {
        const Solved pm = solve(planner::to_pomdp(prior_job->cell.model), solver);
        Progress quiet(nullptr, false, "beliefs", 0, "episodes");
        for (auto& r : run_batch({hname, trial_seeds, &pm.pomdp, &pm.policy, 0.0, true}, episode, options, jobs, quiet))
          for (auto& b : r.beliefs) visited.push_back(std::move(b));
      }
      std::vector<int> ex_visited, pr_visited;
      for (const auto& b : visited) {
        ex_visited.push_back(ex_policy ? ex_policy->action(b) : -1);
        pr_visited.push_back(pr_policy ? pr_policy->action(b) : -1);
      }
      for (const auto& j : jobs_list) {
        if (j.holdout != hname || !ex || !pr) continue;
        const auto& g = greedy.at({j.holdout, j.key});
        int ae = 0, ap = 0;
        for (std::size_t s2 = 0; s2 < g.size(); ++s2) {
          ae += g[s2] == (*ex)[s2];
          ap += g[s2] == (*pr)[s2];
        }
        const auto& pol = policies.at({j.holdout, j.key});
        std::size_t ve = 0, vp = 0;
        for (std::size_t i = 0; i < visited.size(); ++i) {
          const int a = pol.action(visited[i]);
          ve += a == ex_visited[i];
          vp += a == pr_visited[i];
        }
        const double nv = static_cast<double>(visited.size());
        // No visited belief (no DC ever): the shares are undefined, left empty.
        agree += hname + "," + j.cell.method + "," + std::to_string(j.cell.effort) + "," +
                 format_double(ae / static_cast<double>(g.size())) + "," + format_double(ap / static_cast<double>(g.size())) +
                 "," + std::to_string(visited.size()) + "," + (visited.empty() ? "" : format_double(ve / nv)) + "," +
                 (visited.empty() ? "" : format_double(vp / nv)) + "\n";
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
    const auto written = write_results(config, result.trials, options.out);
    result.files.insert(result.files.end(), written.begin(), written.end());
    result.timings.push_back({"results", seconds_since(t0), 0, 0});
  }
  return result;
}

}  // namespace efsim::experiment
