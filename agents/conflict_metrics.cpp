// Time-to-collision and post-encroachment time against crossing rivals (see conflict_metrics.h).
#include "agents/conflict_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace efsim::agents {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSampleM = 0.25;

// [enter, exit] of occupancy from now (s), or {inf, inf} when the vehicle
// will not reach the point (passed it, or standing still before it).
std::pair<double, double> occupancy(const PathState& v, double c, double h) {
  const double near = c - h, far = c + h;
  if (v.s > far) return {kInf, kInf};
  if (v.s >= near) return {0.0, v.speed > 0 ? (far - v.s) / v.speed : kInf};
  if (!(v.speed > 0)) return {kInf, kInf};
  return {(near - v.s) / v.speed, (far - v.s) / v.speed};
}
}  // namespace

ConflictPoint conflict_point(const sim::Polyline& ego_path, const sim::Polyline& rival_path, double meet_radius_m) {
  ConflictPoint p;
  for (double s = 0;; s += kSampleM) {
    const double at = std::min(s, ego_path.length());
    const sim::Vec2 q = ego_path.point_at(at);
    if (rival_path.distance(q) <= meet_radius_m) {
      p.any = true;
      p.ego_s = at;
      p.rival_s = rival_path.project(q);
      return p;
    }
    if (at >= ego_path.length()) return p;
  }
}

double time_to_collision(const PathState& ego, double ego_c, const PathState& rival, double rival_c) {
  const auto [ei, eo] = occupancy(ego, ego_c, 0.5 * ego.length + 0.5 * rival.width);
  const auto [ri, ro] = occupancy(rival, rival_c, 0.5 * rival.length + 0.5 * ego.width);
  if (!std::isfinite(ei) || !std::isfinite(ri)) return kInf;
  const double in = std::max(ei, ri), out = std::min(eo, ro);
  return in <= out ? in : kInf;
}

ConflictMonitor::ConflictMonitor(const sim::Polyline& ego_path, const std::vector<sim::Polyline>& rival_routes,
                                 ConflictSettings settings)
    : settings_(settings), min_ttc_(settings.cap_s) {
  for (const auto& r : rival_routes) points_.push_back(conflict_point(ego_path, r, settings.meet_radius_m));
}

void ConflictMonitor::observe(double t, const PathState& ego, const std::vector<PathState>& rivals) {
  for (const auto& r : rivals) {
    if (r.route < 0 || r.route >= static_cast<int>(points_.size())) continue;
    const auto& cp = points_[static_cast<std::size_t>(r.route)];
    if (!cp.any) continue;
    auto& pt = pairs_[r.id];
    const double ttc = time_to_collision(ego, cp.ego_s, r, cp.rival_s);
    if (ttc < settings_.cap_s) {
      min_ttc_ = std::min(min_ttc_, ttc);
      if (!pt.counted) ++conflict_rivals_;
      pt.counted = true;
    }
    const auto mark = [t](Occupancy& o, bool in) {
      if (!in) return;
      if (o.enter < 0) o.enter = t;
      o.exit = t;
    };
    mark(pt.ego, std::abs(ego.s - cp.ego_s) <= 0.5 * ego.length + 0.5 * r.width);
    mark(pt.rival, std::abs(r.s - cp.rival_s) <= 0.5 * r.length + 0.5 * ego.width);
  }
}

ConflictMetrics ConflictMonitor::result() const {
  ConflictMetrics m;
  m.min_ttc = min_ttc_;
  m.min_pet = settings_.cap_s;
  for (const auto& [id, pt] : pairs_) {
    if (pt.ego.enter < 0 || pt.rival.enter < 0) continue;
    double pet;
    if (pt.ego.exit < pt.rival.enter) pet = pt.rival.enter - pt.ego.exit;
    else if (pt.rival.exit < pt.ego.enter) pet = pt.ego.enter - pt.rival.exit;
    else pet = 0;  // both in the conflict area at once
    m.min_pet = std::min(m.min_pet, pet);
  }
  m.conflict_rivals = conflict_rivals_;
  return m;
}

}  // namespace efsim::agents
