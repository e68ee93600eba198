// efsim subcommands of the "debug" group: trace (one episode -> a per-step
// planner trace, JSON Lines), explain (a trace -> why the ego did what it
// did at a time, or one rival's DC over time) and view (an episode or one or
// two traces -> one self-contained HTML page to scrub through).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "agents/episode_io.h"
#include "tools/debug/explain.h"
#include "tools/debug/trace_run.h"
#include "planner/atomic_file.h"
#include "tools/debug/view_data.h"
#include "tools/efsim/commands.h"
#include "tools/efsim/solver_option.h"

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

struct ViewArgs {
  debug::TraceRunArgs run;
  std::vector<std::string> traces, labels;
  std::string out;
};

void view_command(const ViewArgs& a) {
  if (a.traces.size() > 2) throw CLI::ValidationError("--trace", "give at most two traces (got " + std::to_string(a.traces.size()) + ")");
  const std::size_t runs = a.traces.empty() ? 1 : a.traces.size();
  if (a.labels.size() > runs)
    throw CLI::ValidationError("--label", std::to_string(a.labels.size()) + " labels for " + std::to_string(runs) +
                                              " run" + (runs == 1 ? "" : "s"));
  std::vector<debug::ViewRun> views;
  if (a.traces.empty()) {
    auto traced = debug::run_traced(a.run);
    const std::string name = a.run.env + " seed " + std::to_string(a.run.seed);
    views.push_back({a.labels.empty() ? "" : a.labels[0], name, std::move(traced.trace)});
  } else {
    for (std::size_t i = 0; i < a.traces.size(); ++i)
      views.push_back({i < a.labels.size() ? a.labels[i] : std::filesystem::path(a.traces[i]).stem().string(), a.traces[i],
                       debug::read_trace_file(a.traces[i])});
  }
  const std::string page = debug::view_page(views);
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  agents::write_file_atomic(out, page);
  std::size_t steps = 0;
  for (const auto& v : views) steps += v.trace.steps.size();
  std::printf("%s: %zu run%s, %zu planner steps, %.0f KB\n", a.out.c_str(), views.size(), views.size() == 1 ? "" : "s", steps,
              static_cast<double>(page.size()) / 1024.0);
}

void trace_command(const TraceArgs& a) {
  planner::refuse_directory(a.out);  // before the episode runs: nothing is left behind
  const auto traced = debug::run_traced(a.run);
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  agents::write_file_atomic(out, traced.jsonl);
  const auto& r = traced.result;
  std::printf("%s seed %llu: %zu planner steps, %s after %.2f s -> %s\n", r.env.c_str(),
              static_cast<unsigned long long>(r.seed), traced.steps.size(), agents::outcome_text(r).c_str(),
              r.metrics.total_time, a.out.c_str());
}

}  // namespace

void register_debug_commands(CLI::App& app) {
  {
    auto args = std::make_shared<TraceArgs>();
    auto* c = app.add_subcommand(
        "trace", "Run one episode (as 'efsim run') and write a per-step planner trace (JSON Lines) of every DC");
    auto* world = c->add_option("--world", args->run.world, "World file (XML, schema in worlds/README.md)")->capture_default_str();
    c->add_option("--env", args->run.env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")
        ->capture_default_str();
    c->add_option("--seed", args->run.seed, "Episode seed (with --env fixes every random number)")
        ->capture_default_str()
        ->check(seed_number());
    c->add_option("--model", args->run.model, "Model file (JSON) for MODIA; default: the prior model");
    add_solver_option(c, args->run.solver);
    c->add_option("--policy", args->run.policy, "Ego policy: modia | always-go (ignores rivals, obeys the stop sign)")
        ->capture_default_str();
    c->add_option("--out", args->out, "Trace file to write (JSON Lines, one object per planner step)")->required();
    c->callback([args, world] {
      if (!world->count()) args->run.world = shipped_world_file("t_intersection.xml");
      trace_command(*args);
    });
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
  {
    auto args = std::make_shared<ViewArgs>();
    auto* c = app.add_subcommand(
        "view", "Write one self-contained offline HTML page to scrub through an episode (run here, as 'efsim trace') "
                "or one or two traces: the scene, the actions, every DC's belief and efsim explain's accounts");
    auto* world = c->add_option("--world", args->run.world, "World file (XML), for an episode run here")->capture_default_str();
    auto* env = c->add_option("--env", args->run.env, "Environment VIS-DENSITY-BEHAVIOR, for an episode run here")
                    ->capture_default_str();
    auto* seed = c->add_option("--seed", args->run.seed, "Episode seed, for an episode run here")->capture_default_str();
    auto* model = c->add_option("--model", args->run.model, "Model file (JSON) for MODIA; default: the prior model");
    auto* solver = add_solver_option(c, args->run.solver);
    auto* policy = c->add_option("--policy", args->run.policy, "Ego policy: modia | always-go")->capture_default_str();
    auto* trace = c->add_option("--trace", args->traces,
                                "Trace file written by 'efsim trace' (give two to compare them, scrubbed together)");
    for (auto* o : {world, env, seed, model, policy, solver}) {
      trace->excludes(o);
      o->excludes(trace);
    }
    c->add_option("--label", args->labels, "A name for each run, in --trace order (default: the trace's file name)");
    c->add_option("--out", args->out, "HTML file to write")->required();
    c->callback([args, world] {
      if (!world->count()) args->run.world = shipped_world_file("t_intersection.xml");
      view_command(*args);
    });
  }
}

}  // namespace efsim::cli
