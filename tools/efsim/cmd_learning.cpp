// efsim subcommands of the "learning" group (see commands.h):
//   learn   histories of one environment -> learned model file (SPEC §3)
//   filter  learned models -> Experience Filter model at an unseen env (SPEC §4)
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "planner/atomic_file.h"
#include "planner/environment.h"
#include "planner/experience_filter.h"
#include "planner/history_io.h"
#include "planner/kernel_fit.h"
#include "planner/model_file.h"
#include "planner/transition_counts.h"
#include "agents/scenario.h"
#include "tools/efsim/commands.h"
#include "worlds/world_file.h"

namespace efsim::cli {
namespace {

namespace pl = efsim::planner;

// The environments of --world (its <environments>), or the paper's 18 (the
// default world's) without it.
pl::EnvironmentSpace world_space(const std::string& world) {
  if (world.empty()) return pl::EnvironmentSpace::paper();
  const auto scenario = worlds::load_world(world);
  try {
    return agents::environment_space(scenario);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(world + ": <environments>: " + e.what());
  }
}

struct LearnArgs {
  std::string histories, env, params, out, world;
  double prior_count = 2000;
  std::string count = "belief";  // what a step counts (planner::CountSource); belief is consistent (README)
};

void run_learn(const LearnArgs& a) {
  const pl::EnvironmentSpace space = world_space(a.world);
  const std::string env = space.name(space.parse(a.env));
  const auto params = a.params.empty() ? pl::StopUncontrolledParams{} : pl::load_params_file(a.params);
  // The range the model file's reader accepts (issue 10: inf was written as null).
  if (!(a.prior_count > 0) || !(a.prior_count <= 1e12))
    throw std::invalid_argument("--prior-count: must be a number > 0 and <= 1e12, got " + std::to_string(a.prior_count));
  pl::refuse_directory(a.out);
  const auto histories = pl::read_histories_dir(a.histories, env);
  pl::TransitionCounts counts;
  const auto sum = pl::count_histories(counts, histories, pl::parse_count_source(a.count));
  if (sum.episodes == 0)
    throw std::runtime_error(a.histories + ": the histories of environment " + env +
                             " hold no episodes (a file with only its first line?)");
  std::printf("environment %s: %zu episodes, %zu steps, %zu transitions counted (%zu distinct (s,a,s'))\n",
              env.c_str(), sum.episodes, sum.steps, sum.transitions, counts.size());
  pl::save_model(a.out, pl::ModelFile::learned(space, env, counts, a.prior_count, params));
  std::printf("wrote learned model %s (prior_count %g)\n", a.out.c_str(), a.prior_count);
}

struct FilterArgs {
  std::vector<std::string> models;
  std::string at, kernel = "gaussian", out, world;
  std::vector<double> lengthscale{1.0};
  double sigma = 1;
  bool fit = false, per_axis = false;
};

void run_filter(const FilterArgs& a) {
  pl::FilterOptions opt;
  opt.method = pl::parse_filter_method(a.kernel);
  opt.sigma = a.sigma;
  opt.lengthscales = a.lengthscale;
  if (a.lengthscale.size() != 1 && a.lengthscale.size() != 3)
    throw std::invalid_argument("--lengthscale: want 1 value or 3 (one per axis)");
  if (a.per_axis && !a.fit) throw std::invalid_argument("--per-axis: only with --fit");
  if (a.fit && opt.method != pl::FilterMethod::gaussian)
    throw std::invalid_argument("--fit: only for --kernel gaussian");
  pl::refuse_directory(a.out);
  std::vector<pl::ModelFile> sources;
  for (const auto& m : a.models) sources.push_back(pl::load_model(m));
  // The sources' environments are those of the world they were learned in;
  // --world, when given, must be that world.
  const pl::EnvironmentSpace& space = sources[0].space;
  if (!a.world.empty()) {
    const pl::EnvironmentSpace want = world_space(a.world);
    for (std::size_t i = 0; i < sources.size(); ++i)
      if (sources[i].space != want)
        throw std::invalid_argument(a.models[i] + ": environments: learned in a world whose environments are " +
                                    sources[i].space.describe() + ", not those of --world " + a.world + " (" +
                                    want.describe() + ")");
  }
  for (std::size_t i = 1; i < sources.size(); ++i)
    if (sources[i].space != space)
      throw std::invalid_argument(a.models[i] + ": environments: learned in a world whose environments are " +
                                  sources[i].space.describe() + ", but " + a.models[0] + " in one whose are " +
                                  space.describe());
  const std::string env = space.name(space.parse(a.at));
  if (a.fit) {
    pl::KernelFitOptions fo;
    fo.per_axis = a.per_axis;
    // Normalized as the filter at --at will be, so ℓ is in the filter's units.
    const auto fit = pl::fit_lengthscale(sources, space.coordinates(space.parse(a.at)), fo);
    std::printf("leave-one-environment-out log-likelihood over %zu models:\n", sources.size());
    std::printf("  %-12s %s\n", "lengthscale", "log-likelihood");
    for (const auto& [l, ll] : fit.curve) std::printf("  %-12.5g %.10g\n", l, ll);
    if (fit.lengthscales.size() == 1)
      std::printf("fitted lengthscale %.6g (log-likelihood %.10g)\n", fit.lengthscales[0], fit.log_likelihood);
    else
      std::printf("fitted lengthscales visibility %.6g, density %.6g, behavior %.6g (log-likelihood %.10g)\n",
                  fit.lengthscales[0], fit.lengthscales[1], fit.lengthscales[2], fit.log_likelihood);
    if (fit.skipped_entries)
      std::printf("(%zu entries, %g counts, that no other environment allows were left out)\n",
                  fit.skipped_entries, fit.skipped_counts);
    opt.lengthscales = fit.lengthscales;
  }
  const auto r = pl::experience_filter(sources, env, opt);
  std::printf("method %s at %s", pl::filter_method_name(opt.method), env.c_str());
  if (opt.method == pl::FilterMethod::gaussian) {
    std::printf(" (sigma %g, lengthscale", opt.sigma);
    for (double l : opt.lengthscales) std::printf(" %g", l);
    std::printf(")");
  }
  std::printf("\n  %-20s %-9s %s\n", "source", "weight", "model file");
  for (std::size_t i = 0; i < sources.size(); ++i)
    std::printf("  %-20s %.6f  %s\n", sources[i].env.c_str(), r.weights[i], a.models[i].c_str());
  pl::save_model(a.out, r.model);
  std::printf("wrote filtered model %s\n", a.out.c_str());
}

}  // namespace

void register_learning_commands(CLI::App& app) {
  auto learn_args = std::make_shared<LearnArgs>();
  auto* learn = app.add_subcommand(
      "learn",
      "Learn one environment's transition model from episode histories (SPEC §3): count\n"
      "m[s,a,s'] over consecutive observations of each rival, then the posterior mean of\n"
      "Dirichlet(prior_count * T_prior + m). Reads DIR/ENV.hist and DIR/ENV.*.hist.");
  learn->add_option("--histories", learn_args->histories, "Folder of history files (ENV.hist, ENV.*.hist)")
      ->required();
  learn->add_option("--env", learn_args->env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")->required();
  learn->add_option("--prior-count", learn_args->prior_count, "Dirichlet prior strength (pseudo-counts per row)")
      ->capture_default_str();
  learn->add_option("--params", learn_args->params,
                    "JSON object of prior model parameters (StopUncontrolledParams fields); default: SPEC values");
  learn->add_option("--count", learn_args->count,
                    "What a step counts as the rival's state: belief (the DC's most likely state, recorded\n"
                    "in the history as RIVAL:OBS:STATE) or observation (the raw observation, SPEC §3)")
      ->capture_default_str()
      ->check(CLI::IsMember({"belief", "observation"}));
  learn->add_option("--world", learn_args->world,
                    "World file whose <environments> name --env (default: the paper's 18, those of the\n"
                    "default world); a model of another world records its environments")
      ->check(CLI::ExistingFile);
  learn->add_option("--out", learn_args->out, "Learned model file to write (JSON)")->required();
  learn->callback([learn_args] { run_learn(*learn_args); });

  auto filter_args = std::make_shared<FilterArgs>();
  auto* filter = app.add_subcommand(
      "filter",
      "Experience Filter (SPEC §4): a model for environment ENV as the kernel-weighted mixture\n"
      "of stored models, or a baseline. Prints each source's weight; --fit fits the gaussian\n"
      "lengthscale by leave-one-environment-out likelihood over the given models first.");
  filter->add_option("--models", filter_args->models, "Source model files (learned; filtered ones work for kernels)")
      ->required()
      ->expected(1, -1);
  filter->add_option("--at", filter_args->at, "Target environment VIS-DENSITY-BEHAVIOR")->required();
  filter->add_option("--kernel", filter_args->kernel,
                     "gaussian | nearest | inverse-distance | entire-pooled (pooled counts) | entire-mean "
                     "(mean of T, as the public code) | explicit (the target's own model) |\n"
                     "gaussian-counts (beyond the paper: the gaussian weights mix the sources' counts per row)")
      ->capture_default_str();
  filter->add_option("--lengthscale", filter_args->lengthscale,
                     "Gaussian lengthscale in normalized units: one value, or three (visibility density behavior)")
      ->expected(1, 3)
      ->capture_default_str();
  filter->add_option("--sigma", filter_args->sigma, "Gaussian sigma (cancels in the normalized weights)")
      ->capture_default_str();
  filter->add_flag("--fit", filter_args->fit,
                   "Fit the lengthscale (grid 0.05..10, 41 log-spaced points, then golden section) and use it");
  filter->add_flag("--per-axis", filter_args->per_axis, "With --fit: one lengthscale per axis (coordinate ascent)");
  filter->add_option("--world", filter_args->world,
                     "World file the sources must have been learned in (checked; --at is always named in the\n"
                     "sources' environments)")
      ->check(CLI::ExistingFile);
  filter->add_option("--out", filter_args->out, "Filtered model file to write (JSON)")->required();
  filter->callback([filter_args] { run_filter(*filter_args); });
}

}  // namespace efsim::cli
