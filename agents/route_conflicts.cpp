// Where the routes of a world meet (see route_conflicts.h).
#include "agents/route_conflicts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace efsim::agents {
namespace {

// Half extent of a box along unit axis `n`.
double half_extent(const sim::OrientedBox& b, sim::Vec2 n) {
  const sim::Vec2 f = b.pose.forward(), l = b.pose.left();
  return std::abs(0.5 * b.length * f.dot(n)) + std::abs(0.5 * b.width * l.dot(n));
}

// Whether `box` lies in the corridor of `path` (full width `width`).
bool in_corridor(const sim::Polyline& path, double width, const sim::OrientedBox& box) {
  const double s_o = path.project(box.pose.p);
  const sim::Pose2 q = path.pose_at(s_o);
  const sim::Vec2 off = box.pose.p - q.p;
  if (std::abs(off.dot(q.forward())) > 0.5 * box.length + 0.5 * box.width) return false;
  return std::abs(off.dot(q.left())) <= 0.5 * width + half_extent(box, q.left());
}

// Whether a box lies in the corridor of `path` (half width `half_w`), with
// its projection on the path (the traffic rules' test).
bool in_band(const sim::Polyline& path, double half_w, const sim::OrientedBox& box, double& s_out) {
  const double s = path.project(box.pose.p);
  const sim::Pose2 q = path.pose_at(s);
  const sim::Vec2 off = box.pose.p - q.p, f = box.pose.forward(), l = box.pose.left();
  const sim::Vec2 n = q.left();
  const double half = std::abs(0.5 * box.length * f.dot(n)) + std::abs(0.5 * box.width * l.dot(n));
  s_out = s;
  if (std::abs(off.dot(q.forward())) > 0.5 * box.length + 0.5 * box.width) return false;
  return std::abs(off.dot(n)) <= half_w + half;
}

sim::OrientedBox box_on(const sim::Polyline& path, double s, double length, double width) {
  sim::OrientedBox b;
  b.pose = path.pose_at(s);
  b.length = length;
  b.width = width;
  return b;
}

// Rival × rival conflicts for the traffic rules (moved from TrafficRules).
std::vector<std::vector<char>> rival_conflicts(const Scenario& sc, const std::vector<sim::Polyline>& routes,
                                               const std::vector<JunctionSpan>& spans) {
  const double len = sc.traffic.rival_length_m, wid = sc.traffic.rival_width_m;
  std::vector<std::vector<char>> conflict(routes.size(), std::vector<char>(routes.size(), 0));
  constexpr double step = 0.5;  // m
  for (std::size_t a = 0; a < routes.size(); ++a) {
    const auto& sa = spans[a];
    if (!sa.crosses) continue;
    for (std::size_t b = 0; b < routes.size(); ++b) {
      const auto& sb = spans[b];
      if (a == b || !sb.crosses) continue;
      const double wa = sc.rival_routes[a].width, wb = sc.rival_routes[b].width;
      // Entering from the same lane: they follow each other (car following), no right of way.
      const sim::Pose2 pa = routes[a].pose_at(sa.enter), pb = routes[b].pose_at(sb.enter);
      if ((pa.p - pb.p).norm() < 0.5 * std::min(wa, wb) && std::cos(pa.yaw - pb.yaw) > 0.9) continue;
      for (double s = sa.enter; s <= sa.exit && !conflict[a][b]; s += step) {
        const sim::OrientedBox box = box_on(routes[a], s, len, wid);
        double sb_s = 0;
        if (in_band(routes[b], 0.5 * wb, box, sb_s) && sb_s >= sb.enter && sb_s <= sb.exit) conflict[a][b] = 1;
      }
    }
  }
  // Symmetric: if one sweeps through the other, both must give way by rule.
  for (std::size_t a = 0; a < routes.size(); ++a)
    for (std::size_t b = 0; b < routes.size(); ++b)
      if (conflict[a][b]) conflict[b][a] = 1;
  return conflict;
}

}  // namespace

JunctionSpan junction_span(const sim::Polyline& path, const sim::OrientedBox& junction, double length,
                           double width) {
  JunctionSpan span;
  constexpr double step = 0.05;  // m: fine enough for labels, computed once per world
  for (double s = 0; s <= path.length(); s += step) {
    if (sim::overlaps(box_on(path, s, length, width), junction)) {
      if (!span.crosses) span.enter = s;
      span.crosses = true;
      span.exit = s;
    }
  }
  return span;
}

RouteConflict route_conflict(const sim::Polyline& ego_route, double ego_length, double ego_width,
                             const sim::Polyline& rival_route, double rival_length, double rival_width,
                             double follow_heading_deg, double step) {
  RouteConflict c;
  const double cos_along = std::cos(follow_heading_deg * std::numbers::pi / 180.0);
  // Two boxes can only overlap when their centres are closer than this.
  const double reach = 0.5 * std::hypot(ego_length, ego_width) + 0.5 * std::hypot(rival_length, rival_width);
  std::vector<double> es;
  for (double s = 0; s <= ego_route.length(); s += step) es.push_back(s);
  // The ego route's bounding box grown by `reach`: rival samples outside never overlap.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : ego_route.points()) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  std::vector<std::pair<double, sim::OrientedBox>> rs;
  for (double s = 0; s <= rival_route.length(); s += step) {
    const sim::OrientedBox b = box_on(rival_route, s, rival_length, rival_width);
    if (b.pose.p.x < x0 - reach || b.pose.p.x > x1 + reach || b.pose.p.y < y0 - reach || b.pose.p.y > y1 + reach)
      continue;
    rs.emplace_back(s, b);
  }
  for (double se : es) {
    const sim::OrientedBox e = box_on(ego_route, se, ego_length, ego_width);
    for (const auto& [sr, r] : rs) {
      if ((r.pose.p - e.pose.p).norm() >= reach) continue;
      if (std::cos(r.pose.yaw - e.pose.yaw) >= cos_along) continue;  // along the same lane: following
      if (!sim::overlaps(e, r)) continue;
      if (!c.any) {
        c.ego_enter = c.ego_exit = se;
        c.rival_enter = c.rival_exit = sr;
        c.any = true;
      }
      c.ego_enter = std::min(c.ego_enter, se), c.ego_exit = std::max(c.ego_exit, se);
      c.rival_enter = std::min(c.rival_enter, sr), c.rival_exit = std::max(c.rival_exit, sr);
    }
  }
  return c;
}

std::vector<YieldZone> yield_zones(const Scenario& sc, const std::vector<sim::Polyline>& routes,
                                   const std::vector<double>& widths, const sim::Polyline& route, double length,
                                   double width, double from_s) {
  constexpr double step = 0.1;  // m
  const double cos_along = std::cos(sc.ego.follow_heading_deg * 3.14159265358979 / 180.0);
  std::vector<YieldZone> zones(routes.size());
  for (std::size_t i = 0; i < routes.size(); ++i) {
    YieldZone& c = zones[i];
    const auto& path = routes[i];
    for (double s = std::max(0.0, from_s); s <= route.length(); s += step) {
      const sim::OrientedBox b = box_on(route, s, length, width);
      const bool in = in_corridor(path, widths[i], b);
      if (!in && !c.any) continue;
      const double s_o = path.project(b.pose.p);
      const sim::Pose2 q = path.pose_at(s_o);
      // Left the corridor, or driving along it: cleared (car following from here).
      if (!in || (c.any && std::cos(b.pose.yaw - q.yaw) >= cos_along)) {
        c.ego_out = s;
        break;
      }
      const double near = s_o - half_extent(b, q.forward());
      c.rival_s = c.any ? std::min(c.rival_s, near) : near;
      c.any = true;
      c.ego_out = route.length();
    }
    // Give way before entering the junction box, never inside it (where a
    // waiting rival would stand in front of the ego).
    const JunctionSpan span = junction_span(path, sc.junction, sc.traffic.rival_length_m, sc.traffic.rival_width_m);
    if (c.any && span.crosses) c.rival_s = std::min(c.rival_s, span.enter + 0.5 * sc.traffic.rival_length_m);
  }
  return zones;
}

double segment_crossing_s(const sim::Polyline& route, sim::Vec2 a, sim::Vec2 b) {
  const auto& pts = route.points();
  const auto& cum = route.cumulative();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const sim::Vec2 p = pts[i], r = pts[i + 1] - pts[i], q = a, d = b - a;
    const double den = r.cross(d);
    if (std::abs(den) < 1e-12) continue;
    const double t = (q - p).cross(d) / den, u = (q - p).cross(r) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return cum[i] + t * r.norm();
  }
  return -1;
}

RouteConflicts::Key RouteConflicts::key_of(const Scenario& sc) {
  Key k;
  k.ego_route = sc.ego.route;
  const RouteDesc* ego = nullptr;
  for (const auto& r : sc.ego_routes)
    if (r.id == sc.ego.route && !ego) ego = &r;  // the first, as Scenario::ego_route()
  k.routes.push_back(ego ? ego->points : std::vector<sim::Vec2>{});
  for (const auto& r : sc.rival_routes) {
    k.routes.push_back(r.points);
    k.numbers.insert(k.numbers.end(), {r.width, static_cast<double>(r.rule), r.stop_s});
  }
  const auto& j = sc.junction;
  k.numbers.insert(k.numbers.end(),
                   {j.pose.p.x, j.pose.p.y, j.pose.yaw, j.length, j.width, sc.stop_line_a.x, sc.stop_line_a.y,
                    sc.stop_line_b.x, sc.stop_line_b.y, sc.ego.length_m, sc.ego.width_m, sc.ego.follow_heading_deg,
                    sc.traffic.rival_length_m, sc.traffic.rival_width_m});
  return k;
}

bool RouteConflicts::matches(const Scenario& sc) const {
  const Key k = key_of(sc);
  return k.ego_route == key_.ego_route && k.routes == key_.routes && k.numbers == key_.numbers;
}

std::shared_ptr<const RouteConflicts> compute_route_conflicts(const Scenario& sc) {
  auto out = std::make_shared<RouteConflicts>();
  out->key_ = RouteConflicts::key_of(sc);
  std::vector<sim::Polyline> routes;
  std::vector<double> widths;
  bool any_rule = false;
  for (const auto& r : sc.rival_routes) {
    routes.emplace_back(r.points);
    widths.push_back(r.width);
    any_rule = any_rule || r.rule != RouteRule::priority;
  }
  for (const auto& r : routes)
    out->rival_box.push_back(junction_span(r, sc.junction, sc.traffic.rival_length_m, sc.traffic.rival_width_m));
  out->rivals = any_rule ? rival_conflicts(sc, routes, out->rival_box)
                         : std::vector<std::vector<char>>(routes.size(), std::vector<char>(routes.size(), 0));
  const std::vector<sim::Vec2>& ego_points = out->key_.routes.front();
  if (ego_points.size() < 2) return out;
  const sim::Polyline ego(ego_points);
  const double line_s = segment_crossing_s(ego, sc.stop_line_a, sc.stop_line_b);
  if (line_s < 0) return out;
  out->has_ego = true;
  out->ego_line_s = line_s;
  out->ego_box = junction_span(ego, sc.junction, sc.ego.length_m, sc.ego.width_m);
  for (const auto& r : routes)
    out->with_ego.push_back(route_conflict(ego, sc.ego.length_m, sc.ego.width_m, r, sc.traffic.rival_length_m,
                                           sc.traffic.rival_width_m, sc.ego.follow_heading_deg));
  out->yield = yield_zones(sc, routes, widths, ego, sc.ego.length_m, sc.ego.width_m, line_s);
  return out;
}

std::shared_ptr<const RouteConflicts> route_conflicts(const Scenario& sc) {
  if (sc.conflicts && sc.conflicts->matches(sc)) return sc.conflicts;
  return compute_route_conflicts(sc);
}

}  // namespace efsim::agents
