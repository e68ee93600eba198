// Draws a world snapshot (sim::StaticScene + sim::Snapshot) offscreen with
// OSMesa: ground, roads, markings, stop line, junction box, occluders, ego and
// rivals as extruded shaded boxes (perceived rivals ringed white; the ego last,
// on top of everything, ringed black and white), then, after read-back, text:
// time, the ego's applied action beside it, one-line badges for the DCs that
// matter with leader lines, and a compact legend along the bottom.
// Colours: render/colours.h.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/text.h"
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
  bool rays = false;   // sight rays: white reached; black blocked up to the hit point, faded beyond it
  bool route = false;  // the ego's route polyline
  bool dcs = false;    // DcBadge labels
};
// "rays,route,dcs" (any subset, comma separated; "" or "none" = no overlay).
// Throws std::invalid_argument naming an unknown overlay.
Overlays parse_overlays(const std::string& list);

struct FrameOptions {
  View view = View::topdown;
  int width = 1280, height = 720;
  // Top-down: half-size in metres of the shorter side of the scene area,
  // centred on the junction, then shifted so that no more than frame_margin
  // metres of empty ground show beyond the outermost road or occluder on any
  // side (a T-junction has no road north of it), and just enough to keep the
  // ego in frame; <= 0 uses the scene's own extent. 32 m shows the junction,
  // the stop line and the occluders large; sight rays (50 m) may run off.
  double extent = 32;
  double frame_margin = 8;  // metres of ground kept beyond the roads and occluders
  Overlays overlays;
  // The ego driver's eye (perception's eye point). With hidden_region, the
  // ground hidden from it is shaded: each occluder's shadow cast from the eye
  // (the wedge between the rays through its two silhouette corners, from the
  // occluder outwards), colours::hidden over it; and the road sample points
  // whose sight ray is blocked (snapshot.rays) are marked. Unset: the first
  // sight ray's origin when the snapshot has rays, else no shading.
  std::optional<sim::Vec2> eye;
  bool hidden_region = true;
  std::vector<DcBadge> badges;  // drawn when overlays.dcs (see choose_badges)
  double badge_radius = 35;     // badges for rivals perceived or within this many metres of the ego
  int max_badges = 6;           // at most this many (the deciding DC always among them)
  // Drawn beside the ego when not empty; its first word is the applied
  // action (stop/edge/go, which picks the colour), the rest says what the
  // ego does, e.g. "go (braking for the line)".
  std::string ego_action;
  bool legend = true;  // a strip along the bottom, below the scene (never over the road)
  // The header strip above the scene: `header` (e.g. "no-low-normal  seed 3
  // model prior  policy modia") on the first line when not empty, then
  // "t = 6.30 s   ego 4.2 m/s   go (braking for the line)   visibility 0.42",
  // then `outcome` when not empty (e.g. "collision with rival 13").
  bool caption = true;
  std::string header;
  std::string outcome;
  int collided_with = -1;  // rival id: a collision marker where it meets the ego
  bool rival_ids = true;   // each rival's id on its roof (where it fits)
  bool scale_bar = true;   // top-down: a bar of a round length (1, 2, 5, 10, 20, 50 m) bottom right
  // Font pixel size of every label; 0 = text_size_for(width, height) (18 px at 1280×720).
  int text_size = 0;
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
  int leader_x = 0, leader_y = 0;  // where its leader line leaves the box (runs to the anchor)
  // Chase view: the camera cannot see the rival (an occluder hides its whole
  // roof); the label says "(behind a building)", the leader is dashed and
  // the rival's roof outlined dashed over what hides it.
  bool hidden = false;
};

// The occluder that hides `body` from a camera at `eye` (none of its roof
// centre and four roof corners, pulled 10 % in, is in sight), or nullptr
// when the camera sees some of it.
const sim::BodySnapshot* hiding_occluder(const sim::StaticScene& scene, Vec3 eye, const sim::BodySnapshot& body);

// The scale bar render() draws (top-down): `metres` long, `pixels` wide,
// its left end at (x, y) in image pixels. metres = 0 when none is drawn.
struct ScaleBar {
  double metres = 0;
  int pixels = 0, x = 0, y = 0;
};

// The header strip's lines (see FrameOptions::caption).
std::vector<std::string> frame_header_lines(const sim::Snapshot& snapshot, const FrameOptions& options);

// The legend's entries for these inputs, in drawing order (e.g. "ego", ...,
// "hidden from the ego" when the hidden region is shaded).
std::vector<std::string> legend_labels(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
                                       const FrameOptions& options);

class SceneRenderer {
 public:
  // Creates the OSMesa context (throws std::runtime_error when it cannot).
  SceneRenderer(int width = 1280, int height = 720);

  // The full frame: GL scene, read back, flipped, text drawn on top.
  Image render(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
               const FrameOptions& options);
  // The camera for the whole image (no header or legend strip): what
  // frame_camera() gives when options.caption and options.legend are off.
  static Camera camera(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
                       const FrameOptions& options);
  // The same for a scene area of `height` rows starting `top` rows down.
  static Camera camera(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
                       const FrameOptions& options, int top, int height);
  // The badge boxes render() draws for these inputs (chosen, laid out so no
  // two overlap and none covers the ego or the caption).
  std::vector<BadgePlacement> place_badges(const sim::StaticScene& scene,
                                           const sim::Snapshot& snapshot,
                                           const FrameOptions& options) const;
  // The header lines render() draws for these inputs (empty without caption).
  std::vector<std::string> header_lines(const sim::Snapshot& snapshot, const FrameOptions& options) const;
  ScaleBar scale_bar(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
                     const FrameOptions& options) const;
  // The camera render() uses (for placing labels / tests): the scene area is
  // the image minus the header strip (top) and the legend strip (bottom).
  Camera frame_camera(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
                      const FrameOptions& options) const;

 private:
  // `bottom`: image rows below the scene area (the legend strip).
  void draw_gl(const sim::StaticScene& scene, const sim::Snapshot& snapshot,
               const FrameOptions& options, const Camera& camera, int bottom);
  OsmesaContext ctx_;
  Font font_;
  // Reused between frames: interleaved triangle vertices (xyz) and colours.
  // The ego has its own batch, drawn last over a cleared depth buffer.
  // Translucent batches (shadows, faded ray ends) are drawn after them, blended.
  std::vector<float> tri_xyz_, line_xyz_, ego_xyz_, shade_xyz_, fade_xyz_;
  std::vector<unsigned char> tri_rgba_, line_rgba_, ego_rgba_, shade_rgba_, fade_rgba_;
};

Rgba body_colour(const sim::BodySnapshot& body);  // by role, rivals by behavior

// The shadow of a convex footprint cast from `eye` out to `reach` metres: a
// quadrilateral (silhouette corner A, silhouette corner B, B pushed out, A
// pushed out), counter-clockwise. Empty when the eye is inside the footprint.
std::vector<sim::Vec2> shadow_polygon(const sim::OrientedBox& footprint, sim::Vec2 eye, double reach);

}  // namespace efsim::render
