// The Bullet collision world behind sim::World. Every body is a btBoxShape
// (half extents length/2, width/2, height/2) centred at z = height/2, so it
// stands on the ground. Occluders are static, vehicles kinematic.
#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <btBulletCollisionCommon.h>

namespace efsim::sim {

namespace {

struct Body {
  OrientedBox box;
  double height = 0;
  BodyRole role = BodyRole::rival;
  int group = 0;  // RayMask bit of this body
  Vec2 fwd, left;  // unit axes of box.pose, cached for the ray hot path
  double radius = 0;  // half diagonal: bounding circle for distance culling
  void set_box_pose(const Pose2& p) {
    box.pose = p;
    fwd = p.forward();
    left = p.left();
  }
  double entry(Vec2 from, Vec2 to) const {
    // Most rays pass far from most boxes: a segment farther from the centre
    // than the half-diagonal (plus a margin far above rounding) misses the
    // box, which the slab test below would also answer (-1), with divisions.
    const Vec2 d = to - from, rel = box.pose.p - from;
    // The box's extent across the ray's line: a line that passes farther
    // from the centre misses the box (the separating axis normal to the
    // ray), so the slab test would answer -1 too. Both sides are |d| times a
    // distance; the margin, 1e-6 m times a lower bound of |d|, is far above
    // their rounding (about 1e-16 of |d| times the metres involved).
    const double across = std::abs(d.cross(fwd)) * (box.length / 2) + std::abs(d.cross(left)) * (box.width / 2);
    if (std::abs(d.cross(rel)) > across + 1e-6 * std::max(std::abs(d.x), std::abs(d.y))) return -1.0;
    const double len2 = d.dot(d);
    const double t = len2 > 0 ? std::clamp(rel.dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 off = rel - d * t;
    const double reach = radius + 1e-6;
    if (off.dot(off) > reach * reach) return -1.0;
    return segment_box_entry(from, to, box.pose.p, fwd, left, box.length / 2, box.width / 2);
  }
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btCollisionObject> object;
};

btTransform to_transform(const Pose2& pose, double height) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(btScalar(pose.p.x), btScalar(pose.p.y), btScalar(height / 2)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(pose.yaw)));
  return t;
}

bool is_occluder_role(BodyRole r) { return r == BodyRole::parked_car || r == BodyRole::building; }

const char* role_name(BodyRole r) {
  switch (r) {
    case BodyRole::ego: return "ego";
    case BodyRole::rival: return "rival";
    case BodyRole::parked_car: return "parked_car";
    case BodyRole::building: return "building";
  }
  return "?";
}

void check_size(const OrientedBox& box, double height) {
  auto bad = [](double v) { return !(v > 0) || !std::isfinite(v); };
  if (bad(box.length)) throw std::invalid_argument("body length must be > 0, got " + std::to_string(box.length));
  if (bad(box.width)) throw std::invalid_argument("body width must be > 0, got " + std::to_string(box.width));
  if (bad(height)) throw std::invalid_argument("body height must be > 0, got " + std::to_string(height));
  if (!std::isfinite(box.pose.p.x) || !std::isfinite(box.pose.p.y) || !std::isfinite(box.pose.yaw))
    throw std::invalid_argument("body pose is not finite");
}

}  // namespace

struct World::Impl {
  // The Bullet world is built on the first question only Bullet answers
  // (contacts(), RayMethod::bullet, a ray among more than kScanMax bodies):
  // an episode asks none, and building it (its 4096-entry pools, memset)
  // was a sixth of an episode's set-up. Until then the bodies live here only.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btCollisionWorld> world;  // null until ensure_bullet()
  std::vector<std::unique_ptr<Body>> bodies;  // index = id; null once removed
  std::vector<int> occluders;                 // alive static bodies, ascending id
  std::vector<int> alive;                     // alive bodies, ascending id

  Impl() = default;
  ~Impl() {
    // Bullet objects must leave the world before the world (and its
    // broadphase/dispatcher) go, in that order.
    if (world)
      for (auto& b : bodies)
        if (b) world->removeCollisionObject(b->object.get());
    bodies.clear();
    world.reset();
    broadphase.reset();
    dispatcher.reset();
    config.reset();
  }

  // Gives body `id` its Bullet shape and object at its current pose and adds
  // it to the Bullet world.
  void attach(int id) {
    Body& b = *bodies[static_cast<std::size_t>(id)];
    const bool is_static = b.group == RayMask::occluders;
    b.shape = std::make_unique<btBoxShape>(
        btVector3(btScalar(b.box.length / 2), btScalar(b.box.width / 2), btScalar(b.height / 2)));
    b.object = std::make_unique<btCollisionObject>();
    b.object->setCollisionShape(b.shape.get());
    b.object->setWorldTransform(to_transform(b.box.pose, b.height));
    b.object->setUserIndex(id);
    if (is_static) {
      b.object->setCollisionFlags(b.object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      // Occluders never touch each other: they only collide with vehicles.
      world->addCollisionObject(b.object.get(), RayMask::occluders, RayMask::vehicles);
    } else {
      b.object->setCollisionFlags(b.object->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      b.object->setActivationState(DISABLE_DEACTIVATION);
      world->addCollisionObject(b.object.get(), RayMask::vehicles, RayMask::all);
    }
  }

  void ensure_bullet() {
    if (world) return;
    config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    world = std::make_unique<btCollisionWorld>(dispatcher.get(), broadphase.get(), config.get());
    // set_pose refreshes the AABB of what moved; nothing else ever moves.
    world->setForceUpdateAllAabbs(false);
    for (int id : alive) attach(id);  // ascending id, as if added one by one
  }

  // A ray among few bodies tests each of them (bounding circle, then the
  // exact slab test) instead of walking Bullet's tree: the same hits, since
  // every hit lies inside the tree's (margin-padded) AABBs. Rays below the
  // ground or of zero length keep the tree (its AABB test differs there).
  bool scan(Vec2 from, Vec2 to, double z) const { return alive.size() <= kScanMax && z >= 0 && !(from == to); }
  static constexpr std::size_t kScanMax = 64;

  const Body& get(int id) const {
    if (id < 0 || id >= static_cast<int>(bodies.size()) || !bodies[id])
      throw std::out_of_range("sim::World: no body with id " + std::to_string(id));
    return *bodies[id];
  }
  Body& get(int id) { return const_cast<Body&>(static_cast<const Impl&>(*this).get(id)); }

  // Shared filter of every ray method.
  bool candidate(const Body& b, int id, double z, int mask, int ignore_a, int ignore_b) const {
    return (b.group & mask) != 0 && id != ignore_a && id != ignore_b && b.height > z;
  }
};

World::World() : impl_(std::make_unique<Impl>()) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

int World::add_body(const OrientedBox& box, double height, BodyRole role, bool is_static) {
  check_size(box, height);
  auto b = std::make_unique<Body>();
  b->box = box;
  b->set_box_pose(box.pose);
  b->radius = std::sqrt(box.length * box.length + box.width * box.width) / 2;
  b->height = height;
  b->role = role;
  b->group = is_static ? RayMask::occluders : RayMask::vehicles;
  const int id = static_cast<int>(impl_->bodies.size());
  if (is_static) {
    impl_->occluders.push_back(id);  // ids ascend: stays sorted
    ++occluder_revision_;
  }
  impl_->alive.push_back(id);
  impl_->bodies.push_back(std::move(b));
  if (impl_->world) impl_->attach(id);
  return id;
}

int World::add_occluder(const OrientedBox& box, double height, BodyRole role) {
  if (!is_occluder_role(role))
    throw std::invalid_argument(std::string("add_occluder: role must be parked_car or building, got ") +
                                role_name(role));
  return add_body(box, height, role, true);
}

int World::add_vehicle(const OrientedBox& box, double height, BodyRole role) {
  if (is_occluder_role(role))
    throw std::invalid_argument(std::string("add_vehicle: role must be ego or rival, got ") + role_name(role));
  return add_body(box, height, role, false);
}

void World::set_pose(int id, const Pose2& pose) {
  Body& b = impl_->get(id);
  if (!std::isfinite(pose.p.x) || !std::isfinite(pose.p.y) || !std::isfinite(pose.yaw))
    throw std::invalid_argument("set_pose: pose of body " + std::to_string(id) + " is not finite");
  // Bit for bit the same heading (also the sign of a zero: sin(-0) = -0).
  const bool same_yaw = pose.yaw == b.box.pose.yaw && std::signbit(pose.yaw) == std::signbit(b.box.pose.yaw);
  if (!impl_->world) {
    if (same_yaw)
      b.box.pose = pose;  // same heading: the cached axes stay
    else
      b.set_box_pose(pose);
  } else if (same_yaw) {
    // Same heading (a rival on a straight stretch): the cached axes and the
    // transform's rotation stay as they are, bit for bit; only the origin
    // moves. Saves the sin/cos of the axes and of the quaternion.
    b.box.pose = pose;
    btTransform t = b.object->getWorldTransform();
    t.setOrigin(btVector3(btScalar(pose.p.x), btScalar(pose.p.y), btScalar(b.height / 2)));
    b.object->setWorldTransform(t);
  } else {
    b.set_box_pose(pose);
    b.object->setWorldTransform(to_transform(pose, b.height));
  }
  // Bullet keeps the broadphase AABB until told: without this, rays and
  // pairs would still see the body at its old place.
  if (impl_->world) impl_->world->updateSingleAabb(b.object.get());
}

void World::remove(int id) {
  impl_->get(id);  // throws for unknown ids
  if (impl_->world) impl_->world->removeCollisionObject(impl_->bodies[id]->object.get());
  auto& alive = impl_->alive;
  alive.erase(std::lower_bound(alive.begin(), alive.end(), id));
  if (impl_->bodies[id]->group == RayMask::occluders) {
    auto& occ = impl_->occluders;
    occ.erase(std::remove(occ.begin(), occ.end(), id), occ.end());
    ++occluder_revision_;
  }
  impl_->bodies[id].reset();
}

bool World::alive(int id) const {
  return id >= 0 && id < static_cast<int>(impl_->bodies.size()) && impl_->bodies[id] != nullptr;
}
const OrientedBox& World::box(int id) const { return impl_->get(id).box; }
double World::height(int id) const { return impl_->get(id).height; }
BodyRole World::role(int id) const { return impl_->get(id).role; }

std::vector<int> World::ids() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(impl_->bodies.size()); ++i)
    if (impl_->bodies[i]) out.push_back(i);
  return out;
}

std::vector<int> World::ids(BodyRole role) const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(impl_->bodies.size()); ++i)
    if (impl_->bodies[i] && impl_->bodies[i]->role == role) out.push_back(i);
  return out;
}

std::size_t World::size() const { return impl_->alive.size(); }

// --- rays -------------------------------------------------------------------

namespace {

// Up to this many occluders, rays against occluders alone test each of them
// instead of walking the broadphase (bench_sim: BM_VisibilityRays).
constexpr std::size_t kOccluderScanMax = 32;

// Walks Bullet's DBVT broadphase along the ray and tests each candidate box
// exactly in 2D (a horizontal ray hits an upright box iff its footprint does
// and the box is taller than the ray).
struct BroadphaseRay : btBroadphaseRayCallback {
  const std::vector<std::unique_ptr<Body>>* bodies = nullptr;
  Vec2 from, to;
  double z = 0;
  int mask = 0, ignore_a = -1, ignore_b = -1;
  bool any = false;  // stop at the first hit (ray_blocked)
  double best = 2;   // entry fraction of the closest hit so far
  int best_id = -1;

  BroadphaseRay(const btVector3& f, const btVector3& t) {
    btVector3 dir = t - f;
    dir.normalize();
    for (int i = 0; i < 3; ++i) {
      m_rayDirectionInverse[i] = dir[i] == btScalar(0) ? btScalar(BT_LARGE_FLOAT) : btScalar(1) / dir[i];
      m_signs[i] = m_rayDirectionInverse[i] < 0.0;
    }
    m_lambda_max = dir.dot(t - f);
  }

  bool process(const btBroadphaseProxy* proxy) override {
    if (any && best_id >= 0) return false;
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    const int id = obj->getUserIndex();
    const Body& b = *(*bodies)[id];
    if ((b.group & mask) == 0 || id == ignore_a || id == ignore_b || !(b.height > z)) return true;
    const double t = b.entry(from, to);
    if (t >= 0 && (t < best || (t == best && id < best_id))) {
      best = t;
      best_id = id;
    }
    return true;
  }
};

// btCollisionWorld::rayTest with our filters; `any` makes Bullet stop early
// (a closest fraction of 0 ends the broadphase walk).
struct BulletRay : btCollisionWorld::ClosestRayResultCallback {
  const std::vector<std::unique_ptr<Body>>* bodies = nullptr;
  double z = 0;
  int mask = 0, ignore_a = -1, ignore_b = -1;
  bool any = false;
  BulletRay(const btVector3& f, const btVector3& t) : ClosestRayResultCallback(f, t) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    const int id = obj->getUserIndex();
    const Body& b = *(*bodies)[id];
    return (b.group & mask) != 0 && id != ignore_a && id != ignore_b && b.height > z;
  }
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool normal_in_world) override {
    const btScalar f = ClosestRayResultCallback::addSingleResult(r, normal_in_world);
    if (any) m_closestHitFraction = 0;
    return f;
  }
};

}  // namespace

RayHit World::ray_test(Vec2 from, Vec2 to, double z, int mask, int ignore_a, int ignore_b) const {
  RayHit hit;
  double frac = 2;
  int id = -1;
  switch (ray_method_) {
    case RayMethod::broadphase_analytic: {
      if (impl_->scan(from, to, z)) {
        // Ascending id with a strict `<`: ties go to the lowest id, as in the tree walk.
        for (int i : impl_->alive) {
          const Body& b = *impl_->bodies[static_cast<std::size_t>(i)];
          if (!impl_->candidate(b, i, z, mask, ignore_a, ignore_b)) continue;
          const double e = b.entry(from, to);
          if (e >= 0 && e < frac) frac = e, id = i;
        }
        break;
      }
      impl_->ensure_bullet();
      const btVector3 f(btScalar(from.x), btScalar(from.y), btScalar(z)), t(btScalar(to.x), btScalar(to.y), btScalar(z));
      BroadphaseRay cb(f, t);
      cb.bodies = &impl_->bodies;
      cb.from = from, cb.to = to, cb.z = z, cb.mask = mask, cb.ignore_a = ignore_a, cb.ignore_b = ignore_b;
      impl_->broadphase->rayTest(f, t, cb);
      frac = cb.best, id = cb.best_id;
      break;
    }
    case RayMethod::bullet: {
      impl_->ensure_bullet();
      const btVector3 f(btScalar(from.x), btScalar(from.y), btScalar(z)), t(btScalar(to.x), btScalar(to.y), btScalar(z));
      BulletRay cb(f, t);
      cb.bodies = &impl_->bodies;
      cb.z = z, cb.mask = mask, cb.ignore_a = ignore_a, cb.ignore_b = ignore_b;
      impl_->world->rayTest(f, t, cb);
      if (cb.hasHit()) frac = cb.m_closestHitFraction, id = cb.m_collisionObject->getUserIndex();
      break;
    }
    case RayMethod::brute_force: {
      for (int i = 0; i < static_cast<int>(impl_->bodies.size()); ++i) {
        const auto& b = impl_->bodies[i];
        if (!b || !impl_->candidate(*b, i, z, mask, ignore_a, ignore_b)) continue;
        const double e = b->entry(from, to);
        if (e >= 0 && e < frac) frac = e, id = i;
      }
      break;
    }
  }
  if (id >= 0) {
    hit.hit = true;
    hit.id = id;
    hit.fraction = frac;
    hit.point = from + (to - from) * frac;
  } else {
    hit.point = to;
  }
  return hit;
}

bool World::ray_blocked(Vec2 from, Vec2 to, double z, int mask, int ignore_a, int ignore_b, int* hint) const {
  // The blocker of this ray last time usually still blocks it (a car stays
  // behind the same building): one exact test instead of a tree walk. Any
  // blocker proves "blocked", so the answer does not depend on the hint.
  if (hint && *hint >= 0 && alive(*hint)) {
    const Body& b = *impl_->bodies[*hint];
    if (impl_->candidate(b, *hint, z, mask, ignore_a, ignore_b) && b.entry(from, to) >= 0) return true;
  }
  const int found = first_blocker(from, to, z, mask, ignore_a, ignore_b);
  if (hint) *hint = found;
  return found >= 0;
}

int World::first_blocker(Vec2 from, Vec2 to, double z, int mask, int ignore_a, int ignore_b) const {
  switch (ray_method_) {
    case RayMethod::broadphase_analytic: {
      // Sight rays see occluders only, and a world has a few of them (8 in
      // the T-junction's no-visibility environments, none in the others):
      // the exact test against each beats walking the broadphase tree, which
      // also holds every vehicle. Same answer: a blocker is a blocker.
      if (mask == RayMask::occluders && impl_->occluders.size() <= kOccluderScanMax) {
        for (int i : impl_->occluders) {
          const Body& b = *impl_->bodies[static_cast<std::size_t>(i)];
          if (impl_->candidate(b, i, z, mask, ignore_a, ignore_b) && b.entry(from, to) >= 0) return i;
        }
        return -1;
      }
      if (impl_->scan(from, to, z)) {
        for (int i : impl_->alive) {
          const Body& b = *impl_->bodies[static_cast<std::size_t>(i)];
          if (impl_->candidate(b, i, z, mask, ignore_a, ignore_b) && b.entry(from, to) >= 0) return i;
        }
        return -1;
      }
      impl_->ensure_bullet();
      const btVector3 f(btScalar(from.x), btScalar(from.y), btScalar(z)), t(btScalar(to.x), btScalar(to.y), btScalar(z));
      BroadphaseRay cb(f, t);
      cb.bodies = &impl_->bodies;
      cb.from = from, cb.to = to, cb.z = z, cb.mask = mask, cb.ignore_a = ignore_a, cb.ignore_b = ignore_b;
      cb.any = true;
      impl_->broadphase->rayTest(f, t, cb);
      return cb.best_id;
    }
    case RayMethod::bullet: {
      impl_->ensure_bullet();
      const btVector3 f(btScalar(from.x), btScalar(from.y), btScalar(z)), t(btScalar(to.x), btScalar(to.y), btScalar(z));
      BulletRay cb(f, t);
      cb.bodies = &impl_->bodies;
      cb.z = z, cb.mask = mask, cb.ignore_a = ignore_a, cb.ignore_b = ignore_b;
      cb.any = true;
      impl_->world->rayTest(f, t, cb);
      return cb.hasHit() ? cb.m_collisionObject->getUserIndex() : -1;
    }
    case RayMethod::brute_force:
      for (int i = 0; i < static_cast<int>(impl_->bodies.size()); ++i) {
        const auto& b = impl_->bodies[i];
        if (b && impl_->candidate(*b, i, z, mask, ignore_a, ignore_b) && b->entry(from, to) >= 0) return i;
      }
      return -1;
  }
  return -1;
}

// --- contacts and distances -------------------------------------------------

std::vector<Contact> World::contacts() {
  impl_->ensure_bullet();
  impl_->world->performDiscreteCollisionDetection();
  std::vector<Contact> out;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* man = d->getManifoldByIndexInternal(m);
    double depth = -1;
    for (int k = 0; k < man->getNumContacts(); ++k) {
      const double dist = man->getContactPoint(k).getDistance();
      if (dist <= 0) depth = std::max(depth, -dist);
    }
    if (depth < 0) continue;
    int a = man->getBody0()->getUserIndex(), b = man->getBody1()->getUserIndex();
    if (a > b) std::swap(a, b);
    out.push_back({a, b, impl_->get(a).role, impl_->get(b).role, depth});
  }
  std::sort(out.begin(), out.end(), [](const Contact& x, const Contact& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  out.erase(std::unique(out.begin(), out.end(), [](const Contact& x, const Contact& y) {
              return x.a == y.a && x.b == y.b;
            }),
            out.end());
  return out;
}

Nearest World::nearest_center(int from, BodyRole role) const {
  const Vec2 c = impl_->get(from).box.pose.p;
  Nearest n;
  for (int i = 0; i < static_cast<int>(impl_->bodies.size()); ++i) {
    const auto& b = impl_->bodies[i];
    if (!b || i == from || b->role != role) continue;
    const Vec2 dc = b->box.pose.p - c;
    const double d = std::sqrt(dc.dot(dc));
    if (d < n.distance) n = {i, d};
  }
  return n;
}

Nearest World::nearest_gap(int from, BodyRole role) const {
  const Body& me = impl_->get(from);
  Nearest n;
  for (int i = 0; i < static_cast<int>(impl_->bodies.size()); ++i) {
    const auto& b = impl_->bodies[i];
    if (!b || i == from || b->role != role) continue;
    // Bounding circles give a lower bound on the gap: skip the exact test
    // for bodies that cannot beat the best so far.
    const Vec2 dc = b->box.pose.p - me.box.pose.p;
    const double lower = std::sqrt(dc.dot(dc)) - me.radius - b->radius;
    if (lower >= n.distance) continue;
    const double d = gap(me.box, b->box);
    if (d < n.distance) n = {i, d};
  }
  return n;
}

namespace {
// Snapshots of the live bodies, all of them or those of one role.
template <class Bodies>
std::vector<BodySnapshot> snapshots(const Bodies& bodies, const BodyRole* role) {
  std::vector<BodySnapshot> out;
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i) {
    const auto& b = bodies[i];
    if (!b || (role && b->role != *role)) continue;
    BodySnapshot s;
    s.id = i;
    s.role = b->role;
    s.box = b->box;
    s.height = b->height;
    out.push_back(s);
  }
  return out;
}
}  // namespace

std::vector<BodySnapshot> World::bodies(BodyRole role) const { return snapshots(impl_->bodies, &role); }

std::vector<BodySnapshot> World::bodies() const { return snapshots(impl_->bodies, nullptr); }

}  // namespace efsim::sim
