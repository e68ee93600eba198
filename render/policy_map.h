// Policy maps (SPEC §7, paper Fig. 4): the QMDP action over a 2-D family of
// beliefs with the ego at the stop sign (ego_pos = at), line of sight and
// aggressiveness fixed, and two continuous axes:
//   x ∈ [1, 4]  rival position: 1 before, 2 at, 3 inside, 4 after; x = i + f
//               puts mass 1−f on value i and f on value i+1;
//   y ∈ [1, 2]  rival blocking: 1 = yes (bottom of the image), 2 = no (top);
//               mass 2−y on yes and y−1 on no.
// The belief is the product of those two factors with the others fixed.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/pomdp.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "render/image.h"

namespace efsim::render {

struct PolicyMapOptions {
  planner::Aggressiveness aggressiveness = planner::Aggressiveness::normal;
  bool clear_line_of_sight = false;  // --los yes|no (default no, as the paper's occluded case)
  int resolution = 120;              // grid cells per axis (2..1000)
  std::string title;                 // drawn above the plot; empty = a description of the options
  void validate() const;             // throws std::invalid_argument naming the field
};

// The 192-state belief of point (x, y) (see the header comment).
// Throws std::invalid_argument when x ∉ [1,4] or y ∉ [1,2].
std::vector<double> policy_map_belief(double x, double y, const PolicyMapOptions& options);

struct PolicyMapCell {
  double x = 0, y = 0;          // the belief coordinates of the cell centre
  int action = 0;               // QMDP action index (0 stop, 1 edge, 2 go)
  std::array<double, 3> value{};  // b·alpha_a per action
};

struct PolicyMap {
  int resolution = 0;
  std::vector<PolicyMapCell> cells;  // cells[j * resolution + i]: i along x, j along y (j = 0 at y = 1)
  const PolicyMapCell& cell(int i, int j) const { return cells[j * resolution + i]; }
};

// Cell (i, j) has its centre at x = 1 + 3(i + ½)/N, y = 1 + (j + ½)/N.
PolicyMap compute_policy_map(const planner::QmdpPolicy& policy, const PolicyMapOptions& options);

// Where the plot sits in the image (pixels, origin top-left).
struct PolicyMapLayout {
  int width = 900, height = 460;
  int left = 110, top = 50, plot_width = 600, plot_height = 320;
  // The pixel showing belief point (x, y); x in [1,4], y in [1,2].
  std::array<int, 2> pixel_of(double x, double y) const;
};

Image draw_policy_map(const PolicyMap& map, const PolicyMapOptions& options,
                      const PolicyMapLayout& layout = {});
// "x,y,action,value_stop,value_edge,value_go" then one row per cell.
std::string policy_map_csv(const PolicyMap& map);

// Solves `pomdp` with QMDP and writes DIR/policy_map.png and DIR/policy_map.csv
// (creating DIR). Returns the map.
PolicyMap write_policy_map(const planner::Pomdp& pomdp, const PolicyMapOptions& options,
                           const std::filesystem::path& dir);

}  // namespace efsim::render
