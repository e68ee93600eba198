// Runs one episode on the installed world file with the installed libraries
// and prints what `efsim run` prints in its episode.json metrics.
#include <cstdio>
#include <string>

#include "agents/episode.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "worlds/world_file.h"

int main(int argc, char** argv) {
  using namespace efsim;
  const std::string env = argc > 1 ? argv[1] : "no-low-normal";
  const auto seed = argc > 2 ? std::stoull(argv[2]) : 0ull;
  const auto sc = worlds::load_world(std::string(EFSIM_WORLDS_DIR) + "/t_intersection.xml");
  const auto model = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(model);
  const auto r = agents::run_episode(sc, agents::select_environment(sc, env), seed, model, policy);
  std::printf("%s %.17g %.17g %zu\n", agents::outcome_name(r.outcome), r.metrics.min_distance,
              r.metrics.total_time, r.trace.size());
  return 0;
}
