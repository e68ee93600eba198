// The plain-data description of a world (what a world file says): roads,
// junction, stop line, ego route, rival routes, occluders tagged by
// visibility variant, density and behavior presets, perception, ego, episode
// and MODIA settings. worlds/ fills it from XML; agents/ drives it. Every
// default below is the documented default of the world file
// (worlds/README.md); the shipped worlds/t_intersection.xml spells them all.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/environment.h"
#include "planner/modia_config.h"
#include "sim/geometry.h"
#include "sim/snapshot.h"

namespace efsim::agents {

// A lane: a centre line (for drawing and sight samples) and its width.
struct LaneDesc {
  std::string id;
  std::vector<sim::Vec2> centerline;
  double width = 3.5;    // m
  bool through = false;  // part of the through road: sight samples are taken along it
};

// The traffic rule of a rival route at the junction (agents/traffic_rules.h):
// priority: drive on (the paper's rivals); stop: come to a full stop at the
// route's stop line, then gap acceptance; yield: gap acceptance on the
// approach, stopping at the line only when the gap is too short.
enum class RouteRule { priority, stop, yield };
const char* route_rule_name(RouteRule r);  // "priority" | "stop" | "yield"

// A path a vehicle follows, as a dense polyline (arcs already sampled).
struct RouteDesc {
  std::string id;
  std::vector<sim::Vec2> points;
  double weight = 1.0;   // relative probability of a (re)spawned rival taking it
  double width = 2.8;    // m, corridor: a rival reacts to what overlaps this band along its path
  RouteRule rule = RouteRule::priority;  // rival routes only
  double stop_s = -1;    // m along the route: its stop line (stop and yield; -1 for priority)
};

// A static body that hides the road: a parked car or a building.
struct OccluderDesc {
  sim::BodyRole role = sim::BodyRole::building;
  sim::OrientedBox box;
  double height = 10.0;          // m
  std::string visibility = "no"; // the visibility variant in which it is present
};

struct DensityPreset {
  std::string name;  // low | med | high
  int vehicles = 5;  // rivals kept alive within the traffic radius
};

// One driver behavior: desired speed range, the driver model
// (agents/driver_model.h) with its parameters, and gap acceptance at
// stop/yield-controlled routes (agents/traffic_rules.h).
struct BehaviorPreset {
  std::string name;                  // cautious | normal | aggressive
  std::string model = "idm";         // driver model name (registry: agents/driver_model.cpp)
  std::map<std::string, double> params;  // the model's own parameters (unset: the model's default)
  double speed_min_kmh = 20, speed_max_kmh = 25;
  double headway_s = 1.5;            // IDM time headway T
  double min_gap_m = 2.0;            // IDM jam distance s0
  double accel_mps2 = 1.5;           // IDM maximum acceleration a
  double comfortable_braking_mps2 = 2.0;  // IDM comfortable deceleration b
  double max_braking_mps2 = 6.0;     // hard limit on deceleration
  double reaction_delay_s = 0.5;     // a new obstacle in the path is reacted to after this
  double accel_exponent = 4.0;       // IDM delta
  // Gap acceptance (rivals on stop and yield routes):
  double critical_gap_s = 4.0;       // go only if no priority vehicle reaches the junction within this
  double stop_time_s = 1.0;          // standstill at a stop line before gap acceptance (rule stop)
};

struct TrafficSettings {
  double rival_length_m = 4.5;
  double rival_width_m = 1.8;
  double rival_height_m = 1.5;
  double spawn_clearance_m = 3.0;  // free bumper-to-bumper space required around a spawn spot
  int spawn_attempts = 200;        // random tries per rival at episode start
  double lookahead_m = 80;         // how far along its path a rival looks for obstacles
  double yield_ego_speed_mps = 0;  // rivals yield to an ego past the stop line moving at least this fast (0: also standing)
  double stop_speed_mps = 0.1;     // a rival at or below this speed ...
  double stop_window_m = 2.0;      // ... with its front at most this far before its stop line has stopped there
};

// Position labels and blocking follow from the route geometry
// (agents/perception.h, worlds/README.md "Perception labels").
struct PerceptionSettings {
  double at_distance_m = 10.0;       // rival: "at" within this distance before its junction region
  double ego_at_distance_m = 1.5;    // ego: "at" when its front is within this of the stop line (or past it)
  double cautious_max_kmh = 15;      // measured speed <= this: cautious
  double aggressive_min_kmh = 30;    // measured speed >= this: aggressive
  double visibility_threshold = 0.4; // clr_line_of_sight = yes when visibility > this
  double sensor_range_m = 50;        // rivals perceived within this distance (unobstructed ray)
  double sample_spacing_m = 2.0;     // sight samples along the through road lanes
  double sample_range_m = 50;        // ... within this distance of the junction centre
  double eye_forward_m = 0.3;        // driver's eye relative to the ego's body centre
  double eye_left_m = 0.4;
  double eye_height_m = 1.2;
  double position_noise_m = 0.3;     // σ of the measured rival position (per axis)
  double speed_noise_mps = 0.5;      // σ of the measured rival speed
};

struct EgoSettings {
  std::string route = "ego_left";    // id of the route the ego drives
  double start_before_line_m = 10;   // front bumper distance before the stop line at t=0
  double start_speed_kmh = 0;
  double go_speed_kmh = 25;
  double creep_speed_kmh = 5;        // edge
  double approach_braking_mps2 = 2.5;  // comfortable stop at the line during the approach
  double speed_gain = 2.0;           // 1/s, P-gain of the speed controller
  double stopped_speed_mps = 0.05;   // below this the ego counts as stopped at the line
  double stop_line_window_m = 1.0;   // ... when its front is at most this far before the line
  double length_m = 4.5, width_m = 1.8, height_m = 1.5;
  double wheelbase_m = 2.7;
  double max_steer_rad = 0.6;
  double max_steer_rate = 1.0;       // rad/s
  double max_accel_mps2 = 2.5;
  double max_braking_mps2 = 8.0;     // stop = full braking
  double lookahead_base_m = 3.0;     // pure pursuit lookahead = base + gain * speed
  double lookahead_gain_s = 0.5;
  // Car following after the stop (stop/edge/go never drive into a car ahead
  // going the same way; crossing traffic is the planner's business):
  double follow_headway_s = 1.5;
  double follow_min_gap_m = 2.5;
  double follow_braking_mps2 = 3.0;   // IDM comfortable deceleration
  double follow_heading_deg = 35;     // a rival counts as "ahead, same way" within this heading difference
};

struct EpisodeSettings {
  double dt_s = 0.05;
  double max_time_s = 30;
  double deadlock_speed_mps = 0.1;
  double deadlock_time_s = 10;
  double goal_radius_m = 4;
};

// MODIA's settings are the planner's own (planner/modia_config.h).
using ModiaSettings = planner::ModiaConfig;

// Throws std::invalid_argument "unknown solver 'x' (want qmdp|pbvi)".
void check_solver_name(const std::string& name);

// Simulation steps per planner step: round(decision_period_s / dt_s), 1 when
// decision_period_s is 0. Throws std::invalid_argument when the period is not
// a whole multiple of dt_s (within 1e-9 s).
int decision_steps(const EpisodeSettings& episode, const ModiaSettings& modia);

struct RouteConflicts;  // agents/route_conflicts.h

struct Scenario {
  std::string name;
  std::string source;              // the file it came from
  std::vector<LaneDesc> lanes;
  sim::OrientedBox junction;
  sim::Vec2 stop_line_a, stop_line_b;
  std::vector<RouteDesc> ego_routes;
  std::vector<RouteDesc> rival_routes;
  std::vector<OccluderDesc> occluders;
  std::vector<std::string> visibilities{"no", "yes"};
  std::vector<DensityPreset> densities;
  std::vector<BehaviorPreset> behaviors;
  TrafficSettings traffic;
  PerceptionSettings perception;
  EgoSettings ego;
  EpisodeSettings episode;
  ModiaSettings modia;
  // Where the routes meet, computed once from the geometry above when the
  // world is loaded (agents/route_conflicts.h); null for a hand-made
  // scenario, and ignored when it no longer matches it (route_conflicts()).
  std::shared_ptr<const RouteConflicts> conflicts;

  const RouteDesc& ego_route() const;  // throws std::invalid_argument if ego.route is unknown
};

// One environment of a scenario, named VIS-DENSITY-BEHAVIOR.
struct EnvSelection {
  std::string name;
  std::string visibility;
  DensityPreset density;
  BehaviorPreset behavior;
};

// Throws std::invalid_argument "unknown environment 'x' ..." naming the bad part.
EnvSelection select_environment(const Scenario& scenario, const std::string& name);
// Every VIS-DENSITY-BEHAVIOR of the scenario, visibility outermost, then
// density, then behavior, each in file order (for the shipped world this is
// planner::all_environments()' order).
std::vector<std::string> environment_names(const Scenario& scenario);
// The scenario's environments for learning and the filter: its visibility
// variants, densities and behaviors in declared order, coordinates by the
// paper's coding (planner::EnvironmentSpace: visibility 0,1,..., density =
// vehicles, behavior 1,2,...). The shipped world gives
// planner::EnvironmentSpace::paper(). Throws std::invalid_argument when the
// presets do not make a space (planner::EnvironmentSpace::check()).
planner::EnvironmentSpace environment_space(const Scenario& scenario);

}  // namespace efsim::agents
