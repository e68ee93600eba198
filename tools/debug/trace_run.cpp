// One traced episode (see trace_run.h).
#include "tools/debug/trace_run.h"

#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

namespace efsim::debug {

TracedEpisode run_traced(const TraceRunArgs& a) {
  const auto scenario = worlds::load_world(a.world);
  const auto env = agents::select_environment(scenario, a.env);
  agents::EpisodeOptions opt;
  opt.policy = agents::parse_ego_policy(a.policy);
  // As `efsim run` (tools/efsim/cmd_world.cpp): the prior unless a model file is given.
  const planner::Pomdp pomdp = a.model.empty() ? planner::make_stop_uncontrolled() : planner::load_model_pomdp(a.model);
  const planner::QmdpPolicy policy = planner::solve_qmdp(pomdp);
  TraceRecorder recorder;
  TracedEpisode out;
  out.result = agents::run_episode(scenario, env, a.seed, pomdp, policy, opt, &recorder);
  out.steps = recorder.steps();
  out.jsonl = recorder.jsonl();
  return out;
}

}  // namespace efsim::debug
