// Cameras for snapshots: a top-down orthographic view framing the junction
// and a perspective chase view behind and above the ego. A camera is one
// view-projection matrix (column-major, as GL loads it) plus the image size;
// project() maps a world point to a pixel with the same matrix GL uses, so
// tests and text labels land where GL drew.
#pragma once
#include <array>

#include "sim/geometry.h"
#include "sim/snapshot.h"

namespace efsim::render {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

using Mat4 = std::array<double, 16>;  // column-major: m[col*4 + row]

Mat4 mat_mul(const Mat4& a, const Mat4& b);
Mat4 ortho(double left, double right, double bottom, double top, double near, double far);
Mat4 perspective(double fovy_rad, double aspect, double near, double far);
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);

struct Pixel {
  double x = 0, y = 0;   // image coordinates, origin top-left, y down
  double depth = 0;      // NDC depth in [-1, 1] when inside the view volume
  bool in_front = true;  // false when the point is behind a perspective camera
};

struct Camera {
  Mat4 view_proj{};
  int width = 0, height = 0;  // the viewport the scene is drawn into
  int top = 0;                // image rows above the viewport (a header strip): added to pixel y
  Vec3 eye;                   // where the camera is (world metres): what it can see (chase badges)
  Pixel project(Vec3 world) const;
  Pixel project(sim::Vec2 ground) const { return project(Vec3{ground.x, ground.y, 0}); }
};

// Centred on `centre`, showing ±half_extent metres on the shorter image side
// (the longer side shows more, keeping square pixels). North (+y) is up, east
// (+x) is right. Throws std::invalid_argument for a non-positive size/extent.
Camera topdown_camera(sim::Vec2 centre, double half_extent, int width, int height);
// Centred on the junction box, showing ±scene.extent metres on the shorter side.
Camera topdown_camera(const sim::StaticScene& scene, int width, int height);
// Half-sizes (metres) of the top-down view along x and y for that framing.
sim::Vec2 topdown_half_size(double half_extent, int width, int height);

// A chase view high behind the ego looking down over it, so the junction
// ahead shows above the ego's roof rather than behind it.
struct ChaseOptions {
  double distance_behind = 14;  // metres behind the ego's reference point
  double height = 24;           // metres above the ground: over the 10 m buildings, looking down on the street
  double look_ahead = 14;       // the camera looks at this point ahead of the ego
  // SceneRenderer pulls the look-at point towards the junction centre while
  // it lies ahead of the ego (see chase_target) so the junction is in view.
  double fovy_deg = 55;
  double near = 0.5, far = 400;
};
Camera chase_camera(const sim::Pose2& ego, int width, int height, const ChaseOptions& options = {});
// The same looking at `target` on the ground instead of look_ahead metres ahead.
Camera chase_camera(const sim::Pose2& ego, sim::Vec2 target, int width, int height,
                    const ChaseOptions& options = {});
// The look-at point of a chase view: look_ahead metres ahead of the ego,
// moved towards the junction centre while that lies 0..60 m ahead (fully
// from 10 to 40 m ahead, blended linearly either side, so a video's camera
// never jumps).
sim::Vec2 chase_target(const sim::Pose2& ego, sim::Vec2 junction, const ChaseOptions& options = {});

}  // namespace efsim::render
