// Environment selection over a scenario's presets.
#include "agents/scenario.h"

#include "planner/solver_registry.h"

#include <cmath>

#include <stdexcept>

namespace efsim::agents {

const char* route_rule_name(RouteRule r) {
  switch (r) {
    case RouteRule::stop: return "stop";
    case RouteRule::yield: return "yield";
    case RouteRule::priority: break;
  }
  return "priority";
}

const RouteDesc& Scenario::ego_route() const {
  for (const auto& r : ego_routes)
    if (r.id == ego.route) return r;
  throw std::invalid_argument("ego: route '" + ego.route + "' is not an ego route of the world");
}

EnvSelection select_environment(const Scenario& scenario, const std::string& name) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("unknown environment '" + name +
                                 "': want VIS-DENSITY-BEHAVIOR, e.g. no-low-normal (" + why + ")");
  };
  const auto d1 = name.find('-');
  const auto d2 = d1 == std::string::npos ? d1 : name.find('-', d1 + 1);
  if (d2 == std::string::npos || name.find('-', d2 + 1) != std::string::npos)
    throw bad("not three parts");
  EnvSelection env;
  env.name = name;
  env.visibility = name.substr(0, d1);
  const std::string dens = name.substr(d1 + 1, d2 - d1 - 1), beh = name.substr(d2 + 1);
  bool vis_ok = false;
  for (const auto& v : scenario.visibilities) vis_ok = vis_ok || v == env.visibility;
  if (!vis_ok) throw bad("bad visibility '" + env.visibility + "'");
  bool found = false;
  for (const auto& d : scenario.densities)
    if (d.name == dens) env.density = d, found = true;
  if (!found) throw bad("bad density '" + dens + "'");
  found = false;
  for (const auto& b : scenario.behaviors)
    if (b.name == beh) env.behavior = b, found = true;
  if (!found) throw bad("bad behavior '" + beh + "'");
  return env;
}

void check_solver_name(const std::string& name) { planner::find_solver(name); }

int decision_steps(const EpisodeSettings& episode, const ModiaSettings& modia) {
  if (modia.decision_period_s == 0) return 1;
  const double k = modia.decision_period_s / episode.dt_s;
  const double r = std::round(k);
  if (!(r >= 1) || std::abs(r * episode.dt_s - modia.decision_period_s) > 1e-9)
    throw std::invalid_argument("<modia> attribute 'decision_period_s': " + std::to_string(modia.decision_period_s) +
                                " is not a whole multiple of <episode dt_s> " + std::to_string(episode.dt_s));
  return static_cast<int>(r);
}

std::vector<std::string> environment_names(const Scenario& scenario) {
  std::vector<std::string> out;
  for (const auto& v : scenario.visibilities)
    for (const auto& d : scenario.densities)
      for (const auto& b : scenario.behaviors) out.push_back(v + "-" + d.name + "-" + b.name);
  return out;
}

planner::EnvironmentSpace environment_space(const Scenario& scenario) {
  std::vector<std::pair<std::string, int>> densities;
  for (const auto& d : scenario.densities) densities.emplace_back(d.name, d.vehicles);
  std::vector<std::string> behaviors;
  for (const auto& b : scenario.behaviors) behaviors.push_back(b.name);
  return planner::EnvironmentSpace::from_world(scenario.visibilities, densities, behaviors);
}

}  // namespace efsim::agents
