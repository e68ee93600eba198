// A plain-data picture of the world at one instant: what render/ draws and
// what a trace can store. No Bullet types, no planner types.
#pragma once
#include <string>
#include <vector>

#include "sim/geometry.h"

namespace efsim::sim {

enum class BodyRole { ego, rival, parked_car, building };

struct BodySnapshot {
  int id = -1;
  BodyRole role = BodyRole::rival;
  OrientedBox box;
  double height = 1.5;     // metres, for 3D views
  int behavior = -1;       // rivals: 0 cautious, 1 normal, 2 aggressive; else -1
  double speed = 0;        // m/s
  bool perceived = false;  // rivals: seen by the ego this step
};

struct LaneSnapshot {
  std::vector<Vec2> centerline;
  double width = 3.5;
};

struct SightRay {
  Vec2 from, to;
  bool blocked = false;  // true: an occluder or vehicle stops it before `to`
  Vec2 hit;              // where it stopped when blocked
};

// The parts of the scene that never move during an episode.
struct StaticScene {
  std::vector<LaneSnapshot> lanes;
  Vec2 stop_line_a, stop_line_b;  // the stop line as a segment across the stem
  OrientedBox junction;           // the junction box
  std::vector<BodySnapshot> occluders;  // parked cars and buildings
  std::vector<Vec2> ego_route;
  double extent = 60;             // half-size of the area worth drawing around the junction
};

struct Snapshot {
  double t = 0;
  std::vector<BodySnapshot> vehicles;  // ego first, then rivals
  std::vector<SightRay> rays;          // this step's sight lines (optional overlay)
  double visibility = 0;               // visible fraction of the through road's sample points
};

}  // namespace efsim::sim
