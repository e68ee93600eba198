// Traffic rules for rivals (see traffic_rules.h).
#include "agents/traffic_rules.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agents/perception.h"
#include "agents/traffic.h"

namespace efsim::agents {
namespace {

// Whether a box at `p` of the given size lies in the corridor of `path`
// (half width `half_w`), with its projection on the path.
bool in_band(const sim::Polyline& path, double half_w, const sim::OrientedBox& box, double& s_out) {
  const double s = path.project(box.pose.p);
  const sim::Pose2 q = path.pose_at(s);
  const sim::Vec2 off = box.pose.p - q.p, f = box.pose.forward(), l = box.pose.left();
  const sim::Vec2 n = q.left();
  const double half = std::abs(0.5 * box.length * f.dot(n)) + std::abs(0.5 * box.width * l.dot(n));
  s_out = s;
  if (std::abs(off.dot(q.forward())) > 0.5 * box.length + 0.5 * box.width) return false;
  return std::abs(off.dot(n)) <= half_w + half;
}

}  // namespace

TrafficRules::TrafficRules(const Scenario& sc, const std::vector<sim::Polyline>& routes,
                           const std::vector<double>& widths)
    : scenario_(&sc) {
  const double len = sc.traffic.rival_length_m, wid = sc.traffic.rival_width_m;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    RouteInfo r;
    r.rule = sc.rival_routes[i].rule;
    r.stop_s = sc.rival_routes[i].stop_s;
    const JunctionSpan js = junction_span(routes[i], sc.junction, len, wid);
    r.span.crosses = js.crosses;
    r.span.enter = js.enter;
    r.span.exit = js.exit;
    any_ = any_ || r.rule != RouteRule::priority;
    info_.push_back(r);
  }
  conflict_.assign(routes.size(), std::vector<char>(routes.size(), 0));
  if (!any_) return;  // only rule-bound routes ask (and the paper's world pays nothing)
  constexpr double step = 0.5;  // m: once per episode
  for (std::size_t a = 0; a < routes.size(); ++a) {
    const auto& sa = info_[a].span;
    if (!sa.crosses) continue;
    for (std::size_t b = 0; b < routes.size(); ++b) {
      const auto& sb = info_[b].span;
      if (a == b || !sb.crosses) continue;
      // Entering from the same lane: they follow each other (car following), no right of way.
      const sim::Pose2 pa = routes[a].pose_at(sa.enter), pb = routes[b].pose_at(sb.enter);
      if ((pa.p - pb.p).norm() < 0.5 * std::min(widths[a], widths[b]) && std::cos(pa.yaw - pb.yaw) > 0.9) continue;
      for (double s = sa.enter; s <= sa.exit && !conflict_[a][b]; s += step) {
        sim::OrientedBox box;
        box.pose = routes[a].pose_at(s);
        box.length = len;
        box.width = wid;
        double sb_s = 0;
        if (in_band(routes[b], 0.5 * widths[b], box, sb_s) && sb_s >= sb.enter && sb_s <= sb.exit) conflict_[a][b] = 1;
      }
    }
  }
  // Symmetric: if one sweeps through the other, both must give way by rule.
  for (std::size_t a = 0; a < routes.size(); ++a)
    for (std::size_t b = 0; b < routes.size(); ++b)
      if (conflict_[a][b]) conflict_[b][a] = 1;
}

RuleState TrafficRules::spawn_state(int route, double s) const {
  RuleState st;
  const RouteInfo& r = info_[route];
  if (r.rule != RouteRule::priority) st.passed = s + 0.5 * scenario_->traffic.rival_length_m >= r.stop_s;
  return st;
}

double TrafficRules::spawn_speed(int route, double s, double speed, const BehaviorPreset& b) const {
  const RouteInfo& r = info_[route];
  if (r.rule != RouteRule::stop) return speed;
  const double to_line = r.stop_s - (s + 0.5 * scenario_->traffic.rival_length_m);
  if (to_line < 0) return speed;
  return std::min(speed, std::sqrt(2.0 * b.comfortable_braking_mps2 * to_line));
}

bool TrafficRules::clear(std::size_t i, const std::vector<Rival>& rivals, const BehaviorPreset& b) const {
  const Rival& me = rivals[i];
  for (std::size_t j = 0; j < rivals.size(); ++j) {
    const Rival& v = rivals[j];
    if (j == i || !conflict_[me.route][v.route]) continue;
    const RouteInfo& rv = info_[v.route];
    const auto& sp = rv.span;
    if (v.s > sp.exit) continue;  // through the box already
    if (v.s >= sp.enter || v.rule.committed) return false;
    if (rv.rule == RouteRule::priority) {
      const double dist = sp.enter - v.s;
      if (dist <= scenario_->traffic.lookahead_m && dist / std::max(v.speed, 0.1) < b.critical_gap_s) return false;
    } else if (v.rule.stopped && !v.rule.passed) {
      const bool first = !me.rule.stopped || v.rule.stopped_at < me.rule.stopped_at ||
                         (v.rule.stopped_at == me.rule.stopped_at && v.id < me.id);
      if (first) return false;
    }
  }
  return true;
}

Leader TrafficRules::hold(std::size_t i, std::vector<Rival>& rivals, double t, bool ego_blocks,
                          const BehaviorPreset& b) const {
  Rival& r = rivals[i];
  const RouteInfo& ri = info_[r.route];
  if (ri.rule == RouteRule::priority || r.rule.passed || r.rule.committed) return {};
  const double to_line = ri.stop_s - (r.s + 0.5 * r.box.length);
  if (to_line > scenario_->traffic.lookahead_m) return {};
  const Leader line{true, std::max(0.0, to_line - kLineMargin + b.min_gap_m), 0.0};
  if (ri.rule == RouteRule::stop) {
    if (!r.rule.stopped || t - r.rule.stopped_at + 1e-9 < b.stop_time_s) return line;
    if (ego_blocks || !clear(i, rivals, b)) return line;
    r.rule.committed = true;
    return {};
  }
  // yield
  const bool can_stop = r.speed * r.speed <= 2.0 * b.max_braking_mps2 * std::max(0.0, to_line);
  if (!can_stop) {
    r.rule.committed = true;  // too late to stop: carry on
    return {};
  }
  if (ego_blocks || !clear(i, rivals, b)) return line;
  // Accepted at the line: go; farther out, look again next step.
  if (to_line <= scenario_->traffic.stop_window_m) r.rule.committed = true;
  return {};
}

double TrafficRules::line_center_s(const Rival& r) const { return info_[r.route].stop_s - 0.5 * r.box.length; }

void TrafficRules::after_move(Rival& r, double t) const {
  const RouteInfo& ri = info_[r.route];
  if (ri.rule == RouteRule::priority || r.rule.passed) return;
  const double to_line = ri.stop_s - (r.s + 0.5 * r.box.length);
  if (to_line <= 0) {
    r.rule.passed = true;
    return;
  }
  if (!r.rule.stopped && r.speed <= scenario_->traffic.stop_speed_mps && to_line <= scenario_->traffic.stop_window_m) {
    r.rule.stopped = true;
    r.rule.stopped_at = t;
  }
}

}  // namespace efsim::agents
