// Environment spaces: names, coordinates and the farthest-environments rule.
#include "planner/environment.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace efsim::planner {
namespace {

std::vector<AxisValue> by_position(const std::vector<std::string>& names, double first) {
  std::vector<AxisValue> out;
  for (std::size_t i = 0; i < names.size(); ++i) out.push_back({names[i], first + static_cast<double>(i)});
  return out;
}

std::string fmt(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void check_axis(const char* axis, const std::vector<AxisValue>& values) {
  if (values.empty()) throw std::invalid_argument(std::string(axis) + ": no value declared");
  std::set<std::string> names;
  std::set<double> coords;
  for (const auto& v : values) {
    const std::string what = std::string(axis) + " '" + v.name + "'";
    // A '-' would make VIS-DENSITY-BEHAVIOR ambiguous, a ',' or blank would
    // split a config's list, and "all" means every environment there.
    if (v.name.empty()) throw std::invalid_argument(std::string(axis) + ": empty name");
    if (v.name.find_first_of("-, \t\r\n") != std::string::npos)
      throw std::invalid_argument(what + ": a name has no '-', ',' or blanks (it is a part of VIS-DENSITY-BEHAVIOR)");
    if (v.name == "all") throw std::invalid_argument(what + ": \"all\" means every environment, it cannot be a value");
    if (!names.insert(v.name).second) throw std::invalid_argument(what + ": declared twice");
    if (!std::isfinite(v.coord)) throw std::invalid_argument(what + ": coordinate is not finite");
    if (!coords.insert(v.coord).second)
      throw std::invalid_argument(what + ": coordinate " + fmt(v.coord) +
                                  " is another value's too (the filter could not tell them apart)");
  }
}

std::string joined(const std::vector<AxisValue>& values) {
  std::string s;
  for (const auto& v : values) s += (s.empty() ? "" : "|") + v.name;
  return s;
}

int find_value(const std::vector<AxisValue>& values, const std::string& part) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i].name == part) return static_cast<int>(i);
  return -1;
}

const AxisValue& at(const std::vector<AxisValue>& values, int i, const char* axis) {
  if (i < 0 || static_cast<std::size_t>(i) >= values.size())
    throw std::invalid_argument(std::string("environment: ") + axis + " position " + std::to_string(i) +
                                " is outside its space (" + std::to_string(values.size()) + " values)");
  return values[static_cast<std::size_t>(i)];
}

}  // namespace

EnvironmentSpace EnvironmentSpace::paper() {
  // The public code's coding of density as vehicles kept alive (SPEC §4).
  return from_world({"no", "yes"}, {{"low", 5}, {"med", 15}, {"high", 40}}, {"cautious", "normal", "aggressive"});
}

EnvironmentSpace EnvironmentSpace::from_world(const std::vector<std::string>& visibilities,
                                              const std::vector<std::pair<std::string, int>>& densities,
                                              const std::vector<std::string>& behaviors) {
  EnvironmentSpace s;
  s.visibility = by_position(visibilities, 0);
  for (const auto& [name, vehicles] : densities) s.density.push_back({name, static_cast<double>(vehicles)});
  s.behavior = by_position(behaviors, 1);
  s.check();
  return s;
}

void EnvironmentSpace::check() const {
  check_axis("visibility", visibility);
  check_axis("density", density);
  check_axis("behavior", behavior);
}

std::vector<Environment> EnvironmentSpace::all() const {
  std::vector<Environment> envs;
  for (std::size_t v = 0; v < visibility.size(); ++v)
    for (std::size_t d = 0; d < density.size(); ++d)
      for (std::size_t b = 0; b < behavior.size(); ++b)
        envs.push_back({static_cast<Visibility>(v), static_cast<Density>(d), static_cast<Behavior>(b)});
  return envs;
}

int EnvironmentSpace::order(const Environment& env) const {
  const auto nd = static_cast<int>(density.size()), nb = static_cast<int>(behavior.size());
  return (static_cast<int>(env.visibility) * nd + static_cast<int>(env.density)) * nb + static_cast<int>(env.behavior);
}

Environment EnvironmentSpace::parse(const std::string& name) const {
  const auto bad = [&](const std::string& part) {
    return std::invalid_argument("unknown environment '" + name + "': want VIS-DENSITY-BEHAVIOR with VIS " +
                                 joined(visibility) + ", DENSITY " + joined(density) + ", BEHAVIOR " +
                                 joined(behavior) + " (bad part '" + part + "')");
  };
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dash = name.find('-', start);
    parts.push_back(name.substr(start, dash == std::string::npos ? std::string::npos : dash - start));
    if (dash == std::string::npos) break;
    start = dash + 1;
  }
  if (parts.size() != 3) throw bad(name);
  const int v = find_value(visibility, parts[0]);
  if (v < 0) throw bad(parts[0]);
  const int d = find_value(density, parts[1]);
  if (d < 0) throw bad(parts[1]);
  const int b = find_value(behavior, parts[2]);
  if (b < 0) throw bad(parts[2]);
  return {static_cast<Visibility>(v), static_cast<Density>(d), static_cast<Behavior>(b)};
}

std::string EnvironmentSpace::name(const Environment& env) const {
  return at(visibility, static_cast<int>(env.visibility), "visibility").name + "-" +
         at(density, static_cast<int>(env.density), "density").name + "-" +
         at(behavior, static_cast<int>(env.behavior), "behavior").name;
}

EnvPoint EnvironmentSpace::coordinates(const Environment& env) const {
  return {at(visibility, static_cast<int>(env.visibility), "visibility").coord,
          at(density, static_cast<int>(env.density), "density").coord,
          at(behavior, static_cast<int>(env.behavior), "behavior").coord};
}

std::string EnvironmentSpace::describe() const {
  return "visibility " + joined(visibility) + ", density " + joined(density) + ", behavior " + joined(behavior);
}

std::vector<Environment> EnvironmentSpace::farthest(const Environment& target,
                                                    std::span<const Environment> candidates, int E) const {
  if (E < 0 || static_cast<std::size_t>(E) > candidates.size())
    throw std::invalid_argument("farthest_environments: E = " + std::to_string(E) + " but " +
                                std::to_string(candidates.size()) + " candidates");
  std::vector<EnvPoint> pts{coordinates(target)};
  for (const auto& c : candidates) pts.push_back(coordinates(c));
  const auto norm = AxisNormalization::fit(pts);
  const EnvPoint t = norm.apply(pts[0]);
  std::vector<std::size_t> idx(candidates.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> dist(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i)
    dist[i] = squared_distance(t, norm.apply(pts[i + 1]));
  // Exact comparison of squared distances: the coordinates are small
  // rationals, so equal distances compute to equal doubles.
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    if (dist[a] != dist[b]) return dist[a] > dist[b];
    return order(candidates[a]) < order(candidates[b]);
  });
  std::vector<Environment> out;
  for (int i = 0; i < E; ++i) out.push_back(candidates[idx[i]]);
  return out;
}

namespace {
const EnvironmentSpace& paper_space() {
  static const EnvironmentSpace space = EnvironmentSpace::paper();  // a constant, not configuration
  return space;
}
}  // namespace

Environment parse_environment(const std::string& name) { return paper_space().parse(name); }
std::string environment_name(const Environment& env) { return paper_space().name(env); }
EnvPoint coordinates(const Environment& env) { return paper_space().coordinates(env); }
const std::vector<Environment>& all_environments() {
  static const std::vector<Environment> all = paper_space().all();
  return all;
}
int environment_order(const Environment& env) { return paper_space().order(env); }
std::vector<Environment> farthest_environments(const Environment& target,
                                               std::span<const Environment> candidates, int E) {
  return paper_space().farthest(target, candidates, E);
}

AxisNormalization AxisNormalization::fit(std::span<const EnvPoint> points) {
  AxisNormalization n;
  if (points.empty()) return n;
  EnvPoint lo = points[0], hi = points[0];
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  n.min = lo;
  for (int k = 0; k < 3; ++k) n.range[k] = hi[k] - lo[k];
  return n;
}

EnvPoint AxisNormalization::apply(const EnvPoint& x) const {
  EnvPoint y{};
  for (int k = 0; k < 3; ++k) y[k] = range[k] > 0 ? (x[k] - min[k]) / range[k] : 0.0;
  return y;
}

double squared_distance(const EnvPoint& a, const EnvPoint& b) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  return d;
}

}  // namespace efsim::planner
