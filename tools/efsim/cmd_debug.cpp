// efsim subcommands of the "debug" group: trace (one episode -> a per-step
// planner trace, JSON Lines) and explain (a trace -> why the ego did what it
// did at a time, or one rival's DC over time).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "agents/episode_io.h"
#include "tools/debug/explain.h"
#include "tools/debug/trace_run.h"
#include "planner/atomic_file.h"
#include "tools/efsim/commands.h"

namespace efsim::cli {
namespace {

struct TraceArgs {
  debug::TraceRunArgs run;
  std::string out;
};

struct ExplainArgs {
  std::string trace;
  double t = 0;
  int rival = -1;
};

void trace_command(const TraceArgs& a) {
  planner::refuse_directory(a.out);  // before the episode runs: nothing is left behind
  const auto traced = debug::run_traced(a.run);
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  agents::write_file_atomic(out, traced.jsonl);
  const auto& r = traced.result;
  std::printf("%s seed %llu: %zu planner steps, %s after %.2f s -> %s\n", r.env.c_str(),
              static_cast<unsigned long long>(r.seed), traced.steps.size(), agents::outcome_name(r.outcome),
              r.metrics.total_time, a.out.c_str());
}

}  // namespace

void register_debug_commands(CLI::App& app) {
  {
    auto args = std::make_shared<TraceArgs>();
    auto* c = app.add_subcommand(
        "trace", "Run one episode (as 'efsim run') and write a per-step planner trace (JSON Lines) of every DC");
    c->add_option("--world", args->run.world, "World file (XML, schema in worlds/README.md)")->capture_default_str();
    c->add_option("--env", args->run.env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")
        ->capture_default_str();
    c->add_option("--seed", args->run.seed, "Episode seed (with --env fixes every random number)")
        ->capture_default_str()
        ->check(seed_number());
    c->add_option("--model", args->run.model, "Model file (JSON) for MODIA; default: the prior model");
    c->add_option("--policy", args->run.policy, "Ego policy: modia | always-go (ignores rivals, obeys the stop sign)")
        ->capture_default_str();
    c->add_option("--out", args->out, "Trace file to write (JSON Lines, one object per planner step)")->required();
    c->callback([args] { trace_command(*args); });
  }
  {
    auto args = std::make_shared<ExplainArgs>();
    auto* c = app.add_subcommand(
        "explain", "Explain a trace: why the ego did what it did at a time (--t), or one rival's DC over time (--rival)");
    c->add_option("--trace", args->trace, "Trace file written by 'efsim trace'")->required();
    auto* t = c->add_option("--t", args->t, "Time in seconds: explain the nearest planner step (give --t or --rival)");
    auto* r = c->add_option("--rival", args->rival, "Rival id: follow its decision component step by step (give --t or --rival)");
    t->excludes(r);
    r->excludes(t);
    c->callback([args, t, r] {
      if (t->count() == 0 && r->count() == 0) throw CLI::RequiredError("--t or --rival");
      if (t->count() && !(std::isfinite(args->t) && args->t >= 0))
        throw std::invalid_argument("--t: must be a time in seconds >= 0, got " + t->as<std::string>());
      const auto steps = debug::read_trace(args->trace);
      if (r->count())
        std::cout << debug::explain_rival(steps, args->rival, args->trace);
      else
        std::cout << debug::explain_at(steps, args->t);
    });
  }
}

}  // namespace efsim::cli
