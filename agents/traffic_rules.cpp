// Traffic rules for rivals (see traffic_rules.h).
#include "agents/traffic_rules.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agents/traffic.h"

namespace efsim::agents {
TrafficRules::TrafficRules(const Scenario& sc, const RouteConflicts& conflicts)
    : scenario_(&sc), conflict_(&conflicts.rivals) {
  for (std::size_t i = 0; i < sc.rival_routes.size(); ++i) {
    RouteInfo r;
    r.rule = sc.rival_routes[i].rule;
    r.stop_s = sc.rival_routes[i].stop_s;
    r.span = conflicts.rival_box[i];
    any_ = any_ || r.rule != RouteRule::priority;
    info_.push_back(r);
  }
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
    if (j == i || !(*conflict_)[me.route][v.route]) continue;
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
