// Load-time checks that a world makes sense as a road scene (issue 12 item 6),
// beyond each value being well-formed: routes lie on lanes, the ego route
// crosses the stop line, occluders do not sit on any route.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "agents/scenario.h"

namespace efsim::worlds {

// Where the checked elements are in the file (for FILE:LINE).
struct WorldLines {
  int world = 1, ego = 1, stop_line = 1;
  std::map<std::string, int> routes;  // route id -> line of its <route>
  std::vector<int> occluders;         // per Scenario::occluders entry
  // Per occluder: its allow_on_route="true" (a truck parked in a lane on
  // purpose, an obstacle the scene is about): exempt from the route check.
  std::vector<bool> occluder_on_route_allowed;
};

// How far a route may stray from a lane's edge (m) before it is off the road:
// the route points of the shipped worlds are on lane centre lines; a small
// slack lets a hand-written corner cut the kerb.
constexpr double kRouteLaneSlack = 0.5;

// Throws std::runtime_error "FILE:LINE: message":
//  - a route point (sampled every 1 m) farther than width/2 + kRouteLaneSlack
//    from every lane's centre line and outside the junction box (skipped when
//    the world declares no lanes);
//  - the ego route <ego route> not crossing the <stop_line> segment;
//  - an occluder overlapping the footprint of a vehicle on any route (the
//    ego's size on ego routes, the rivals' on rival routes), unless it says
//    allow_on_route="true".
void check_world_sanity(const agents::Scenario& sc, const WorldLines& lines);

}  // namespace efsim::worlds
