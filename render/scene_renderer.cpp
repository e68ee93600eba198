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
// Rings (m beyond the footprint): perceived rivals white; the ego white inside black.
constexpr double kPerceivedRing = 0.35, kEgoRingInner = 0.3, kEgoRingOuter = 0.6;
// How close (m) to the frame edge the top-down view lets the ego come before
// the frame shifts to keep it in view (leaves room for the legend rows).
constexpr double kEgoFrameMargin = 7;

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

namespace {
const sim::BodySnapshot* find_ego(const sim::Snapshot& snap) {
  const auto ego = std::find_if(snap.vehicles.begin(), snap.vehicles.end(),
                                [](const auto& v) { return v.role == sim::BodyRole::ego; });
  return ego == snap.vehicles.end() ? nullptr : &*ego;
}
}  // namespace

Camera SceneRenderer::camera(const sim::StaticScene& scene, const sim::Snapshot& snap,
                             const FrameOptions& o) {
  const sim::BodySnapshot* ego = find_ego(snap);
  if (o.view == View::topdown) {
    const double extent = o.extent > 0 ? o.extent : scene.extent;
    const sim::Vec2 half = topdown_half_size(extent, o.width, o.height);
    // Centred on the junction, shifted only as far as it takes to keep the
    // ego kEgoFrameMargin inside the frame (e.g. far down the stem at t = 0).
    sim::Vec2 c = scene.junction.pose.p;
    if (ego) {
      const sim::Vec2 e = ego->box.pose.p;
      const double mx = std::min(kEgoFrameMargin, half.x / 2), my = std::min(kEgoFrameMargin, half.y / 2);
      c.x = std::clamp(c.x, e.x - half.x + mx, e.x + half.x - mx);
      c.y = std::clamp(c.y, e.y - half.y + my, e.y + half.y - my);
    }
    return topdown_camera(c, extent, o.width, o.height);
  }
  if (!ego) throw std::invalid_argument("chase view: the snapshot has no ego vehicle");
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
  ego_xyz_.clear();
  ego_rgba_.clear();
  Batch ego{ego_xyz_, ego_rgba_};
  for (const auto& v : snap.vehicles) {
    if (v.role == sim::BodyRole::ego) {
      // Rings only from above: in a chase view the ego is plain in front of the camera.
      if (o.view == View::topdown) ego.ring(v.box, v.height - 0.04, kEgoRingOuter, colours::ego_ring_outer);
      if (o.view == View::topdown) ego.ring(v.box, v.height - 0.02, kEgoRingInner, colours::ego_ring_inner);
      ego.box(v.box, v.height, body_colour(v), true);
      continue;
    }
    if (v.role == sim::BodyRole::rival && v.perceived)
      tri.ring(v.box, v.height - 0.02, kPerceivedRing, colours::perceived_ring);
    tri.box(v.box, v.height, body_colour(v), true);
  }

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
  return {120, 120, 120, 255};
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

std::vector<LegendEntry> legend_entries(const FrameOptions& o) {
  std::vector<LegendEntry> e = {{colours::ego, "ego", true},
                                {colours::rival_cautious, "cautious"},
                                {colours::rival_normal, "normal"},
                                {colours::rival_aggressive, "aggressive"},
                                {{120, 120, 120, 255}, "perceived", true},
                                {colours::parked_car, "parked car"},
                                {colours::building, "building"}};
  if (o.overlays.rays) {
    e.push_back({colours::ray_clear, "ray clear"});
    e.push_back({colours::ray_blocked, "ray blocked"});
  }
  if (o.overlays.route) e.push_back({colours::route, "route"});
  if (o.overlays.dcs) {
    e.push_back({colours::action_stop, "DC wants stop"});
    e.push_back({colours::action_edge, "edge"});
    e.push_back({colours::action_go, "go"});
    e.push_back({{120, 120, 120, 255}, "deciding DC", true});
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

LegendLayout layout_legend(const FrameOptions& o) {
  const int s = o.text_scale, pad = 2 * s, sw = (kCellHeight - 1) * s, gap = 7 * s;
  const int line = (kCellHeight + 2) * s, x_min = 4 + pad, x_max = o.width - 4 - pad;
  LegendLayout l;
  int x = x_min, row = 0, widest = 0;
  for (const auto& e : legend_entries(o)) {
    const int w = sw + s * 2 + measure_text(e.name, s).width;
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

void draw_legend(Image& img, const FrameOptions& o, const LegendLayout& l) {
  const int s = o.text_scale, sw = (kCellHeight - 1) * s;
  img.fill_rect(l.bar.x, l.bar.y, l.bar.w, l.bar.h, colours::label_background);
  for (const auto& i : l.items) {
    if (i.entry.ring) img.fill_rect(i.x - s, i.y - s, sw + 2 * s, sw + 2 * s, colours::perceived_ring);
    img.fill_rect(i.x, i.y, sw, sw, i.entry.colour);
    draw_text(img, i.x + sw + 2 * s, i.y, i.entry.name, colours::text, s);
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

std::string badge_label(const DcBadge& b) {
  return std::to_string(b.rival_id) + " " + b.action + (b.text.empty() ? "" : "  " + b.text);
}

std::string note_text(int omitted) {
  return "+" + std::to_string(omitted) + (omitted == 1 ? " DC" : " DCs") + " not shown";
}

FrameLayout layout_frame(const sim::StaticScene& scene, const sim::Snapshot& snap,
                         const FrameOptions& o, const Camera& cam) {
  FrameLayout f;
  const int s = o.text_scale, pad = s;
  const auto box_of = [&](int x, int y, const std::string& text) {
    const auto m = measure_text(text, s);
    return TextBox{{x, y, m.width + 2 * pad, m.height + 2 * pad}, text};
  };
  int y = 4;
  if (o.caption) {
    f.caption = box_of(4, y, "t = " + fixed(snap.t, 2) + " s   visibility " + fixed(snap.visibility, 2));
    y += f.caption.rect.h + 2 * s;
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
      l.rect.y = std::clamp(f.ego.y + f.ego.h / 2 - l.rect.h / 2, 2, std::max(2, o.height - 2 - l.rect.h));
      f.ego_label = l;
    }
  }
  if (o.legend) f.legend = layout_legend(o), f.has_legend = true;

  std::vector<Rect> hard;  // never covered by a badge
  for (const TextBox* t : {&f.caption, &f.note, &f.ego_label})
    if (!t->text.empty()) hard.push_back(t->rect);
  if (!f.ego.empty()) hard.push_back(f.ego);
  if (f.has_legend) hard.push_back(f.legend.bar);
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
    const bool on_screen = !r.empty() && r.x < o.width && r.y < o.height && r.x + r.w > 0 && r.y + r.h > 0;
    if (!on_screen && (!badge.deciding || r.empty())) {
      ++choice.omitted;  // out of the frame (or behind a chase camera)
      continue;
    }
    // Clamp to the frame: a rival off-screen gets a badge at the edge, its
    // leader line pointing out towards it.
    r.x = std::clamp(r.x, 0, o.width - 1);
    r.y = std::clamp(r.y, 0, o.height - 1);
    r.w = std::clamp(r.w, 1, o.width - r.x);
    r.h = std::clamp(r.h, 1, o.height - r.y);
    const Pixel roof = cam.project(Vec3{v->box.pose.p.x, v->box.pose.p.y, v->height});
    BadgePlacement p;
    p.badge = badge;
    p.label = badge_label(badge);
    const auto m = measure_text(p.label, s);
    p.w = m.width + 2 * pad;
    p.h = m.height + 2 * pad;
    p.anchor_x = std::clamp(static_cast<int>(roof.x), 0, o.width - 1);
    p.anchor_y = std::clamp(static_cast<int>(roof.y), 0, o.height - 1);
    // Just above the rival first, then just below, then a row further out
    // each way, centred on it or flush to either side: the first spot that
    // covers no other badge, the ego, the caption or the legend (and, on a
    // first pass, no other vehicle).
    bool placed = false;
    for (int pass = 0; pass < 2 && !placed; ++pass)
      for (int k = 0; !placed; ++k) {
        bool in_frame = false;
        for (int side = 0; side < 2 && !placed; ++side) {
          const int by = side == 0 ? r.y - gap - p.h - k * (p.h + gap) : r.y + r.h + gap + k * (p.h + gap);
          if (by < 2 || by + p.h > o.height - 2) continue;
          in_frame = true;
          for (int bx : {p.anchor_x - p.w / 2, p.anchor_x - 4 * s, p.anchor_x + 4 * s - p.w}) {
            const Rect b{std::clamp(bx, 2, std::max(2, o.width - 2 - p.w)), by, p.w, p.h};
            const auto hits = [&](const Rect& q) { return b.overlaps(q.grown(s)); };
            if (std::any_of(hard.begin(), hard.end(), hits)) continue;
            if (pass == 0 && std::any_of(soft.begin(), soft.end(), hits)) continue;
            p.x = b.x, p.y = b.y;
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

std::vector<BadgePlacement> SceneRenderer::place_badges(const sim::StaticScene& scene,
                                                        const sim::Snapshot& snap,
                                                        const FrameOptions& o) {
  return layout_frame(scene, snap, o, camera(scene, snap, o)).badges;
}

Image SceneRenderer::render(const sim::StaticScene& scene, const sim::Snapshot& snap,
                            const FrameOptions& o) {
  ctx_.resize(o.width, o.height);
  const Camera cam = camera(scene, snap, o);
  draw_gl(scene, snap, o, cam);
  Image img = Image::from_bottom_up(ctx_.pixels().data(), o.width, o.height);

  const int s = o.text_scale;
  const FrameLayout f = layout_frame(scene, snap, o, cam);
  // Leader lines first, so a badge is never crossed by another's line.
  for (const auto& p : f.badges) {
    const int lx = std::clamp(p.anchor_x, p.x + 2 * s, p.x + p.w - 2 * s);
    const int ly = p.anchor_y >= p.y + p.h ? p.y + p.h : p.anchor_y <= p.y ? p.y : p.y + p.h / 2;
    img.draw_line(lx, ly, p.anchor_x, p.anchor_y, colours::leader_shadow, s + 2);
    img.draw_line(lx, ly, p.anchor_x, p.anchor_y, action_colour(p.badge.action), s);
  }
  for (const auto& p : f.badges) {
    Rgba bg = action_colour(p.badge.action);
    bg.a = 230;
    draw_label(img, p.x, p.y, p.label, colours::text_dark, bg, s, s);
    // A thin dark edge lifts green badges off the grass; the deciding DC's is white.
    if (p.badge.deciding) img.draw_rect(p.x - s, p.y - s, p.w + 2 * s, p.h + 2 * s, colours::text, s);
    else img.draw_rect(p.x, p.y, p.w, p.h, colours::leader_shadow, 1);
  }
  if (!f.ego_label.text.empty())
    draw_label(img, f.ego_label.rect.x, f.ego_label.rect.y, f.ego_label.text, colours::text_dark,
               action_colour(o.ego_action), s, s);
  for (const TextBox* t : {&f.caption, &f.note})
    if (!t->text.empty())
      draw_label(img, t->rect.x, t->rect.y, t->text, colours::text, colours::label_background, s, s);
  if (f.has_legend) draw_legend(img, o, f.legend);
  return img;
}

}  // namespace efsim::render
