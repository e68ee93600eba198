// World XML -> agents::Scenario with strict validation: every element and
// attribute is known, every number finite and in range, every error names
// FILE:LINE, the element and the attribute.
#include "worlds/world_file.h"

#include "agents/scenario_params.h"

#include <tinyxml2.h>

#include "agents/driver_model.h"
#include "agents/route_conflicts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "worlds/world_sanity.h"

namespace efsim::worlds {
namespace {

using agents::Scenario;
using sim::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Physical ranges (issue 10: unbounded values exhausted the machine). Every
// coordinate lies within 10 km of the origin; yaw is in radians; the episode
// and perception limits below also bound the derived sizes.
constexpr double kMaxCoord = 1e4;                  // m
constexpr double kMaxYaw = 2 * std::numbers::pi;   // rad
constexpr double kMaxSteps = 1e6;                  // max_time_s / dt_s
constexpr double kMinSpacing = 0.05;               // m: <perception sample_spacing_m>, <routes arc_step>
constexpr double kMaxSamplePoints = 1e5;           // through-lane length / sample_spacing_m

// One element being read: remembers which attributes were consumed so that
// finish() can reject the unknown ones.
class Elem {
 public:
  Elem(const tinyxml2::XMLElement* e, const std::string& file) : e_(e), file_(file) {}

  std::string where() const { return file_ + ":" + std::to_string(e_->GetLineNum()) + ": "; }
  [[noreturn]] void fail(const std::string& msg) const { throw std::runtime_error(where() + msg); }
  std::string tag() const { return std::string("<") + e_->Name() + ">"; }
  const tinyxml2::XMLElement* xml() const { return e_; }

  bool has(const char* name) const { return e_->Attribute(name) != nullptr; }

  std::string text(const char* name, const std::string& def, bool required = false) {
    used_.insert(name);
    const char* v = e_->Attribute(name);
    if (!v) {
      if (required) fail(tag() + ": missing attribute '" + name + "'");
      return def;
    }
    return v;
  }

  double parse_number(const std::string& s, const char* name) const {
    std::istringstream in(s);
    in.imbue(std::locale::classic());
    double v = 0;
    std::string rest;
    if (s.find_first_of("nN") != std::string::npos &&
        (s.find("nan") != std::string::npos || s.find("NaN") != std::string::npos ||
         s.find("NAN") != std::string::npos))
      fail(tag() + " attribute '" + name + "': NaN is not allowed");
    if (!(in >> v) || (in >> rest)) fail(tag() + " attribute '" + name + "': not a number '" + s + "'");
    if (!std::isfinite(v)) fail(tag() + " attribute '" + name + "': must be finite, got '" + s + "'");
    return v;
  }

  // A number in [lo, hi] (lo_open: > lo).
  double num(const char* name, double def, double lo = -kInf, double hi = kInf, bool lo_open = false,
             bool required = false) {
    used_.insert(name);
    const char* v = e_->Attribute(name);
    if (!v) {
      if (required) fail(tag() + ": missing attribute '" + name + "'");
      return def;
    }
    const double x = parse_number(v, name);
    unit_.clear();
    if (std::string(name) == "yaw") unit_ = " (radians)";
    if ((lo_open ? !(x > lo) : x < lo) || x > hi) {
      std::ostringstream msg;
      // Signed quantities (lo 0) say the sign, or the upper limit when that is
      // what was crossed; other ranges are given whole.
      const std::string at = tag() + " attribute '" + name + "': must be ";
      if (lo == 0 && hi == 1)
        msg << at << "a probability in [0,1], got " << v;
      else if (lo == 0 && x > hi)
        msg << at << "<= " << hi << unit_ << ", got " << v;
      else if (lo == 0 || hi == kInf)
        msg << at << (lo_open ? "> " : ">= ") << lo << unit_ << ", got " << v;
      else if (lo == -kInf)
        msg << at << "<= " << hi << unit_ << ", got " << v;
      else
        msg << at << "in " << (lo_open ? "(" : "[") << lo << "," << hi << "]" << unit_ << ", got " << v;
      fail(msg.str());
    }
    return x;
  }
  // A whole number in [lo, hi] ("5.5 vehicles" is an error, not 5).
  int integer(const char* name, int def, double lo, double hi, bool required = false) {
    const double x = num(name, def, lo, hi, false, required);
    if (x != std::floor(x)) fail(tag() + " attribute '" + name + "': must be an integer, got " + e_->Attribute(name));
    return static_cast<int>(x);
  }
  double length(const char* name, double def, double hi, bool required = false) {  // in (0, hi]
    return num(name, def, 0, hi, true, required);
  }
  double nonneg(const char* name, double def, double hi) { return num(name, def, 0, hi); }  // in [0, hi]
  double coord(const char* name) { return num(name, 0, -kMaxCoord, kMaxCoord, false, true); }
  double prob(const char* name, double def) { return num(name, def, 0, 1); }

  bool flag(const char* name, bool def) {
    const std::string v = text(name, def ? "true" : "false");
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    fail(tag() + " attribute '" + name + "': want true or false, got '" + v + "'");
  }

  std::vector<Vec2> points(const char* name) {
    const std::string v = text(name, "", true);
    std::vector<Vec2> out;
    std::istringstream in(v);
    std::string tok;
    while (in >> tok) {
      const auto comma = tok.find(',');
      if (comma == std::string::npos) fail(tag() + " attribute '" + name + "': want 'x,y x,y ...', got '" + tok + "'");
      const Vec2 q{parse_number(tok.substr(0, comma), name), parse_number(tok.substr(comma + 1), name)};
      if (std::abs(q.x) > kMaxCoord || std::abs(q.y) > kMaxCoord)
        fail(tag() + " attribute '" + name + "': coordinates must be in [-10000,10000] m, got '" + tok + "'");
      out.push_back(q);
    }
    const bool distinct = std::any_of(out.begin(), out.end(), [&](const Vec2& q) { return !(q == out[0]); });
    if (out.size() < 2 || !distinct)
      fail(tag() + " attribute '" + name + "': empty route/lane (needs at least 2 distinct points)");
    return out;
  }

  // Rejects every attribute no reader asked for and, for a leaf element
  // (one whose children nobody reads), every child element.
  void finish(bool leaf = true) const {
    for (const auto* a = e_->FirstAttribute(); a; a = a->Next())
      if (!used_.count(a->Name()))
        fail(std::string("unknown attribute '") + a->Name() + "' on " + tag());
    if (leaf) children({});
  }

  // Children, rejecting any element whose name is not in `allowed`.
  std::vector<const tinyxml2::XMLElement*> children(std::initializer_list<const char*> allowed) const {
    std::vector<const tinyxml2::XMLElement*> out;
    for (const auto* c = e_->FirstChildElement(); c; c = c->NextSiblingElement()) {
      bool ok = false;
      for (const char* n : allowed) ok = ok || std::string(n) == c->Name();
      if (!ok)
        throw std::runtime_error(file_ + ":" + std::to_string(c->GetLineNum()) + ": unknown element <" +
                                 c->Name() + "> in " + tag());
      out.push_back(c);
    }
    return out;
  }

 private:
  const tinyxml2::XMLElement* e_;
  const std::string& file_;
  std::set<std::string> used_;
  std::string unit_;  // said after a range, e.g. " (radians)"
};

// Every attribute of a settings table (agents/scenario_params.h), in table
// order, into `s` (absent attributes keep the struct default).
template <class S, std::size_t N>
void read_params(Elem& e, S& s, const planner::Param<S> (&table)[N]) {
  for (const auto& p : table) {
    if (p.whole) s.*p.whole = e.integer(p.name, s.*p.whole, p.lo, p.hi);
    else s.*p.real = e.num(p.name, s.*p.real, p.lo, p.hi, p.lower == planner::Lower::open);
  }
}

sim::OrientedBox read_box(Elem& e) {
  sim::OrientedBox b;
  b.pose.p = {e.coord("x"), e.coord("y")};
  b.pose.yaw = e.num("yaw", 0, -kMaxYaw, kMaxYaw);
  b.length = e.length("length", 0, 1000, true);
  b.width = e.length("width", 0, 1000, true);
  return b;
}

// A route: <point> then any mix of <point> and <arc> (arc from the previous
// point to x,y around cx,cy, the shorter way, sampled every arc_step metres).
agents::RouteDesc read_route(Elem& e, const std::string& file, double arc_step) {
  agents::RouteDesc r;
  r.id = e.text("id", "", true);
  r.width = e.length("width", r.width, 20);  // RouteDesc's documented default (2.8)
  for (const auto* c : e.children({"point", "arc"})) {
    Elem p(c, file);
    const Vec2 q{p.coord("x"), p.coord("y")};
    if (std::string(c->Name()) == "arc") {
      const Vec2 ctr{p.coord("cx"), p.coord("cy")};
      if (r.points.empty()) p.fail("<arc> needs a <point> before it");
      const Vec2 a = r.points.back();
      const double ra = (a - ctr).norm(), rb = (q - ctr).norm();
      if (ra <= 0 || std::abs(ra - rb) > 0.01 * std::max(ra, rb))
        p.fail("<arc>: start and end are not on one circle around (cx,cy) (radii " + std::to_string(ra) +
               " and " + std::to_string(rb) + ")");
      const double a0 = std::atan2(a.y - ctr.y, a.x - ctr.x);
      double sweep = std::atan2(q.y - ctr.y, q.x - ctr.x) - a0;
      while (sweep > std::numbers::pi) sweep -= 2 * std::numbers::pi;
      while (sweep < -std::numbers::pi) sweep += 2 * std::numbers::pi;
      const int n = std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * ra / arc_step)));
      for (int i = 1; i < n; ++i) {
        const double ang = a0 + sweep * i / n;
        r.points.push_back({ctr.x + ra * std::cos(ang), ctr.y + ra * std::sin(ang)});
      }
    }
    p.finish();
    r.points.push_back(q);
  }
  // Repeated points collapse in sim::Polyline: count the distinct ones.
  const bool distinct = std::any_of(r.points.begin(), r.points.end(), [&](const Vec2& q) { return !(q == r.points[0]); });
  if (r.points.size() < 2 || !distinct) e.fail("<route id='" + r.id + "'>: empty route (needs at least 2 points)");
  return r;
}

void read_behavior(Elem& e, agents::BehaviorPreset& b) {
  b.name = e.text("name", "", true);
  b.model = e.text("model", b.model);
  const agents::DriverModelInfo* model = agents::find_driver_model(b.model);
  if (!model)
    e.fail(e.tag() + " attribute 'model': no driver model '" + b.model + "' (known: " + agents::driver_model_names() + ")");
  for (const auto& p : model->params) b.params[p.name] = e.num(p.name, p.def, p.lo, p.hi);
  read_params(e, b, agents::kBehaviorParams);
  if (b.speed_max_kmh < b.speed_min_kmh) e.fail(e.tag() + " attribute 'speed_max_kmh': must be >= speed_min_kmh");
}

void read_world(Elem& root, const std::string& file, Scenario& sc) {
  WorldLines lines;
  lines.world = root.xml()->GetLineNum();
  sc.name = root.text("name", "world");
  root.num("version", 1, 1, 1);
  root.finish(false);
  sc.visibilities.clear();
  bool have_junction = false, have_stop = false;
  int modia_line = root.xml()->GetLineNum();  // where a bad decision period is reported
  // Elements that may appear once, and names that must be unique per kind
  // (issue 10: a second one silently replaced or added to the first).
  std::map<std::string, int> first_line;
  std::map<std::string, std::map<std::string, int>> names;  // kind -> name -> line
  auto unique_name = [&](const Elem& x, const std::string& kind, const std::string& name) {
    const auto [it, fresh] = names[kind].emplace(name, x.xml()->GetLineNum());
    if (!fresh)
      x.fail(x.tag() + ": duplicate " + kind + " '" + name + "' (first at line " + std::to_string(it->second) + ")");
  };
  std::vector<std::pair<std::string, int>> occluder_visibilities;  // checked once all are declared
  for (const auto* c : root.children({"lanes", "junction", "stop_line", "routes", "occluders", "environments",
                                      "traffic", "perception", "ego", "episode", "modia"})) {
    Elem e(c, file);
    const std::string n = c->Name();
    if (n != "occluders") {
      const auto [it, fresh] = first_line.emplace(n, c->GetLineNum());
      if (!fresh) e.fail("second " + e.tag() + " (the first is at line " + std::to_string(it->second) + ")");
    }
    if (n == "lanes") {
      e.finish(false);
      for (const auto* l : e.children({"lane"})) {
        Elem le(l, file);
        agents::LaneDesc lane;
        lane.id = le.text("id", "", true);
        unique_name(le, "lane id", lane.id);
        lane.width = le.length("width", lane.width, 20);
        lane.through = le.flag("through", false);
        lane.centerline = le.points("points");
        le.finish();
        sc.lanes.push_back(std::move(lane));
      }
    } else if (n == "junction") {
      sc.junction = read_box(e);
      e.finish();
      have_junction = true;
    } else if (n == "stop_line") {
      sc.stop_line_a = {e.coord("x1"), e.coord("y1")};
      sc.stop_line_b = {e.coord("x2"), e.coord("y2")};
      if ((sc.stop_line_a - sc.stop_line_b).norm() <= 0) e.fail("<stop_line>: zero length");
      e.finish();
      have_stop = true;
      lines.stop_line = c->GetLineNum();
    } else if (n == "routes") {
      const double arc_step = e.num("arc_step", 0.5, kMinSpacing, 100);
      e.finish(false);
      for (const auto* r : e.children({"route"})) {
        Elem re(r, file);
        const std::string role = re.text("role", "rival");
        if (role != "ego" && role != "rival") re.fail("<route> attribute 'role': want ego or rival, got '" + role + "'");
        const double weight = re.prob("weight", 1.0);
        unique_name(re, "route id", re.text("id", "", true));
        const std::string rule = re.text("rule", "priority");
        const bool has_stop = re.has("stop_s_m");
        const double stop_s = re.num("stop_s_m", -1, 0, kInf, true);
        auto route = read_route(re, file, arc_step);
        route.weight = weight;
        if (re.has("rule") && role == "ego")
          re.fail("<route role=\"ego\"> attribute 'rule': only rival routes have a rule (the ego's is its <stop_line>)");
        if (rule == "stop") route.rule = agents::RouteRule::stop;
        else if (rule == "yield") route.rule = agents::RouteRule::yield;
        else if (rule != "priority")
          re.fail("<route> attribute 'rule': want priority, stop or yield, got '" + rule + "'");
        if (route.rule == agents::RouteRule::priority && has_stop)
          re.fail("<route> attribute 'stop_s_m': only with rule=\"stop\" or rule=\"yield\"");
        if (route.rule != agents::RouteRule::priority) {
          if (!has_stop) re.fail("<route id='" + route.id + "'> rule=\"" + rule + "\": missing attribute 'stop_s_m'");
          const double len = sim::Polyline(route.points).length();
          if (stop_s >= len) {
            std::ostringstream msg;
            msg << "<route> attribute 'stop_s_m': must be < the route's length " << len << " m, got " << stop_s;
            re.fail(msg.str());
          }
          route.stop_s = stop_s;
        }
        lines.routes[route.id] = r->GetLineNum();
        re.finish(false);
        (role == "ego" ? sc.ego_routes : sc.rival_routes).push_back(std::move(route));
      }
    } else if (n == "occluders") {
      const std::string vis = e.text("visibility", "no");
      occluder_visibilities.emplace_back(vis, c->GetLineNum());
      e.finish(false);
      for (const auto* o : e.children({"building", "parked_car"})) {
        Elem oe(o, file);
        agents::OccluderDesc d;
        d.role = std::string(o->Name()) == "building" ? sim::BodyRole::building : sim::BodyRole::parked_car;
        d.box = read_box(oe);
        d.height = oe.length("height", d.role == sim::BodyRole::building ? 10.0 : 1.5, 1000);
        d.visibility = vis;
        lines.occluder_on_route_allowed.push_back(oe.flag("allow_on_route", false));
        oe.finish();
        sc.occluders.push_back(d);
        lines.occluders.push_back(o->GetLineNum());
      }
    } else if (n == "environments") {
      e.finish(false);
      std::map<int, std::pair<std::string, int>> vehicle_counts;  // vehicles -> (density, line)
      for (const auto* x : e.children({"visibility", "density", "behavior"})) {
        Elem xe(x, file);
        const std::string xn = x->Name();
        // The names make VIS-DENSITY-BEHAVIOR and the experiment config's
        // comma lists (planner::EnvironmentSpace::check()).
        const auto value_name = [&] {
          const std::string v = xe.text("name", "", true);
          if (v.empty() || v.find_first_of("-, \t\r\n") != std::string::npos || v == "all")
            xe.fail(xe.tag() + " attribute 'name': '" + v +
                    "' cannot name an environment part (want no '-', ',' or blanks, and not \"all\")");
          return v;
        };
        if (xn == "visibility") {
          sc.visibilities.push_back(value_name());
          unique_name(xe, "visibility", sc.visibilities.back());
        } else if (xn == "density") {
          agents::DensityPreset d;
          d.name = value_name();
          unique_name(xe, "density", d.name);
          d.vehicles = xe.integer("vehicles", 5, 0, 1000, true);
          // The vehicle count is the density's coordinate for the filter.
          const auto [it, fresh] = vehicle_counts.emplace(d.vehicles, std::make_pair(d.name, x->GetLineNum()));
          if (!fresh)
            xe.fail(xe.tag() + " attribute 'vehicles': " + std::to_string(d.vehicles) + " is also density '" +
                    it->second.first + "' (line " + std::to_string(it->second.second) +
                    "): the vehicle count is the density's coordinate, so each density needs its own");
          sc.densities.push_back(d);
        } else {
          agents::BehaviorPreset b;
          value_name();
          read_behavior(xe, b);
          unique_name(xe, "behavior", b.name);
          sc.behaviors.push_back(b);
        }
        xe.finish();
      }
    } else if (n == "traffic") {
      read_params(e, sc.traffic, agents::kTrafficParams);
      e.finish();
    } else if (n == "perception") {
      read_params(e, sc.perception, agents::kPerceptionParams);
      if (sc.perception.aggressive_min_kmh < sc.perception.cautious_max_kmh)
        e.fail("<perception> attribute 'aggressive_min_kmh': must be >= cautious_max_kmh");
      e.finish();
    } else if (n == "ego") {
      auto& g = sc.ego;
      g.route = e.text("route", g.route);
      lines.ego = c->GetLineNum();
      read_params(e, g, agents::kEgoParams);
      e.finish();
    } else if (n == "episode") {
      auto& p = sc.episode;
      read_params(e, p, agents::kEpisodeParams);
      if (p.max_time_s / p.dt_s > kMaxSteps) {
        std::ostringstream msg;
        msg << "<episode>: max_time_s / dt_s = " << p.max_time_s << " / " << p.dt_s << " = "
            << p.max_time_s / p.dt_s << " steps, more than the limit of " << kMaxSteps;
        e.fail(msg.str());
      }
      e.finish();
    } else if (n == "modia") {
      read_params(e, sc.modia, planner::kModiaParams);
      sc.modia.solver = e.text("solver", sc.modia.solver);
      try {
        agents::check_solver_name(sc.modia.solver);
      } catch (const std::invalid_argument& err) {
        e.fail(e.tag() + " attribute 'solver': " + err.what());
      }
      modia_line = c->GetLineNum();
      e.finish();
    }
  }
  const std::string top = file + ":" + std::to_string(root.xml()->GetLineNum()) + ": <world>: ";
  if (!have_junction) throw std::runtime_error(top + "missing <junction>");
  if (!have_stop) throw std::runtime_error(top + "missing <stop_line>");
  if (sc.ego_routes.empty()) throw std::runtime_error(top + "no ego route (<route role=\"ego\">)");
  if (sc.rival_routes.empty()) throw std::runtime_error(top + "no rival route");
  if (sc.visibilities.empty()) sc.visibilities = {"no", "yes"};
  // Exact names: "No" is not "no" (a case typo meant no occluders at all).
  for (const auto& [vis, line] : occluder_visibilities)
    if (std::find(sc.visibilities.begin(), sc.visibilities.end(), vis) == sc.visibilities.end()) {
      std::string known;
      for (const auto& v : sc.visibilities) known += (known.empty() ? "" : ", ") + v;
      throw std::runtime_error(file + ":" + std::to_string(line) + ": <occluders> attribute 'visibility': no visibility '" +
                               vis + "' (declared: " + known + "; names are case-sensitive)");
    }
  // Derived sizes: the sight samples along the through lanes.
  double through_length = 0;
  for (const auto& l : sc.lanes)
    if (l.through)
      for (std::size_t i = 1; i < l.centerline.size(); ++i) through_length += (l.centerline[i] - l.centerline[i - 1]).norm();
  if (through_length / sc.perception.sample_spacing_m > kMaxSamplePoints) {
    std::ostringstream msg;
    msg << top << "through lanes of " << through_length << " m at <perception sample_spacing_m> "
        << sc.perception.sample_spacing_m << " give " << through_length / sc.perception.sample_spacing_m
        << " sample points, more than the limit of " << kMaxSamplePoints;
    throw std::runtime_error(msg.str());
  }
  if (sc.densities.empty()) throw std::runtime_error(top + "no <density> preset");
  if (sc.behaviors.empty()) throw std::runtime_error(top + "no <behavior> preset");
  bool ego_ok = false;
  for (const auto& r : sc.ego_routes) ego_ok = ego_ok || r.id == sc.ego.route;
  if (!ego_ok) throw std::runtime_error(top + "<ego> attribute 'route': no ego route '" + sc.ego.route + "'");
  // Checked after the loop: <episode dt_s> may come after <modia>.
  try {
    agents::decision_steps(sc.episode, sc.modia);
  } catch (const std::invalid_argument& ex) {
    throw std::runtime_error(file + ":" + std::to_string(modia_line) + ": " + ex.what());
  }
  check_world_sanity(sc, lines);
  // Where the routes meet: computed once here, shared by every episode.
  sc.conflicts = agents::compute_route_conflicts(sc);
}

}  // namespace

Scenario parse_world(const std::string& xml_text, const std::string& source_name) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml_text.c_str(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    std::string what = doc.ErrorStr() ? doc.ErrorStr() : "parse error";
    throw std::runtime_error(source_name + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + what);
  }
  const auto* root = doc.RootElement();
  if (!root) throw std::runtime_error(source_name + ":1: malformed XML: no root element");
  if (std::string(root->Name()) != "world")
    throw std::runtime_error(source_name + ":" + std::to_string(root->GetLineNum()) + ": unknown element <" +
                             root->Name() + "> (want <world>)");
  Scenario sc;
  sc.source = source_name;
  Elem e(root, source_name);
  read_world(e, source_name, sc);
  return sc;
}

Scenario load_world(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(path + ":0: is a directory, not a world file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ":0: cannot open world file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_world(ss.str(), path);
}

}  // namespace efsim::worlds
