// The paper's Fig. 4 as a vector figure: one policy-map panel per model,
// side by side with a shared legend. Each panel: the ego at the stop sign,
// x = the rival position (before, at, inside, after; mixed between
// neighbours as in policy_map.h), y = P(blocking) from 0 (bottom) to 1 (top),
// ticks 0 / 0.5 / 1, each region in its QMDP action's colour. Boundaries are
// smooth: in each of `columns` strips the belief points where the action
// changes are found by bisection (to 1e-5 in P), and drawn as lines joining
// neighbouring strips, not as cell staircases.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "planner/qmdp.h"
#include "render/figure.h"
#include "render/policy_map.h"

namespace efsim::render {

struct PolicyPanel {
  std::string label;          // panel title, e.g. "before learning (prior)"
  planner::QmdpPolicy policy;
  PolicyMapOptions options;   // aggressiveness and line of sight held fixed
};

// One strip of a panel: the action change points along P(blocking).
struct PolicyStrip {
  double x = 0;                     // rival position coordinate of the strip's centre, in [1, 4]
  std::vector<double> change_p;     // P(blocking) where the action changes, ascending
  std::vector<int> actions;         // actions between them, from P = 0 up (change_p.size() + 1)
};
// The strips of a panel: `columns` of them evenly across x ∈ [1, 4].
std::vector<PolicyStrip> policy_strips(const planner::QmdpPolicy& policy, const PolicyMapOptions& options,
                                       int columns);

// Writes DIR/NAME.{svg,pdf,png} (the formats asked for). Throws
// std::invalid_argument for no panels.
std::vector<std::filesystem::path> write_policy_figure(const std::vector<PolicyPanel>& panels,
                                                       const std::filesystem::path& dir, const std::string& name,
                                                       const std::vector<FigureFormat>& formats, int columns = 300);

}  // namespace efsim::render
