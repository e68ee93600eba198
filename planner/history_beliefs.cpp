#include "planner/history_beliefs.h"

#include <map>
#include <stdexcept>
#include <string>

#include "planner/belief.h"

namespace efsim::planner {

std::vector<std::vector<double>> replay_dc_beliefs(const Pomdp& model, std::span<const EpisodeHistory> histories) {
  const BeliefUpdater updater(model);
  std::vector<std::vector<double>> out;
  std::vector<double> next(model.num_states());
  for (const EpisodeHistory& h : histories) {
    struct Dc {
      std::size_t last_step;
      std::vector<double> belief;
    };
    std::map<int, Dc> dcs;
    for (std::size_t t = 0; t < h.steps.size(); ++t) {
      const int a = static_cast<int>(t == 0 ? Action::stop : h.steps[t - 1].applied);
      for (const RivalObservation& ro : h.steps[t].observations) {
        if (ro.observation < 0 || static_cast<std::size_t>(ro.observation) >= model.num_observations())
          throw std::invalid_argument(h.env + " seed " + std::to_string(h.seed) + " step " + std::to_string(t) +
                                      ": observation " + std::to_string(ro.observation) +
                                      " is not one of the model's " + std::to_string(model.num_observations()));
        auto it = dcs.find(ro.rival_id);
        if (it == dcs.end() || it->second.last_step + 1 != t)
          it = dcs.insert_or_assign(ro.rival_id, Dc{t, BeliefUpdater::uniform(model.num_states())}).first;
        updater.update(it->second.belief, a, ro.observation, next);
        it->second.belief.swap(next);
        it->second.last_step = t;
        out.push_back(it->second.belief);
      }
    }
  }
  return out;
}

}  // namespace efsim::planner
