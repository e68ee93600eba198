// One traced episode (see trace_run.h).
#include "tools/debug/trace_run.h"

#include "agents/perception.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/solver_registry.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

namespace efsim::debug {

TraceHeader trace_header(const agents::Scenario& sc, const agents::EnvSelection& env, const TraceRunArgs& a,
                         const agents::EpisodeResult& result) {
  TraceHeader h;
  h.world = a.world;
  h.env = env.name;
  h.seed = a.seed;
  h.policy = a.policy;
  h.model = a.model;
  h.solver = a.solver.empty() ? sc.modia.solver : a.solver;
  h.outcome = agents::outcome_name(result.outcome);
  if (result.outcome == agents::Outcome::collision) h.collision = agents::collision_text(result.collision);
  h.total_time = result.metrics.total_time;
  h.dt = sc.episode.dt_s;
  h.stop_hold_s = sc.modia.stop_hold_s;
  const sim::StaticScene scene = agents::static_scene(sc, env.visibility);
  h.geometry.lanes = scene.lanes;
  h.geometry.stop_line_a = scene.stop_line_a;
  h.geometry.stop_line_b = scene.stop_line_b;
  h.geometry.junction = scene.junction;
  for (const auto& o : scene.occluders)
    h.geometry.occluders.push_back({o.role == sim::BodyRole::building ? "building" : "parked_car", o.box, o.height});
  h.geometry.ego_route = scene.ego_route;
  h.geometry.ego_length = sc.ego.length_m;
  h.geometry.ego_width = sc.ego.width_m;
  h.geometry.sight_samples = agents::sight_samples(sc);  // the order Perception casts its rays in
  return h;
}

TracedEpisode run_traced(const TraceRunArgs& a) {
  const auto scenario = worlds::load_world(a.world);
  const auto env = agents::select_environment(scenario, a.env);
  agents::EpisodeOptions opt;
  opt.policy = agents::parse_ego_policy(a.policy);
  opt.record_rays = true;  // the trace's "sight" flags; recording does not change the run
  // As `efsim run` (tools/efsim/cmd_world.cpp): the prior unless a model file is given.
  const planner::Pomdp pomdp = a.model.empty() ? planner::make_stop_uncontrolled() : planner::load_model_pomdp(a.model);
  const planner::AlphaPolicy policy =
      planner::solve_policy(a.solver.empty() ? scenario.modia.solver : a.solver, pomdp).policy;
  std::vector<std::string> behavior_names;
  for (const auto& b : scenario.behaviors) behavior_names.push_back(b.name);
  TraceRecorder recorder(behavior_names);
  TracedEpisode out;
  out.result = agents::run_episode(scenario, env, a.seed, pomdp, policy, opt, &recorder);
  out.trace.header = trace_header(scenario, env, a, out.result);
  out.trace.steps = recorder.steps();
  out.steps = out.trace.steps;
  out.jsonl = trace_text(out.trace);
  return out;
}

}  // namespace efsim::debug
