#include "tools/experiment/episode_source.h"

#include "agents/episode.h"

namespace efsim::experiment {
namespace {
// Every DC's belief at each planner step (after its update).
struct BeliefRecorder : agents::StepObserver {
  std::vector<std::vector<double>> beliefs;
  void on_step(const agents::StepView& v) override {
    if (!v.planner_step || !v.components) return;
    for (const auto& [id, dc] : *v.components) beliefs.push_back(dc.belief);
  }
};
}  // namespace

EpisodeFn simulator_episodes(std::shared_ptr<const agents::Scenario> scenario) {
  return [scenario](const std::string& env, std::uint64_t seed, const planner::Pomdp& model,
                    const planner::BeliefPolicy& policy, double exploration, bool record_beliefs) {
    const auto selection = agents::select_environment(*scenario, env);
    agents::EpisodeOptions options;
    options.exploration.rate = exploration;
    BeliefRecorder recorder;
    auto r = agents::run_episode(*scenario, selection, seed, model, policy, options,
                                 record_beliefs ? &recorder : nullptr);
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
    out.beliefs = std::move(recorder.beliefs);
    return out;
  };
}

}  // namespace efsim::experiment
