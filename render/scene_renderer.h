// Draws a world snapshot (sim::StaticScene + sim::Snapshot) offscreen with
// OSMesa: ground, roads, markings, stop line, junction box, occluders, ego and
// rivals as extruded shaded boxes, then, after read-back, text: legend, time,
// the ego's applied action and per-DC badges. Colours: render/colours.h.
#pragma once
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "sim/snapshot.h"

namespace efsim::render {

enum class View { topdown, chase };
View parse_view(const std::string& name);  // "topdown" | "chase"; throws std::invalid_argument

// One decision component's label, drawn next to its rival: the action it
// wants and its leading belief, e.g. {3, "stop", "at-inside-yes 0.62"}.
struct DcBadge {
  int rival_id = -1;
  std::string action;  // "stop" | "edge" | "go" (anything else is drawn grey)
  std::string text;
};

struct Overlays {
  bool rays = false;   // sight rays: green reached, red blocked (up to the hit point)
  bool route = false;  // the ego's route polyline
  bool dcs = false;    // DcBadge labels
};
// "rays,route,dcs" (any subset, comma separated; "" or "none" = no overlay).
// Throws std::invalid_argument naming an unknown overlay.
Overlays parse_overlays(const std::string& list);

struct FrameOptions {
  View view = View::topdown;
  int width = 1280, height = 720;
  Overlays overlays;
  std::vector<DcBadge> badges;  // drawn when overlays.dcs
  std::string ego_action;       // drawn top-left when not empty
  bool legend = true;
  bool caption = true;          // time (and visibility) top-left
  int text_scale = 2;
  ChaseOptions chase;
};

class SceneRenderer {
 public:
  // Creates the OSMesa context (throws std::runtime_error when it cannot).
  SceneRenderer(int width = 1280, int height = 720);

  // The full frame: GL scene, read back, flipped, text drawn on top.
  Image render(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
               const FrameOptions& options);
  // The camera render() uses for these inputs (for placing labels / tests).
  static Camera camera(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
                       const FrameOptions& options);

 private:
  void draw_gl(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
               const FrameOptions& options, const Camera& camera);
  OsmesaContext ctx_;
  // Reused between frames: interleaved triangle vertices (xyz) and colours.
  std::vector<float> tri_xyz_, line_xyz_;
  std::vector<unsigned char> tri_rgba_, line_rgba_;
};

Rgba body_colour(const sim::BodySnapshot& body);  // by role, rivals by behavior

}  // namespace efsim::render
