// SUMO network -> world file text (see sumo_import.h). Geometry is moved so
// that the ego's junction is the origin (real maps sit kilometres away, and
// the world format bounds coordinates to 10 km).
#include "worlds/sumo_import.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/geometry.h"

namespace efsim::worlds {
namespace {

using sim::Vec2;
using Path = std::vector<Vec2>;

struct Lane {
  std::string id, edge;
  int index = 0;
  double width = 3.2;  // SUMO's default lane width
  Path shape;
};
struct Edge {
  std::string id, from, to;
  bool internal = false;
  std::vector<std::string> lanes;  // ids, by index
};
struct Connection {
  std::string from, to, via, dir, state;
  int from_lane = 0, to_lane = 0, line = 0;
};
struct Junction {
  std::string id, type;
  Vec2 p;
  Path shape;
  int line = 0;
};

struct Net {
  std::string file;
  std::map<std::string, Lane> lanes;
  std::map<std::string, Edge> edges;
  std::vector<Connection> connections;
  std::map<std::string, Junction> junctions;
};

[[noreturn]] void fail(const std::string& file, int line, const std::string& msg) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + msg);
}

Path parse_shape(const char* text, const std::string& file, int line, const char* what) {
  Path out;
  std::istringstream in(text ? text : "");
  in.imbue(std::locale::classic());
  std::string tok;
  while (in >> tok) {
    const auto c = tok.find(',');
    Vec2 q;
    std::istringstream a(tok.substr(0, c == std::string::npos ? 0 : c)), b(c == std::string::npos ? "" : tok.substr(c + 1));
    a.imbue(std::locale::classic());
    b.imbue(std::locale::classic());
    if (c == std::string::npos || !(a >> q.x) || !(b >> q.y) || !std::isfinite(q.x) || !std::isfinite(q.y))
      fail(file, line, std::string(what) + " attribute 'shape': want 'x,y x,y ...', got '" + tok + "'");
    if (out.empty() || !(out.back() == q)) out.push_back(q);
  }
  return out;
}

std::string attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

tinyxml2::XMLDocument& open_xml(tinyxml2::XMLDocument& doc, const std::string& path, const char* root) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ":0: cannot open " + std::string(root) + " file");
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    fail(path, doc.ErrorLineNum(), std::string("malformed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != root)
    fail(path, doc.RootElement() ? doc.RootElement()->GetLineNum() : 1,
         std::string("want a SUMO <") + root + "> file, got <" + (doc.RootElement() ? doc.RootElement()->Name() : "") + ">");
  return doc;
}

Net read_net(const std::string& path) {
  tinyxml2::XMLDocument doc;
  open_xml(doc, path, "net");
  Net net;
  net.file = path;
  for (const auto* e = doc.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    const int line = e->GetLineNum();
    if (n == "edge") {
      Edge ed;
      ed.id = attr(e, "id");
      ed.from = attr(e, "from");
      ed.to = attr(e, "to");
      ed.internal = attr(e, "function") == "internal" || (!ed.id.empty() && ed.id[0] == ':');
      for (const auto* l = e->FirstChildElement("lane"); l; l = l->NextSiblingElement("lane")) {
        Lane lane;
        lane.id = attr(l, "id");
        lane.edge = ed.id;
        lane.index = l->IntAttribute("index", 0);
        lane.width = l->DoubleAttribute("width", lane.width);
        lane.shape = parse_shape(l->Attribute("shape"), path, l->GetLineNum(), "<lane>");
        if (lane.shape.size() < 2) fail(path, l->GetLineNum(), "<lane id='" + lane.id + "'>: shape needs 2 distinct points");
        ed.lanes.push_back(lane.id);
        net.lanes[lane.id] = std::move(lane);
      }
      net.edges[ed.id] = std::move(ed);
    } else if (n == "junction") {
      Junction j;
      j.id = attr(e, "id");
      j.type = attr(e, "type");
      j.p = {e->DoubleAttribute("x"), e->DoubleAttribute("y")};
      j.shape = parse_shape(e->Attribute("shape"), path, line, "<junction>");
      j.line = line;
      net.junctions[j.id] = std::move(j);
    } else if (n == "connection") {
      Connection c;
      c.from = attr(e, "from");
      c.to = attr(e, "to");
      c.from_lane = e->IntAttribute("fromLane");
      c.to_lane = e->IntAttribute("toLane");
      c.via = attr(e, "via");
      c.dir = attr(e, "dir");
      c.state = attr(e, "state");
      c.line = line;
      net.connections.push_back(std::move(c));
    }
  }
  return net;
}

// The rule a rival on this link obeys (the agreed <route rule>).
std::string rule_of(const std::string& state, const std::string& minor_rule) {
  if (state == "s" || state == "w") return "stop";  // stop sign; all-way stop
  if (state == "m") return minor_rule;
  if (state == "Z" || state == "g") return "yield";  // zipper; permissive green
  return "priority";                                 // M, =, O and the rest
}

double path_length(const Path& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

// The last `keep` metres of p (all of it when shorter).
Path tail(const Path& p, double keep) {
  Path out{p.back()};
  double s = 0;
  for (std::size_t i = p.size() - 1; i > 0; --i) {
    const double seg = (p[i] - p[i - 1]).norm();
    if (s + seg >= keep) {
      out.push_back(p[i] + (p[i - 1] - p[i]) * ((keep - s) / seg));
      break;
    }
    s += seg;
    out.push_back(p[i - 1]);
  }
  std::reverse(out.begin(), out.end());
  return out;
}
// The first `keep` metres of p.
Path head(const Path& p, double keep) {
  Path r(p.rbegin(), p.rend());
  Path t = tail(r, keep);
  return Path(t.rbegin(), t.rend());
}
// The part of p from its end (incoming) or start (outgoing) that stays within
// radius r of the origin.
Path within(const Path& p, double r, bool from_end) {
  Path q = from_end ? p : Path(p.rbegin(), p.rend());
  Path out{q.back()};
  for (std::size_t i = q.size() - 1; i > 0; --i) {
    const Vec2 a = q[i], b = q[i - 1];
    if (b.norm() <= r) {
      out.push_back(b);
      continue;
    }
    // a inside, b outside: the crossing by bisection (robust, exact enough).
    double lo = 0, hi = 1;
    for (int k = 0; k < 50; ++k) {
      const double m = 0.5 * (lo + hi);
      ((a + (b - a) * m).norm() <= r ? lo : hi) = m;
    }
    out.push_back(a + (b - a) * lo);
    break;
  }
  std::reverse(out.begin(), out.end());
  return from_end ? out : Path(out.rbegin(), out.rend());
}

void append(Path& to, const Path& p) {
  for (const auto& q : p)
    if (to.empty() || (to.back() - q).norm() > 1e-6) to.push_back(q);
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::abs(v) < 5e-4 ? 0.0 : v);
  return buf;
}

std::string points_text(const Path& p) {
  std::string s;
  for (const auto& q : p) s += (s.empty() ? "" : " ") + fmt(q.x) + "," + fmt(q.y);
  return s;
}

// A route's points: incoming lane part, the internal lanes of the
// connection (following via chains), outgoing part.
struct Link {
  const Connection* c = nullptr;
  Path internal;
  std::string rule;
};

}  // namespace

std::string import_sumo_net(const std::string& net_path, const ImportOptions& o) {
  if (o.minor_rule != "stop" && o.minor_rule != "yield")
    throw std::invalid_argument("--minor-rule: want stop or yield, got '" + o.minor_rule + "'");
  Net net = read_net(net_path);
  const std::string& F = net.file;

  // Internal continuation: (internal edge, lane index) -> next internal lane.
  std::map<std::pair<std::string, int>, std::string> next_via;
  for (const auto& c : net.connections)
    if (!c.from.empty() && c.from[0] == ':' && !c.via.empty()) next_via[{c.from, c.from_lane}] = c.via;

  auto lane_id = [&](const std::string& edge, int index) {
    const auto it = net.edges.find(edge);
    if (it == net.edges.end() || index < 0 || index >= static_cast<int>(it->second.lanes.size())) return std::string();
    return it->second.lanes[index];
  };

  // Major incoming edges: those with a priority link (SUMO's 'M', '=', 'O').
  std::set<std::string> major_in;
  for (const auto& c : net.connections)
    if (rule_of(c.state, "stop") == "priority" && !c.from.empty() && c.from[0] != ':') major_in.insert(c.from);

  // Entry links: from a normal edge into a junction.
  std::vector<Link> links;
  for (const auto& c : net.connections) {
    const auto fe = net.edges.find(c.from);
    const auto te = net.edges.find(c.to);
    if (fe == net.edges.end() || te == net.edges.end() || fe->second.internal || te->second.internal) continue;
    if (c.dir == "t" || c.dir == "T") continue;  // turnarounds
    if (lane_id(c.from, c.from_lane).empty() || lane_id(c.to, c.to_lane).empty())
      fail(F, c.line, "<connection from='" + c.from + "'>: no lane " + std::to_string(c.from_lane) + " / " +
                          std::to_string(c.to_lane));
    Link l;
    l.c = &c;
    // On a major road a minor link ('m', or 's' at SUMO's priority_stop,
    // which puts the stop on every minor link) is a turn yielding to oncoming
    // traffic: a two-way stop has its signs on the minor arms only.
    l.rule = rule_of(c.state, major_in.count(c.from) ? "yield" : o.minor_rule);
    if (major_in.count(c.from) && l.rule == "stop") l.rule = "yield";
    std::string via = c.via;
    for (int guard = 0; !via.empty() && guard < 16; ++guard) {
      const auto it = net.lanes.find(via);
      if (it == net.lanes.end()) fail(F, c.line, "<connection>: via lane '" + via + "' does not exist");
      append(l.internal, it->second.shape);
      const auto nx = next_via.find({it->second.edge, it->second.index});
      via = nx == next_via.end() ? "" : nx->second;
    }
    links.push_back(std::move(l));
  }
  if (links.empty()) fail(F, 1, "no connection between two normal edges (is this a SUMO network with a junction?)");

  // The ego's link.
  auto matches = [&](const std::string& want, const std::string& edge, int lane) {
    return want.empty() || want == edge || want == lane_id(edge, lane);
  };
  for (const auto* want : {&o.ego_from, &o.ego_to})
    if (!want->empty() && !net.edges.count(*want) && !net.lanes.count(*want))
      throw std::runtime_error(F + ":0: " + (want == &o.ego_from ? "--ego-from" : "--ego-to") + " '" + *want +
                               "': no edge or lane of that id");
  const Link* ego = nullptr;
  if (o.ego_from.empty() && o.ego_to.empty()) {
    for (const auto& l : links)
      if (!ego && l.rule == "stop" && (l.c->dir == "l" || l.c->dir == "L")) ego = &l;
    if (!ego)
      throw std::runtime_error(F + ":0: no stop-controlled approach turning left (no link with state 's', 'w'" +
                               std::string(o.minor_rule == "stop" ? " or 'm'" : "") +
                               " and dir 'l'); say --ego-from and --ego-to");
  } else {
    for (const auto& l : links)
      if (!ego && matches(o.ego_from, l.c->from, l.c->from_lane) && matches(o.ego_to, l.c->to, l.c->to_lane) &&
          (!o.ego_to.empty() || l.c->dir == "l" || l.c->dir == "L"))
        ego = &l;
    for (const auto& l : links)  // no left turn from there: any link
      if (!ego && matches(o.ego_from, l.c->from, l.c->from_lane) && matches(o.ego_to, l.c->to, l.c->to_lane)) ego = &l;
    if (!ego)
      throw std::runtime_error(F + ":0: no connection from '" + (o.ego_from.empty() ? "any" : o.ego_from) + "' to '" +
                               (o.ego_to.empty() ? "any" : o.ego_to) + "'");
  }
  const std::string jid = net.edges.at(ego->c->from).to;
  const auto jit = net.junctions.find(jid);
  if (jit == net.junctions.end()) fail(F, ego->c->line, "edge '" + ego->c->from + "' ends at an unknown junction '" + jid + "'");
  const Junction& J = jit->second;
  const Vec2 origin = J.p;
  auto moved = [&](Path p) {
    for (auto& q : p) q = q - origin;
    return p;
  };

  // Everything below is relative to the junction.
  const Lane& ego_in = net.lanes.at(lane_id(ego->c->from, ego->c->from_lane));
  const Lane& ego_out = net.lanes.at(lane_id(ego->c->to, ego->c->to_lane));
  const Path ein = moved(ego_in.shape);
  const Vec2 line_p = ein.back();
  const Vec2 fwd = (ein.back() - ein[ein.size() - 2]) * (1.0 / (ein.back() - ein[ein.size() - 2]).norm());
  const Vec2 left{-fwd.y, fwd.x};

  // Junction area: the junction shape's extent in the ego's approach frame.
  Path jshape = moved(J.shape);
  if (jshape.size() < 3) {
    jshape.clear();
    for (const auto& l : links)
      if (net.edges.at(l.c->from).to == jid) {
        jshape.push_back(moved(net.lanes.at(lane_id(l.c->from, l.c->from_lane)).shape).back());
        jshape.push_back(moved(net.lanes.at(lane_id(l.c->to, l.c->to_lane)).shape).front());
      }
  }
  double f0 = std::numeric_limits<double>::infinity(), f1 = -f0, l0 = f0, l1 = -f0;
  for (const auto& q : jshape) {
    f0 = std::min(f0, q.dot(fwd));
    f1 = std::max(f1, q.dot(fwd));
    l0 = std::min(l0, q.dot(left));
    l1 = std::max(l1, q.dot(left));
  }
  const Vec2 jc = fwd * (0.5 * (f0 + f1)) + left * (0.5 * (l0 + l1));
  const double jyaw = std::atan2(fwd.y, fwd.x);

  // Edges at this junction, and which are the major (through) road: incoming
  // with a priority link, or reached straight on from one (netconvert's
  // OpenDRIVE import gives the two directions of a road unrelated node ids).
  std::vector<const Edge*> at_j;
  std::map<std::string, bool> major;
  for (const auto& [id, e] : net.edges)
    if (!e.internal && (e.from == jid || e.to == jid)) at_j.push_back(&e);
  for (const auto& l : links)
    if (net.edges.at(l.c->from).to == jid && major_in.count(l.c->from)) {
      major[l.c->from] = true;
      if (l.c->dir == "s") major[l.c->to] = true;
    }
  const bool ego_major = major.count(ego->c->from) > 0;

  tinyxml2::XMLDocument out;
  out.InsertEndChild(out.NewDeclaration());
  const std::string stem = std::filesystem::path(F).stem().stem().string();
  out.InsertEndChild(out.NewComment(
      (" Imported by efsim import from " + std::filesystem::path(F).filename().string() + ": junction '" + jid +
       "' (SUMO type " + J.type + ") at (" + fmt(origin.x) + "," + fmt(origin.y) +
       ") is the origin. Lanes and routes within " + fmt(o.radius_m) +
       " m; one route per connection, rule from the link state. Schema: worlds/README.md. ")
          .c_str()));
  auto* root = out.NewElement("world");
  out.InsertEndChild(root);
  root->SetAttribute("name", (o.name.empty() ? stem : o.name).c_str());
  root->SetAttribute("version", 1);

  auto* lanes = root->InsertNewChildElement("lanes");
  for (const auto* e : at_j)
    for (const auto& lid : e->lanes) {
      const Lane& l = net.lanes.at(lid);
      const Path p = within(moved(l.shape), o.radius_m, e->to == jid);
      if (path_length(p) <= 0) continue;
      auto* x = lanes->InsertNewChildElement("lane");
      x->SetAttribute("id", l.id.c_str());
      x->SetAttribute("width", fmt(l.width).c_str());
      // The road the ego must look down: the major road (all other roads when the ego has priority itself).
      const bool through = ego_major ? e->id != ego->c->from && e->id != ego->c->to : major.count(e->id) > 0;
      x->SetAttribute("through", through ? "true" : "false");
      x->SetAttribute("points", points_text(p).c_str());
    }

  auto* jx = root->InsertNewChildElement("junction");
  jx->SetAttribute("x", fmt(jc.x).c_str());
  jx->SetAttribute("y", fmt(jc.y).c_str());
  jx->SetAttribute("yaw", fmt(jyaw).c_str());
  jx->SetAttribute("length", fmt(std::max(0.1, f1 - f0)).c_str());
  jx->SetAttribute("width", fmt(std::max(0.1, l1 - l0)).c_str());

  // The stop line across the ego's lane where it ends (SUMO's stop position).
  auto* sl = root->InsertNewChildElement("stop_line");
  const Vec2 a = line_p + left * (0.5 * ego_in.width), b = line_p - left * (0.5 * ego_in.width);
  sl->SetAttribute("x1", fmt(a.x).c_str());
  sl->SetAttribute("y1", fmt(a.y).c_str());
  sl->SetAttribute("x2", fmt(b.x).c_str());
  sl->SetAttribute("y2", fmt(b.y).c_str());

  auto* routes = root->InsertNewChildElement("routes");
  auto add_route = [&](const std::string& id, const char* role, const Path& in, const Path& mid, const Path& outp,
                       const Link& l, double width) {
    Path p;
    append(p, in);
    append(p, mid);
    append(p, outp);
    auto* r = routes->InsertNewChildElement("route");
    r->SetAttribute("id", id.c_str());
    r->SetAttribute("role", role);
    if (width > 0) r->SetAttribute("width", fmt(width).c_str());
    if (std::string(role) == "rival" && l.rule != "priority") {
      r->SetAttribute("rule", l.rule.c_str());
      r->SetAttribute("stop_s_m", fmt(path_length(in)).c_str());
    }
    for (const auto& q : p) {
      auto* pt = r->InsertNewChildElement("point");
      pt->SetAttribute("x", fmt(q.x).c_str());
      pt->SetAttribute("y", fmt(q.y).c_str());
    }
  };
  const std::string ego_id = "ego";
  add_route(ego_id, "ego", tail(ein, o.ego_approach_m), moved(ego->internal), head(moved(ego_out.shape), o.ego_exit_m),
            *ego, ego_in.width);
  int rivals = 0;
  for (const auto& l : links) {
    if (net.edges.at(l.c->from).to != jid || l.c->from == ego->c->from) continue;  // not from the ego's arm
    const Lane& in = net.lanes.at(lane_id(l.c->from, l.c->from_lane));
    const Lane& to = net.lanes.at(lane_id(l.c->to, l.c->to_lane));
    const Path pin = within(moved(in.shape), o.radius_m, true);
    add_route(in.id + ">" + to.id, "rival", pin, moved(l.internal), within(moved(to.shape), o.radius_m, false), l, 0);
    ++rivals;
  }
  if (rivals == 0) fail(F, J.line, "junction '" + jid + "': no connection from an arm other than the ego's");

  // Occluders from polygon files: SUMO <poly>; a type naming a car is a parked car.
  bool have_occ = false;
  auto* occ = out.NewElement("occluders");
  occ->SetAttribute("visibility", "no");
  for (const auto& pf : o.polygon_files) {
    tinyxml2::XMLDocument pd;
    open_xml(pd, pf, "additional");
    for (const auto* e = pd.RootElement()->FirstChildElement("poly"); e; e = e->NextSiblingElement("poly")) {
      Path s = moved(parse_shape(e->Attribute("shape"), pf, e->GetLineNum(), "<poly>"));
      if (s.size() >= 2 && s.front() == s.back()) s.pop_back();
      if (s.size() < 3) fail(pf, e->GetLineNum(), "<poly id='" + attr(e, "id") + "'>: shape needs 3 distinct points");
      if (std::none_of(s.begin(), s.end(), [&](const Vec2& q) { return q.norm() <= o.radius_m; })) continue;
      // Smallest box over the polygon's edge directions (exact for rectangles).
      double best = std::numeric_limits<double>::infinity();
      sim::OrientedBox box;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec2 d = s[(i + 1) % s.size()] - s[i];
        if (d.norm() <= 1e-9) continue;
        const Vec2 u = d * (1.0 / d.norm()), v{-u.y, u.x};
        double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
        for (const auto& q : s) {
          u0 = std::min(u0, q.dot(u)), u1 = std::max(u1, q.dot(u));
          v0 = std::min(v0, q.dot(v)), v1 = std::max(v1, q.dot(v));
        }
        if ((u1 - u0) * (v1 - v0) < best - 1e-9) {
          best = (u1 - u0) * (v1 - v0);
          box.pose.p = u * (0.5 * (u0 + u1)) + v * (0.5 * (v0 + v1));
          box.pose.yaw = std::atan2(u.y, u.x);
          box.length = u1 - u0;
          box.width = v1 - v0;
        }
      }
      if (!(box.length > 0 && box.width > 0)) fail(pf, e->GetLineNum(), "<poly id='" + attr(e, "id") + "'>: no area");
      std::string type = attr(e, "type");
      std::transform(type.begin(), type.end(), type.begin(), [](unsigned char ch) { return std::tolower(ch); });
      const bool car = type.find("car") != std::string::npos || type.find("vehicle") != std::string::npos;
      auto* b = occ->InsertNewChildElement(car ? "parked_car" : "building");
      b->SetAttribute("x", fmt(box.pose.p.x).c_str());
      b->SetAttribute("y", fmt(box.pose.p.y).c_str());
      b->SetAttribute("yaw", fmt(box.pose.yaw).c_str());
      b->SetAttribute("length", fmt(box.length).c_str());
      b->SetAttribute("width", fmt(box.width).c_str());
      double h = e->DoubleAttribute("height", car ? 1.5 : 10.0);
      b->SetAttribute("height", fmt(h > 0 ? h : (car ? 1.5 : 10.0)).c_str());
      have_occ = true;
    }
  }
  if (have_occ) root->InsertEndChild(occ);
  else out.DeleteNode(occ);

  // Everything that is not geometry, from the template world.
  if (!o.template_world.empty()) {
    tinyxml2::XMLDocument td;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.template_world, ec))
      throw std::runtime_error(o.template_world + ":0: cannot open template world file");
    if (td.LoadFile(o.template_world.c_str()) != tinyxml2::XML_SUCCESS)
      fail(o.template_world, td.ErrorLineNum(), "malformed XML");
    const auto* troot = td.RootElement();
    for (const char* n : {"environments", "traffic", "perception", "ego", "episode", "modia"}) {
      const auto* e = troot ? troot->FirstChildElement(n) : nullptr;
      if (!e) continue;
      auto* copy = e->DeepClone(&out)->ToElement();
      if (std::string(n) == "ego") copy->SetAttribute("route", ego_id.c_str());
      root->InsertEndChild(copy);
    }
  }
  if (!root->FirstChildElement("ego")) root->InsertNewChildElement("ego")->SetAttribute("route", ego_id.c_str());
  tinyxml2::XMLPrinter pr;
  out.Print(&pr);
  return pr.CStr();
}

}  // namespace efsim::worlds
