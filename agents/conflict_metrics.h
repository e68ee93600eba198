// Conflict safety metrics (issue 9): against rivals whose path crosses or
// joins the ego's, the minimum time-to-collision (TTC) and the minimum
// post-encroachment time (PET) over an episode. Unlike 1/min-distance, a
// rival passing in the adjacent lane (3.5 m away, paths never meeting) is no
// conflict, and standing still at the line is safe whatever passes.
//
// Conflict point of an ego path and a rival path: the first point along the
// ego path (sampled every 0.25 m) that lies within `meet_radius_m` of the
// rival path; the arc lengths c_e (ego path) and c_r (rival path, its
// projection). No such point: the rival's path does not cross the ego's.
// A vehicle occupies the conflict point while its centre is within
// h = own length / 2 + other's width / 2 of it along its path.
// TTC at one step (constant speeds along the paths): each vehicle's interval
// [enter, exit] of occupancy from now; when both intervals overlap, TTC =
// the later of the two entries (0 when both are in it now); a vehicle that
// stands still outside, or has passed the point, has no conflict.
// PET of one rival: the time from the first vehicle leaving the conflict
// point to the second one entering it (0 if they occupy it at once); only
// when both passed through it during the episode.
// Both are capped at `cap_s` (the cap means "no conflict within cap_s").
#pragma once
#include <map>
#include <vector>

#include "sim/geometry.h"

namespace efsim::agents {

struct ConflictSettings {
  double meet_radius_m = 1.0;  // paths closer than this meet (lanes are 3.5 m apart)
  double cap_s = 10.0;         // TTC and PET above this are reported as this
};

struct ConflictPoint {
  bool any = false;
  double ego_s = 0;    // c_e: arc length on the ego path
  double rival_s = 0;  // c_r: arc length on the rival path
};

ConflictPoint conflict_point(const sim::Polyline& ego_path, const sim::Polyline& rival_path,
                             double meet_radius_m);

struct ConflictMetrics {
  double min_ttc = 0;       // s, capped at cap_s
  double min_pet = 0;       // s, capped at cap_s
  int conflict_rivals = 0;  // rivals on a crossing path that came within the TTC horizon (TTC < cap)
};

// One vehicle at one step, as the monitor needs it.
struct PathState {
  int id = -1;     // rival id (unused for the ego)
  int route = -1;  // rival route index (unused for the ego)
  double s = 0;    // centre arc length along its path
  double speed = 0;
  double length = 0, width = 0;
};

// TTC of one pair at one step (see above), +inf when there is no conflict.
double time_to_collision(const PathState& ego, double ego_c, const PathState& rival, double rival_c);

class ConflictMonitor {
 public:
  // Conflict points of the ego path with every rival route, once.
  ConflictMonitor(const sim::Polyline& ego_path, const std::vector<sim::Polyline>& rival_routes,
                  ConflictSettings settings = {});
  // After each simulation step, at time t (end of the step).
  void observe(double t, const PathState& ego, const std::vector<PathState>& rivals);
  ConflictMetrics result() const;
  const std::vector<ConflictPoint>& points() const { return points_; }

 private:
  struct Occupancy {
    double enter = -1, exit = -1;  // first time in, last time in (-1: never)
  };
  struct PairTrack {
    Occupancy ego, rival;
    bool counted = false;
  };
  ConflictSettings settings_;
  std::vector<ConflictPoint> points_;
  std::map<int, PairTrack> pairs_;  // by rival id
  double min_ttc_;
  int conflict_rivals_ = 0;
};

}  // namespace efsim::agents
