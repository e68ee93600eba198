// The ego's perception: from the simulated geometry to one planner
// observation tuple per perceived rival (SPEC §5). Visibility is the visible
// fraction of sight samples along the through road (sim::Raycaster); a rival
// is perceived when an unobstructed ray reaches it within the sensor range;
// its position and speed are measured with seeded Gaussian noise and then
// labelled. Positions and blocking follow from the route geometry
// (agents/route_conflicts.h: each rival route's conflict area with the ego
// route, computed once per world), not from a box of hand-set size:
//   ego    before; "at" from its front ego_at_distance_m before the stop
//          line; "inside" once its footprint reaches the first conflict
//          area of its route (never before its front is at the line);
//          "after" once it has left the last conflict area and the
//          junction box. Without any conflict area: the junction box.
//   rival  its region is its conflict area with the ego route joined with
//          its junction-box span; "at" within at_distance_m before it,
//          "inside" in it, "after" past it.
//   blocking  the rival occupies its route's conflict area with the ego
//          route (its centre between the area's first and last crossing
//          overlap), or reaches it at its measured speed within the ego's
//          crossing time — the time the ego needs at go_speed_kmh from
//          where it is to the far side of that area — while the ego has not
//          passed that far side yet.
// Aggressiveness by the measured speed, line of sight by the visibility
// threshold.
#pragma once
#include <vector>

#include "agents/ego.h"
#include "agents/random.h"
#include "agents/route_conflicts.h"
#include "agents/scenario.h"
#include "agents/traffic.h"
#include "planner/stop_uncontrolled.h"
#include "sim/raycaster.h"

namespace efsim::agents {

// before / at / inside / after from progress s along a path: inside while the
// footprint overlaps the box, after once past it, at from at_from on.
planner::Position position_label(double s, double at_from, const JunctionSpan& span);

planner::Aggressiveness aggressiveness_label(double speed_mps, const PerceptionSettings& p);

// The ego's label region on its route (centre arc lengths): inside from
// `enter`, after past `exit` (see the top of this file); `crosses` false
// when the ego route was not found or misses the stop line.
JunctionSpan ego_region(const RouteConflicts& conflicts, double ego_length);
// Rival route `route`'s label region: its conflict area with the ego route
// joined with its junction-box span.
JunctionSpan rival_region(const RouteConflicts& conflicts, int route);
// Whether a rival at centre arc length rival_s with speed rival_speed blocks
// an ego at centre arc length ego_s driving at go_speed_mps (top of file).
bool blocking(const RouteConflict& conflict, double rival_s, double rival_speed, double ego_s, double go_speed_mps);

// The sample points along the scenario's through lanes within sample_range_m of the junction.
std::vector<sim::Vec2> sight_samples(const Scenario& scenario);

struct PerceivedRival {
  int id = -1;
  sim::Vec2 measured_position;
  double measured_speed = 0;
  double distance = 0;      // true eye-to-centre distance
  planner::StateTuple tuple;
  int observation = -1;     // tuple.index()
};

struct Percept {
  double visibility = 0;
  bool clear_line_of_sight = false;
  planner::Position ego_position = planner::Position::before;
  std::vector<PerceivedRival> rivals;  // ascending id
  std::vector<sim::SightRay> rays;     // filled only when asked
  sim::Eye eye;
};

class Perception {
 public:
  // References must outlive the Perception.
  Perception(const Scenario& scenario, const sim::World& world, const Traffic& traffic, const Ego& ego,
             int ego_id);
  planner::Position ego_position(const Ego& ego) const;
  // Draws noise from rng in a fixed order (ascending rival id).
  Percept sense(const Ego& ego, Rng& rng, bool want_rays) const;
  sim::Eye eye(const Ego& ego) const;
  const std::vector<sim::Vec2>& samples() const { return samples_; }
  const sim::Raycaster& raycaster() const { return raycaster_; }

 private:
  const PerceptionSettings* p_;
  const Traffic* traffic_;
  int ego_id_;
  sim::Raycaster raycaster_;
  std::vector<sim::Vec2> samples_;
  std::shared_ptr<const RouteConflicts> conflicts_;  // the traffic's (computed once per world)
  JunctionSpan ego_span_;
  double ego_at_from_ = 0;
  double go_speed_mps_ = 0;
  std::vector<JunctionSpan> rival_spans_;
};

}  // namespace efsim::agents
