// A SUMO network (.net.xml, as netconvert writes it, also from OpenDRIVE) ->
// the text of a world file (schema: worlds/README.md): the lanes around one
// junction, the junction area, the ego's stop line, one route per connection
// with its traffic rule, occluders from polygon files, and every setting that
// is not geometry copied from a template world. `efsim import` is the CLI.
#pragma once
#include <string>
#include <vector>

namespace efsim::worlds {

struct ImportOptions {
  std::string name;                 // <world name>; empty: the net file's stem
  std::string ego_from, ego_to;     // edge or lane ids; empty: a stop-controlled approach, turning left
  // SUMO's link state 'm' (a minor link at a priority junction) as a rule:
  // "stop" (the paper's stop-controlled arm; OpenDRIVE input carries no stop
  // signs through netconvert, so minor links are all it says) or "yield".
  std::string minor_rule = "stop";
  double radius_m = 100;            // lanes and routes are cut to this distance from the junction centre
  double ego_approach_m = 34;       // the ego route starts this far before the stop line (the paper's world: 34)
  double ego_exit_m = 25;           // ... and ends this far past the junction area
  std::string template_world;       // environments, traffic, perception, ego, episode, modia copied from it
  std::vector<std::string> polygon_files;  // SUMO <poly> shapes -> occluders of visibility "no"
};

// Throws std::runtime_error "FILE:LINE: message" for a net without a junction
// the ego can use, unknown --ego-from/--ego-to ids or a bad polygon; the text
// returned loads with load_world().
std::string import_sumo_net(const std::string& net_path, const ImportOptions& options);

}  // namespace efsim::worlds
