// Fixed-function GL drawing of a snapshot with client-side vertex arrays: the
// whole scene is a few thousand triangles, so one glDrawArrays per primitive
// type is all llvmpipe needs (see bench_render for the frame time).
#include "render/scene_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "render/colours.h"
#include "render/text.h"

namespace efsim::render {

View parse_view(const std::string& name) {
  if (name == "topdown") return View::topdown;
  if (name == "chase") return View::chase;
  throw std::invalid_argument("view: unknown view '" + name + "' (want topdown or chase)");
}

Overlays parse_overlays(const std::string& list) {
  Overlays o;
  if (list.empty() || list == "none") return o;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "rays") o.rays = true;
    else if (item == "route") o.route = true;
    else if (item == "dcs") o.dcs = true;
    else
      throw std::invalid_argument("overlays: unknown overlay '" + item +
                                  "' (want a comma-separated subset of rays,route,dcs)");
  }
  return o;
}

Rgba body_colour(const sim::BodySnapshot& b) {
  switch (b.role) {
    case sim::BodyRole::ego: return colours::ego;
    case sim::BodyRole::rival: return colours::for_behavior(b.behavior);
    case sim::BodyRole::parked_car: return colours::parked_car;
    case sim::BodyRole::building: return colours::building;
  }
  return colours::rival_unknown;
}

namespace {

// A building seen from the chase camera: colours::building_chase (lighter,
// so its Lambert-shaded walls read as walls rather than a flat dark mass);
// everything else its body colour.
Rgba occluder_colour(const sim::BodySnapshot& b, bool chase) {
  return chase && b.role == sim::BodyRole::building ? colours::building_chase : body_colour(b);
}

// Layer heights (m) keep coplanar ground markings from z-fighting.
constexpr double kRoadZ = 0.02, kMarkZ = 0.04, kJunctionZ = 0.05, kRouteZ = 0.06, kShadeZ = 0.08,
                 kRayZ = 0.3, kPointZ = 0.32;
// Shadows reach this far (m) from the eye: past any frame the views draw.
constexpr double kShadowReach = 600;
// Hidden road sample points: a black square this wide (m) in a white one.
constexpr double kHiddenPoint = 0.6, kHiddenPointRing = 0.25;
constexpr double kEdgeWidth = 0.15, kStopLineWidth = 0.5, kJunctionLineWidth = 0.3,
                 kRouteWidth = 0.35;
// Rings (m beyond the footprint): perceived rivals white; the ego white inside black.
constexpr double kPerceivedRing = 0.35, kEgoRingInner = 0.3, kEgoRingOuter = 0.6;
// How close (m) to the frame edge the top-down view lets the ego come before
// the frame shifts to keep it in view (leaves room for the legend rows).
constexpr double kEgoFrameMargin = 7;
// Badge rows tried on each side of a rival while avoiding vehicles, roads and
// occluders, before covering them is allowed.
constexpr int kOpenRows = 3;

Rgba shade(Rgba c, double k) {
  auto f = [k](std::uint8_t v) { return static_cast<std::uint8_t>(std::clamp(v * k, 0.0, 255.0)); };
  return {f(c.r), f(c.g), f(c.b), c.a};
}

struct Batch {
  std::vector<float>& xyz;
  std::vector<unsigned char>& rgba;
  void vertex(double x, double y, double z, Rgba c) {
    xyz.insert(xyz.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
    rgba.insert(rgba.end(), {c.r, c.g, c.b, c.a});
  }
  void tri(Vec3 a, Vec3 b, Vec3 c, Rgba col) {
    vertex(a.x, a.y, a.z, col);
    vertex(b.x, b.y, b.z, col);
    vertex(c.x, c.y, c.z, col);
  }
  void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgba col) {
    tri(a, b, c, col);
    tri(a, c, d, col);
  }
  // A flat strip of `width` along segment p→q at height z.
  void strip(sim::Vec2 p, sim::Vec2 q, double width, double z, Rgba col) {
    const sim::Vec2 d = q - p;
    const double n = d.norm();
    if (n < 1e-9) return;
    const sim::Vec2 l{-d.y / n * width / 2, d.x / n * width / 2};
    quad({p.x - l.x, p.y - l.y, z}, {q.x - l.x, q.y - l.y, z}, {q.x + l.x, q.y + l.y, z},
         {p.x + l.x, p.y + l.y, z}, col);
  }
  void disc(sim::Vec2 c, double r, double z, Rgba col, int sides = 12) {
    for (int i = 0; i < sides; ++i) {
      const double a0 = 2 * std::numbers::pi * i / sides, a1 = 2 * std::numbers::pi * (i + 1) / sides;
      tri({c.x, c.y, z}, {c.x + r * std::cos(a0), c.y + r * std::sin(a0), z},
          {c.x + r * std::cos(a1), c.y + r * std::sin(a1), z}, col);
    }
  }
  void polyline(const std::vector<sim::Vec2>& pts, double width, double z, Rgba col, bool joints) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) strip(pts[i], pts[i + 1], width, z, col);
    if (joints)
      for (std::size_t i = 1; i + 1 < pts.size(); ++i) disc(pts[i], width / 2, z, col);
  }
  // A flat plate `margin` metres larger than the footprint on every side, just
  // under the roof at `height`: from above it reads as a ring round the body.
  void ring(const sim::OrientedBox& b, double height, double margin, Rgba col) {
    sim::OrientedBox r = b;
    r.length += 2 * margin;
    r.width += 2 * margin;
    const auto c = r.corners();
    quad({c[0].x, c[0].y, height}, {c[1].x, c[1].y, height}, {c[2].x, c[2].y, height},
         {c[3].x, c[3].y, height}, col);
  }
  // A quad with one colour per corner (smooth-shaded in the chase view).
  void quad4(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgba ca, Rgba cb, Rgba cc, Rgba cd) {
    vertex(a.x, a.y, a.z, ca), vertex(b.x, b.y, b.z, cb), vertex(c.x, c.y, c.z, cc);
    vertex(a.x, a.y, a.z, ca), vertex(c.x, c.y, c.z, cc), vertex(d.x, d.y, d.z, cd);
  }
  // An extruded footprint: exact colour on top (what the top-down view and
  // the pixel tests see); walls Lambert-shaded by a fixed sun, and with
  // `height_shading` darker towards the ground (a cheap ambient occlusion
  // that separates walls from the ground and from each other in the chase view).
  void box(const sim::OrientedBox& b, double height, Rgba col, bool heading_mark, bool height_shading = false) {
    const auto c = b.corners();
    // The sun: from the south-west-ish, 35 degrees up (unit vector, x y z);
    // a wall's brightness is ambient + diffuse * max(0, n . sun).
    constexpr double sun[3] = {0.38, 0.68, 0.57}, ambient = 0.5, diffuse = 0.62;
    for (int i = 0; i < 4; ++i) {
      const sim::Vec2 p = c[i], q = c[(i + 1) % 4];
      const sim::Vec2 e = q - p;
      const double n = e.norm();
      const double nx = n > 0 ? e.y / n : 0, ny = n > 0 ? -e.x / n : 0;  // outward for CCW
      const double k = ambient + diffuse * std::max(0.0, nx * sun[0] + ny * sun[1]);
      const Rgba top = shade(col, k), foot = shade(col, height_shading ? k * 0.6 : k);
      quad4({p.x, p.y, 0}, {q.x, q.y, 0}, {q.x, q.y, height}, {p.x, p.y, height}, foot, foot, top, top);
    }
    quad({c[0].x, c[0].y, height}, {c[1].x, c[1].y, height}, {c[2].x, c[2].y, height},
         {c[3].x, c[3].y, height}, col);
    if (heading_mark) {
      // A dark windscreen band over the front fifth shows which way it faces.
      const sim::Vec2 f = b.pose.forward(), l = b.pose.left();
      const sim::Vec2 m0 = b.pose.p + f * (b.length * 0.28), m1 = b.pose.p + f * (b.length * 0.42);
      const sim::Vec2 hl = l * (b.width * 0.42);
      const double z = height + 0.01;
      quad({m0.x - hl.x, m0.y - hl.y, z}, {m1.x - hl.x, m1.y - hl.y, z},
           {m1.x + hl.x, m1.y + hl.y, z}, {m0.x + hl.x, m0.y + hl.y, z}, shade(col, 0.45));
    }
  }
};

bool inside_box(const sim::OrientedBox& b, sim::Vec2 q) {
  const sim::Vec2 d = q - b.pose.p;
  return std::abs(d.dot(b.pose.forward())) <= b.length / 2 &&
         std::abs(d.dot(b.pose.left())) <= b.width / 2;
}

// Lane edge markings: the centre line offset by ±w/2, in pieces of about 1 m,
// leaving out the pieces inside the junction box (no markings across it).
void lane_edges(Batch& tri, const sim::LaneSnapshot& lane, const sim::OrientedBox& junction) {
  const auto& pts = lane.centerline;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const sim::Vec2 d = pts[i + 1] - pts[i];
    const double len = d.norm();
    if (len < 1e-9) continue;
    const sim::Vec2 l{-d.y / len * lane.width / 2, d.x / len * lane.width / 2};
    const int pieces = std::max(1, static_cast<int>(std::ceil(len)));
    for (int k = 0; k < pieces; ++k) {
      const sim::Vec2 a = pts[i] + d * (static_cast<double>(k) / pieces);
      const sim::Vec2 b = pts[i] + d * (static_cast<double>(k + 1) / pieces);
      for (double side : {-1.0, 1.0}) {
        const sim::Vec2 pa = a + l * side, pb = b + l * side;
        if (inside_box(junction, (pa + pb) * 0.5)) continue;
        tri.strip(pa, pb, kEdgeWidth, kMarkZ, colours::lane_edge);
      }
    }
  }
}

// A dashed polyline: 2 m dashes, 1.5 m gaps, continuing across vertices.
void dashed(Batch& tri, const std::vector<sim::Vec2>& pts, double width, double z, Rgba col) {
  constexpr double dash = 2.0, gap = 1.5;
  double phase = 0;  // distance into the current dash+gap period
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const sim::Vec2 d = pts[i + 1] - pts[i];
    const double len = d.norm();
    if (len < 1e-9) continue;
    double s = 0;
    while (s < len) {
      const bool on = phase < dash;
      const double step = std::min(len - s, on ? dash - phase : dash + gap - phase);
      if (on) tri.strip(pts[i] + d * (s / len), pts[i] + d * ((s + step) / len), width, z, col);
      s += step;
      phase = std::fmod(phase + step, dash + gap);
    }
  }
}

}  // namespace

std::vector<sim::Vec2> shadow_polygon(const sim::OrientedBox& b, sim::Vec2 eye, double reach) {
  if (inside_box(b, eye)) return {};
  const auto c = b.corners();
  // Angles of the corners seen from the eye, measured from the direction to
  // the centre (so they never wrap around ±π for a box the eye is outside of).
  const sim::Vec2 d0 = b.pose.p - eye;
  int lo = 0, hi = 0;
  double amin = 1e9, amax = -1e9;
  for (int i = 0; i < 4; ++i) {
    const sim::Vec2 v = c[i] - eye;
    const double a = std::atan2(d0.x * v.y - d0.y * v.x, d0.dot(v));
    if (a < amin) amin = a, lo = i;
    if (a > amax) amax = a, hi = i;
  }
  const auto out = [&](sim::Vec2 p) {
    const sim::Vec2 v = p - eye;
    const double n = v.norm();
    return n < 1e-9 ? p : eye + v * (reach / n);
  };
  return {c[lo], out(c[lo]), out(c[hi]), c[hi]};
}

SceneRenderer::SceneRenderer(int width, int height) : ctx_(width, height) {}

namespace {
const sim::BodySnapshot* find_ego(const sim::Snapshot& snap) {
  const auto ego = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                [](const auto& v) { return v.role == sim::BodyRole::ego; });
  return ego == snap.vehicles.end() ? nullptr : &*ego;
}
}  // namespace

Camera SceneRenderer::camera(const sim::StaticScene& scene, const sim::Snapshot& snap,
                             const FrameOptions& o) {
  return camera(scene, snap, o, 0, o.height);
}

Camera SceneRenderer::camera(const sim::StaticScene& scene, const sim::Snapshot& snap,
                             const FrameOptions& o, int top, int height) {
  const sim::BodySnapshot* ego = find_ego(snap);
  Camera cam;
  if (o.view == View::topdown) {
    const double extent = o.extent > 0 ? o.extent : scene.extent;
    const sim::Vec2 half = topdown_half_size(extent, o.width, height);
    sim::Vec2 c = scene.junction.pose.p;
    // What is worth showing: the roads and the occluders (grown by the
    // margin). Along an axis where that is shorter than the view, centre on
    // the junction but slide so no edge shows more than the margin beyond it
    // (a T-junction's empty north); where it is longer, stay on the junction.
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    const auto grow = [&](sim::Vec2 p, double r) {
      x0 = std::min(x0, p.x - r), x1 = std::max(x1, p.x + r);
      y0 = std::min(y0, p.y - r), y1 = std::max(y1, p.y + r);
    };
    for (const auto& lane : scene.lanes)
      for (const auto& p : lane.centerline) grow(p, lane.width / 2);
    for (const auto& b : scene.occluders)
      for (const auto& p : b.box.corners()) grow(p, 0);
    for (const auto& p : scene.junction.corners()) grow(p, 0);
    x0 -= o.frame_margin, y0 -= o.frame_margin, x1 += o.frame_margin, y1 += o.frame_margin;
    const auto slide = [](double centre, double h, double lo, double hi) {
      if (hi - lo <= 2 * h) {  // content narrower than the view: keep it all in, junction-centred if possible
        if (centre + h > hi) centre = std::max(hi - h, (lo + hi) / 2);
        if (centre - h < lo) centre = std::min(lo + h, (lo + hi) / 2);
        return centre;
      }
      return std::clamp(centre, lo + h, hi - h);  // longer: no edge beyond the content
    };
    c.x = slide(c.x, half.x, x0, x1);
    c.y = slide(c.y, half.y, y0, y1);
    // Then only as far as it takes to keep the ego kEgoFrameMargin inside
    // the frame (e.g. far down the stem at t = 0).
    if (ego) {
      const sim::Vec2 e = ego->box.pose.p;
      const double mx = std::min(kEgoFrameMargin, half.x / 2), my = std::min(kEgoFrameMargin, half.y / 2);
      c.x = std::clamp(c.x, e.x - half.x + mx, e.x + half.x - mx);
      c.y = std::clamp(c.y, e.y - half.y + my, e.y + half.y - my);
    }
    cam = topdown_camera(c, extent, o.width, height);
  } else {
    if (!ego) throw std::invalid_argument("chase view: the snapshot has no ego vehicle");
    cam = chase_camera(ego->box.pose, chase_target(ego->box.pose, scene.junction.pose.p, o.chase), o.width,
                       height, o.chase);
  }
  cam.top = top;
  return cam;
}

void SceneRenderer::draw_gl(const sim::StaticScene& scene, const sim::Snapshot& snap,
                            const FrameOptions& o, const Camera& cam, int bottom) {
  tri_xyz_.clear();
  tri_rgba_.clear();
  line_xyz_.clear();
  line_rgba_.clear();
  Batch tri{tri_xyz_, tri_rgba_};
  Batch lines{line_xyz_, line_rgba_};
  fade_xyz_.clear();
  fade_rgba_.clear();
  Batch fade{fade_xyz_, fade_rgba_};

  const sim::Vec2 c = scene.junction.pose.p;
  if (o.view == View::chase) {
    // The ground as one big quad under a sky-coloured clear.
    const double g = std::max(scene.extent * 6, 300.0);
    tri.quad({c.x - g, c.y - g, 0}, {c.x + g, c.y - g, 0}, {c.x + g, c.y + g, 0},
             {c.x - g, c.y + g, 0}, colours::background);
  }
  for (const auto& lane : scene.lanes) tri.polyline(lane.centerline, lane.width, kRoadZ, colours::road, true);
  // The junction surface is road too (lanes may not cover its corners).
  {
    const auto j = scene.junction.corners();
    tri.quad({j[0].x, j[0].y, kRoadZ}, {j[1].x, j[1].y, kRoadZ}, {j[2].x, j[2].y, kRoadZ},
             {j[3].x, j[3].y, kRoadZ}, colours::road);
    for (int i = 0; i < 4; ++i)
      tri.strip(j[i], j[(i + 1) % 4], kJunctionLineWidth, kJunctionZ, colours::junction);
  }
  for (const auto& lane : scene.lanes) lane_edges(tri, lane, scene.junction);
  tri.strip(scene.stop_line_a, scene.stop_line_b, kStopLineWidth, kJunctionZ, colours::stop_line);
  if (o.overlays.route) dashed(tri, scene.ego_route, kRouteWidth, kRouteZ, colours::route);

  const bool chase = o.view == View::chase;
  for (const auto& b : scene.occluders) tri.box(b.box, b.height, occluder_colour(b, chase), false, chase);
  ego_xyz_.clear();
  ego_rgba_.clear();
  Batch ego{ego_xyz_, ego_rgba_};
  for (const auto& v : snap.vehicles) {
    if (v.role == sim::BodyRole::ego) {
      // Rings only from above: in a chase view the ego is plain in front of the camera.
      if (o.view == View::topdown) ego.ring(v.box, v.height - 0.04, kEgoRingOuter, colours::ego_ring_outer);
      if (o.view == View::topdown) ego.ring(v.box, v.height - 0.02, kEgoRingInner, colours::ego_ring_inner);
      ego.box(v.box, v.height, body_colour(v), true, chase);
      continue;
    }
    if (v.role == sim::BodyRole::rival && v.perceived)
      tri.ring(v.box, v.height - 0.02, kPerceivedRing, colours::perceived_ring);
    tri.box(v.box, v.height, body_colour(v), true, chase);
  }

  // Translucent layers, drawn after the opaque ones with blending.
  shade_xyz_.clear();
  shade_rgba_.clear();
  Batch shade{shade_xyz_, shade_rgba_};
  const std::optional<sim::Vec2> eye = o.eye ? o.eye
                                     : snap.rays.empty() ? std::nullopt
                                                         : std::optional<sim::Vec2>(snap.rays.front().from);
  if (o.hidden_region && eye)
    for (const auto& b : scene.occluders) {
      const auto poly = shadow_polygon(b.box, *eye, kShadowReach);
      if (poly.size() == 4)
        shade.quad({poly[0].x, poly[0].y, kShadeZ}, {poly[1].x, poly[1].y, kShadeZ},
                   {poly[2].x, poly[2].y, kShadeZ}, {poly[3].x, poly[3].y, kShadeZ}, colours::hidden);
    }
  if (o.overlays.rays)
    for (const auto& r : snap.rays) {
      const sim::Vec2 end = r.blocked ? r.hit : r.to;
      const Rgba col = r.blocked ? colours::ray_blocked : colours::ray_clear;
      lines.vertex(r.from.x, r.from.y, kRayZ, col);
      lines.vertex(end.x, end.y, kRayZ, col);
      if (r.blocked) {  // faded past the hit, so the hidden stretch shows where it aimed
        fade.vertex(r.hit.x, r.hit.y, kRayZ, colours::ray_blocked_beyond);
        fade.vertex(r.to.x, r.to.y, kRayZ, colours::ray_blocked_beyond);
      }
    }
  if (o.hidden_region)
    for (const auto& r : snap.rays)
      if (r.blocked) {
        const auto square = [&](double half, Rgba col, double z) {
          tri.quad({r.to.x - half, r.to.y - half, z}, {r.to.x + half, r.to.y - half, z},
                   {r.to.x + half, r.to.y + half, z}, {r.to.x - half, r.to.y + half, z}, col);
        };
        square(kHiddenPoint / 2 + kHiddenPointRing, colours::text, kPointZ);
        square(kHiddenPoint / 2, colours::hidden_point, kPointZ + 0.01);
      }

  ctx_.make_current();
  glViewport(0, bottom, cam.width, cam.height);  // GL rows count from the bottom: above the legend strip
  const Rgba clear = o.view == View::chase ? colours::sky : colours::background;
  glClearColor(clear.r / 255.f, clear.g / 255.f, clear.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DITHER);  // exact palette colours (tests read pixels)
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  // Smooth only in the chase view (walls darken towards the ground); flat
  // elsewhere so every top-down pixel is an exact palette colour.
  glShadeModel(o.view == View::chase ? GL_SMOOTH : GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(cam.view_proj.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  if (!tri_xyz_.empty()) {
    glVertexPointer(3, GL_FLOAT, 0, tri_xyz_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, tri_rgba_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tri_xyz_.size() / 3));
  }
  if (!line_xyz_.empty()) {
    glLineWidth(2.f);
    glVertexPointer(3, GL_FLOAT, 0, line_xyz_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, line_rgba_.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_xyz_.size() / 3));
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (!shade_xyz_.empty()) {
    // GL_LESS at one height: where shadows overlap the second fails the
    // depth test, so the shade is applied once per pixel (one known colour).
    glDepthFunc(GL_LESS);
    glVertexPointer(3, GL_FLOAT, 0, shade_xyz_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, shade_rgba_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(shade_xyz_.size() / 3));
    glDepthFunc(GL_LEQUAL);
  }
  if (!fade_xyz_.empty()) {
    glLineWidth(2.f);
    glVertexPointer(3, GL_FLOAT, 0, fade_xyz_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, fade_rgba_.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(fade_xyz_.size() / 3));
  }
  glDisable(GL_BLEND);
  if (!ego_xyz_.empty()) {
    // Over everything (rays, badges' rivals, buildings in a chase view), but
    // still depth-tested against itself so its own faces sort.
    glClear(GL_DEPTH_BUFFER_BIT);
    glVertexPointer(3, GL_FLOAT, 0, ego_xyz_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, ego_rgba_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(ego_xyz_.size() / 3));
  }
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(err) + " while drawing a frame");
}

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream ss;
  ss.setf(std::ios::fixed);
  ss.precision(digits);
  ss << v;
  return ss.str();
}

Rgba action_colour(const std::string& a) {
  if (a == "stop") return colours::action_stop;
  if (a == "edge") return colours::action_edge;
  if (a == "go") return colours::action_go;
  return colours::unknown_action;
}

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  bool overlaps(const Rect& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
  Rect grown(int m) const { return {x - m, y - m, w + 2 * m, h + 2 * m}; }
  bool empty() const { return w <= 0 || h <= 0; }
};

// Screen bounding box of a body grown by `margin` metres (footprint corners at
// the ground and at the roof); empty when no corner is in front of the camera.
Rect screen_rect(const Camera& cam, const sim::BodySnapshot& b, double margin = 0) {
  sim::OrientedBox box = b.box;
  box.length += 2 * margin;
  box.width += 2 * margin;
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const auto& c : box.corners())
    for (double z : {0.0, b.height}) {
      const Pixel p = cam.project(Vec3{c.x, c.y, z});
      if (!p.in_front) continue;
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
  if (x1 < x0) return {};
  const auto clampi = [](double v) { return static_cast<int>(std::clamp(v, -1e6, 1e6)); };
  return {clampi(std::floor(x0)), clampi(std::floor(y0)), clampi(std::ceil(x1 - x0)) + 1,
          clampi(std::ceil(y1 - y0)) + 1};
}

// The legend: colour swatches with short names flowing left to right in
// rows along the bottom edge.
struct LegendEntry {
  Rgba colour;
  const char* name;
  bool ring = false;  // swatch drawn with a white ring (perceived / deciding)
};

std::vector<LegendEntry> legend_entries(const FrameOptions& o, bool shaded, bool hidden_points) {
  std::vector<LegendEntry> e = {{colours::ego, "ego", true},
                                {colours::rival_cautious, "cautious"},
                                {colours::rival_normal, "normal"},
                                {colours::rival_aggressive, "aggressive"},
                                {colours::unknown_action, "perceived", true},
                                {colours::parked_car, "parked car"},
                                {colours::building, "building"}};
  if (shaded) e.push_back({colours::hidden_over(colours::background), "hidden from the ego"});
  if (hidden_points) e.push_back({colours::hidden_point, "hidden road point", true});
  if (o.overlays.rays) {
    e.push_back({colours::ray_clear, "ray clear"});
    e.push_back({colours::ray_blocked, "ray blocked"});
  }
  if (o.overlays.route) e.push_back({colours::route, "route"});
  if (o.overlays.dcs) {
    e.push_back({colours::action_stop, "DC wants stop"});
    e.push_back({colours::action_edge, "edge"});
    e.push_back({colours::action_go, "go"});
    e.push_back({colours::unknown_action, "deciding DC", true});
  }
  return e;
}

struct LegendItem {
  LegendEntry entry;
  int x = 0, y = 0;
};
struct LegendLayout {
  Rect bar;
  std::vector<LegendItem> items;
};

// Text metrics of one frame: the font, its pixel size and a spacing unit
// (pads, gaps, line widths) that grows with it.
struct TextStyle {
  const Font& font;
  int px = 18;
  int s = 2;
  TextStyle(const Font& f, const FrameOptions& o)
      : font(f), px(o.text_size > 0 ? o.text_size : text_size_for(o.width, o.height)), s(std::max(1, px / 9)) {}
  TextSize measure(const std::string& t) const { return font.measure(t, px); }
};

std::vector<LegendEntry> legend_entries(const sim::StaticScene& scene, const sim::Snapshot& snap,
                                        const FrameOptions& o) {
  const bool shaded = o.hidden_region && !scene.occluders.empty() && (o.eye || !snap.rays.empty());
  const bool points = o.hidden_region && std::any_of(snap.rays.begin(), snap.rays.end(),
                                                     [](const auto& r) { return r.blocked; });
  return legend_entries(o, shaded, points);
}

LegendLayout layout_legend(const sim::StaticScene& scene, const sim::Snapshot& snap,
                           const FrameOptions& o, const TextStyle& ts) {
  const int s = ts.s, pad = 2 * s, sw = ts.font.line_height(ts.px) - 2 * s, gap = 7 * s;
  const int line = ts.font.line_height(ts.px) + 2 * s, x_min = 4 + pad, x_max = o.width - 4 - pad;
  LegendLayout l;
  int x = x_min, row = 0, widest = 0;
  for (const auto& e : legend_entries(scene, snap, o)) {
    const int w = sw + s * 2 + ts.measure(e.name).width;
    if (x > x_min && x + w > x_max) x = x_min, ++row;
    l.items.push_back({e, x, row * line});
    x += w + gap;
    widest = std::max(widest, x - gap);
  }
  const int h = (row + 1) * line + 2 * pad - 2 * s;
  l.bar = {4, o.height - 4 - h, widest - 4 + pad, h};
  for (auto& i : l.items) i.y += l.bar.y + pad;
  return l;
}

void draw_legend(Image& img, const TextStyle& ts, const LegendLayout& l) {
  const int s = ts.s, sw = ts.font.line_height(ts.px) - 2 * s;
  img.fill_rect(l.bar.x, l.bar.y, l.bar.w, l.bar.h, colours::label_background);
  for (const auto& i : l.items) {
    if (i.entry.ring) img.fill_rect(i.x - s, i.y - s, sw + 2 * s, sw + 2 * s, colours::perceived_ring);
    img.fill_rect(i.x, i.y, sw, sw, i.entry.colour);
    ts.font.draw(img, i.x + sw + 2 * s, i.y - s, i.entry.name, colours::text, ts.px);
  }
}

struct TextBox {
  Rect rect;
  std::string text;
};

// Everything drawn after read-back, laid out before drawing so badges can
// avoid the rest.
struct FrameLayout {
  TextBox caption, note, ego_label;  // empty text = not drawn
  Rect ego;                          // the ego on screen (with its rings)
  LegendLayout legend;
  bool has_legend = false;
  std::vector<BadgePlacement> badges;
  int omitted = 0;
};

// Where a badge's leader line leaves its box: the nearest point of the box's
// lower or upper edge (or the side's middle) towards the anchor.
std::pair<int, int> leader_start(const Rect& b, int ax, int ay, int s) {
  const int lx = std::clamp(ax, b.x + 2 * s, b.x + b.w - 2 * s);
  const int ly = ay >= b.y + b.h ? b.y + b.h : ay <= b.y ? b.y : b.y + b.h / 2;
  return {lx, ly};
}

struct Segment {
  int x0, y0, x1, y1;
};
// Does the segment pass through the rectangle's interior (Liang–Barsky clip)?
bool crosses(const Segment& g, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double dx = g.x1 - g.x0, dy = g.y1 - g.y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {static_cast<double>(g.x0 - r.x), static_cast<double>(r.x + r.w - g.x0),
                       static_cast<double>(g.y0 - r.y), static_cast<double>(r.y + r.h - g.y0)};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      if (q[i] <= 0) return false;  // parallel and outside (or on the edge)
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

// Does the segment a→b (world metres) pass through the occluder (its
// footprint extruded from the ground to its height)? Slab test in the box's frame.
bool segment_hits(Vec3 a, Vec3 b, const sim::BodySnapshot& occ) {
  const sim::Vec2 f = occ.box.pose.forward(), l = occ.box.pose.left();
  const sim::Vec2 da{a.x - occ.box.pose.p.x, a.y - occ.box.pose.p.y}, db{b.x - occ.box.pose.p.x, b.y - occ.box.pose.p.y};
  const double p0[3] = {da.dot(f), da.dot(l), a.z}, p1[3] = {db.dot(f), db.dot(l), b.z};
  const double lo[3] = {-occ.box.length / 2, -occ.box.width / 2, 0}, hi[3] = {occ.box.length / 2, occ.box.width / 2, occ.height};
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    const double d = p1[i] - p0[i];
    if (std::abs(d) < 1e-12) {
      if (p0[i] < lo[i] || p0[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - p0[i]) / d, tb = (hi[i] - p0[i]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

const sim::BodySnapshot* hiding_occluder(const sim::StaticScene& scene, Vec3 eye, const sim::BodySnapshot& body) {
  // Its roof centre and roof corners pulled 10 % in: hidden when the
  // camera sees none of the five.
  std::vector<Vec3> points{{body.box.pose.p.x, body.box.pose.p.y, body.height}};
  sim::OrientedBox inner = body.box;
  inner.length *= 0.8, inner.width *= 0.8;
  for (const auto& c : inner.corners()) points.push_back({c.x, c.y, body.height});
  const sim::BodySnapshot* first = nullptr;
  for (const Vec3& p : points) {
    const auto it = std::find_if(scene.occluders.begin(), scene.occluders.end(),
                                 [&](const auto& occ) { return segment_hits(eye, p, occ); });
    if (it == scene.occluders.end()) return nullptr;
    if (!first) first = &*it;
  }
  return first;
}

namespace {

// Do two segments cross (proper intersection; touching ends do not count)?
bool segments_cross(const Segment& a, const Segment& b) {
  const auto side = [](double x0, double y0, double x1, double y1, double px, double py) {
    const double c = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0);
    return c > 1e-9 ? 1 : c < -1e-9 ? -1 : 0;
  };
  const int s1 = side(a.x0, a.y0, a.x1, a.y1, b.x0, b.y0), s2 = side(a.x0, a.y0, a.x1, a.y1, b.x1, b.y1);
  const int s3 = side(b.x0, b.y0, b.x1, b.y1, a.x0, a.y0), s4 = side(b.x0, b.y0, b.x1, b.y1, a.x1, a.y1);
  return s1 * s2 < 0 && s3 * s4 < 0;
}

std::string badge_label(const DcBadge& b) {
  return std::to_string(b.rival_id) + " " + b.action + (b.text.empty() ? "" : "  " + b.text);
}

std::string note_text(int omitted) {
  return "+" + std::to_string(omitted) + (omitted == 1 ? " DC" : " DCs") + " not shown";
}

FrameLayout layout_frame(const sim::StaticScene& scene, const sim::Snapshot& snap,
                         const FrameOptions& o, const Camera& cam, const TextStyle& ts) {
  FrameLayout f;
  const int s = ts.s, pad = s;
  const auto box_of = [&](int x, int y, const std::string& text) {
    const auto m = ts.measure(text);
    return TextBox{{x, y, m.width + 2 * pad, m.height + 2 * pad}, text};
  };
  // The scene area: rows [top, bottom) of the image.
  const int top = cam.top, bottom = cam.top + cam.height;
  const int y = top + 4;
  if (o.caption) {
    std::string text;
    for (const auto& line : frame_header_lines(snap, o)) text += (text.empty() ? "" : "\n") + line;
    f.caption = box_of(4, 4, text);
  }
  BadgeChoice choice;
  if (o.overlays.dcs) {
    choice = choose_badges(snap, o);
    // Reserved at its widest (every DC unplaced) so placement cannot move it.
    f.note = box_of(4, y, note_text(static_cast<int>(o.badges.size())));
  }
  if (const sim::BodySnapshot* ego = find_ego(snap)) {
    f.ego = screen_rect(cam, *ego, o.view == View::topdown ? kEgoRingOuter : 0);
    if (!o.ego_action.empty() && !f.ego.empty()) {
      TextBox l = box_of(0, 0, "ego " + o.ego_action);
      l.rect.x = f.ego.x + f.ego.w + 3 * s;
      if (l.rect.x + l.rect.w > o.width - 2) l.rect.x = f.ego.x - 3 * s - l.rect.w;
      l.rect.x = std::clamp(l.rect.x, 2, std::max(2, o.width - 2 - l.rect.w));
      l.rect.y = std::clamp(f.ego.y + f.ego.h / 2 - l.rect.h / 2, top + 2, std::max(top + 2, bottom - 2 - l.rect.h));
      f.ego_label = l;
    }
  }
  if (o.legend) f.legend = layout_legend(scene, snap, o, ts), f.has_legend = true;

  std::vector<Rect> hard;  // never covered by a badge
  for (const TextBox* t : {&f.caption, &f.note, &f.ego_label})
    if (!t->text.empty()) hard.push_back(t->rect);
  if (!f.ego.empty()) hard.push_back(f.ego);
  if (f.has_legend) hard.push_back(f.legend.bar);
  const std::vector<Rect> hard_text = hard;  // what leaders avoid too (badges are checked separately)
  // What a reader wants to see: avoided while there is room elsewhere (the
  // open ground), covered only when there is not.
  std::vector<Rect> soft;
  for (const auto& v : snap.vehicles)
    if (v.role != sim::BodyRole::ego)
      if (Rect r = screen_rect(cam, v); !r.empty()) soft.push_back(r);
  // From above, the road, the junction and the occluders too; a chase view
  // shows little else, so there the badges only avoid other vehicles.
  const bool topdown = o.view == View::topdown;
  for (const auto& b : scene.occluders)
    if (Rect r = screen_rect(cam, b); topdown && !r.empty()) soft.push_back(r);
  if (topdown) {
    sim::BodySnapshot j;
    j.box = scene.junction;
    j.height = 0;
    if (Rect r = screen_rect(cam, j); !r.empty()) soft.push_back(r);
  }
  for (const auto& lane : scene.lanes)
    for (std::size_t i = 0; topdown && i + 1 < lane.centerline.size(); ++i) {
      // Each segment as a flat box (exact for the axis-aligned roads of the
      // shipped worlds, a bounding box for diagonal ones).
      const sim::Vec2 a = lane.centerline[i], b = lane.centerline[i + 1], d = b - a;
      if (d.norm() < 1e-9) continue;
      sim::BodySnapshot seg;
      seg.box = {{(a + b) * 0.5, std::atan2(d.y, d.x)}, d.norm(), lane.width};
      seg.height = 0;
      if (Rect r = screen_rect(cam, seg); !r.empty()) soft.push_back(r);
    }

  const int gap = 3 * s;
  for (const auto& badge : choice.shown) {
    const auto v = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                [&](const auto& b) { return b.id == badge.rival_id; });
    Rect r = screen_rect(cam, *v);
    const bool on_screen = !r.empty() && r.x < o.width && r.y < bottom && r.x + r.w > 0 && r.y + r.h > top;
    if (!on_screen && (!badge.deciding || r.empty())) {
      ++choice.omitted;  // out of the frame (or behind a chase camera)
      continue;
    }
    // Clamp to the frame: a rival off-screen gets a badge at the edge, its
    // leader line pointing out towards it.
    r.x = std::clamp(r.x, 0, o.width - 1);
    r.y = std::clamp(r.y, top, bottom - 1);
    r.w = std::clamp(r.w, 1, o.width - r.x);
    r.h = std::clamp(r.h, 1, bottom - r.y);
    const Pixel roof = cam.project(Vec3{v->box.pose.p.x, v->box.pose.p.y, v->height});
    BadgePlacement p;
    p.badge = badge;
    p.label = badge_label(badge);
    // A chase camera may not see the rival (behind a building): say so on
    // the badge (its leader is drawn dashed and the rival outlined).
    if (o.view == View::chase)
      if (const sim::BodySnapshot* occ = hiding_occluder(scene, cam.eye, *v)) {
        p.hidden = true;
        p.label += occ->role == sim::BodyRole::building ? "  (behind a building)" : "  (hidden behind a car)";
      }
    const auto m = ts.measure(p.label);
    p.w = m.width + 2 * pad;
    p.h = m.height + 2 * pad;
    p.anchor_x = std::clamp(static_cast<int>(roof.x), 0, o.width - 1);
    p.anchor_y = std::clamp(static_cast<int>(roof.y), top, bottom - 1);
    // Just above the rival first, then just below, then a row further out
    // each way, centred on it, flush to either side or beside it: the first spot that
    // covers no other badge, the ego, the caption or the legend (and, on a
    // first pass, no other vehicle), whose leader line crosses no badge
    // placed before and whose box no earlier leader line crosses.
    bool placed = false;
    for (int pass = 0; pass < 2 && !placed; ++pass)
      // The first pass stays within kOpenRows rows of the rival (an open spot
      // far away makes a leader across the frame); the second goes further.
      for (int k = 0; !placed && (pass == 1 || k < kOpenRows); ++k) {
        bool in_frame = false;
        for (int side = 0; side < 2 && !placed; ++side) {
          const int by = side == 0 ? r.y - gap - p.h - k * (p.h + gap) : r.y + r.h + gap + k * (p.h + gap);
          if (by < top + 2 || by + p.h > bottom - 2) continue;
          in_frame = true;
          // Centred, flush either side, then beside it (a slanted leader),
          // which leaves room when neighbours' leaders fill the column.
          for (int bx : {p.anchor_x - p.w / 2, p.anchor_x - 4 * s, p.anchor_x + 4 * s - p.w,
                         p.anchor_x + 8 * s, p.anchor_x - 8 * s - p.w, p.anchor_x + p.w / 2,
                         p.anchor_x - p.w * 3 / 2}) {
            const Rect b{std::clamp(bx, 2, std::max(2, o.width - 2 - p.w)), by, p.w, p.h};
            const auto hits = [&](const Rect& q) { return b.overlaps(q.grown(s)); };
            if (std::any_of(hard.begin(), hard.end(), hits)) continue;
            if (pass == 0 && std::any_of(soft.begin(), soft.end(), hits)) continue;
            const auto [lx, ly] = leader_start(b, p.anchor_x, p.anchor_y, s);
            const Segment leader{lx, ly, p.anchor_x, p.anchor_y};
            // No leader through the ego, its label or the strips' text
            // while there is another spot (the second pass allows it).
            if (pass == 0 && std::any_of(hard_text.begin(), hard_text.end(),
                                         [&](const Rect& q) { return crosses(leader, q); }))
              continue;
            // Nor across another leader, on either pass.
            if (std::any_of(f.badges.begin(), f.badges.end(), [&](const BadgePlacement& q) {
                  return segments_cross(leader, {q.leader_x, q.leader_y, q.anchor_x, q.anchor_y});
                }))
              continue;
            if (std::any_of(f.badges.begin(), f.badges.end(), [&](const BadgePlacement& q) {
                  return crosses(leader, Rect{q.x, q.y, q.w, q.h}) ||
                         crosses({q.leader_x, q.leader_y, q.anchor_x, q.anchor_y}, b);
                }))
              continue;
            p.x = b.x, p.y = b.y;
            p.leader_x = lx, p.leader_y = ly;
            placed = true;
            break;
          }
        }
        if (!in_frame) break;
      }
    if (!placed) {
      ++choice.omitted;
      continue;
    }
    hard.push_back({p.x, p.y, p.w, p.h});
    f.badges.push_back(std::move(p));
  }
  f.omitted = choice.omitted;
  if (o.overlays.dcs) {
    if (f.omitted > 0) f.note.text = note_text(f.omitted);
    else f.note.text.clear();
  }
  return f;
}

}  // namespace

std::vector<std::string> legend_labels(const sim::StaticScene& scene, const sim::Snapshot& snap,
                                       const FrameOptions& o) {
  std::vector<std::string> out;
  for (const auto& e : legend_entries(scene, snap, o)) out.emplace_back(e.name);
  return out;
}

BadgeChoice choose_badges(const sim::Snapshot& snap, const FrameOptions& o) {
  const sim::BodySnapshot* ego = find_ego(snap);
  struct Candidate {
    int group;
    double distance;
    int id;
    std::size_t index;
  };
  std::vector<Candidate> c;
  for (std::size_t i = 0; i < o.badges.size(); ++i) {
    const auto& b = o.badges[i];
    const auto v = std::find_if(snap.vehicles.begin(), snap.vehicles.end(), [&](const auto& x) {
      return x.id == b.rival_id && x.role == sim::BodyRole::rival;
    });
    if (v == snap.vehicles.end()) continue;
    const double d = ego ? (v->box.pose.p - ego->box.pose.p).norm() : 0;
    const int group = b.deciding ? 0 : v->perceived ? 1 : d <= o.badge_radius ? 2 : -1;
    if (group >= 0) c.push_back({group, d, b.rival_id, i});
  }
  std::sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.group, a.distance, a.id) < std::tie(b.group, b.distance, b.id);
  });
  BadgeChoice out;
  for (const auto& k : c)
    if (static_cast<int>(out.shown.size()) < o.max_badges || k.group == 0)
      out.shown.push_back(o.badges[k.index]);
  out.omitted = static_cast<int>(o.badges.size() - out.shown.size());
  return out;
}

namespace {

// The strips above and below the scene area (pixels); 0 when not drawn.
struct Strips {
  int header = 0, legend = 0;
};
Strips strips(const sim::StaticScene& scene, const sim::Snapshot& snap, const FrameOptions& o,
              const TextStyle& ts) {
  Strips st;
  if (o.caption) st.header = static_cast<int>(frame_header_lines(snap, o).size()) * ts.font.line_height(ts.px) + 2 * ts.s + 8;
  if (o.legend) st.legend = layout_legend(scene, snap, o, ts).bar.h + 8;
  if (o.height - st.header - st.legend < 32)
    throw std::invalid_argument("frame " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " is too small for its header and legend (less than 32 rows of scene left)");
  return st;
}

// The longest round length (1, 2, 5 × 10^k m) no wider than a sixth of the
// scene area.
double scale_bar_metres(double px_per_m, int width) {
  const double max_m = width / 6.0 / px_per_m;
  double best = 0;
  for (double decade = 0.1; decade <= 1e4; decade *= 10)
    for (double k : {1.0, 2.0, 5.0})
      if (k * decade <= max_m) best = k * decade;
  return best;
}

// A dashed line, `dash` pixels on and off, each dash black-edged.
void dashed_line(Image& img, double x0, double y0, double x1, double y1, Rgba c, int width, int dash) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (len < 1) return;
  for (double d = 0; d < len; d += 2 * dash) {
    const double e = std::min(len, d + dash);
    const double ax = x0 + (x1 - x0) * d / len, ay = y0 + (y1 - y0) * d / len;
    const double bx = x0 + (x1 - x0) * e / len, by = y0 + (y1 - y0) * e / len;
    img.draw_line(ax, ay, bx, by, colours::leader_shadow, width + 2);
    img.draw_line(ax, ay, bx, by, c, width);
  }
}

// A collision marker: a white disc with a black centre and eight black
// spikes around it, `r` pixels across the disc.
void draw_collision_marker(Image& img, double cx, double cy, int r) {
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;
    img.draw_line(cx + r * std::cos(a), cy + r * std::sin(a), cx + 2.2 * r * std::cos(a), cy + 2.2 * r * std::sin(a),
                  colours::text, std::max(3, r / 2) + 2);
    img.draw_line(cx + r * std::cos(a), cy + r * std::sin(a), cx + 2.2 * r * std::cos(a), cy + 2.2 * r * std::sin(a),
                  colours::collision, std::max(2, r / 2));
  }
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x) {
      const int d2 = x * x + y * y;
      if (d2 > r * r) continue;
      img.set(static_cast<int>(cx) + x, static_cast<int>(cy) + y,
              d2 * 4 <= r * r ? colours::collision : colours::text);
    }
}

}  // namespace

std::vector<std::string> frame_header_lines(const sim::Snapshot& snap, const FrameOptions& o) {
  std::vector<std::string> lines;
  if (!o.header.empty()) lines.push_back(o.header);
  std::string now = "t = " + fixed(snap.t, 2) + " s";
  if (const sim::BodySnapshot* ego = find_ego(snap)) now += "   ego " + fixed(ego->speed, 1) + " m/s";
  if (!o.ego_action.empty()) now += "   " + o.ego_action;
  now += "   visibility " + fixed(snap.visibility, 2);
  lines.push_back(now);
  if (!o.outcome.empty()) lines.push_back(o.outcome);
  return lines;
}

std::vector<std::string> SceneRenderer::header_lines(const sim::Snapshot& snap, const FrameOptions& o) const {
  return o.caption ? frame_header_lines(snap, o) : std::vector<std::string>{};
}

Camera SceneRenderer::frame_camera(const sim::StaticScene& scene, const sim::Snapshot& snap,
                                   const FrameOptions& o) const {
  const Strips st = strips(scene, snap, o, TextStyle(font_, o));
  return camera(scene, snap, o, st.header, o.height - st.header - st.legend);
}

ScaleBar SceneRenderer::scale_bar(const sim::StaticScene& scene, const sim::Snapshot& snap,
                                  const FrameOptions& o) const {
  if (!o.scale_bar || o.view != View::topdown) return {};
  const TextStyle ts(font_, o);
  const Camera cam = frame_camera(scene, snap, o);
  const double px_per_m = cam.project(Vec3{1, 0, 0}).x - cam.project(Vec3{0, 0, 0}).x;
  ScaleBar b;
  b.metres = scale_bar_metres(px_per_m, cam.width);
  if (b.metres <= 0) return {};
  b.pixels = static_cast<int>(std::lround(b.metres * px_per_m));
  b.x = cam.width - 12 * ts.s - b.pixels;
  b.y = cam.top + cam.height - 6 * ts.s;
  return b;
}

std::vector<BadgePlacement> SceneRenderer::place_badges(const sim::StaticScene& scene,
                                                        const sim::Snapshot& snap,
                                                        const FrameOptions& o) const {
  return layout_frame(scene, snap, o, frame_camera(scene, snap, o), TextStyle(font_, o)).badges;
}

Image SceneRenderer::render(const sim::StaticScene& scene, const sim::Snapshot& snap,
                            const FrameOptions& o) {
  ctx_.resize(o.width, o.height);
  const TextStyle ts(font_, o);
  const int s = ts.s;
  const Strips st = strips(scene, snap, o, ts);
  const Camera cam = camera(scene, snap, o, st.header, o.height - st.header - st.legend);
  draw_gl(scene, snap, o, cam, st.legend);
  Image img = Image::from_bottom_up(ctx_.pixels().data(), o.width, o.height);
  // The strips are panels of their own, outside the scene.
  img.fill_rect(0, 0, o.width, st.header, colours::panel);
  img.fill_rect(0, o.height - st.legend, o.width, st.legend, colours::panel);

  const FrameLayout f = layout_frame(scene, snap, o, cam, ts);
  // Rival ids on their roofs, where the id fits inside the roof.
  if (o.rival_ids)
    for (const auto& v : snap.vehicles) {
      if (v.role != sim::BodyRole::rival) continue;
      const Rect r = screen_rect(cam, v);
      if (r.empty() || r.x + r.w < 0 || r.x >= o.width || r.y + r.h < cam.top || r.y >= cam.top + cam.height) continue;
      if (o.view == View::chase && hiding_occluder(scene, cam.eye, v)) continue;  // would sit on the building
      const std::string id = std::to_string(v.id);
      const int px = std::min(ts.px, std::min(r.w, r.h) * 9 / 10);
      if (px < 8) continue;  // too small to read: the badge (if any) still names it
      const TextSize m = font_.measure(id, px);
      if (m.width > std::max(r.w, r.h)) continue;
      const Pixel c = cam.project(Vec3{v.box.pose.p.x, v.box.pose.p.y, v.height});
      font_.draw(img, static_cast<int>(c.x) - m.width / 2, static_cast<int>(c.y) - m.height / 2, id,
                 colours::text_dark, px);
    }
  // Leader lines first, so a badge is never crossed by another's line.
  for (const auto& p : f.badges) {
    if (p.hidden) {
      // Dashed, to a dashed outline of the rival's roof drawn over whatever hides it.
      const auto v = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                  [&](const auto& b) { return b.id == p.badge.rival_id; });
      if (v != snap.vehicles.end()) {
        const auto c = v->box.corners();
        for (int i = 0; i < 4; ++i) {
          const Pixel a = cam.project(Vec3{c[i].x, c[i].y, v->height});
          const Pixel b = cam.project(Vec3{c[(i + 1) % 4].x, c[(i + 1) % 4].y, v->height});
          if (a.in_front && b.in_front) dashed_line(img, a.x, a.y, b.x, b.y, body_colour(*v), s, 3 * s);
        }
      }
      dashed_line(img, p.leader_x, p.leader_y, p.anchor_x, p.anchor_y, action_colour(p.badge.action), s, 4 * s);
      continue;
    }
    img.draw_line(p.leader_x, p.leader_y, p.anchor_x, p.anchor_y, colours::leader_shadow, s + 2);
    img.draw_line(p.leader_x, p.leader_y, p.anchor_x, p.anchor_y, action_colour(p.badge.action), s);
  }
  for (const auto& p : f.badges) {
    Rgba bg = action_colour(p.badge.action);
    bg.a = 230;
    draw_label(img, font_, p.x, p.y, p.label, colours::text_dark, bg, ts.px, s);
    // A thin dark edge lifts badges off the ground; the deciding DC's is white.
    if (p.badge.deciding) img.draw_rect(p.x - s, p.y - s, p.w + 2 * s, p.h + 2 * s, colours::text, s);
    else img.draw_rect(p.x, p.y, p.w, p.h, colours::leader_shadow, 1);
  }
  if (o.collided_with >= 0) {
    const sim::BodySnapshot* ego = find_ego(snap);
    const auto other = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                    [&](const auto& v) { return v.id == o.collided_with; });
    if (ego && other != snap.vehicles.end()) {
      const sim::Vec2 m = (ego->box.pose.p + other->box.pose.p) * 0.5;
      const Pixel c = cam.project(Vec3{m.x, m.y, std::max(ego->height, other->height)});
      if (c.in_front) draw_collision_marker(img, c.x, c.y, 4 * s);
    }
  }
  if (!f.ego_label.text.empty()) {
    const std::string first = o.ego_action.substr(0, o.ego_action.find(' '));
    draw_label(img, font_, f.ego_label.rect.x, f.ego_label.rect.y, f.ego_label.text, colours::text_dark,
               action_colour(first), ts.px, s);
  }
  if (!f.note.text.empty())
    draw_label(img, font_, f.note.rect.x, f.note.rect.y, f.note.text, colours::text, colours::label_background, ts.px, s);
  if (!f.caption.text.empty()) font_.draw(img, f.caption.rect.x + s, f.caption.rect.y + s, f.caption.text, colours::text, ts.px);
  if (const ScaleBar b = scale_bar(scene, snap, o); b.metres > 0) {
    const std::string label = fixed(b.metres, b.metres < 1 ? 1 : 0) + " m";
    const TextSize m = font_.measure(label, ts.px);
    const int h = 2 * s;
    img.fill_rect(b.x - s - m.width - 3 * s, b.y - h / 2 - m.height / 2 - s, b.pixels + m.width + 5 * s,
                  m.height + 2 * s, colours::label_background);
    img.fill_rect(b.x, b.y - h / 2, b.pixels, h, colours::text);
    font_.draw(img, b.x - m.width - 2 * s, b.y - m.height / 2, label, colours::text, ts.px);
  }
  if (f.has_legend) draw_legend(img, ts, f.legend);
  return img;
}

}  // namespace efsim::render
