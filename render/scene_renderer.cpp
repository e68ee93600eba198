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

// Layer heights (m) keep coplanar ground markings from z-fighting.
constexpr double kRoadZ = 0.02, kMarkZ = 0.04, kJunctionZ = 0.05, kRouteZ = 0.06, kRayZ = 0.3;
constexpr double kEdgeWidth = 0.15, kStopLineWidth = 0.5, kJunctionLineWidth = 0.3,
                 kRouteWidth = 0.35;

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
  // An extruded footprint: exact colour on top, sides shaded by a fixed sun
  // direction so the chase view reads as 3D.
  void box(const sim::OrientedBox& b, double height, Rgba col, bool heading_mark) {
    const auto c = b.corners();
    const double light[2] = {0.5, 0.8};  // horizontal part of the sun direction
    for (int i = 0; i < 4; ++i) {
      const sim::Vec2 p = c[i], q = c[(i + 1) % 4];
      const sim::Vec2 e = q - p;
      const double n = e.norm();
      const double nx = n > 0 ? e.y / n : 0, ny = n > 0 ? -e.x / n : 0;  // outward for CCW
      const double k = 0.55 + 0.3 * std::max(0.0, nx * light[0] + ny * light[1]);
      quad({p.x, p.y, 0}, {q.x, q.y, 0}, {q.x, q.y, height}, {p.x, p.y, height}, shade(col, k));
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

}  // namespace

SceneRenderer::SceneRenderer(int width, int height) : ctx_(width, height) {}

Camera SceneRenderer::camera(const sim::StaticScene& scene, const sim::Snapshot& snap,
                             const FrameOptions& o) {
  if (o.view == View::topdown) return topdown_camera(scene, o.width, o.height);
  const auto ego = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                [](const auto& v) { return v.role == sim::BodyRole::ego; });
  if (ego == snap.vehicles.end())
    throw std::invalid_argument("chase view: the snapshot has no ego vehicle");
  return chase_camera(ego->box.pose, o.width, o.height, o.chase);
}

void SceneRenderer::draw_gl(const sim::StaticScene& scene, const sim::Snapshot& snap,
                            const FrameOptions& o, const Camera& cam) {
  tri_xyz_.clear();
  tri_rgba_.clear();
  line_xyz_.clear();
  line_rgba_.clear();
  Batch tri{tri_xyz_, tri_rgba_};
  Batch lines{line_xyz_, line_rgba_};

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
  if (o.overlays.route) tri.polyline(scene.ego_route, kRouteWidth, kRouteZ, colours::route, true);

  for (const auto& b : scene.occluders) tri.box(b.box, b.height, body_colour(b), false);
  for (const auto& v : snap.vehicles) tri.box(v.box, v.height, body_colour(v), true);

  if (o.overlays.rays)
    for (const auto& r : snap.rays) {
      const sim::Vec2 end = r.blocked ? r.hit : r.to;
      const Rgba col = r.blocked ? colours::ray_blocked : colours::ray_clear;
      lines.vertex(r.from.x, r.from.y, kRayZ, col);
      lines.vertex(end.x, end.y, kRayZ, col);
    }

  ctx_.make_current();
  glViewport(0, 0, cam.width, cam.height);
  const Rgba clear = o.view == View::chase ? colours::sky : colours::background;
  glClearColor(clear.r / 255.f, clear.g / 255.f, clear.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DITHER);  // exact palette colours (tests read pixels)
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(GL_FLAT);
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
  return {120, 120, 120, 255};
}

void draw_legend(Image& img, const FrameOptions& o) {
  struct Entry {
    Rgba c;
    const char* name;
  };
  std::vector<Entry> entries = {{colours::ego, "ego"},
                                {colours::rival_cautious, "rival cautious"},
                                {colours::rival_normal, "rival normal"},
                                {colours::rival_aggressive, "rival aggressive"},
                                {colours::parked_car, "parked car"},
                                {colours::building, "building"}};
  if (o.overlays.rays) {
    entries.push_back({colours::ray_clear, "sight ray clear"});
    entries.push_back({colours::ray_blocked, "sight ray blocked"});
  }
  if (o.overlays.route) entries.push_back({colours::route, "ego route"});
  const int s = o.text_scale, line = (kCellHeight + 3) * s, sw = kCellHeight * s;
  int w = 0;
  for (const auto& e : entries) w = std::max(w, measure_text(e.name, s).width);
  const int box_w = w + sw + 6 * s, box_h = static_cast<int>(entries.size()) * line + 4 * s;
  const int x0 = 8, y0 = img.height - box_h - 8;
  img.fill_rect(x0, y0, box_w, box_h, colours::label_background);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = y0 + 2 * s + static_cast<int>(i) * line;
    img.fill_rect(x0 + 2 * s, y, sw, sw - s, entries[i].c);
    draw_text(img, x0 + 4 * s + sw, y, entries[i].name, colours::text, s);
  }
}

}  // namespace

Image SceneRenderer::render(const sim::StaticScene& scene, const sim::Snapshot& snap,
                            const FrameOptions& o) {
  ctx_.resize(o.width, o.height);
  const Camera cam = camera(scene, snap, o);
  draw_gl(scene, snap, o, cam);
  Image img = Image::from_bottom_up(ctx_.pixels().data(), o.width, o.height);

  const int s = o.text_scale;
  std::vector<std::array<int, 4>> placed;  // x, y, w, h of the badges drawn so far
  if (o.overlays.dcs)
    for (const auto& badge : o.badges) {
      const auto v = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                  [&](const auto& b) { return b.id == badge.rival_id; });
      if (v == snap.vehicles.end()) continue;  // the DC's rival is not in this snapshot
      const Pixel p = cam.project(Vec3{v->box.pose.p.x, v->box.pose.p.y, v->height});
      if (!p.in_front) continue;
      const std::string text = "DC " + std::to_string(badge.rival_id) + ": " + badge.action +
                               (badge.text.empty() ? "" : "\n" + badge.text);
      Rgba bg = action_colour(badge.action);
      bg.a = 210;
      // Rivals bunch up near the junction: push a badge down until it no
      // longer overlaps one already placed, so every label stays readable.
      const auto size = measure_text(text, s);
      const int w = size.width + 4 * s, h = size.height + 4 * s;
      int bx = static_cast<int>(p.x) + 6 * s, by = static_cast<int>(p.y) - 14 * s;
      for (bool moved = true; moved;) {
        moved = false;
        for (const auto& r : placed)
          if (bx < r[0] + r[2] && r[0] < bx + w && by < r[1] + r[3] && r[1] < by + h) {
            by = r[1] + r[3] + s;
            moved = true;
          }
      }
      placed.push_back({bx, by, w, h});
      draw_label(img, bx, by, text, colours::text_dark, bg, s, 2 * s);
    }
  int y = 8;
  if (o.caption) {
    const std::string cap = "t = " + fixed(snap.t, 2) + " s   visibility " + fixed(snap.visibility, 2);
    y += draw_label(img, 8, y, cap, colours::text, colours::label_background, s, 2 * s).height + 4;
  }
  if (!o.ego_action.empty()) {
    Rgba bg = action_colour(o.ego_action);
    draw_label(img, 8, y, "ego action: " + o.ego_action, colours::text_dark, bg, s, 2 * s);
  }
  if (o.legend) draw_legend(img, o);
  return img;
}

}  // namespace efsim::render
