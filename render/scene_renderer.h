// Draws a world snapshot (sim::StaticScene + sim::Snapshot) offscreen with
// OSMesa: ground, roads, markings, stop line, junction box, occluders, ego and
// rivals as extruded shaded boxes (perceived rivals ringed white; the ego last,
// on top of everything, ringed black and white), then, after read-back, text:
// time, the ego's applied action beside it, one-line badges for the DCs that
// matter with leader lines, and a compact legend along the bottom.
// Colours: render/colours.h.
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

// One decision component's label: the action it wants and a short belief
// text, drawn as one line "13 stop  rv=at .62 blk=yes .81 los=no .55" in the
// action's colour with a leader line to its rival.
struct DcBadge {
  int rival_id = -1;
  std::string action;     // "stop" | "edge" | "go" (anything else is drawn grey)
  std::string text;       // e.g. "rv=at .62 blk=yes .81 los=no .55"
  bool deciding = false;  // the DC whose wish the ego took: always drawn, white frame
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
  // Top-down: half-size in metres of the shorter image side, centred on the
  // junction (shifted just enough to keep the ego in frame); <= 0 uses the
  // scene's own extent. 32 m shows the junction, the stop line and the
  // occluders large; sight rays (50 m) may run off the frame.
  double extent = 32;
  Overlays overlays;
  std::vector<DcBadge> badges;  // drawn when overlays.dcs (see choose_badges)
  double badge_radius = 35;     // badges for rivals perceived or within this many metres of the ego
  int max_badges = 6;           // at most this many (the deciding DC always among them)
  std::string ego_action;       // drawn beside the ego when not empty
  bool legend = true;           // one or two rows along the bottom
  bool caption = true;          // time and visibility top-left
  int text_scale = 2;
  ChaseOptions chase;
};

// The badges render() draws, most important first: the deciding DC, then
// rivals perceived this step, then the others within badge_radius of the ego,
// each group nearest first (ties: lower rival id), at most max_badges (but
// never dropping the deciding DC). A badge whose rival is not in the snapshot
// is never drawn. `omitted` = badges.size() - shown.size().
struct BadgeChoice {
  std::vector<DcBadge> shown;
  int omitted = 0;
};
BadgeChoice choose_badges(const sim::Snapshot& snapshot, const FrameOptions& options);

// Where a badge went: its box in image pixels and the point its leader line
// runs to (the rival's roof centre).
struct BadgePlacement {
  DcBadge badge;
  std::string label;  // the drawn text
  int x = 0, y = 0, w = 0, h = 0;
  int anchor_x = 0, anchor_y = 0;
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
  // The badge boxes render() draws for these inputs (chosen, laid out so no
  // two overlap and none covers the ego or the caption).
  static std::vector<BadgePlacement> place_badges(const sim::StaticScene& scene,
                                                  const sim::Snapshot& snapshot,
                                                  const FrameOptions& options);

 private:
  void draw_gl(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
               const FrameOptions& options, const Camera& camera);
  OsmesaContext ctx_;
  // Reused between frames: interleaved triangle vertices (xyz) and colours.
  // The ego has its own batch, drawn last over a cleared depth buffer.
  std::vector<float> tri_xyz_, line_xyz_, ego_xyz_;
  std::vector<unsigned char> tri_rgba_, line_rgba_, ego_rgba_;
};

Rgba body_colour(const sim::BodySnapshot& body);  // by role, rivals by behavior

}  // namespace efsim::render
