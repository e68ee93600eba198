// The collision world: every car, parked car and building as a box extruded
// from the ground (z = 0) to its height, held in a Bullet btCollisionWorld.
// Occluders are static, vehicles kinematic (moved with set_pose each step).
// Answers the physical questions of an episode: which bodies touch
// (contacts), what a horizontal ray at height z hits first (ray_test), how
// close the ego came to a rival. Bullet types stay inside world.cpp.
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "sim/geometry.h"
#include "sim/snapshot.h"

namespace efsim::sim {

// Collision filter groups: a ray (or pair test) names which groups can stop it.
struct RayMask {
  static constexpr int occluders = 1;  // parked cars and buildings
  static constexpr int vehicles = 2;   // ego and rivals
  static constexpr int all = occluders | vehicles;
};

// How ray_test finds the first hit (all give the same answer; see bench_sim).
enum class RayMethod {
  broadphase_analytic,  // default: exact 2D slab test per candidate; candidates from Bullet's DBVT
                        // broadphase ray walk above 64 bodies, else every body (see world.cpp)
  bullet,               // btCollisionWorld::rayTest (GJK/subsimplex convex cast per candidate)
  brute_force,          // exact 2D slab test against every body (no Bullet)
};

struct RayHit {
  bool hit = false;
  int id = -1;          // the body hit first
  Vec2 point;           // where (on the ray, in the plane)
  double fraction = 1;  // along from->to, in [0, 1]
};

struct Contact {
  int a = -1, b = -1;  // body ids, a < b
  BodyRole role_a = BodyRole::rival, role_b = BodyRole::rival;
  double depth = 0;    // penetration depth (>= 0) reported by Bullet's narrowphase
};

// Closest body of a role to a reference body, by one distance measure.
struct Nearest {
  int id = -1;  // -1 when there is no body of that role
  double distance = std::numeric_limits<double>::infinity();
};

class World {
 public:
  World();
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Static body; role must be parked_car or building. Returns its id (ids are
  // never reused within a World). Throws std::invalid_argument on bad sizes.
  int add_occluder(const OrientedBox& box, double height, BodyRole role);
  // Kinematic body; role must be ego or rival.
  int add_vehicle(const OrientedBox& box, double height, BodyRole role);
  // Moves a body (keeps its size) and refreshes its broadphase AABB so the
  // next ray_test / contacts() see it at the new place (the Bullet world
  // itself is built on the first question that needs it: see world.cpp).
  void set_pose(int id, const Pose2& pose);
  void remove(int id);

  bool alive(int id) const;
  const OrientedBox& box(int id) const;  // throws std::out_of_range for a dead/unknown id
  double height(int id) const;
  BodyRole role(int id) const;
  std::vector<int> ids() const;                // alive ids, ascending
  std::vector<int> ids(BodyRole role) const;   // alive ids of one role, ascending
  std::size_t size() const;                    // alive bodies

  // First body hit by the horizontal segment from->to at height z among the
  // groups in `mask`, skipping ignore_a / ignore_b (-1 = none). A body blocks
  // only if its height exceeds z.
  RayHit ray_test(Vec2 from, Vec2 to, double z, int mask, int ignore_a = -1, int ignore_b = -1) const;
  // True if anything (as above) lies between from and to (early exit).
  // `hint` (optional, in/out): a body id to test first, set to the blocker
  // found (or -1); the answer is the same with or without it.
  bool ray_blocked(Vec2 from, Vec2 to, double z, int mask, int ignore_a = -1, int ignore_b = -1,
                   int* hint = nullptr) const;
  void set_ray_method(RayMethod m) { ray_method_ = m; }
  // Changes whenever an occluder is added or removed (occluders never move):
  // what rays against occluders alone see depends on nothing else.
  std::uint64_t occluder_revision() const { return occluder_revision_; }
  RayMethod ray_method() const { return ray_method_; }

  // Overlapping pairs found by Bullet's narrowphase (manifold points with
  // distance <= 0): vehicle-vehicle and vehicle-occluder, never
  // occluder-occluder. Sorted by (a, b).
  std::vector<Contact> contacts();

  // Nearest body of `role` to body `from`: by centre-to-centre distance (the
  // paper's code) or by footprint gap (0 when touching).
  Nearest nearest_center(int from, BodyRole role) const;
  Nearest nearest_gap(int from, BodyRole role) const;

  // Plain-data pictures of the bodies of one role (render / traces).
  std::vector<BodySnapshot> bodies(BodyRole role) const;
  std::vector<BodySnapshot> bodies() const;  // all alive bodies, ascending id

 private:
  struct Impl;
  int add_body(const OrientedBox& box, double height, BodyRole role, bool is_static);
  int first_blocker(Vec2 from, Vec2 to, double z, int mask, int ignore_a, int ignore_b) const;
  std::unique_ptr<Impl> impl_;
  RayMethod ray_method_ = RayMethod::broadphase_analytic;
  std::uint64_t occluder_revision_ = 0;
};

}  // namespace efsim::sim
