// Visibility and detection rays over sim::World (see raycaster.h).
#include "sim/raycaster.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace efsim::sim {

void RaycasterParams::validate() const {
  if (!(detection_range > 0) || !std::isfinite(detection_range))
    throw std::invalid_argument("RaycasterParams.detection_range must be > 0, got " + std::to_string(detection_range));
  if (!(corner_inset >= 0) || !std::isfinite(corner_inset))
    throw std::invalid_argument("RaycasterParams.corner_inset must be >= 0, got " + std::to_string(corner_inset));
}

Raycaster::Raycaster(const World& world, RaycasterParams params) : world_(&world), params_(params) {
  params_.validate();
}

Visibility Raycaster::visibility(const Eye& eye, std::span<const Vec2> samples, std::vector<SightRay>* rays) const {
  const int mask = params_.vehicles_block_visibility ? RayMask::all : RayMask::occluders;
  // Same eye, same samples, same occluders: the same answer (exact
  // comparisons; a NaN never matches). Half an episode is spent standing at
  // the stop line or waiting for a gap.
  const bool reusable = !rays && params_.reuse_static_visibility && mask == RayMask::occluders;
  if (reusable && last_.valid && last_.eye.p.x == eye.p.x && last_.eye.p.y == eye.p.y && last_.eye.z == eye.z &&
      last_.eye.self == eye.self && last_.occluder_revision == world_->occluder_revision() &&
      std::equal(samples.begin(), samples.end(), last_.samples.begin(), last_.samples.end(),
                 [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }))
    return last_.result;
  Visibility v;
  v.total = static_cast<int>(samples.size());
  if (rays) {
    rays->clear();
    rays->reserve(samples.size());
  }
  if (sample_hint_.size() != samples.size()) sample_hint_.assign(samples.size(), -1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Vec2 q = samples[i];
    bool blocked;
    if (rays) {  // drawing needs the first hit, not just any
      const RayHit h = world_->ray_test(eye.p, q, eye.z, mask, eye.self);
      blocked = h.hit;
      sample_hint_[i] = h.id;
      rays->push_back({eye.p, q, blocked, h.point});
    } else {
      blocked = world_->ray_blocked(eye.p, q, eye.z, mask, eye.self, -1, &sample_hint_[i]);
    }
    v.visible += blocked ? 0 : 1;
  }
  rays_cast_ += v.total;
  v.fraction = v.total > 0 ? static_cast<double>(v.visible) / v.total : 0.0;
  if (reusable) {
    last_.valid = true;
    last_.eye = eye;
    last_.samples.assign(samples.begin(), samples.end());
    last_.occluder_revision = world_->occluder_revision();
    last_.result = v;
  }
  return v;
}

bool Raycaster::perceives(const Eye& eye, int target, SightRay* ray) const {
  const OrientedBox& b = world_->box(target);
  const Vec2 d = b.pose.p - eye.p;
  if (d.dot(d) > params_.detection_range * params_.detection_range) return false;
  if (aim_hint_.size() < 5 * static_cast<std::size_t>(target) + 5) aim_hint_.resize(5 * static_cast<std::size_t>(target) + 5, -1);
  // Aim at the centre first (the usual clear case), then the corners pulled
  // inside the box so a ray does not graze a neighbour sharing the edge.
  const double hx = std::max(0.0, b.length / 2 - params_.corner_inset);
  const double hy = std::max(0.0, b.width / 2 - params_.corner_inset);
  const Vec2 f = b.pose.forward(), l = b.pose.left(), c = b.pose.p;
  const Vec2 aims[5] = {c, c + f * hx + l * hy, c - f * hx + l * hy, c - f * hx - l * hy, c + f * hx - l * hy};
  for (int k = 0; k < 5; ++k) {
    const Vec2 q = aims[k];
    int& hint = aim_hint_[5 * static_cast<std::size_t>(target) + k];
    ++rays_cast_;
    if (ray) {
      const RayHit h = world_->ray_test(eye.p, q, eye.z, RayMask::all, eye.self, target);
      hint = h.id;
      *ray = {eye.p, q, h.hit, h.point};
      if (!h.hit) return true;
    } else if (!world_->ray_blocked(eye.p, q, eye.z, RayMask::all, eye.self, target, &hint)) {
      return true;
    }
  }
  return false;
}

std::vector<int> Raycaster::perceived_rivals(const Eye& eye) const {
  std::vector<int> out;
  for (int id : world_->ids(BodyRole::rival))
    if (perceives(eye, id)) out.push_back(id);
  return out;
}

}  // namespace efsim::sim
