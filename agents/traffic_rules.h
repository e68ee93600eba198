// Traffic rules for rivals (issue 12): every rival route has a rule at the
// junction (<route rule="priority|stop|yield" stop_s_m="...">).
//   priority  drive on; only car following and the ego's conflict zone
//             (agents/traffic.h) slow it down. The paper's rivals.
//   stop      come to a full stop at the route's stop line (speed <=
//             <traffic stop_speed_mps> with the front within stop_window_m
//             of the line), stand for the behavior's stop_time_s, then go
//             only when the gap is acceptable (below); until then the line
//             is a standing obstacle to the driver model.
//   yield     the same gap acceptance on the approach, without the stop:
//             the line is an obstacle only while the gap is too short and
//             the rival can still stop (v² <= 2 max_braking · distance).
// Gap acceptance for a rival R on a stop/yield route, against every vehicle
// V on a route that conflicts with R's (their corridors overlap inside the
// junction box and they do not enter from the same lane):
//   - V is inside the junction box, or has accepted its own gap and not yet
//     left the box: wait;
//   - V's route is priority and V reaches the box within the behavior's
//     critical_gap_s (distance / max(speed, 0.1 m/s)): wait;
//   - V's route is stop/yield and V is waiting at its line and stopped
//     before R (first come, first served; ties: the lower id): wait;
//   - the ego is pulling out and has not cleared R's conflict zone: wait.
// Two-way stops: stop on the minor arms, priority on the major. All-way
// stops: stop on every arm (first come, first served). Once a rival accepts
// (or a yield rival can no longer stop) it is committed and goes.
// The rules draw no random numbers; a world without stop/yield routes
// behaves exactly as before.
#pragma once
#include <cstddef>
#include <vector>

#include "agents/driver_model.h"
#include "agents/route_conflicts.h"
#include "agents/scenario.h"
#include "sim/geometry.h"

namespace efsim::agents {

struct Rival;

// m: a held rival aims to stop this far before its line (a driver model
// approaches its jam distance from above and may overshoot it slightly).
inline constexpr double kLineMargin = 0.5;

// One rival's progress through its rule.
struct RuleState {
  bool passed = false;     // front past the stop line (or spawned past it)
  bool stopped = false;    // came to a full stop at the line
  double stopped_at = 0;   // s, when (first come, first served)
  bool committed = false;  // accepted its gap: goes without checking again
};

class TrafficRules {
 public:
  // The junction spans and route conflicts come from `conflicts` (computed
  // once per world, agents/route_conflicts.h); both must outlive the rules.
  TrafficRules(const Scenario& scenario, const RouteConflicts& conflicts);

  bool any() const { return any_; }  // some route is stop or yield
  RouteRule rule(int route) const { return info_[route].rule; }
  // Whether rivals on routes a and b must give way to each other at the junction.
  bool conflicting(int a, int b) const { return (*conflict_)[a][b] != 0; }

  // State of a rival placed with its centre at s on `route`.
  RuleState spawn_state(int route, double s) const;
  // The highest speed a rival placed at s on a stop route may start with so
  // that it stops at its line with comfortable braking; `speed` elsewhere.
  double spawn_speed(int route, double s, double speed, const BehaviorPreset& b) const;

  // The stop line as a standing leader (gap from the front to the line plus
  // min_gap_m less kLineMargin, so the driver model's jam distance ends just
  // before the line; Traffic also never moves a held rival's front past it) for
  // rivals[i] at time t, or none; marks the rival committed when it accepts.
  // `ego_blocks`: the ego is pulling out through this rival's conflict zone.
  Leader hold(std::size_t i, std::vector<Rival>& rivals, double t, bool ego_blocks, const BehaviorPreset& b) const;
  // The centre arc length at which rival r's front is at its route's stop line.
  double line_center_s(const Rival& r) const;
  // After the rival moved during the step that started at t: passed / stopped.
  void after_move(Rival& r, double t) const;

 private:
  struct RouteInfo {
    RouteRule rule = RouteRule::priority;
    double stop_s = -1;
    JunctionSpan span;  // where the route's footprint meets the junction box
  };
  bool clear(std::size_t i, const std::vector<Rival>& rivals, const BehaviorPreset& b) const;

  const Scenario* scenario_;
  std::vector<RouteInfo> info_;
  const std::vector<std::vector<char>>* conflict_;
  bool any_ = false;
};

}  // namespace efsim::agents
