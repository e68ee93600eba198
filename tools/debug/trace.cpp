// The planner debug trace (see trace.h).
#include "tools/debug/trace.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace efsim::debug {
namespace {

using planner::Action;
using planner::DecisionReason;

// JSON has no inf/nan and nlohmann writes them as null, which the reader
// refuses ("is not a number"): the writer refuses them first, naming the field.
void require_finite(const nlohmann::ordered_json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::invalid_argument(std::string("trace: cannot write the non-finite number ") +
                                (std::isnan(j.get<double>()) ? "nan" : j.get<double>() > 0 ? "inf" : "-inf") + " at '" + path + "'");
  if (j.is_object())
    for (const auto& [k, v] : j.items()) require_finite(v, path.empty() ? k : path + "." + k);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) require_finite(j[i], path + "[" + std::to_string(i) + "]");
}

std::string dump_finite(const nlohmann::ordered_json& j) {
  require_finite(j, "");
  return j.dump();
}

const char* position_name(planner::Position p) {
  return planner::stop_uncontrolled_space().factor(0).values.at(static_cast<std::size_t>(p)).c_str();
}

// --- reading: every accessor names the line and the field ---------------
struct LineContext {
  const std::string& source;
  int line;
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
  }
};

const nlohmann::ordered_json& field(const LineContext& c, const nlohmann::ordered_json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) c.fail(where + ": not an object");
  const auto it = obj.find(key);
  if (it == obj.end()) c.fail("missing field '" + where + (where.empty() ? "" : ".") + key + "'");
  return *it;
}
std::string path_of(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

double number(const LineContext& c, const nlohmann::ordered_json& obj, const char* key, const std::string& where = "") {
  const auto& v = field(c, obj, key, where);
  if (!v.is_number()) c.fail("field '" + path_of(where, key) + "' is not a number");
  return v.get<double>();
}
int integer(const LineContext& c, const nlohmann::ordered_json& obj, const char* key, const std::string& where = "") {
  const auto& v = field(c, obj, key, where);
  if (!v.is_number_integer()) c.fail("field '" + path_of(where, key) + "' is not an integer");
  return v.get<int>();
}
bool boolean(const LineContext& c, const nlohmann::ordered_json& obj, const char* key, const std::string& where = "") {
  const auto& v = field(c, obj, key, where);
  if (!v.is_boolean()) c.fail("field '" + path_of(where, key) + "' is not true/false");
  return v.get<bool>();
}
std::string text(const LineContext& c, const nlohmann::ordered_json& obj, const char* key, const std::string& where = "") {
  const auto& v = field(c, obj, key, where);
  if (!v.is_string()) c.fail("field '" + path_of(where, key) + "' is not a string");
  return v.get<std::string>();
}
Action action(const LineContext& c, const nlohmann::ordered_json& obj, const char* key, const std::string& where = "") {
  const std::string s = text(c, obj, key, where);
  try {
    return planner::parse_action(s);
  } catch (const std::exception&) {
    c.fail("field '" + path_of(where, key) + "': unknown action '" + s + "' (want stop, edge or go)");
  }
}

DcTrace parse_dc(const LineContext& c, const nlohmann::ordered_json& j, const std::string& where) {
  DcTrace d;
  d.rival = integer(c, j, "rival", where);
  d.perceived = boolean(c, j, "perceived", where);
  d.created = boolean(c, j, "created", where);
  const auto& obs = field(c, j, "observation", where);
  if (!obs.is_null()) {
    if (!obs.is_object()) c.fail("field '" + where + ".observation' is neither an object nor null");
    std::vector<std::pair<std::string, std::string>> o;
    for (const auto& [k, v] : obs.items()) {
      if (!v.is_string()) c.fail("field '" + where + ".observation." + k + "' is not a string");
      o.emplace_back(k, v.get<std::string>());
    }
    d.observation = std::move(o);
  }
  const auto& belief = field(c, j, "belief", where);
  const std::string bw = where + ".belief";
  const auto& margs = field(c, belief, "marginals", bw);
  if (!margs.is_object()) c.fail("field '" + bw + ".marginals' is not an object");
  for (const auto& [f, vals] : margs.items()) {
    if (!vals.is_object() || vals.empty()) c.fail("field '" + bw + ".marginals." + f + "' is not a non-empty object");
    planner::FactorMarginal m;
    m.factor = f;
    for (const auto& [v, p] : vals.items()) {
      if (!p.is_number()) c.fail("field '" + bw + ".marginals." + f + "." + v + "' is not a number");
      m.values.emplace_back(v, p.get<double>());
    }
    d.marginals.push_back(std::move(m));
  }
  const auto& top = field(c, belief, "top", bw);
  if (!top.is_array()) c.fail("field '" + bw + ".top' is not an array");
  for (std::size_t i = 0; i < top.size(); ++i) {
    const std::string tw = bw + ".top[" + std::to_string(i) + "]";
    planner::StateProbability sp;
    sp.name = text(c, top[i], "state", tw);
    sp.index = static_cast<std::size_t>(integer(c, top[i], "index", tw));
    sp.p = number(c, top[i], "p", tw);
    d.top.push_back(std::move(sp));
  }
  const auto& values = field(c, j, "values", where);
  const std::string vw = where + ".values";
  for (int a = 0; a < planner::kNumActions; ++a)
    d.values[static_cast<std::size_t>(a)] = number(c, values, planner::action_name(static_cast<Action>(a)), vw);
  d.wanted = action(c, j, "wanted", where);
  d.fallback = boolean(c, j, "fallback", where);
  return d;
}

const nlohmann::ordered_json& array_field(const LineContext& c, const nlohmann::ordered_json& obj, const char* key,
                                          const std::string& where = "") {
  const auto& v = field(c, obj, key, where);
  if (!v.is_array()) c.fail("field '" + path_of(where, key) + "' is not an array");
  return v;
}

sim::Vec2 point(const LineContext& c, const nlohmann::ordered_json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    c.fail("field '" + where + "' is not a point [x, y]");
  return {v[0].get<double>(), v[1].get<double>()};
}
std::vector<sim::Vec2> points(const LineContext& c, const nlohmann::ordered_json& obj, const char* key,
                              const std::string& where = "") {
  const auto& a = array_field(c, obj, key, where);
  std::vector<sim::Vec2> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(point(c, a[i], path_of(where, key) + "[" + std::to_string(i) + "]"));
  return out;
}
sim::OrientedBox box(const LineContext& c, const nlohmann::ordered_json& j, const std::string& where) {
  sim::OrientedBox b;
  b.pose.p = {number(c, j, "x", where), number(c, j, "y", where)};
  b.pose.yaw = number(c, j, "yaw", where);
  b.length = number(c, j, "length", where);
  b.width = number(c, j, "width", where);
  return b;
}

void parse_truth(const LineContext& c, const nlohmann::ordered_json& j, TraceStep& s) {
  const auto& rivals = array_field(c, j, "rivals");
  for (std::size_t i = 0; i < rivals.size(); ++i) {
    const std::string w = "rivals[" + std::to_string(i) + "]";
    RivalTruth r;
    r.id = integer(c, rivals[i], "id", w);
    const auto b = box(c, rivals[i], w);
    r.x = b.pose.p.x;
    r.y = b.pose.p.y;
    r.yaw = b.pose.yaw;
    r.length = b.length;
    r.width = b.width;
    r.speed = number(c, rivals[i], "speed", w);
    r.behavior = text(c, rivals[i], "behavior", w);
    r.perceived = boolean(c, rivals[i], "perceived", w);
    s.rivals.push_back(std::move(r));
  }
  s.eye = point(c, field(c, j, "eye", ""), "eye");
  s.sight = text(c, j, "sight");
  if (s.sight.find_first_not_of("01") != std::string::npos) c.fail("field 'sight' holds a character other than 0 and 1");
  s.has_truth = true;
}

TraceStep parse_step(const LineContext& c, const nlohmann::ordered_json& j) {
  if (!j.is_object()) c.fail("a trace line must be a JSON object");
  TraceStep s;
  s.t = number(c, j, "t");
  s.step = integer(c, j, "step");
  const auto& ego = field(c, j, "ego", "");
  s.x = number(c, ego, "x", "ego");
  s.y = number(c, ego, "y", "ego");
  s.yaw = number(c, ego, "yaw", "ego");
  s.speed = number(c, ego, "speed", "ego");
  s.position = text(c, ego, "position", "ego");
  s.applied = action(c, ego, "applied", "ego");
  s.planned = action(c, ego, "planned", "ego");
  const auto& by = field(c, ego, "decided_by", "ego");
  if (by.is_string() && by.get<std::string>() == planner::reason_name(DecisionReason::stop_sign_rule)) {
    s.decided_by.reason = DecisionReason::stop_sign_rule;
  } else if (by.is_string() && by.get<std::string>() == planner::reason_name(DecisionReason::no_dc)) {
    s.decided_by.reason = DecisionReason::no_dc;
  } else if (by.is_object()) {
    s.decided_by.reason = DecisionReason::decision_component;
    s.decided_by.rival = integer(c, by, "dc", "ego.decided_by");
  } else {
    c.fail("field 'ego.decided_by' must be \"stop-sign rule\", \"no DC -> go\" or {\"dc\": rival}");
  }
  s.visibility = number(c, j, "visibility");
  s.released = boolean(c, j, "released");
  const auto& dcs = field(c, j, "dcs", "");
  if (!dcs.is_array()) c.fail("field 'dcs' is not an array");
  for (std::size_t i = 0; i < dcs.size(); ++i) s.dcs.push_back(parse_dc(c, dcs[i], "dcs[" + std::to_string(i) + "]"));
  const auto& dropped = field(c, j, "dropped", "");
  if (!dropped.is_array()) c.fail("field 'dropped' is not an array");
  for (const auto& d : dropped) {
    if (!d.is_number_integer()) c.fail("field 'dropped' holds a non-integer");
    s.dropped.push_back(d.get<int>());
  }
  // Version-2 fields: all three or none (parse_trace_file requires them
  // under a version-2 header).
  if (j.contains("rivals") || j.contains("eye") || j.contains("sight")) parse_truth(c, j, s);
  if (s.decided_by.reason == DecisionReason::decision_component) {
    bool found = false;
    for (const auto& d : s.dcs) found = found || d.rival == s.decided_by.rival;
    if (!found) c.fail("decided_by names rival " + std::to_string(s.decided_by.rival) + ", which has no DC here");
  }
  return s;
}

TraceHeader parse_header(const LineContext& c, const nlohmann::ordered_json& j) {
  TraceHeader h;
  h.version = integer(c, j, "efsim_trace");
  if (h.version != kTraceVersion)
    c.fail("trace version " + std::to_string(h.version) + " is not supported (this efsim reads 1 and " +
           std::to_string(kTraceVersion) + ")");
  h.world = text(c, j, "world");
  h.env = text(c, j, "env");
  const auto& seed = field(c, j, "seed", "");
  if (!seed.is_number_unsigned()) c.fail("field 'seed' is not a non-negative integer");
  h.seed = seed.get<std::uint64_t>();
  h.policy = text(c, j, "policy");
  h.model = text(c, j, "model");
  if (j.contains("solver")) h.solver = text(c, j, "solver");
  h.outcome = text(c, j, "outcome");
  if (j.contains("collision")) h.collision = text(c, j, "collision");
  h.total_time = number(c, j, "total_time");
  h.dt = number(c, j, "dt");
  if (!(h.dt > 0)) c.fail("field 'dt' must be > 0");
  h.stop_hold_s = number(c, j, "stop_hold_s");
  const auto& g = field(c, j, "geometry", "");
  const std::string gw = "geometry";
  const auto& lanes = array_field(c, g, "lanes", gw);
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const std::string w = gw + ".lanes[" + std::to_string(i) + "]";
    sim::LaneSnapshot l;
    l.width = number(c, lanes[i], "width", w);
    l.centerline = points(c, lanes[i], "centerline", w);
    h.geometry.lanes.push_back(std::move(l));
  }
  const auto stop = points(c, g, "stop_line", gw);
  if (stop.size() != 2) c.fail("field 'geometry.stop_line' must hold two points");
  h.geometry.stop_line_a = stop[0];
  h.geometry.stop_line_b = stop[1];
  h.geometry.junction = box(c, field(c, g, "junction", gw), gw + ".junction");
  const auto& occ = array_field(c, g, "occluders", gw);
  for (std::size_t i = 0; i < occ.size(); ++i) {
    const std::string w = gw + ".occluders[" + std::to_string(i) + "]";
    TraceOccluder o;
    o.role = text(c, occ[i], "role", w);
    if (o.role != "parked_car" && o.role != "building")
      c.fail("field '" + w + ".role': unknown role '" + o.role + "' (want parked_car or building)");
    o.box = box(c, occ[i], w);
    o.height = number(c, occ[i], "height", w);
    h.geometry.occluders.push_back(std::move(o));
  }
  h.geometry.ego_route = points(c, g, "ego_route", gw);
  const auto& ego = field(c, g, "ego", gw);
  h.geometry.ego_length = number(c, ego, "length", gw + ".ego");
  h.geometry.ego_width = number(c, ego, "width", gw + ".ego");
  h.geometry.sight_samples = points(c, g, "sight_samples", gw);
  return h;
}

nlohmann::ordered_json xy(sim::Vec2 p) { return nlohmann::ordered_json::array({p.x, p.y}); }
nlohmann::ordered_json xys(const std::vector<sim::Vec2>& ps) {
  auto a = nlohmann::ordered_json::array();
  for (const auto& p : ps) a.push_back(xy(p));
  return a;
}
void put_box(nlohmann::ordered_json& j, const sim::OrientedBox& b) {
  j["x"] = b.pose.p.x;
  j["y"] = b.pose.p.y;
  j["yaw"] = b.pose.yaw;
  j["length"] = b.length;
  j["width"] = b.width;
}

}  // namespace

std::string trace_header_line(const TraceHeader& h) {
  using oj = nlohmann::ordered_json;
  oj g;
  oj lanes = oj::array();
  for (const auto& l : h.geometry.lanes) lanes.push_back(oj{{"width", l.width}, {"centerline", xys(l.centerline)}});
  g["lanes"] = lanes;
  g["stop_line"] = oj::array({xy(h.geometry.stop_line_a), xy(h.geometry.stop_line_b)});
  oj junction;
  put_box(junction, h.geometry.junction);
  g["junction"] = junction;
  oj occ = oj::array();
  for (const auto& o : h.geometry.occluders) {
    oj j;
    j["role"] = o.role;
    put_box(j, o.box);
    j["height"] = o.height;
    occ.push_back(std::move(j));
  }
  g["occluders"] = occ;
  g["ego_route"] = xys(h.geometry.ego_route);
  g["ego"] = oj{{"length", h.geometry.ego_length}, {"width", h.geometry.ego_width}};
  g["sight_samples"] = xys(h.geometry.sight_samples);
  oj out;
  out["efsim_trace"] = h.version;
  out["world"] = h.world;
  out["env"] = h.env;
  out["seed"] = h.seed;
  out["policy"] = h.policy;
  out["model"] = h.model;
  if (!h.solver.empty() && h.solver != "qmdp") out["solver"] = h.solver;
  out["outcome"] = h.outcome;
  if (!h.collision.empty()) out["collision"] = h.collision;
  out["total_time"] = h.total_time;
  out["dt"] = h.dt;
  out["stop_hold_s"] = h.stop_hold_s;
  out["geometry"] = g;
  return dump_finite(out);
}

std::string trace_text(const Trace& t) {
  std::string out;
  if (t.header) out += trace_header_line(*t.header) + "\n";
  for (const auto& s : t.steps) out += trace_line(s) + "\n";
  return out;
}

int deciding_dc(const std::vector<DcTrace>& dcs, Action action) {
  for (const auto& d : dcs)
    if (d.wanted == action) return d.rival;
  return -1;
}

TraceStep trace_step(const agents::StepView& v, const std::vector<std::string>& behavior_names) {
  if (!v.snapshot || !v.decision || !v.components || v.snapshot->vehicles.empty())
    throw std::invalid_argument("trace: incomplete step view (no snapshot, decision or components)");
  const auto& space = planner::stop_uncontrolled_space();
  TraceStep s;
  s.step = v.step;
  s.t = v.t;
  const auto& ego = v.snapshot->vehicles.front();  // the ego comes first
  s.x = ego.box.pose.p.x;
  s.y = ego.box.pose.p.y;
  s.yaw = ego.box.pose.yaw;
  s.speed = ego.speed;
  s.position = position_name(v.ego_position);
  s.applied = v.applied;
  s.planned = v.decision->planned;
  s.visibility = v.snapshot->visibility;
  s.released = v.released;
  s.dropped = v.decision->dropped;
  for (const auto& dc : v.decision->dcs) {
    DcTrace d;
    d.rival = dc.rival_id;
    d.perceived = dc.observed;
    d.created = dc.created;
    if (dc.observed) d.observation = planner::tuple_values(space, static_cast<std::size_t>(dc.observation));
    const auto it = v.components->find(dc.rival_id);
    if (it == v.components->end())
      throw std::invalid_argument("trace: DC of rival " + std::to_string(dc.rival_id) + " has no belief");
    d.marginals = planner::marginals(space, it->second.belief);
    d.top = planner::top_states(space, it->second.belief, 3);
    if (dc.values.size() != d.values.size())
      throw std::invalid_argument("trace: DC of rival " + std::to_string(dc.rival_id) + " has " +
                                  std::to_string(dc.values.size()) + " action values, want 3");
    for (std::size_t a = 0; a < d.values.size(); ++a) d.values[a] = dc.values[a];
    d.wanted = dc.wanted;
    d.fallback = dc.fallback;
    s.dcs.push_back(std::move(d));
  }
  if (v.percept) {
    s.has_truth = true;
    for (std::size_t i = 1; i < v.snapshot->vehicles.size(); ++i) {
      const auto& b = v.snapshot->vehicles[i];
      if (b.role != sim::BodyRole::rival) continue;
      RivalTruth r;
      r.id = b.id;
      r.x = b.box.pose.p.x;
      r.y = b.box.pose.p.y;
      r.yaw = b.box.pose.yaw;
      r.length = b.box.length;
      r.width = b.box.width;
      r.speed = b.speed;
      r.behavior = b.behavior >= 0 && static_cast<std::size_t>(b.behavior) < behavior_names.size()
                       ? behavior_names[static_cast<std::size_t>(b.behavior)]
                       : "unknown";
      r.perceived = b.perceived;
      s.rivals.push_back(std::move(r));
    }
    std::sort(s.rivals.begin(), s.rivals.end(), [](const RivalTruth& a, const RivalTruth& b) { return a.id < b.id; });
    s.eye = v.percept->eye.p;
    for (const auto& ray : v.percept->rays) s.sight += ray.blocked ? '0' : '1';
  }
  s.decided_by.reason = v.decision->reason;
  if (s.decided_by.reason == DecisionReason::decision_component) {
    s.decided_by.rival = deciding_dc(s.dcs, s.applied);
    if (s.decided_by.rival != v.decision->deciding_rival)
      throw std::invalid_argument("trace: step " + std::to_string(v.step) + ": MODIA's deciding rival " +
                                  std::to_string(v.decision->deciding_rival) + " is not the safest DC wanting " +
                                  planner::action_name(s.applied) + " (" + std::to_string(s.decided_by.rival) + ")");
  }
  return s;
}

nlohmann::ordered_json to_json(const TraceStep& s) {
  using oj = nlohmann::ordered_json;
  oj ego;
  ego["x"] = s.x;
  ego["y"] = s.y;
  ego["yaw"] = s.yaw;
  ego["speed"] = s.speed;
  ego["position"] = s.position;
  ego["applied"] = planner::action_name(s.applied);
  ego["planned"] = planner::action_name(s.planned);
  if (s.decided_by.reason == DecisionReason::decision_component)
    ego["decided_by"] = oj{{"dc", s.decided_by.rival}};
  else
    ego["decided_by"] = planner::reason_name(s.decided_by.reason);
  oj dcs = oj::array();
  for (const auto& d : s.dcs) {
    oj j;
    j["rival"] = d.rival;
    j["perceived"] = d.perceived;
    j["created"] = d.created;
    if (d.observation) {
      oj o = oj::object();
      for (const auto& [f, v] : *d.observation) o[f] = v;
      j["observation"] = o;
    } else {
      j["observation"] = nullptr;
    }
    oj margs = oj::object();
    for (const auto& m : d.marginals) {
      oj vals = oj::object();
      for (const auto& [v, p] : m.values) vals[v] = p;
      margs[m.factor] = vals;
    }
    oj top = oj::array();
    for (const auto& t : d.top) top.push_back(oj{{"state", t.name}, {"index", t.index}, {"p", t.p}});
    j["belief"] = oj{{"marginals", margs}, {"top", top}};
    oj values;
    for (int a = 0; a < planner::kNumActions; ++a)
      values[planner::action_name(static_cast<Action>(a))] = d.values[static_cast<std::size_t>(a)];
    j["values"] = values;
    j["wanted"] = planner::action_name(d.wanted);
    j["fallback"] = d.fallback;
    dcs.push_back(std::move(j));
  }
  oj out;
  out["t"] = s.t;
  out["step"] = s.step;
  out["ego"] = ego;
  out["visibility"] = s.visibility;
  out["released"] = s.released;
  out["dcs"] = dcs;
  out["dropped"] = s.dropped;
  if (s.has_truth) {
    oj rivals = oj::array();
    for (const auto& r : s.rivals) {
      oj j;
      j["id"] = r.id;
      j["x"] = r.x;
      j["y"] = r.y;
      j["yaw"] = r.yaw;
      j["length"] = r.length;
      j["width"] = r.width;
      j["speed"] = r.speed;
      j["behavior"] = r.behavior;
      j["perceived"] = r.perceived;
      rivals.push_back(std::move(j));
    }
    out["rivals"] = rivals;
    out["eye"] = xy(s.eye);
    out["sight"] = s.sight;
  }
  return out;
}

std::string trace_line(const TraceStep& s) { return dump_finite(to_json(s)); }

std::string TraceRecorder::jsonl() const {
  std::string out;
  for (const auto& s : steps_) {
    out += trace_line(s);
    out += '\n';
  }
  return out;
}

Trace parse_trace_file(const std::string& content, const std::string& source) {
  Trace trace;
  auto& steps = trace.steps;
  std::istringstream in(content);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const LineContext c{source, n};
    nlohmann::ordered_json j;
    try {
      j = nlohmann::ordered_json::parse(line);
    } catch (const nlohmann::ordered_json::parse_error& e) {
      c.fail(std::string("malformed JSON: ") + e.what());
    } catch (const nlohmann::ordered_json::out_of_range&) {  // 1e999: it escaped without FILE:LINE
      c.fail("a number out of the double range (not finite)");
    }
    // nlohmann reads 1e999 as inf, which the writer refuses: so does the reader.
    try {
      require_finite(j, "");
    } catch (const std::invalid_argument&) {
      c.fail("a number out of the double range (not finite)");
    }
    if (j.is_object() && j.contains("efsim_trace")) {
      if (trace.header || !steps.empty()) c.fail("a trace header must be the first line");
      trace.header = parse_header(c, j);
      continue;
    }
    steps.push_back(parse_step(c, j));
    if (trace.header) {
      if (!steps.back().has_truth) c.fail("missing field 'rivals' (required by the version-2 header)");
      if (steps.back().sight.size() != trace.header->geometry.sight_samples.size())
        c.fail("field 'sight' has " + std::to_string(steps.back().sight.size()) + " flags, the header " +
               std::to_string(trace.header->geometry.sight_samples.size()) + " sight samples");
    }
    if (steps.size() > 1 && !(steps.back().t > steps[steps.size() - 2].t))
      c.fail("time " + std::to_string(steps.back().t) + " does not increase");
  }
  if (steps.empty()) throw std::runtime_error(source + ": empty trace (no step)");
  return trace;
}

std::vector<TraceStep> parse_trace(const std::string& content, const std::string& source) {
  return parse_trace_file(content, source).steps;
}

Trace read_trace_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open trace");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_trace_file(ss.str(), path);
}

std::vector<TraceStep> read_trace(const std::string& path) { return read_trace_file(path).steps; }

}  // namespace efsim::debug
