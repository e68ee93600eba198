// Rival traffic: the density's number of rivals spawned at random free spots
// along the rival routes at episode start, moved by the behavior's driver
// model (agents/driver_model.h, one instance per rival; IDM by default)
// along their paths (reacting, after their reaction delay, to other rivals
// and to the ego when its footprint is in their lane corridor ahead, at
// once to a parked car or building in it, and to their route's traffic
// rule: agents/traffic_rules.h), and respawned at a route entry when they
// leave the traffic area.
// Every rival is a kinematic body of the sim::World; its id is the body id
// (a respawned rival is a new body with a new id).
#pragma once
#include <memory>
#include <utility>
#include <vector>

#include "agents/driver_model.h"
#include "agents/traffic_rules.h"
#include "agents/random.h"
#include "agents/route_conflicts.h"
#include "agents/scenario.h"
#include "sim/geometry.h"
#include "sim/world.h"

namespace efsim::agents {

struct Rival {
  int id = -1;            // sim::World body id
  int route = 0;          // index into Traffic::routes()
  double s = 0;           // arc length of the body centre along the route
  double speed = 0;       // m/s
  double desired_speed = 0;
  double accel = 0;       // last applied
  sim::OrientedBox box;   // current footprint
  sim::Vec2 fwd, left;    // box.pose.forward() and left(), cached when Traffic moves it
  // Obstacles in the path and since when (the reaction delay starts there).
  std::vector<std::pair<int, double>> noticed;
  bool fresh = true;      // just spawned: already knows what is ahead
  RuleState rule;         // progress through its route's traffic rule
  std::shared_ptr<DriverModel> driver;  // its own driver-model instance
};

// Something a rival may have to react to.
struct Obstacle {
  int id = -1;
  sim::OrientedBox box;
  double speed = 0;
  // The ego only: its centre's arc length on its route, and whether it is
  // pulling out (released at the stop sign with its front past the line).
  double route_s = -1;
  bool pulling_out = false;
};

class Traffic {
 public:
  // `world` must outlive the Traffic; count rivals of `behavior`. The route
  // geometry is `conflicts` (null: the scenario's, agents/route_conflicts.h
  // route_conflicts); its yield zones are set_ego_path's for the scenario's
  // ego route from its stop line on.
  Traffic(const Scenario& scenario, const BehaviorPreset& behavior, int count, sim::World& world,
          std::shared_ptr<const RouteConflicts> conflicts = nullptr);

  // The ego's route (centre line) and footprint size, from `from_s` on
  // (past the stop line): for every rival route, the stretch of that
  // route's corridor the ego's footprint sweeps while crossing or joining it
  // (the conflict zone). A rival yields to an ego that is pulling out
  // (Obstacle::pulling_out) and has not cleared the zone yet, as to a
  // standing car at the zone's near edge (at the latest where it would enter
  // the junction box), if it can still stop before it
  // with max_braking_mps2; else it carries on (and reacts to the ego's
  // footprint only once it is in its corridor).
  // (Tests and hand-made scenes; an episode uses the precomputed zones.)
  void set_ego_path(const sim::Polyline& route, double length, double width, double from_s);

  // Places up to `count` rivals at random free spots (free of `ego` and the
  // occluders by spawn_clearance_m); fewer if no free spot is found in
  // spawn_attempts tries (reported by rivals().size()).
  void spawn_initial(Rng& rng, const Obstacle& ego);
  // One step of length dt at time t (before the step).
  void step(double t, double dt, Rng& rng, const Obstacle& ego);

  const std::vector<Rival>& rivals() const { return rivals_; }
  // The conflict zone of rival route `route` with the ego's path (set_ego_path):
  // {ego centre arc length from which the ego has cleared it, arc length of the
  // zone's near edge on the rival route}; {-1, -1} when the paths never meet.
  std::pair<double, double> conflict_zone(int route) const;
  const std::vector<sim::Polyline>& routes() const { return routes_; }
  const TrafficRules& rules() const { return rules_; }
  // Where the routes meet (computed once per world; shared with Perception).
  const std::shared_ptr<const RouteConflicts>& conflicts() const { return geometry_; }
  // Ids of the parked cars and buildings in the world, with their boxes
  // (rivals brake for those in their corridor).
  const std::vector<std::pair<int, sim::OrientedBox>>& occluders() const { return occluders_; }
  int pending() const { return pending_; }  // rivals waiting for a free entry

  // The first obstacle in `r`'s corridor ahead (nearest gap), or nothing;
  // exposed for tests.
  Leader in_path(const Rival& r, const Obstacle& o) const;
  // Adds a rival on route index `route` at arc length s (body centre) with
  // the given speed and desired speed; exposed for tests and hand-made scenes.
  void add_rival(int route, double s, double speed, double desired);

 private:
  sim::OrientedBox box_at(int route, double s) const;
  // box_at with the box's forward() and left() (cached per route segment).
  sim::OrientedBox box_at(int route, double s, sim::Vec2& fwd, sim::Vec2& left) const;
  // Where an obstacle's centre projects onto a route: arc length and frame.
  // A step asks it once per (route, obstacle), not per rival pair.
  struct Projection {
    bool valid = false;
    double s = 0;
    sim::Polyline::Frame q;
  };
  Projection project(int route, sim::Vec2 p) const;
  // in_path with the rival's forward() and the obstacle's forward() and
  // left() given (the per-step pass computes each once, not per pair), and
  // the obstacle's projection onto the rival's route (filled in when first
  // needed if `proj` is not valid yet; null: computed here).
  Leader in_path(const Rival& r, sim::Vec2 r_fwd, const Obstacle& o, sim::Vec2 o_fwd, sim::Vec2 o_left,
                 Projection* proj = nullptr) const;
  // Where the ego's swept path meets a rival route's corridor.
  using Conflict = YieldZone;
  std::vector<Conflict> conflicts_;
  int pick_route(Rng& rng) const;
  bool spot_free(const sim::OrientedBox& box, const Obstacle& ego, double clearance) const;

  const Scenario* scenario_;
  std::shared_ptr<const RouteConflicts> geometry_;
  BehaviorPreset behavior_;
  int count_;
  sim::World* world_;
  std::vector<sim::Polyline> routes_;
  std::vector<double> route_width_;
  std::vector<double> weights_;
  std::vector<Rival> rivals_;
  std::vector<std::pair<int, sim::OrientedBox>> occluders_;
  std::vector<std::pair<sim::Vec2, sim::Vec2>> occluder_axes_;  // forward(), left() of occluders_
  std::vector<Projection> occluder_proj_;  // [route · |occluders| + k]: they never move
  std::vector<Projection> proj_;           // per step: [route · (n + 1) + j], j = n the ego
  // step()'s working lists, kept between steps for their capacity (no allocation per step).
  std::vector<std::vector<std::pair<int, Leader>>> found_;
  std::vector<std::vector<char>> skip_;
  std::vector<std::pair<int, Leader>> obstacles_;
  std::vector<std::pair<int, double>> noticed_;
  TrafficRules rules_;
  int pending_ = 0;
};

}  // namespace efsim::agents
