// The ego's perception (see perception.h).
#include "agents/perception.h"

#include <algorithm>
#include <cmath>

namespace efsim::agents {

planner::Position position_label(double s, double at_from, const JunctionSpan& span) {
  using planner::Position;
  if (!span.crosses) return s >= at_from ? Position::at : Position::before;
  if (s > span.exit) return Position::after;
  if (s >= span.enter) return Position::inside;
  if (s >= at_from) return Position::at;
  return Position::before;
}

planner::Aggressiveness aggressiveness_label(double speed_mps, const PerceptionSettings& p) {
  const double kmh = speed_mps * 3.6;
  if (kmh <= p.cautious_max_kmh + 1e-9) return planner::Aggressiveness::cautious;
  if (kmh >= p.aggressive_min_kmh - 1e-9) return planner::Aggressiveness::aggressive;
  return planner::Aggressiveness::normal;
}

JunctionSpan ego_region(const RouteConflicts& c, double ego_length) {
  JunctionSpan out;
  if (!c.has_ego) return out;
  bool any = false;
  double enter = 0, exit = 0;
  for (const auto& rc : c.with_ego) {
    if (!rc.any) continue;
    enter = any ? std::min(enter, rc.ego_enter) : rc.ego_enter;
    exit = any ? std::max(exit, rc.ego_exit) : rc.ego_exit;
    any = true;
  }
  if (!any) return c.ego_box;
  // Inside is past the line: never before the front reaches it.
  out.crosses = true;
  out.enter = std::max(enter, c.ego_line_s - 0.5 * ego_length);
  out.exit = c.ego_box.crosses ? std::max(exit, c.ego_box.exit) : exit;
  out.exit = std::max(out.exit, out.enter);
  return out;
}

JunctionSpan rival_region(const RouteConflicts& c, int route) {
  JunctionSpan out = c.rival_box[route];
  if (!c.has_ego) return out;
  const RouteConflict& rc = c.with_ego[route];
  if (!rc.any) return out;
  if (!out.crosses) return {true, rc.rival_enter, rc.rival_exit};
  out.enter = std::min(out.enter, rc.rival_enter);
  out.exit = std::max(out.exit, rc.rival_exit);
  return out;
}

bool blocking(const RouteConflict& c, double rival_s, double rival_speed, double ego_s, double go_speed_mps) {
  if (!c.any || ego_s > c.ego_exit || rival_s > c.rival_exit) return false;
  if (rival_s >= c.rival_enter) return true;  // occupies the conflict area
  // Reaches it before the ego, going, has crossed it.
  const double crossing_time = (c.ego_exit - ego_s) / go_speed_mps;
  return c.rival_enter - rival_s <= rival_speed * crossing_time;
}

std::vector<sim::Vec2> sight_samples(const Scenario& sc) {
  std::vector<sim::Vec2> out;
  const auto& p = sc.perception;
  for (const auto& lane : sc.lanes) {
    if (!lane.through) continue;
    const sim::Polyline line(lane.centerline);
    for (const auto& q : line.sample(0, line.length(), p.sample_spacing_m))
      if ((q - sc.junction.pose.p).norm() <= p.sample_range_m) out.push_back(q);
  }
  return out;
}

Perception::Perception(const Scenario& scenario, const sim::World& world, const Traffic& traffic,
                       const Ego& ego, int ego_id)
    : p_(&scenario.perception),
      traffic_(&traffic),
      ego_id_(ego_id),
      raycaster_(world, [&] {
        sim::RaycasterParams rp;
        rp.detection_range = scenario.perception.sensor_range_m;
        return rp;
      }()),
      samples_(sight_samples(scenario)) {
  const auto& g = scenario.ego;
  conflicts_ = traffic.conflicts();
  ego_span_ = ego_region(*conflicts_, g.length_m);
  ego_at_from_ = ego.stop_line_s() - 0.5 * g.length_m - p_->ego_at_distance_m;
  go_speed_mps_ = g.go_speed_kmh / 3.6;
  for (std::size_t i = 0; i < traffic.routes().size(); ++i)
    rival_spans_.push_back(rival_region(*conflicts_, static_cast<int>(i)));
}

planner::Position Perception::ego_position(const Ego& ego) const {
  return position_label(ego.center_s(), ego_at_from_, ego_span_);
}

sim::Eye Perception::eye(const Ego& ego) const {
  const sim::Pose2 c = ego.center();
  sim::Eye e;
  e.p = c.p + c.forward() * p_->eye_forward_m + c.left() * p_->eye_left_m;
  e.z = p_->eye_height_m;
  e.self = ego_id_;
  return e;
}

Percept Perception::sense(const Ego& ego, Rng& rng, bool want_rays) const {
  Percept out;
  out.eye = eye(ego);
  const auto vis = raycaster_.visibility(out.eye, samples_, want_rays ? &out.rays : nullptr);
  out.visibility = vis.fraction;
  out.clear_line_of_sight = vis.fraction > p_->visibility_threshold;
  out.ego_position = ego_position(ego);
  for (const auto& r : traffic_->rivals()) {  // ascending id: rivals are appended as they spawn
    const double dist = (r.box.pose.p - out.eye.p).norm();
    if (dist > p_->sensor_range_m) continue;
    if (!raycaster_.perceives(out.eye, r.id)) continue;
    PerceivedRival pr;
    pr.id = r.id;
    pr.distance = dist;
    const sim::Vec2 noise{gaussian(rng, p_->position_noise_m), gaussian(rng, p_->position_noise_m)};
    pr.measured_position = r.box.pose.p + noise;
    pr.measured_speed = std::max(0.0, r.speed + gaussian(rng, p_->speed_noise_mps));
    // Progress along its own path, shifted by the noise's along-path part.
    const double s_meas = r.s + noise.dot(r.box.pose.forward());
    pr.tuple.ego = out.ego_position;
    pr.tuple.rival = position_label(s_meas, rival_spans_[r.route].enter - p_->at_distance_m,
                                    rival_spans_[r.route]);
    pr.tuple.blocking = conflicts_->has_ego && blocking(conflicts_->with_ego[r.route], s_meas, pr.measured_speed,
                                                        ego.center_s(), go_speed_mps_);
    pr.tuple.aggressiveness = aggressiveness_label(pr.measured_speed, *p_);
    pr.tuple.clear_line_of_sight = out.clear_line_of_sight;
    pr.observation = pr.tuple.index();
    out.rivals.push_back(pr);
  }
  return out;
}

}  // namespace efsim::agents
