// The ego's perception (see perception.h).
#include "agents/perception.h"

#include <algorithm>
#include <cmath>

namespace efsim::agents {

JunctionSpan junction_span(const sim::Polyline& path, const sim::OrientedBox& junction, double length,
                           double width) {
  JunctionSpan span;
  constexpr double step = 0.05;  // m: fine enough for labels, computed once per route
  for (double s = 0; s <= path.length(); s += step) {
    sim::OrientedBox b;
    b.pose = path.pose_at(s);
    b.length = length;
    b.width = width;
    if (sim::overlaps(b, junction)) {
      if (!span.crosses) span.enter = s;
      span.crosses = true;
      span.exit = s;
    }
  }
  return span;
}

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

sim::OrientedBox blocking_box(const sim::Pose2& c, double ego_length, double ego_speed,
                              const PerceptionSettings& p) {
  sim::OrientedBox b;
  b.length = p.blocking_length_m + p.blocking_speed_gain_s * ego_speed;
  b.width = p.blocking_width_m;
  b.pose.yaw = c.yaw;
  b.pose.p = c.p + c.forward() * (0.5 * ego_length + 0.5 * b.length);
  return b;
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
  ego_span_ = junction_span(ego.route(), scenario.junction, g.length_m, g.width_m);
  ego_at_from_ = ego.stop_line_s() - 0.5 * g.length_m - p_->ego_at_distance_m;
  for (const auto& r : traffic.routes())
    rival_spans_.push_back(
        junction_span(r, scenario.junction, scenario.traffic.rival_length_m, scenario.traffic.rival_width_m));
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
  const sim::OrientedBox block = blocking_box(ego.center(), ego.settings().length_m, ego.speed(), *p_);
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
    sim::OrientedBox measured = r.box;
    measured.pose.p = pr.measured_position;
    pr.tuple.ego = out.ego_position;
    pr.tuple.rival = position_label(s_meas, rival_spans_[r.route].enter - p_->at_distance_m,
                                    rival_spans_[r.route]);
    pr.tuple.blocking = sim::overlaps(measured, block);
    pr.tuple.aggressiveness = aggressiveness_label(pr.measured_speed, *p_);
    pr.tuple.clear_line_of_sight = out.clear_line_of_sight;
    pr.observation = pr.tuple.index();
    out.rivals.push_back(pr);
  }
  return out;
}

}  // namespace efsim::agents
