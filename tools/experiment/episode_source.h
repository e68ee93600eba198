// The simulator as the experiment's episode function: one loaded world file,
// shared read-only by every thread, and agents::run_episode per call.
#pragma once
#include <memory>
#include <string>

#include "agents/scenario.h"
#include "tools/experiment/trial.h"

namespace efsim::experiment {

// Keeps the scenario alive inside the returned function.
EpisodeFn simulator_episodes(std::shared_ptr<const agents::Scenario> scenario);

}  // namespace efsim::experiment
