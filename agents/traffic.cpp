// Rival traffic (see traffic.h).
#include "agents/traffic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace efsim::agents {
namespace {

// Half extent of a box along unit axis `n`, given the box's forward() and left().
double half_extent(const sim::OrientedBox& b, sim::Vec2 f, sim::Vec2 l, sim::Vec2 n) {
  return std::abs(0.5 * b.length * f.dot(n)) + std::abs(0.5 * b.width * l.dot(n));
}

}  // namespace

Traffic::Traffic(const Scenario& scenario, const BehaviorPreset& behavior, int count, sim::World& world,
                 std::shared_ptr<const RouteConflicts> conflicts)
    : scenario_(&scenario),
      geometry_(conflicts ? std::move(conflicts) : route_conflicts(scenario)),
      behavior_(behavior),
      count_(count),
      world_(&world),
      rules_(scenario, *geometry_) {
  make_driver_model(behavior);  // an unknown model fails here, not at the first spawn
  for (const auto& r : scenario.rival_routes) {
    routes_.emplace_back(r.points);
    route_width_.push_back(r.width);
    weights_.push_back(r.weight);
  }
  for (auto role : {sim::BodyRole::parked_car, sim::BodyRole::building})
    for (int id : world.ids(role)) occluders_.emplace_back(id, world.box(id));
  conflicts_ = geometry_->yield;
  for (const auto& [id, box] : occluders_) occluder_axes_.emplace_back(box.pose.forward(), box.pose.left());
  for (std::size_t r = 0; r < routes_.size(); ++r)
    for (const auto& [id, box] : occluders_) occluder_proj_.push_back(project(static_cast<int>(r), box.pose.p));
}

sim::OrientedBox Traffic::box_at(int route, double s) const {
  sim::OrientedBox b;
  b.pose = routes_[route].pose_at(s);
  b.length = scenario_->traffic.rival_length_m;
  b.width = scenario_->traffic.rival_width_m;
  return b;
}

sim::OrientedBox Traffic::box_at(int route, double s, sim::Vec2& fwd, sim::Vec2& left) const {
  const auto f = routes_[route].frame_at(s);
  sim::OrientedBox b;
  b.pose = f.pose;
  b.length = scenario_->traffic.rival_length_m;
  b.width = scenario_->traffic.rival_width_m;
  fwd = f.forward;
  left = f.left;
  return b;
}

void Traffic::set_ego_path(const sim::Polyline& route, double length, double width, double from_s) {
  conflicts_ = yield_zones(*scenario_, routes_, route_width_, route, length, width, from_s);
}

std::pair<double, double> Traffic::conflict_zone(int route) const {
  if (route < 0 || route >= static_cast<int>(conflicts_.size()) || !conflicts_[route].any) return {-1, -1};
  return {conflicts_[route].ego_out, conflicts_[route].rival_s};
}

int Traffic::pick_route(Rng& rng) const {
  double total = 0;
  for (double w : weights_) total += w;
  double u = uniform01(rng) * total;
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    if (u < weights_[i]) return static_cast<int>(i);
    u -= weights_[i];
  }
  return static_cast<int>(weights_.size()) - 1;
}

bool Traffic::spot_free(const sim::OrientedBox& box, const Obstacle& ego, double clearance) const {
  const double reach = box.length + clearance + 6.0;
  for (const auto& r : rivals_)
    if (sim::norm_less(r.box.pose.p - box.pose.p, reach) && sim::gap(r.box, box) < clearance) return false;
  if (ego.id >= 0 && sim::gap(ego.box, box) < clearance) return false;
  for (const auto& [id, o] : occluders_)
    if (sim::overlaps(o, box)) return false;
  return true;
}

void Traffic::add_rival(int route, double s, double speed, double desired) {
  Rival r;
  r.route = route;
  r.s = s;
  r.speed = speed;
  r.desired_speed = desired;
  r.box = box_at(route, s, r.fwd, r.left);
  r.rule = rules_.spawn_state(route, s);
  r.driver = make_driver_model(behavior_);
  r.id = world_->add_vehicle(r.box, scenario_->traffic.rival_height_m, sim::BodyRole::rival);
  rivals_.push_back(std::move(r));
}

Leader Traffic::in_path(const Rival& r, const Obstacle& o) const {
  return in_path(r, r.box.pose.forward(), o, o.box.pose.forward(), o.box.pose.left());
}

Traffic::Projection Traffic::project(int route, sim::Vec2 p) const {
  Projection out;
  out.valid = true;
  out.s = routes_[route].project(p);
  out.q = routes_[route].frame_at(out.s);
  return out;
}

Leader Traffic::in_path(const Rival& r, sim::Vec2 fwd, const Obstacle& o, sim::Vec2 o_fwd, sim::Vec2 o_left,
                        Projection* proj) const {
  Leader none;
  const double look = scenario_->traffic.lookahead_m;
  const sim::Vec2 d = o.box.pose.p - r.box.pose.p;
  const double reach = look + o.box.length;
  if (d.x * d.x + d.y * d.y > reach * reach) return none;
  if (d.dot(fwd) < 0) return none;  // behind the rival's centre
  Projection local;
  if (!proj) proj = &local;
  if (!proj->valid) *proj = project(r.route, o.box.pose.p);
  const double s_o = proj->s;
  if (s_o <= r.s || s_o - r.s > look) return none;
  const auto& q = proj->q;
  const sim::Vec2 t = q.forward, n = q.left;
  // Beyond the path's end the projection clamps to the end point: not in the path.
  if (std::abs((o.box.pose.p - q.pose.p).dot(t)) > 0.5 * o.box.length + 0.5 * o.box.width) return none;
  const double lateral = std::abs((o.box.pose.p - q.pose.p).dot(n));
  if (lateral > 0.5 * route_width_[r.route] + half_extent(o.box, o_fwd, o_left, n)) return none;
  Leader l;
  l.present = true;
  l.gap = std::max(0.0, s_o - r.s - 0.5 * r.box.length - half_extent(o.box, o_fwd, o_left, t));
  l.speed = std::max(0.0, o.speed * std::cos(o.box.pose.yaw - q.pose.yaw));
  return l;
}

void Traffic::spawn_initial(Rng& rng, const Obstacle& ego) {
  const double clear = scenario_->traffic.spawn_clearance_m;
  for (int k = 0; k < count_; ++k) {
    for (int attempt = 0; attempt < scenario_->traffic.spawn_attempts; ++attempt) {
      const int route = pick_route(rng);
      const double s = uniform01(rng) * routes_[route].length();
      const auto box = box_at(route, s);
      if (!spot_free(box, ego, clear)) continue;
      const double v0 = uniform(rng, behavior_.speed_min_kmh, behavior_.speed_max_kmh) / 3.6;
      add_rival(route, s, rules_.spawn_speed(route, s, v0, behavior_), v0);
      break;
    }
  }
  // Start no faster than a close leader: nobody begins in an unavoidable crash.
  for (auto& r : rivals_) {
    for (const auto& o : rivals_) {
      if (o.id == r.id) continue;
      const Leader l = in_path(r, r.fwd, {o.id, o.box, o.speed}, o.fwd, o.left);
      if (l.present && l.gap < behavior_.min_gap_m + r.speed * behavior_.headway_s)
        r.speed = std::min(r.speed, o.speed * 0.5);
    }
  }
}

void Traffic::step(double t, double dt, Rng& rng, const Obstacle& ego) {
  const std::size_t n = rivals_.size();
  proj_.assign(routes_.size() * (n + 1), Projection{});
  auto proj = [&](int route, std::size_t j) { return &proj_[static_cast<std::size_t>(route) * (n + 1) + j]; };
  // Pass 1: every rival's obstacles in its corridor ahead (rivals and ego).
  auto& found = found_;
  if (found.size() < n) found.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    found[i].clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const Rival& o = rivals_[j];
      const Leader l =
          in_path(rivals_[i], rivals_[i].fwd, {o.id, o.box, o.speed}, o.fwd, o.left, proj(rivals_[i].route, j));
      if (l.present) found[i].push_back({static_cast<int>(j), l});
    }
  }
  // Two rivals each in the other's path (crossing in the junction): the one
  // farther from the other yields, so they never lock each other up.
  auto has = [&](std::size_t i, std::size_t j) -> const Leader* {
    for (const auto& [k, l] : found[i])
      if (static_cast<std::size_t>(k) == j) return &l;
    return nullptr;
  };
  auto& skip = skip_;
  if (skip.size() < n) skip.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    skip[i].assign(found[i].size(), 0);
    for (std::size_t f = 0; f < found[i].size(); ++f) {
      const std::size_t j = static_cast<std::size_t>(found[i][f].first);
      if (const Leader* back = has(j, i)) {
        const double gi = found[i][f].second.gap, gj = back->gap;
        const bool i_goes = gi < gj || (gi == gj && rivals_[i].id < rivals_[j].id);
        if (i_goes) skip[i][f] = 1;
      }
    }
  }
  // Pass 2: IDM on the nearest obstacle noticed for at least the reaction delay.
  std::vector<double> acc(n, 0.0);
  std::vector<char> held(n, 0);  // held at its stop line by its route's rule this step
  const sim::Vec2 ego_fwd = ego.box.pose.forward(), ego_left = ego.box.pose.left();
  for (std::size_t i = 0; i < n; ++i) {
    Rival& r = rivals_[i];
    auto& obstacles = obstacles_;
    obstacles.clear();
    for (std::size_t f = 0; f < found[i].size(); ++f)
      if (!skip[i][f]) obstacles.push_back({rivals_[found[i][f].first].id, found[i][f].second});
    if (ego.id >= 0) {
      Leader l = in_path(r, r.fwd, ego, ego_fwd, ego_left, proj(r.route, n));
      // Not in the corridor yet but pulling out towards it: yield if it can still stop.
      // Pulling out, or standing in this rival's corridor: keep clear of the ego's whole swept zone.
      if ((ego.pulling_out || l.present) && r.route < static_cast<int>(conflicts_.size())) {
        const Conflict& c = conflicts_[r.route];
        const double gap = c.rival_s - (r.s + 0.5 * r.box.length);
        if (c.any && ego.route_s < c.ego_out && gap > 0 && gap <= scenario_->traffic.lookahead_m &&
            r.speed * r.speed <= 2.0 * behavior_.max_braking_mps2 * gap && (!l.present || gap < l.gap))
          l = {true, gap, 0.0};
      }
      if (l.present) obstacles.push_back({ego.id, l});
    }
    auto& noticed = noticed_;
    noticed.clear();
    Leader lead;
    for (const auto& [id, l] : obstacles) {
      double since = r.fresh ? -std::numeric_limits<double>::infinity() : t;
      for (const auto& [nid, ns] : r.noticed)
        if (nid == id) since = ns;
      noticed.push_back({id, since});
      if (t - since + 1e-9 >= behavior_.reaction_delay_s && (!lead.present || l.gap < lead.gap)) lead = l;
    }
    r.noticed.swap(noticed);  // noticed_ keeps the old list's capacity for the next rival
    r.fresh = false;
    // Parked cars and buildings never move: no reaction delay.
    for (std::size_t k = 0; k < occluders_.size(); ++k) {
      const auto& [id, box] = occluders_[k];
      Projection p = occluder_proj_[static_cast<std::size_t>(r.route) * occluders_.size() + k];
      const Leader l = in_path(r, r.fwd, {id, box, 0.0}, occluder_axes_[k].first, occluder_axes_[k].second, &p);
      if (l.present && (!lead.present || l.gap < lead.gap)) lead = l;
    }
    if (rules_.any()) {
      bool ego_blocks = false;
      if (ego.id >= 0 && ego.pulling_out && r.route < static_cast<int>(conflicts_.size())) {
        const Conflict& c = conflicts_[r.route];
        ego_blocks = c.any && ego.route_s < c.ego_out;
      }
      const Leader h = rules_.hold(i, rivals_, t, ego_blocks, behavior_);
      held[i] = h.present;
      if (h.present && (!lead.present || h.gap < lead.gap)) lead = h;
    }
    acc[i] = r.driver->acceleration(r.speed, r.desired_speed, lead, dt, rng);
  }
  // Pass 3: move, and retire rivals that left the area.
  std::size_t kept = 0;  // rivals_[0, kept) stay, in order
  for (std::size_t i = 0; i < n; ++i) {
    Rival& r = rivals_[i];
    double v1 = std::max(0.0, r.speed + acc[i] * dt);
    double s1 = r.s + 0.5 * (r.speed + v1) * dt;
    // A driver model may creep a few cm past its standstill gap: a held
    // rival's front never passes its line.
    if (held[i] && s1 > rules_.line_center_s(r) - 1e-3) {
      s1 = std::max(r.s, rules_.line_center_s(r) - 1e-3);  // 1 mm short: it stopped, not passed
      v1 = 0;
    }
    r.s = s1;
    r.accel = (v1 - r.speed) / dt;
    r.speed = v1;
    if (r.s >= routes_[r.route].length()) {
      world_->remove(r.id);
      ++pending_;
      continue;
    }
    r.box = box_at(r.route, r.s, r.fwd, r.left);
    world_->set_pose(r.id, r.box.pose);
    rules_.after_move(r, t);
    if (kept != i) rivals_[kept] = std::move(r);
    ++kept;
  }
  rivals_.erase(rivals_.begin() + static_cast<std::ptrdiff_t>(kept), rivals_.end());
  // Respawn at route entries when there is room (one try per pending rival per step).
  const double clear = scenario_->traffic.spawn_clearance_m;
  for (int k = pending_; k > 0; --k) {
    const int route = pick_route(rng);
    const double v0 = uniform(rng, behavior_.speed_min_kmh, behavior_.speed_max_kmh) / 3.6;
    Rival probe;
    const auto box = box_at(route, 0.0, probe.fwd, probe.left);
    if (!spot_free(box, ego, clear + v0 * behavior_.headway_s)) continue;
    probe.route = route;
    probe.box = box;
    double v = v0;
    for (const auto& o : rivals_) {
      const Leader l = in_path(probe, probe.fwd, {o.id, o.box, o.speed}, o.fwd, o.left);
      if (l.present && l.gap < behavior_.min_gap_m + v0 * behavior_.headway_s * 2) v = std::min(v, o.speed);
    }
    add_rival(route, 0.0, rules_.spawn_speed(route, 0.0, v, behavior_), v0);
    --pending_;
  }
}

}  // namespace efsim::agents
