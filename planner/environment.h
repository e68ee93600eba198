// Environment names and coordinates for the Experience Filter (SPEC §4, §6):
// "VIS-DENSITY-BEHAVIOR" (e.g. "no-low-normal"), the 18 combinations, their
// coordinates as the paper's public code coded them, min–max normalization,
// and the "E farthest environments" training-set rule.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

namespace efsim::planner {

enum class Visibility : int { no = 0, yes = 1 };
enum class Density : int { low = 0, med = 1, high = 2 };
enum class Behavior : int { cautious = 0, normal = 1, aggressive = 2 };

struct Environment {
  Visibility visibility = Visibility::no;
  Density density = Density::low;
  Behavior behavior = Behavior::normal;
  bool operator==(const Environment&) const = default;
};

// Raw coordinates x = (ψ1, ψ2, ψ3): visibility no=0/yes=1, density
// low/med/high = 5/15/40 vehicles, behavior cautious/normal/aggressive = 1/2/3.
using EnvPoint = std::array<double, 3>;

// Throws std::invalid_argument
// "unknown environment 'x': want VIS-DENSITY-BEHAVIOR with VIS yes|no, ... (bad part 'p')".
Environment parse_environment(const std::string& name);
std::string environment_name(const Environment& env);  // "no-low-normal"
EnvPoint coordinates(const Environment& env);

// The 18 environments in a fixed order: visibility (no, yes) outermost, then
// density (low, med, high), then behavior (cautious, normal, aggressive)
// innermost. Index 0 is no-low-cautious, index 1 is no-low-normal.
const std::vector<Environment>& all_environments();
int environment_order(const Environment& env);  // position in all_environments()

// Per-axis min–max normalization to [0,1] fitted on a set of points; an axis
// whose points all agree (zero range) maps every value to 0.
struct AxisNormalization {
  EnvPoint min{0, 0, 0};
  EnvPoint range{0, 0, 0};  // max − min per axis
  static AxisNormalization fit(std::span<const EnvPoint> points);
  EnvPoint apply(const EnvPoint& x) const;
};

double squared_distance(const EnvPoint& a, const EnvPoint& b);

// The E candidates farthest from `target` in normalized coordinates (the
// public code's training-set rule, SPEC §6), farthest first. Normalization is
// fitted over candidates ∪ {target}: with the 17 other environments as
// candidates that is the normalization over all 18 (SPEC: (no,low,normal) =
// (0,0,0.5)). Ties in distance go to the environment earlier in
// all_environments(). Throws std::invalid_argument if E < 0 or E > candidates.
std::vector<Environment> farthest_environments(const Environment& target,
                                               std::span<const Environment> candidates, int E);

}  // namespace efsim::planner
