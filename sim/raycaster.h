// Sight lines from the ego driver's eye: how much of the through road the ego
// can see (visibility) and which rivals it can see (detection). All rays are
// horizontal at the eye height: a road sample point counts as visible when a
// car-height object standing there could be seen.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "sim/snapshot.h"
#include "sim/world.h"

namespace efsim::sim {

struct RaycasterParams {
  double detection_range = 50.0;   // m, eye to a rival's box centre (the consideration radius)
  // Default false: visibility measures the CORNER (the environment's ψ1),
  // so only parked cars and buildings hide the road; rivals do not.
  bool vehicles_block_visibility = false;
  double corner_inset = 0.1;       // m, detection rays aim this far inside a rival's corners
  // Default true: when only occluders block sight (above), an eye that has
  // not moved since the last call sees what it saw then (occluders never
  // move; World::occluder_revision tells when one is added or removed), so
  // visibility() returns that without casting. False: always cast (bench_sim
  // measures the rays).
  bool reuse_static_visibility = true;
  void validate() const;           // throws std::invalid_argument naming the field
};

struct Eye {
  Vec2 p;          // driver's eye in the plane
  double z = 1.2;  // m above ground
  int self = -1;   // the ego's body id (never blocks its own rays), -1 = none
};

struct Visibility {
  double fraction = 0;  // visible samples / samples (0 when there are no samples)
  int visible = 0, total = 0;
};

// Keeps, per sight sample and per detection aim, the body that blocked the
// ray last time and tests it first (exact: any blocker proves a ray
// blocked). That cache makes a Raycaster single-threaded: use one per
// episode / thread, like the World it reads.
class Raycaster {
 public:
  explicit Raycaster(const World& world, RaycasterParams params = {});
  const RaycasterParams& params() const { return params_; }

  // One ray per sample point. If `rays` is non-null it is cleared and filled
  // with one SightRay per sample (hit = first blocker), for drawing.
  Visibility visibility(const Eye& eye, std::span<const Vec2> samples,
                        std::vector<SightRay>* rays = nullptr) const;

  // Is body `target` perceived: within range, and at least one of the rays to
  // its centre then its four (inset) corners is clear of occluders and other
  // vehicles. Stops at the first clear ray. `ray` (optional) gets the clear
  // ray, or the last blocked one (left untouched when out of range).
  bool perceives(const Eye& eye, int target, SightRay* ray = nullptr) const;
  // All alive rivals perceived, ascending id.
  std::vector<int> perceived_rivals(const Eye& eye) const;

  // Rays cast since construction (for benchmarks: cost per ray).
  long long rays_cast() const { return rays_cast_; }

 private:
  const World* world_;
  RaycasterParams params_;
  mutable long long rays_cast_ = 0;
  mutable std::vector<int> sample_hint_;  // per sample index
  mutable std::vector<int> aim_hint_;     // per (target id, aim) = 5 * id + aim
  // The last visibility() answer and what it was asked (reuse_static_visibility).
  struct LastVisibility {
    bool valid = false;
    Eye eye;
    std::vector<Vec2> samples;
    std::uint64_t occluder_revision = 0;
    Visibility result;
  };
  mutable LastVisibility last_;
};

}  // namespace efsim::sim
