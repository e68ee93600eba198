// Environment names, coordinates and the farthest-environments rule.
#include "planner/environment.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace efsim::planner {
namespace {

constexpr const char* kVis[] = {"no", "yes"};
constexpr const char* kDensity[] = {"low", "med", "high"};
constexpr const char* kBehavior[] = {"cautious", "normal", "aggressive"};
// The public code's coding of density as vehicles kept alive (SPEC §4).
constexpr double kDensityVehicles[] = {5, 15, 40};

[[noreturn]] void bad_name(const std::string& name, const std::string& part) {
  throw std::invalid_argument("unknown environment '" + name +
                              "': want VIS-DENSITY-BEHAVIOR with VIS yes|no, DENSITY "
                              "low|med|high, BEHAVIOR cautious|normal|aggressive (bad part '" +
                              part + "')");
}

template <std::size_t N>
int find_value(const char* const (&values)[N], const std::string& part) {
  for (std::size_t i = 0; i < N; ++i)
    if (part == values[i]) return static_cast<int>(i);
  return -1;
}

}  // namespace

Environment parse_environment(const std::string& name) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dash = name.find('-', start);
    parts.push_back(name.substr(start, dash == std::string::npos ? std::string::npos : dash - start));
    if (dash == std::string::npos) break;
    start = dash + 1;
  }
  if (parts.size() != 3) bad_name(name, name);
  const int v = find_value(kVis, parts[0]);
  if (v < 0) bad_name(name, parts[0]);
  const int d = find_value(kDensity, parts[1]);
  if (d < 0) bad_name(name, parts[1]);
  const int b = find_value(kBehavior, parts[2]);
  if (b < 0) bad_name(name, parts[2]);
  return {static_cast<Visibility>(v), static_cast<Density>(d), static_cast<Behavior>(b)};
}

std::string environment_name(const Environment& env) {
  return std::string(kVis[static_cast<int>(env.visibility)]) + "-" +
         kDensity[static_cast<int>(env.density)] + "-" + kBehavior[static_cast<int>(env.behavior)];
}

EnvPoint coordinates(const Environment& env) {
  return {static_cast<double>(static_cast<int>(env.visibility)),
          kDensityVehicles[static_cast<int>(env.density)],
          static_cast<double>(static_cast<int>(env.behavior) + 1)};
}

const std::vector<Environment>& all_environments() {
  static const std::vector<Environment> all = [] {
    std::vector<Environment> envs;
    for (int v = 0; v < 2; ++v)
      for (int d = 0; d < 3; ++d)
        for (int b = 0; b < 3; ++b)
          envs.push_back({static_cast<Visibility>(v), static_cast<Density>(d), static_cast<Behavior>(b)});
    return envs;
  }();
  return all;
}

int environment_order(const Environment& env) {
  return static_cast<int>(env.visibility) * 9 + static_cast<int>(env.density) * 3 +
         static_cast<int>(env.behavior);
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

std::vector<Environment> farthest_environments(const Environment& target,
                                               std::span<const Environment> candidates, int E) {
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
    return environment_order(candidates[a]) < environment_order(candidates[b]);
  });
  std::vector<Environment> out;
  for (int i = 0; i < E; ++i) out.push_back(candidates[idx[i]]);
  return out;
}

}  // namespace efsim::planner
