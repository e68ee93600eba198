// The data of an efsim view page (see view_data.h).
#include "tools/debug/view_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "tools/debug/explain.h"

namespace efsim::debug {
namespace {

using nlohmann::json;

double pos(double x) { return quantize(x, kViewPositionStep); }

void push_xy(json& a, sim::Vec2 p) {
  a.push_back(pos(p.x));
  a.push_back(pos(p.y));
}
json flat(const std::vector<sim::Vec2>& ps) {
  json a = json::array();
  for (const auto& p : ps) push_xy(a, p);
  return a;
}
json box(const sim::OrientedBox& b) {
  return json::array({pos(b.pose.p.x), pos(b.pose.p.y), quantize(b.pose.yaw, kViewAngleStep), pos(b.length), pos(b.width)});
}
char action_char(planner::Action a) { return planner::action_name(a)[0]; }  // s | e | g

// Signed side of p relative to the stop line a->b.
double side(sim::Vec2 a, sim::Vec2 b, sim::Vec2 p) { return (b - a).cross(p - a); }

const TraceHeader& header_of(const ViewRun& run) {
  if (!run.trace.header)
    throw std::invalid_argument(run.source + ": a version-1 trace (no header line with the world geometry): "
                                "write it again with this efsim's 'efsim trace' to view it");
  return *run.trace.header;
}

}  // namespace

double quantize(double x, double step) { return std::round(x / step) * step; }

int line_crossing_step(const Trace& trace) {
  if (!trace.header || trace.steps.empty()) return -1;
  const auto& g = trace.header->geometry;
  auto front = [&](const TraceStep& s) {
    return sim::Vec2{s.x, s.y} + sim::Pose2{{s.x, s.y}, s.yaw}.forward() * (0.5 * g.ego_length);
  };
  // The side the route starts on (its first point: the ego spawns behind the line).
  const sim::Vec2 start = g.ego_route.empty() ? front(trace.steps.front()) : g.ego_route.front();
  const double s0 = side(g.stop_line_a, g.stop_line_b, start);
  for (std::size_t i = 0; i < trace.steps.size(); ++i)
    if (side(g.stop_line_a, g.stop_line_b, front(trace.steps[i])) * s0 < 0) return static_cast<int>(i);
  return -1;
}

std::optional<std::pair<int, int>> stop_hold_steps(const Trace& trace) {
  if (!trace.header) return std::nullopt;
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    if (!trace.steps[i].released) continue;
    // The release happens during step i - 1, after stop_hold_s of standing.
    const int n = static_cast<int>(std::lround(trace.header->stop_hold_s / trace.header->dt));
    const int last = static_cast<int>(i) - 1;
    return std::make_pair(std::max(0, last - n + 1), last);
  }
  return std::nullopt;
}

int first_differing_step(const Trace& a, const Trace& b) {
  const std::size_t n = std::min(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < n; ++i)
    if (a.steps[i].applied != b.steps[i].applied) return static_cast<int>(i);
  return a.steps.size() == b.steps.size() ? -1 : static_cast<int>(n);
}

json view_run_data(const ViewRun& run) {
  const TraceHeader& h = header_of(run);
  const auto& steps = run.trace.steps;
  const auto& g = h.geometry;
  json out;
  out["label"] = run.label;
  out["source"] = run.source;
  out["meta"] = {{"world", h.world}, {"env", h.env},           {"seed", h.seed},
                 {"policy", h.policy}, {"model", h.model},     {"outcome", h.outcome},
                 {"total_time", h.total_time}, {"dt", h.dt}};
  json lanes = json::array();
  for (const auto& l : g.lanes) lanes.push_back({{"w", pos(l.width)}, {"c", flat(l.centerline)}});
  json stop = json::array();
  push_xy(stop, g.stop_line_a);
  push_xy(stop, g.stop_line_b);
  json occ = json::array();
  for (const auto& o : g.occluders) {
    json b = box(o.box);
    b.insert(b.begin(), o.role);
    occ.push_back(b);
  }
  out["geo"] = {{"lanes", lanes},  {"stop", stop}, {"junction", box(g.junction)}, {"occ", occ},
                {"route", flat(g.ego_route)}, {"ego", json::array({pos(g.ego_length), pos(g.ego_width)})},
                {"samples", flat(g.sight_samples)}};

  // Per step: time, ego, actions, who decided, visibility, eye, sight, rivals.
  json t = json::array(), ego = json::array(), position = json::array(), vis = json::array(), eye = json::array(),
       sight = json::array(), dec = json::array(), rivals = json::array(), explain = json::array();
  std::string applied, planned, released;
  std::vector<std::string> position_names;
  std::map<int, json> rinfo;
  for (const auto& s : steps) {
    t.push_back(quantize(s.t, 1e-6));
    ego.push_back(pos(s.x));
    ego.push_back(pos(s.y));
    ego.push_back(quantize(s.yaw, kViewAngleStep));
    ego.push_back(quantize(s.speed, kViewSpeedStep));
    auto it = std::find(position_names.begin(), position_names.end(), s.position);
    if (it == position_names.end()) it = position_names.insert(position_names.end(), s.position);
    position.push_back(it - position_names.begin());
    applied += action_char(s.applied);
    planned += action_char(s.planned);
    released += s.released ? '1' : '0';
    dec.push_back(s.decided_by.reason == planner::DecisionReason::decision_component ? s.decided_by.rival
                  : s.decided_by.reason == planner::DecisionReason::stop_sign_rule   ? -2
                                                                                      : -1);
    vis.push_back(quantize(s.visibility, kViewProbabilityStep));
    push_xy(eye, s.eye);
    sight.push_back(s.sight);
    json rs = json::array();
    for (const auto& r : s.rivals) {
      rs.push_back(r.id);
      rs.push_back(pos(r.x));
      rs.push_back(pos(r.y));
      rs.push_back(quantize(r.yaw, kViewAngleStep));
      rs.push_back(quantize(r.speed, kViewSpeedStep));
      rs.push_back(r.perceived ? 1 : 0);
      if (!rinfo.count(r.id)) rinfo[r.id] = json::array({pos(r.length), pos(r.width), r.behavior});
    }
    rivals.push_back(rs);
    explain.push_back(explain_at(steps, s.t));
  }
  out["n"] = steps.size();
  out["t"] = t;
  out["ego"] = ego;
  out["pos"] = position;
  out["posnames"] = position_names;
  out["applied"] = applied;
  out["planned"] = planned;
  out["released"] = released;
  out["dec"] = dec;
  out["vis"] = vis;
  out["eye"] = eye;
  out["sight"] = sight;
  out["rivals"] = rivals;
  json ri = json::object();
  for (const auto& [id, info] : rinfo) ri[std::to_string(id)] = info;
  out["rinfo"] = ri;
  out["explain"] = explain;

  // Per DC (rival id): the steps it existed and what it observed, believed,
  // valued and wanted there. Factor value names once in "factors".
  std::map<int, json> dcs;
  json factors = json::object();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    for (const auto& d : steps[i].dcs) {
      json& j = dcs[d.rival];
      if (j.is_null()) j = {{"steps", json::array()}, {"perc", ""}, {"obs", json::array()}, {"marg", json::object()},
                            {"vals", json::array()}, {"want", ""}};
      j["steps"].push_back(i);
      j["perc"] = j["perc"].get<std::string>() + (d.perceived ? '1' : '0');
      if (d.observation) {
        json o = json::array();
        for (const auto& [f, v] : *d.observation) o.push_back(v);
        j["obs"].push_back(o);
      } else {
        j["obs"].push_back(nullptr);
      }
      for (const auto& m : d.marginals) {
        if (!factors.contains(m.factor)) {
          json names = json::array();
          for (const auto& [v, p] : m.values) names.push_back(v);
          factors[m.factor] = names;
        }
        json ps = json::array();
        // Integers in units of kViewProbabilityStep (permille): "973" for 0.973.
        for (const auto& [v, p] : m.values) ps.push_back(static_cast<int>(std::lround(p / kViewProbabilityStep)));
        j["marg"][m.factor].push_back(ps);
      }
      for (double v : d.values) j["vals"].push_back(quantize(v, kViewValueStep));
      j["want"] = j["want"].get<std::string>() + action_char(d.wanted);
    }
  }
  json dj = json::object(), rival_text = json::object();
  for (auto& [id, j] : dcs) {
    rival_text[std::to_string(id)] = explain_rival(steps, id, run.source);
    dj[std::to_string(id)] = std::move(j);
  }
  out["dcs"] = dj;
  out["factors"] = factors;
  out["obsfactors"] = json::array();
  for (const auto& s : steps)
    for (const auto& d : s.dcs)
      if (d.observation && out["obsfactors"].empty())
        for (const auto& [f, v] : *d.observation) out["obsfactors"].push_back(f);
  out["explain_rival"] = rival_text;

  // Marks on the timeline.
  int release = -1;
  for (std::size_t i = 0; i < steps.size() && release < 0; ++i)
    if (steps[i].released) release = static_cast<int>(i);
  const auto hold = stop_hold_steps(run.trace);
  out["marks"] = {{"release", release},
                  {"hold", hold ? json::array({hold->first, hold->second}) : json(nullptr)},
                  {"line", line_crossing_step(run.trace)},
                  {"end", h.outcome}};
  return out;
}

json view_data(const std::vector<ViewRun>& runs) {
  if (runs.empty() || runs.size() > 2)
    throw std::invalid_argument("view: give one or two traces (got " + std::to_string(runs.size()) + ")");
  json out;
  out["version"] = 1;
  out["runs"] = json::array();
  for (const auto& r : runs) out["runs"].push_back(view_run_data(r));
  if (runs.size() == 2) out["first_diff"] = first_differing_step(runs[0].trace, runs[1].trace);
  return out;
}

}  // namespace efsim::debug
