// The closed-loop episode runner (see episode.h).
#include "agents/episode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "agents/conflict_metrics.h"
#include "agents/ego.h"
#include "agents/exploration.h"
#include "agents/random.h"
#include "agents/traffic.h"
#include "sim/world.h"

namespace efsim::agents {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::goal: return "goal";
    case Outcome::collision: return "collision";
    case Outcome::deadlock: return "deadlock";
    case Outcome::timeout: return "timeout";
  }
  return "?";
}

EgoPolicy parse_ego_policy(const std::string& name) {
  if (name == "modia") return EgoPolicy::modia;
  if (name == "always-go") return EgoPolicy::always_go;
  throw std::invalid_argument("policy: unknown ego policy '" + name + "' (want modia or always-go)");
}
const char* ego_policy_name(EgoPolicy p) { return p == EgoPolicy::modia ? "modia" : "always-go"; }

sim::StaticScene static_scene(const Scenario& sc, const std::string& visibility) {
  sim::StaticScene s;
  for (const auto& l : sc.lanes) s.lanes.push_back({l.centerline, l.width});
  s.stop_line_a = sc.stop_line_a;
  s.stop_line_b = sc.stop_line_b;
  s.junction = sc.junction;
  int id = 0;
  for (const auto& o : sc.occluders) {
    if (o.visibility != visibility) continue;
    sim::BodySnapshot b;
    b.id = id++;
    b.role = o.role;
    b.box = o.box;
    b.height = o.height;
    s.occluders.push_back(b);
  }
  s.ego_route = sc.ego_route().points;
  s.extent = 60;
  return s;
}

namespace {

// Arc length at which the route crosses the stop line segment.
double stop_line_s(const sim::Polyline& route, sim::Vec2 a, sim::Vec2 b, const Scenario& sc) {
  const auto& pts = route.points();
  const auto& cum = route.cumulative();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const sim::Vec2 p = pts[i], r = pts[i + 1] - pts[i], q = a, d = b - a;
    const double den = r.cross(d);
    if (std::abs(den) < 1e-12) continue;
    const double t = (q - p).cross(d) / den, u = (q - p).cross(r) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return cum[i] + t * r.norm();
  }
  throw std::invalid_argument(sc.source + ": <ego> attribute 'route': ego route '" + sc.ego.route +
                              "' does not cross the <stop_line>");
}

// The nearest rival ahead of the ego on its route, in its lane corridor and
// heading the same way (car following; crossing rivals are not leaders).
Leader leader_ahead(const Ego& ego, int ego_id, const Traffic& traffic, const Scenario& sc) {
  Leader best;
  const auto& route = ego.route();
  const double cos_max = std::cos(sc.ego.follow_heading_deg * std::numbers::pi / 180.0);
  const sim::Pose2 c = ego.center();
  for (const auto& r : traffic.rivals()) {
    // A rival already waiting for the ego is not a leader: no mutual lock.
    bool waits = false;
    for (const auto& [id, since] : r.noticed) waits = waits || id == ego_id;
    if (waits) continue;
    const sim::Vec2 d = r.box.pose.p - c.p;
    if (d.norm() > sc.traffic.lookahead_m || d.dot(c.forward()) < 0) continue;
    const double s = route.project(r.box.pose.p);
    if (s <= ego.center_s()) continue;
    const sim::Pose2 q = route.pose_at(s);
    const sim::Vec2 off = r.box.pose.p - q.p;
    // A rival beyond the route's end projects onto the end point: it is not on the route.
    if (std::abs(off.dot(q.forward())) > 0.5 * r.box.length) continue;
    if (std::abs(off.dot(q.left())) > 0.5 * (sc.ego.width_m + sc.traffic.rival_width_m)) continue;
    const double cosd = std::cos(r.box.pose.yaw - q.yaw);
    if (cosd < cos_max) continue;
    const double gap = std::max(0.0, s - ego.center_s() - 0.5 * (sc.ego.length_m + r.box.length));
    if (!best.present || gap < best.gap) best = {true, gap, r.speed * cosd};
  }
  return best;
}

}  // namespace

EpisodeResult run_episode(const Scenario& sc, const EnvSelection& env, std::uint64_t seed,
                          const planner::Pomdp& model, const planner::QmdpPolicy& policy,
                          const EpisodeOptions& options, StepObserver* observer) {
  Rng rng = episode_rng(seed, env.name);
  sim::World world;
  for (const auto& o : sc.occluders)
    if (o.visibility == env.visibility) world.add_occluder(o.box, o.height, o.role);

  const sim::Polyline route(sc.ego_route().points);
  Ego ego(sc.ego, sc.modia.stop_hold_s, route, stop_line_s(route, sc.stop_line_a, sc.stop_line_b, sc));
  const int ego_id = world.add_vehicle(ego.footprint(), sc.ego.height_m, sim::BodyRole::ego);
  Traffic traffic(sc, env.behavior, env.density.vehicles, world);
  traffic.set_ego_path(route, sc.ego.length_m, sc.ego.width_m, ego.stop_line_s());
  traffic.spawn_initial(rng, {ego_id, ego.footprint(), ego.speed()});
  Perception perception(sc, world, traffic, ego, ego_id);
  planner::ModiaConfig mc;
  mc.drop_after_unseen_s = sc.modia.drop_after_unseen_s;
  mc.stop_hold_s = sc.modia.stop_hold_s;
  planner::Modia modia(model, policy, mc);

  EpisodeResult res;
  res.env = env.name;
  res.seed = seed;
  res.history.env = env.name;
  res.history.seed = seed;
  const double dt = sc.episode.dt_s;
  const int max_steps = static_cast<int>(std::ceil(sc.episode.max_time_s / dt - 1e-9));
  const sim::Vec2 goal = route.points().back();
  res.trace.reserve(max_steps);
  res.history.steps.reserve(max_steps);

  sim::StaticScene scene;
  if (observer) scene = static_scene(sc, env.visibility);
  const int behavior_index = [&] {
    for (std::size_t i = 0; i < sc.behaviors.size(); ++i)
      if (sc.behaviors[i].name == env.behavior.name) return static_cast<int>(i);
    return -1;
  }();

  double min_dist = std::numeric_limits<double>::infinity();
  double slow_for = 0;
  planner::Action prev = planner::Action::stop;
  res.outcome = Outcome::timeout;
  std::vector<planner::DcInput> inputs;
  // The planner runs every `period` simulation steps (<modia
  // decision_period_s>); in between the ego holds the planner's action and
  // nothing is sensed, so beliefs, the history and the learned model all
  // describe one planner step. period 1 is the paper's every-0.05 s planner.
  const int period = decision_steps(sc.episode, sc.modia);
  Explorer explorer(options.exploration, seed, env.name);
  ConflictMonitor conflicts(route, traffic.routes());
  Percept percept;
  planner::ModiaDecision decision;
  planner::Action wanted = planner::Action::stop;
  bool released = false;
  int k = 0;
  for (; k < max_steps; ++k) {
    const double t = k * dt;
    const bool planner_step = k % period == 0;
    if (planner_step) {
      percept = perception.sense(ego, rng, options.record_rays && observer);
      released = ego.released();
      inputs.clear();
      for (const auto& r : percept.rivals) inputs.push_back({r.id, r.observation});
      decision = {};
      if (options.policy == EgoPolicy::modia) {
        decision = modia.step(t, prev, inputs, released);
        wanted = decision.action;
      } else {
        wanted = released ? planner::Action::go : planner::Action::stop;
        decision.action = wanted;
        decision.planned = planner::Action::go;
        decision.reason = released ? planner::DecisionReason::no_dc : planner::DecisionReason::stop_sign_rule;
      }
      wanted = explorer.choose(wanted, released);
    }
    ego.set_leader(leader_ahead(ego, ego_id, traffic, sc));
    const planner::Action applied = ego.apply(wanted, dt);
    const sim::OrientedBox ego_box = ego.footprint();
    world.set_pose(ego_id, ego_box.pose);
    traffic.step(t, dt, rng,
                 {ego_id, ego_box, ego.speed(), ego.center_s(), ego.released() && ego.front_s() > ego.stop_line_s() &&
                                                             ego.speed() >= sc.traffic.yield_ego_speed_mps});

    res.metrics.discomfort += std::abs(ego.accel()) * dt;
    double nearest = std::numeric_limits<double>::infinity();
    bool collided = false;
    for (const auto& r : traffic.rivals()) {
      const double d = (r.box.pose.p - ego_box.pose.p).norm();
      nearest = std::min(nearest, d);
      if (d < 0.5 * (r.box.length + ego_box.length) + 0.5 * (r.box.width + ego_box.width) &&
          sim::overlaps(r.box, ego_box))
        collided = true;
    }
    min_dist = std::min(min_dist, nearest);
    {
      std::vector<PathState> rs;
      rs.reserve(traffic.rivals().size());
      for (const auto& r : traffic.rivals()) rs.push_back({r.id, r.route, r.s, r.speed, r.box.length, r.box.width});
      conflicts.observe((k + 1) * dt, {-1, -1, ego.center_s(), ego.speed(), sc.ego.length_m, sc.ego.width_m}, rs);
    }

    if (planner_step) {
      // One history step per planner step; its action is the one applied
      // right after the observations (the ego holds it for the period).
      planner::HistoryStep hs;
      hs.applied = applied;
      const auto& dcs = modia.components();
      for (const auto& r : percept.rivals) {
        planner::RivalObservation ro{r.id, r.observation, -1};
        if (options.policy == EgoPolicy::modia)
          if (const auto it = dcs.find(r.id); it != dcs.end()) {
            const auto& b = it->second.belief;
            ro.state = static_cast<int>(std::max_element(b.begin(), b.end()) - b.begin());
          }
        hs.observations.push_back(ro);
      }
      res.history.steps.push_back(std::move(hs));
      prev = applied;
    }

    TraceRow row;
    row.t = (k + 1) * dt;
    const sim::Pose2 c = ego.center();
    row.x = c.p.x;
    row.y = c.p.y;
    row.yaw = c.yaw;
    row.speed = ego.speed();
    row.accel = ego.accel();
    row.ego_pos = percept.ego_position;
    row.action = applied;
    row.visibility = percept.visibility;
    row.num_dcs = options.policy == EgoPolicy::modia ? static_cast<int>(modia.components().size()) : 0;
    row.nearest_rival_distance = nearest;
    res.trace.push_back(row);

    if (observer) {
      sim::Snapshot snap;
      snap.t = t;
      snap.visibility = percept.visibility;
      snap.rays = percept.rays;
      sim::BodySnapshot eb;
      eb.id = ego_id;
      eb.role = sim::BodyRole::ego;
      eb.box = ego_box;
      eb.height = sc.ego.height_m;
      eb.speed = ego.speed();
      snap.vehicles.push_back(eb);
      for (const auto& r : traffic.rivals()) {
        sim::BodySnapshot b;
        b.id = r.id;
        b.role = sim::BodyRole::rival;
        b.box = r.box;
        b.height = sc.traffic.rival_height_m;
        b.behavior = behavior_index;
        b.speed = r.speed;
        for (const auto& p : percept.rivals) b.perceived = b.perceived || p.id == r.id;
        snap.vehicles.push_back(b);
      }
      StepView v;
      v.step = k;
      v.t = t;
      v.scene = &scene;
      v.first = k == 0;
      v.snapshot = &snap;
      v.ego = &ego.state();
      v.ego_position = percept.ego_position;
      v.percept = &percept;
      v.decision = &decision;
      v.components = &modia.components();
      v.released = released;
      v.planner_step = planner_step;
      v.applied = applied;
      v.traffic = &traffic;
      observer->on_step(v);
    }

    if (collided) {
      res.metrics.collisions = 1;
      res.outcome = Outcome::collision;
      ++k;
      break;
    }
    if ((c.p - goal).norm() <= sc.episode.goal_radius_m) {
      res.outcome = Outcome::goal;
      ++k;
      break;
    }
    slow_for = ego.speed() < sc.episode.deadlock_speed_mps ? slow_for + dt : 0;
    if (slow_for >= sc.episode.deadlock_time_s - 1e-9) {
      res.outcome = Outcome::deadlock;
      ++k;
      break;
    }
  }
  res.metrics.total_time = k * dt;
  res.metrics.min_distance = min_dist;
  // Centres closer than 1 cm count as 1 cm, so the risk stays finite and a
  // (practically impossible) zero distance is the worst score, not the best.
  res.metrics.collision_risk = std::isfinite(min_dist) ? 1.0 / std::max(min_dist, 0.01) : 0.0;
  res.metrics.time_taken = ego.released() ? res.metrics.total_time - ego.release_time() : 0.0;
  const ConflictMetrics cm = conflicts.result();
  res.metrics.min_ttc = cm.min_ttc;
  res.metrics.min_pet = cm.min_pet;
  res.metrics.conflict_rivals = cm.conflict_rivals;
  return res;
}

}  // namespace efsim::agents
