#include "tools/experiment/episode_source.h"

#include "agents/episode.h"

namespace efsim::experiment {

EpisodeFn simulator_episodes(std::shared_ptr<const agents::Scenario> scenario) {
  return [scenario](const std::string& env, std::uint64_t seed, const planner::Pomdp& model,
                    const planner::QmdpPolicy& policy, double exploration) {
    const auto selection = agents::select_environment(*scenario, env);
    agents::EpisodeOptions options;
    options.exploration.rate = exploration;
    auto r = agents::run_episode(*scenario, selection, seed, model, policy, options);
    EpisodeRun out;
    out.metrics.outcome = agents::outcome_name(r.outcome);
    out.metrics.min_distance = r.metrics.min_distance;
    out.metrics.collision_risk = r.metrics.collision_risk;
    out.metrics.discomfort = r.metrics.discomfort;
    out.metrics.time_taken = r.metrics.time_taken;
    out.metrics.total_time = r.metrics.total_time;
    out.metrics.collisions = r.metrics.collisions;
    out.metrics.min_ttc = r.metrics.min_ttc;
    out.metrics.min_pet = r.metrics.min_pet;
    out.history = std::move(r.history);
    return out;
  };
}

}  // namespace efsim::experiment
