// The experiment pipeline driven by a hand-made episode function (no
// simulator): stages, cache reuse, byte-identical reruns, output columns.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "planner/environment.h"
#include "tests/cli/cli_runner.h"
#include "tools/experiment/config.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/files.h"
#include "tools/experiment/results.h"

using namespace efsim::experiment;
using efsim::test::TempDir;
namespace planner = efsim::planner;

namespace {

// Deterministic in (env, seed, model): the model enters through its QMDP
// values, so different methods give different metrics.
EpisodeRun fake_episode(const std::string& env, std::uint64_t seed, const planner::Pomdp&,
                        const planner::BeliefPolicy& policy, double, bool) {
  std::mt19937_64 rng(seed * 1000003u + std::hash<std::string>{}(env) % 1000);
  EpisodeRun r;
  r.history.env = env;
  r.history.seed = seed;
  std::uniform_int_distribution<int> obs(0, 191), act(0, 2);
  for (int t = 0; t < 30; ++t) {
    planner::HistoryStep step;
    step.applied = static_cast<planner::Action>(act(rng));
    if (t % 7 != 3) step.observations.push_back({1, obs(rng)});
    r.history.steps.push_back(step);
  }
  // A QMDP value that depends on the model (the experiment passes AlphaPolicy).
  const double v = dynamic_cast<const planner::AlphaPolicy&>(policy).alpha[2][5];
  r.metrics.outcome = seed % 5 == 4 ? "collision" : "goal";
  r.metrics.collisions = seed % 5 == 4;
  r.metrics.min_distance = 2.0 + static_cast<double>(seed % 3);
  r.metrics.collision_risk = 1.0 / r.metrics.min_distance;
  r.metrics.discomfort = 10 + std::fmod(std::abs(v), 7.0);
  r.metrics.time_taken = 5 + static_cast<double>(seed);
  r.metrics.total_time = r.metrics.time_taken + 3;
  return r;
}

ExperimentConfig tiny_config() {
  ExperimentConfig c;
  c.world_file = "unused.xml";
  for (const char* e : {"no-low-normal", "yes-high-aggressive", "no-high-cautious", "yes-low-normal"})
    c.training_envs.push_back(planner::parse_environment(e));
  c.training_seeds = {0, 1, 2, 3};
  c.holdouts = {planner::parse_environment("no-low-normal")};
  c.efforts = {1, 2, 3};
  c.trials = 5;
  c.bootstrap_samples = 200;
  c.text = "<experiment/>";
  return c;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TEST_CASE("the pipeline writes every output and a rerun reuses the cache byte for byte") {
  TempDir dir;
  RunOptions o;
  o.out = dir.path;
  o.jobs = 2;
  const auto first = run_experiment(tiny_config(), fake_episode, "world", o);
  // 4 training envs × 4 seeds, then (EF, entire, NN) × 3 efforts + explicit + prior = 11 cells × 5 trials.
  REQUIRE(first.timings.size() == 4);
  CHECK(first.timings[0].episodes_run == 16);
  CHECK(first.timings[2].episodes_run == 55);
  CHECK(first.trials.size() == 55);
  for (const char* f : {"trials.csv", "table1.csv", "table1.md", "summary.json", "config.xml",
                        "models/learned/no-low-normal.json", "models/no-low-normal/experience-filter-E2.json",
                        "models/no-low-normal/explicit-training.json"})
    CHECK_MESSAGE(std::filesystem::exists(dir / f), f);
  const std::string trials = read_file(dir / "trials.csv");
  CHECK(first_line(trials) ==
        "holdout,method,effort,seed,outcome,collisions,min_distance,collision_risk,discomfort,time_taken,"
        "total_time,min_ttc,min_pet,collision_risk_norm,discomfort_norm,time_taken_norm");
  CHECK(first_line(read_file(dir / "table1.csv")).rfind("holdout,method,effort,n,collision_risk_mean,", 0) == 0);
  // Normalization: time_taken is 5 + seed, the largest is 9 (seed 4).
  CHECK(trials.find("no-low-normal,explicit-training,0,4,collision,1,3,0.33333333333333331,") != std::string::npos);
  const auto summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  CHECK(summary["claims"].size() == 6);  // the paper's 3, explicit-vs-prior, ef-vs-prior, ef-distance-to-explicit
  CHECK(summary["claims"][0]["id"] == "ef-beats-entire");
  CHECK(summary["claims"][3]["id"] == "explicit-vs-prior");
  CHECK(summary["claims"][5]["id"] == "ef-distance-to-explicit");
  // The prior method is the prior model: it agrees with itself on every state.
  const std::string agreement = read_file(dir / "agreement.csv");
  CHECK(first_line(agreement) ==
        "holdout,method,effort,agree_explicit,agree_prior,beliefs_visited,agree_explicit_visited,agree_prior_visited");
  // The fake episodes record no beliefs: 0 visited, shares left empty.
  CHECK(agreement.find("\nno-low-normal,prior,0,1,1,0,,\n") != std::string::npos);
  CHECK(agreement.find("\nno-low-normal,prior,0,") != std::string::npos);
  CHECK(agreement.find("\nno-low-normal,explicit-training,0,1,") != std::string::npos);
  CHECK(trials.find(",prior,0,") != std::string::npos);
  // time_taken depends only on the seed: every paired difference is 0, so undecided.
  CHECK(summary["claims"][0]["metrics"]["time_taken"]["verdict"] == "no data");  // efforts < 6 here

  const auto second = run_experiment(tiny_config(), fake_episode, "world", o);
  CHECK(second.timings[0].episodes_run == 0);
  CHECK(second.timings[0].episodes_cached == 16);
  CHECK(second.timings[2].episodes_run == 0);
  CHECK(read_file(dir / "trials.csv") == trials);

  // A changed world file is new content: nothing is reused.
  const auto third = run_experiment(tiny_config(), fake_episode, "another world", o);
  CHECK(third.timings[0].episodes_run == 16);
}

TEST_CASE("a training effort larger than the candidates is refused before any episode") {
  TempDir dir;
  auto c = tiny_config();
  c.efforts = {4};
  RunOptions o;
  o.out = dir.path;
  CHECK_THROWS_WITH(run_experiment(c, fake_episode, "w", o),
                    "training effort 4 needs 4 training environments besides the holdout no-low-normal, have 3");
}

TEST_CASE("the claims compare paired seeds: a method that is always better holds") {
  std::vector<TrialRow> t;
  for (std::uint64_t s = 0; s < 10; ++s)
    for (int e : {6, 9}) {
      TrialRow ef{"no-low-normal", kExperienceFilter, e, s, {}, 0, 0, 0};
      ef.raw.collision_risk = 0.2 + 0.01 * static_cast<double>(s);
      ef.raw.discomfort = ef.raw.time_taken = 1;
      ef.raw.outcome = "goal";  // trials.csv refuses an empty outcome
      TrialRow en = ef;
      en.method = kEntireDataset;
      en.raw.collision_risk += 0.1;
      t.push_back(ef);
      t.push_back(en);
    }
  TrialRow ex{"no-low-normal", kExplicitTraining, 0, 0, {}, 0, 0, 0};
  ex.raw.collision_risk = 1.0;
  ex.raw.outcome = "goal";
  t.push_back(ex);
  normalize_trials(t);
  CHECK(t.back().collision_risk_norm == doctest::Approx(1.0));
  TempDir dir;
  auto c = tiny_config();
  c.efforts = {6, 9};
  c.trials = 10;
  const auto files = write_results(c, t, dir.path);
  const auto summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  const auto& risk = summary["claims"][0]["metrics"]["collision_risk"];
  CHECK(risk["verdict"] == "holds");
  CHECK(risk["pairs"] == 20);
  CHECK(risk["mean_difference"].get<double>() == doctest::Approx(-0.1));
  CHECK(summary["claims"][0]["metrics"]["discomfort"]["verdict"] == "undecided");
}

TEST_CASE("every training environment held out in turn, pooled in an 'all' section") {
  TempDir dir;
  auto c = tiny_config();
  c.holdouts = c.training_envs;
  c.efforts = {1, 2};
  c.kernel = KernelChoice::fitted;
  RunOptions o;
  o.out = dir.path;
  const auto r = run_experiment(c, fake_episode, "world", o);
  // 4 holdouts × ((EF, EF fitted, entire, NN) × 2 efforts + explicit + prior) × 5 trials.
  CHECK(r.trials.size() == 4 * 10 * 5);
  const std::string md = read_file(dir / "table1.md");
  CHECK(md.find("## Held-out environment: all (pooled over every holdout)") != std::string::npos);
  CHECK(md.find("## Held-out environment: yes-low-normal") != std::string::npos);
  const std::string fits = read_file(dir / "kernel_fits.csv");
  CHECK(first_line(fits) == "holdout,effort,lengthscales,log_likelihood,skipped_entries");
  CHECK(std::count(fits.begin(), fits.end(), '\n') == 1 + 4 * 2);
  const auto summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  CHECK(summary["claims"].back()["id"] == "fitted-vs-fixed-lengthscale");
  CHECK(summary["holdouts"].size() == 4);
}
