// Where the routes of a world meet (issue 12 item 4): per rival route, its
// span over the junction box and its conflict area with the ego route (where
// the two swept footprints overlap at a crossing angle), the zone a rival
// gives way to a pulling-out ego in, and which rival routes conflict with
// each other (traffic rules). It depends only on the scenario's geometry, so
// it is computed once when the world is loaded (Scenario::conflicts) and
// shared by every episode's Perception, Traffic and TrafficRules; before it
// each of them swept boxes along every route per episode (about 12 % of an
// episode's time).
#pragma once
#include <memory>
#include <vector>

#include "agents/scenario.h"
#include "sim/geometry.h"

namespace efsim::agents {

// Where a path meets the junction box, for a vehicle of a given length.
struct JunctionSpan {
  bool crosses = false;
  double enter = 0, exit = 0;  // arc length (of the body centre) where its footprint first / last overlaps the box
};
JunctionSpan junction_span(const sim::Polyline& path, const sim::OrientedBox& junction, double length,
                           double width);

// The conflict area of the ego route and one rival route: the ego's
// footprint moved along its route and the rival's along its own overlap
// there with headings more than <ego follow_heading_deg> apart (running
// along the same lane is car following, not a conflict). Arc lengths are of
// the body centres; `any` false when the footprints never cross.
struct RouteConflict {
  bool any = false;
  double ego_enter = 0, ego_exit = 0;      // ego centre s: first / last crossing overlap
  double rival_enter = 0, rival_exit = 0;  // rival centre s: first / last crossing overlap
};
// Sampled every `step` metres along both routes.
RouteConflict route_conflict(const sim::Polyline& ego_route, double ego_length, double ego_width,
                             const sim::Polyline& rival_route, double rival_length, double rival_width,
                             double follow_heading_deg, double step = 0.1);

// Where the ego's swept path (from `from_s` on: past the stop line) meets a
// rival route's corridor (agents/traffic.h set_ego_path).
struct YieldZone {
  bool any = false;
  double ego_out = 0;  // ego centre arc length from which it has cleared the corridor
                       // (left it, or runs along it: then car following takes over)
  double rival_s = 0;  // arc length on the rival route of the swept footprints' nearest edge
                       // (at the latest where the rival would enter the junction box)
};
std::vector<YieldZone> yield_zones(const Scenario& scenario, const std::vector<sim::Polyline>& rival_routes,
                                   const std::vector<double>& corridor_widths, const sim::Polyline& ego_route,
                                   double length, double width, double from_s);

// The arc length at which `route` crosses the segment a-b, or -1.
double segment_crossing_s(const sim::Polyline& route, sim::Vec2 a, sim::Vec2 b);

struct RouteConflicts {
  bool has_ego = false;                 // the ego route is known and crosses the stop line
  double ego_line_s = 0;                // arc length of the ego route's crossing of the stop line
  JunctionSpan ego_box;                 // ego route × junction box (ego footprint)
  std::vector<JunctionSpan> rival_box;  // per rival route × junction box (rival footprint)
  std::vector<RouteConflict> with_ego;  // per rival route: its conflict area with the ego route
  std::vector<YieldZone> yield;         // per rival route (empty without has_ego)
  // rivals[a][b]: rivals on routes a and b give way to each other by rule
  // (computed only when some route is stop or yield; else all 0).
  std::vector<std::vector<char>> rivals;

  // Whether this was computed from the geometry `scenario` has now (a
  // scenario edited after loading gets its own).
  bool matches(const Scenario& scenario) const;

 private:
  friend std::shared_ptr<const RouteConflicts> compute_route_conflicts(const Scenario& scenario);
  struct Key {
    std::string ego_route;
    std::vector<std::vector<sim::Vec2>> routes;  // the ego route's points first, then the rivals'
    std::vector<double> numbers;                 // widths, sizes, junction, stop line, rules
  } key_;
  static Key key_of(const Scenario& scenario);
};

// Computes it (never throws for a missing ego route or stop line crossing:
// has_ego is false then, and the episode reports that itself).
std::shared_ptr<const RouteConflicts> compute_route_conflicts(const Scenario& scenario);
// scenario.conflicts when it matches the scenario, else computed.
std::shared_ptr<const RouteConflicts> route_conflicts(const Scenario& scenario);

}  // namespace efsim::agents
