// The closed-loop episode as a stepper (see episode_stepper.h). run_episode
// (episode.cpp) is a loop over observe/decide/advance.
#include "agents/episode_stepper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "agents/conflict_metrics.h"
#include "agents/ego.h"
#include "agents/exploration.h"
#include "agents/random.h"
#include "agents/route_conflicts.h"
#include "agents/traffic.h"
#include "planner/constant_policy.h"
#include "sim/world.h"

namespace efsim::agents {

namespace {

// Arc length at which the route crosses the stop line segment.
double stop_line_s(const sim::Polyline& route, sim::Vec2 a, sim::Vec2 b, const Scenario& sc) {
  const double s = segment_crossing_s(route, a, b);
  if (s >= 0) return s;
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
  const sim::Vec2 c_fwd = c.forward();
  for (const auto& r : traffic.rivals()) {
    // A rival already waiting for the ego is not a leader: no mutual lock.
    bool waits = false;
    for (const auto& [id, since] : r.noticed) waits = waits || id == ego_id;
    if (waits) continue;
    const sim::Vec2 d = r.box.pose.p - c.p;
    if (sim::norm_greater(d, sc.traffic.lookahead_m) || d.dot(c_fwd) < 0) continue;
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

const char* role_name(sim::BodyRole r) {
  switch (r) {
    case sim::BodyRole::ego: return "ego";
    case sim::BodyRole::rival: return "rival";
    case sim::BodyRole::parked_car: return "parked_car";
    case sim::BodyRole::building: break;
  }
  return "building";
}

// The ego executes stop / edge / go: the model must have exactly those.
const planner::Pomdp& check_actions(const planner::Pomdp& model) {
  if (model.num_actions() != static_cast<std::size_t>(planner::kNumActions))
    throw std::invalid_argument("MODIA: the model has " + std::to_string(model.num_actions()) +
                                " actions, want 3 (stop, edge, go)");
  return model;
}

// The first occluder `box` overlaps, or -1.
int occluder_hit(const sim::OrientedBox& box, const Traffic& traffic) {
  for (const auto& [id, o] : traffic.occluders()) {
    const double reach = 0.5 * (box.length + box.width + o.length + o.width);
    if (sim::norm_less(o.pose.p - box.pose.p, reach) && sim::overlaps(o, box)) return id;
  }
  return -1;
}

planner::ModiaConfig modia_config(const Scenario& sc) { return sc.modia; }

}  // namespace

// Member order is construction order: the world before what refers to it.
struct EpisodeStepper::State {
  const Scenario& sc;
  EnvSelection env;
  EpisodeOptions options;
  StepObserver* observer;
  Rng rng;
  sim::World world;
  sim::Polyline route;
  Ego ego;
  int ego_id;
  Traffic traffic;
  std::optional<Perception> perception;  // built once the initial traffic is placed
  planner::ConstantPolicy always_go;     // the policy when options.policy is always-go
  planner::Modia modia;

  EpisodeResult res;
  double dt;
  int max_steps;
  sim::Vec2 goal;
  sim::StaticScene scene;
  int behavior_index = -1;

  // Episode state carried from step to step.
  int k = 0;  // steps advanced
  bool finished = false;
  double min_dist = std::numeric_limits<double>::infinity();
  double slow_for = 0;
  planner::Action prev = planner::Action::stop;

  // The current step's phases: observed (percept valid for step k), decided.
  bool observed = false, decided = false, any_percept = false;
  double percept_t = 0;
  bool released_at_observe = false;
  Percept percept;
  planner::ModiaDecision decision;
  planner::Action wanted = planner::Action::stop;  // the built-in policy's action, after exploration
  std::vector<planner::DcInput> inputs;
  // The planner runs every `period` simulation steps (<modia
  // decision_period_s>); in between the ego holds the planner's action and
  // nothing is sensed, so beliefs, the history and the learned model all
  // describe one planner step. period 1 is the paper's every-0.05 s planner.
  int period = 1;
  Explorer explorer;
  std::optional<ConflictMonitor> conflicts;
  bool planner_step() const { return k % period == 0; }

  State(const Scenario& scenario, const EnvSelection& e, std::uint64_t seed, const planner::Pomdp& model,
        const planner::BeliefPolicy& policy, const EpisodeOptions& o, StepObserver* obs)
      : sc(scenario),
        env(e),
        options(o),
        observer(obs),
        rng(episode_rng(seed, e.name)),
        world(add_occluders(scenario, e)),
        route(scenario.ego_route().points),
        ego(scenario.ego, scenario.modia.stop_hold_s, route,
            stop_line_s(route, scenario.stop_line_a, scenario.stop_line_b, scenario)),
        ego_id(world.add_vehicle(ego.footprint(), scenario.ego.height_m, sim::BodyRole::ego)),
        traffic(scenario, e.behavior, e.density.vehicles, world, route_conflicts(scenario)),
        always_go(planner::always_go_policy()),
        // EgoPolicy is resolved here, once: the loop only ever asks a BeliefPolicy.
        modia(model, o.policy == EgoPolicy::always_go ? always_go : policy, modia_config(scenario)),
        period(decision_steps(scenario.episode, scenario.modia)),
        explorer(o.exploration, seed, e.name) {
    // Spawning never places a vehicle inside a parked car or building.
    for (const auto& [id, box] : traffic.occluders())
      if (sim::overlaps(box, ego.footprint())) {
        std::ostringstream msg;
        msg << sc.source << ": <ego>: the ego's start (route '" << sc.ego.route << "', start_before_line_m "
            << sc.ego.start_before_line_m << ") overlaps the " << role_name(world.role(id)) << " at ("
            << box.pose.p.x << ", " << box.pose.p.y << ") of visibility '" << env.visibility << "'";
        throw std::invalid_argument(msg.str());
      }
    // The yield zones of the ego's path (from its stop line on) come with the
    // world's route geometry (agents/route_conflicts.h), computed once.
    traffic.spawn_initial(rng, {ego_id, ego.footprint(), ego.speed()});
    perception.emplace(sc, world, traffic, ego, ego_id);
    conflicts.emplace(route, traffic.routes());
    res.env = env.name;
    res.seed = seed;
    res.history.env = env.name;
    res.history.seed = seed;
    res.outcome = Outcome::timeout;
    dt = sc.episode.dt_s;
    max_steps = static_cast<int>(std::ceil(sc.episode.max_time_s / dt - 1e-9));
    goal = route.points().back();
    res.trace.reserve(max_steps);
    res.history.steps.reserve(max_steps);
    scene = static_scene(sc, env.visibility);
    for (std::size_t i = 0; i < sc.behaviors.size(); ++i)
      if (sc.behaviors[i].name == env.behavior.name) {
        behavior_index = static_cast<int>(i);
        break;
      }
    if (max_steps <= 0) finish();
  }

  static sim::World add_occluders(const Scenario& sc, const EnvSelection& env) {
    sim::World w;
    for (const auto& o : sc.occluders)
      if (o.visibility == env.visibility) w.add_occluder(o.box, o.height, o.role);
    return w;
  }

  void finish() {
    finished = true;
    res.metrics.total_time = k * dt;
    res.metrics.min_distance = min_dist;
    // Centres closer than 1 cm count as 1 cm, so the risk stays finite and a
    // (practically impossible) zero distance is the worst score, not the best.
    res.metrics.collision_risk = std::isfinite(min_dist) ? 1.0 / std::max(min_dist, 0.01) : 0.0;
    res.metrics.time_taken = ego.released() ? res.metrics.total_time - ego.release_time() : 0.0;
    const ConflictMetrics cm = conflicts->result();
    res.metrics.min_ttc = cm.min_ttc;
    res.metrics.min_pet = cm.min_pet;
    res.metrics.conflict_rivals = cm.conflict_rivals;
  }

  sim::Snapshot snapshot() const {
    sim::Snapshot snap;
    snap.t = percept_t;
    snap.visibility = percept.visibility;
    snap.rays = percept.rays;
    sim::BodySnapshot eb;
    eb.id = ego_id;
    eb.role = sim::BodyRole::ego;
    eb.box = ego.footprint();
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
    return snap;
  }
};

EpisodeStepper::EpisodeStepper(const Scenario& scenario, const EnvSelection& env, std::uint64_t seed,
                               const planner::Pomdp& model, const planner::BeliefPolicy& policy,
                               const EpisodeOptions& options, StepObserver* observer)
    : s_(std::make_unique<State>(scenario, env, seed, check_actions(model), policy, options, observer)) {}
EpisodeStepper::~EpisodeStepper() = default;
EpisodeStepper::EpisodeStepper(EpisodeStepper&&) noexcept = default;
EpisodeStepper& EpisodeStepper::operator=(EpisodeStepper&&) noexcept = default;

bool EpisodeStepper::done() const { return s_->finished; }
int EpisodeStepper::step_index() const { return s_->k; }
double EpisodeStepper::time() const { return s_->k * s_->dt; }

const Percept& EpisodeStepper::observe() {
  State& s = *s_;
  if (s.finished) throw std::logic_error("episode: observe() after the episode ended");
  if (!s.observed) {
    if (s.planner_step()) {  // between planner steps the last percept holds
      s.percept = s.perception->sense(s.ego, s.rng, s.options.record_rays && s.observer);
      s.percept_t = s.k * s.dt;
      s.released_at_observe = s.ego.released();
    }
    s.observed = s.any_percept = true;
  }
  return s.percept;
}

// The policy slot: MODIA over the BeliefPolicy (QMDP, point-based, always-go).
const planner::ModiaDecision& EpisodeStepper::decide() {
  State& s = *s_;
  observe();
  if (s.decided) return s.decision;
  s.decided = true;
  if (!s.planner_step()) return s.decision;  // held since the last planner step
  const bool released = s.released_at_observe;
  s.inputs.clear();
  for (const auto& r : s.percept.rivals) s.inputs.push_back({r.id, r.observation});
  s.decision = s.modia.step(s.k * s.dt, s.prev, s.inputs, released);
  s.wanted = s.explorer.choose(s.decision.action, released);
  return s.decision;
}

planner::Action EpisodeStepper::policy_action() {
  decide();
  return s_->wanted;
}

planner::Action EpisodeStepper::advance(planner::Action wanted) {
  State& s = *s_;
  if (s.finished) throw std::logic_error("episode: advance() after the episode ended");
  observe();
  const bool planner_step = s.planner_step();
  if (!s.decided && planner_step) {  // an external agent chose: no DC was consulted this step
    s.decision = {};
    s.decision.action = s.decision.planned = wanted;
  }
  const Percept& percept = s.percept;
  const int k = s.k;
  const double t = k * s.dt, dt = s.dt;
  Ego& ego = s.ego;
  const Scenario& sc = s.sc;

  ego.set_leader(leader_ahead(ego, s.ego_id, s.traffic, sc));
  const planner::Action applied = ego.apply(wanted, dt);
  const sim::OrientedBox ego_box = ego.footprint();
  s.world.set_pose(s.ego_id, ego_box.pose);
  s.traffic.step(t, dt, s.rng,
                 {s.ego_id, ego_box, ego.speed(), ego.center_s(),
                  ego.released() && ego.front_s() > ego.stop_line_s() && ego.speed() >= sc.traffic.yield_ego_speed_mps});

  s.res.metrics.discomfort += std::abs(ego.accel()) * dt;
  double nearest = std::numeric_limits<double>::infinity();
  bool collided = false;
  int collided_with = -1;  // for the observer: which rival (the first in traffic order)
  // The nearest centre distance: hypot only for the rivals whose squared
  // distance is within 1e-9 of the least (the others cannot be the minimum).
  double least2 = std::numeric_limits<double>::infinity();
  for (const auto& r : s.traffic.rivals()) {
    const sim::Vec2 d = r.box.pose.p - ego_box.pose.p;
    least2 = std::min(least2, d.x * d.x + d.y * d.y);
  }
  for (const auto& r : s.traffic.rivals()) {
    const sim::Vec2 d = r.box.pose.p - ego_box.pose.p;
    if (!(d.x * d.x + d.y * d.y <= least2 * (1 + 1e-9))) continue;
    nearest = std::min(nearest, d.norm());
  }
  for (const auto& r : s.traffic.rivals()) {
    if (sim::norm_less(r.box.pose.p - ego_box.pose.p,
                       0.5 * (r.box.length + ego_box.length) + 0.5 * (r.box.width + ego_box.width)) &&
        sim::overlaps(r.box, ego_box)) {
      if (!collided) collided_with = r.id;
      collided = true;
    }
  }
  s.min_dist = std::min(s.min_dist, nearest);
  // Occluders are solid: the ego or a rival driving into one is a collision.
  Collision hit;
  if (collided) {
    hit = {"ego", s.ego_id, "rival", collided_with};
  } else if (const int o = occluder_hit(ego_box, s.traffic); o >= 0) {
    hit = {"ego", s.ego_id, role_name(s.world.role(o)), o};
  } else {
    for (const auto& r : s.traffic.rivals())
      if (const int o2 = occluder_hit(r.box, s.traffic); o2 >= 0) {
        hit = {"rival", r.id, role_name(s.world.role(o2)), o2};
        break;
      }
  }
  {
    std::vector<PathState> rs;
    rs.reserve(s.traffic.rivals().size());
    for (const auto& r : s.traffic.rivals()) rs.push_back({r.id, r.route, r.s, r.speed, r.box.length, r.box.width});
    s.conflicts->observe((k + 1) * dt, {-1, -1, ego.center_s(), ego.speed(), sc.ego.length_m, sc.ego.width_m}, rs);
  }

  if (planner_step) {
    // One history step per planner step; its action is the one applied right
    // after the observations (the ego holds it for the period). With MODIA,
    // each rival also records its DC's most likely state after the update.
    planner::HistoryStep hs;
    hs.applied = applied;
    const auto& dcs = s.modia.components();
    for (const auto& r : percept.rivals) {
      planner::RivalObservation ro{r.id, r.observation, -1};
      if (s.decided)  // a belief-free policy (always-go) has no DCs: state stays -1
        if (const auto it = dcs.find(r.id); it != dcs.end()) {
          const auto& b = it->second.belief;
          ro.state = static_cast<int>(std::max_element(b.begin(), b.end()) - b.begin());
        }
      hs.observations.push_back(ro);
    }
    s.res.history.steps.push_back(std::move(hs));
    s.prev = applied;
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
  row.num_dcs = static_cast<int>(s.modia.components().size());
  row.nearest_rival_distance = nearest;
  s.res.trace.push_back(row);

  if (s.observer) {
    const sim::Snapshot snap = s.snapshot();
    StepView v;
    v.step = k;
    v.t = t;
    v.scene = &s.scene;
    v.first = k == 0;
    v.snapshot = &snap;
    v.ego = &ego.state();
    v.ego_position = percept.ego_position;
    v.percept = &percept;
    v.decision = &s.decision;
    v.components = &s.modia.components();
    v.released = s.released_at_observe;
    v.planner_step = planner_step;
    v.applied = applied;
    v.traffic = &s.traffic;
    v.collided_with = collided_with;
    s.observer->on_step(v);
  }
  s.k = k + 1;
  s.observed = s.decided = false;

  if (hit.hit_id >= 0) {
    s.res.metrics.collisions = 1;
    s.res.outcome = Outcome::collision;
    s.res.collision = hit;
    s.finish();
  } else if ((c.p - s.goal).norm() <= sc.episode.goal_radius_m) {
    s.res.outcome = Outcome::goal;
    s.finish();
  } else {
    s.slow_for = ego.speed() < sc.episode.deadlock_speed_mps ? s.slow_for + dt : 0;
    if (s.slow_for >= sc.episode.deadlock_time_s - 1e-9) {
      s.res.outcome = Outcome::deadlock;
      s.finish();
    } else if (s.k >= s.max_steps) {
      s.finish();  // Outcome::timeout
    }
  }
  return applied;
}

const Percept* EpisodeStepper::last_percept() const { return s_->any_percept ? &s_->percept : nullptr; }
const std::map<int, planner::Modia::Component>& EpisodeStepper::components() const { return s_->modia.components(); }
const sim::BicycleState& EpisodeStepper::ego_state() const { return s_->ego.state(); }
bool EpisodeStepper::released() const { return s_->ego.released(); }
const Traffic& EpisodeStepper::traffic() const { return s_->traffic; }
sim::Snapshot EpisodeStepper::snapshot() const { return s_->snapshot(); }
const sim::StaticScene& EpisodeStepper::scene() const { return s_->scene; }
const EpisodeResult& EpisodeStepper::result() const { return s_->res; }
EpisodeResult EpisodeStepper::take_result() { return std::move(s_->res); }

}  // namespace efsim::agents
