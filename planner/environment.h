// Environments for the Experience Filter (SPEC §4, §6): "VIS-DENSITY-BEHAVIOR"
// names (e.g. "no-low-normal") over the three axes a world declares, their
// coordinates, min–max normalization, and the "E farthest environments"
// training-set rule.
//
// The axes, their values and coordinates are an EnvironmentSpace, built from
// a world file's <environments> (agents::environment_space) and passed to
// whatever names, parses or places environments. The paper's space (the 18 of
// the default world, EnvironmentSpace::paper()) is also behind the free
// functions below, kept for the code and tests that only ever mean the paper.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

namespace efsim::planner {

// The enumerators name the paper's values; in another world's space the
// fields are plain positions on its axes (0-based, declared order).
enum class Visibility : int { no = 0, yes = 1 };
enum class Density : int { low = 0, med = 1, high = 2 };
enum class Behavior : int { cautious = 0, normal = 1, aggressive = 2 };

// One environment: the position of its value on each axis of its space.
struct Environment {
  Visibility visibility = Visibility::no;
  Density density = Density::low;
  Behavior behavior = Behavior::normal;
  bool operator==(const Environment&) const = default;
};

// Raw coordinates x = (ψ1, ψ2, ψ3). Paper: visibility no=0/yes=1, density
// low/med/high = 5/15/40 vehicles, behavior cautious/normal/aggressive = 1/2/3.
using EnvPoint = std::array<double, 3>;

// A value of one axis and its raw coordinate.
struct AxisValue {
  std::string name;
  double coord = 0;
  bool operator==(const AxisValue&) const = default;
};

// The axes of a world's environments. Coordinates follow the paper's coding:
// visibility by declared position (0, 1, 2, ...), density by its vehicle
// count, behavior by declared position + 1 (1, 2, 3, ...).
struct EnvironmentSpace {
  std::vector<AxisValue> visibility, density, behavior;
  bool operator==(const EnvironmentSpace&) const = default;

  // The paper's 18 (the default world worlds/t_intersection.xml).
  static EnvironmentSpace paper();
  // From a world's declared values, coordinates by the rule above. Throws
  // std::invalid_argument for an empty axis, a bad or repeated name, or two
  // densities with the same vehicle count (see check()).
  static EnvironmentSpace from_world(const std::vector<std::string>& visibilities,
                                     const std::vector<std::pair<std::string, int>>& densities,
                                     const std::vector<std::string>& behaviors);
  // Throws std::invalid_argument "<axis> 'x': ..." when an axis is empty, a
  // name is empty, has '-', ',' or whitespace or is "all", a name or a
  // coordinate repeats on an axis, or a coordinate is not finite.
  void check() const;

  std::size_t size() const { return visibility.size() * density.size() * behavior.size(); }
  // Every environment, visibility outermost, then density, then behavior,
  // each in declared order (the paper: index 0 no-low-cautious, 1 no-low-normal).
  std::vector<Environment> all() const;
  int order(const Environment& env) const;  // position in all()
  // Throws std::invalid_argument "unknown environment 'x': want
  // VIS-DENSITY-BEHAVIOR with VIS a|b, DENSITY ..., BEHAVIOR ... (bad part 'p')".
  Environment parse(const std::string& name) const;
  std::string name(const Environment& env) const;
  EnvPoint coordinates(const Environment& env) const;
  // "visibility no|yes, density low|med|high, behavior cautious|normal|aggressive"
  std::string describe() const;
  // The E candidates farthest from `target` in normalized coordinates (the
  // public code's training-set rule, SPEC §6), farthest first. Normalization
  // is fitted over candidates ∪ {target}: with every other environment as
  // candidates that is the normalization over the whole space (paper:
  // (no,low,normal) = (0,0,0.5)). Ties in distance go to the environment
  // earlier in all(). Throws std::invalid_argument if E < 0 or E > candidates.
  std::vector<Environment> farthest(const Environment& target, std::span<const Environment> candidates,
                                    int E) const;
};

// The paper's space (EnvironmentSpace::paper()):
Environment parse_environment(const std::string& name);
std::string environment_name(const Environment& env);  // "no-low-normal"
EnvPoint coordinates(const Environment& env);
const std::vector<Environment>& all_environments();  // the 18, in all() order
int environment_order(const Environment& env);       // position in all_environments()
std::vector<Environment> farthest_environments(const Environment& target,
                                               std::span<const Environment> candidates, int E);

// Per-axis min–max normalization to [0,1] fitted on a set of points; an axis
// whose points all agree (zero range) maps every value to 0.
struct AxisNormalization {
  EnvPoint min{0, 0, 0};
  EnvPoint range{0, 0, 0};  // max − min per axis
  static AxisNormalization fit(std::span<const EnvPoint> points);
  EnvPoint apply(const EnvPoint& x) const;
};

double squared_distance(const EnvPoint& a, const EnvPoint& b);

}  // namespace efsim::planner
