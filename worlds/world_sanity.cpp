// Load-time sanity of a world's geometry (see world_sanity.h).
#include "worlds/world_sanity.h"

#include <cstdio>
#include <stdexcept>

#include "sim/geometry.h"

namespace efsim::worlds {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

int line_of(const WorldLines& l, const std::string& route) {
  const auto it = l.routes.find(route);
  return it == l.routes.end() ? l.world : it->second;
}

void check_on_lanes(const agents::Scenario& sc, const agents::RouteDesc& r, const WorldLines& lines) {
  if (sc.lanes.empty()) return;
  std::vector<sim::Polyline> centres;
  for (const auto& l : sc.lanes) centres.emplace_back(l.centerline);
  const sim::Polyline path(r.points);
  for (const auto& q : path.sample(0, path.length(), 1.0)) {
    if (sc.junction.contains(q)) continue;
    double best = 1e300;
    bool on = false;
    for (std::size_t i = 0; i < centres.size() && !on; ++i) {
      const double d = centres[i].distance(q);
      best = std::min(best, d - 0.5 * sc.lanes[i].width);
      on = d <= 0.5 * sc.lanes[i].width + kRouteLaneSlack;
    }
    if (!on)
      throw std::runtime_error(sc.source + ":" + std::to_string(line_of(lines, r.id)) + ": <route id='" + r.id +
                               "'>: point (" + num(q.x) + "," + num(q.y) + ") is " + num(best) +
                               " m outside every lane and outside the <junction> (routes must lie on lanes)");
  }
}

// The first place along the route where a vehicle of this size overlaps the box, or -1.
double first_overlap(const sim::Polyline& path, double length, double width, const sim::OrientedBox& box) {
  constexpr double step = 0.25;  // m: finer than any vehicle or occluder we expect
  for (double s = 0; s <= path.length() + 1e-9; s += step) {
    sim::OrientedBox b;
    b.pose = path.pose_at(s);
    b.length = length;
    b.width = width;
    if (sim::overlaps(b, box)) return s;
  }
  return -1;
}

}  // namespace

void check_world_sanity(const agents::Scenario& sc, const WorldLines& lines) {
  for (const auto* group : {&sc.ego_routes, &sc.rival_routes})
    for (const auto& r : *group) check_on_lanes(sc, r, lines);

  const auto& ego = sc.ego_route();
  bool crosses = false;
  for (std::size_t i = 0; i + 1 < ego.points.size() && !crosses; ++i)
    crosses = sim::segments_intersect(ego.points[i], ego.points[i + 1], sc.stop_line_a, sc.stop_line_b);
  if (!crosses)
    throw std::runtime_error(sc.source + ":" + std::to_string(lines.ego) + ": <ego> attribute 'route': ego route '" +
                             sc.ego.route + "' does not cross the <stop_line> (line " +
                             std::to_string(lines.stop_line) + ")");

  for (std::size_t k = 0; k < sc.occluders.size(); ++k) {
    const auto& o = sc.occluders[k];
    if (k < lines.occluder_on_route_allowed.size() && lines.occluder_on_route_allowed[k]) continue;
    for (const auto* group : {&sc.ego_routes, &sc.rival_routes}) {
      const bool is_ego = group == &sc.ego_routes;
      for (const auto& r : *group) {
        const double s = first_overlap(sim::Polyline(r.points), is_ego ? sc.ego.length_m : sc.traffic.rival_length_m,
                                       is_ego ? sc.ego.width_m : sc.traffic.rival_width_m, o.box);
        if (s >= 0)
          throw std::runtime_error(sc.source + ":" + std::to_string(k < lines.occluders.size() ? lines.occluders[k] : lines.world) +
                                   ": <" + (o.role == sim::BodyRole::building ? "building" : "parked_car") +
                                   ">: sits on route '" + r.id + "' (a vehicle on it overlaps the occluder at s = " +
                                   num(s) + " m; line " + std::to_string(line_of(lines, r.id)) + ")");
      }
    }
  }
}

}  // namespace efsim::worlds
