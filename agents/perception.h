// The ego's perception: from the simulated geometry to one planner
// observation tuple per perceived rival (SPEC §5). Visibility is the visible
// fraction of sight samples along the through road (sim::Raycaster); a rival
// is perceived when an unobstructed ray reaches it within the sensor range;
// its position and speed are measured with seeded Gaussian noise and then
// labelled: positions by progress along each vehicle's own path, blocking by
// the box in front of the ego, aggressiveness by the measured speed, line of
// sight by the visibility threshold.
#pragma once
#include <vector>

#include "agents/ego.h"
#include "agents/random.h"
#include "agents/scenario.h"
#include "agents/traffic.h"
#include "planner/stop_uncontrolled.h"
#include "sim/raycaster.h"

namespace efsim::agents {

// Where a path meets the junction box, for a vehicle of a given length.
struct JunctionSpan {
  bool crosses = false;
  double enter = 0, exit = 0;  // arc length (of the body centre) where its footprint first / last overlaps the box
};
JunctionSpan junction_span(const sim::Polyline& path, const sim::OrientedBox& junction, double length,
                           double width);

// before / at / inside / after from progress s along a path: inside while the
// footprint overlaps the box, after once past it, at from at_from on.
planner::Position position_label(double s, double at_from, const JunctionSpan& span);

planner::Aggressiveness aggressiveness_label(double speed_mps, const PerceptionSettings& p);

// The blocking box: blocking_width_m wide, blocking_length_m + gain * speed
// long, from the ego's front bumper forward.
sim::OrientedBox blocking_box(const sim::Pose2& ego_center, double ego_length, double ego_speed,
                              const PerceptionSettings& p);

// The sample points along the scenario's through lanes within sample_range_m of the junction.
std::vector<sim::Vec2> sight_samples(const Scenario& scenario);

struct PerceivedRival {
  int id = -1;
  sim::Vec2 measured_position;
  double measured_speed = 0;
  double distance = 0;      // true eye-to-centre distance
  planner::StateTuple tuple;
  int observation = -1;     // tuple.index()
};

struct Percept {
  double visibility = 0;
  bool clear_line_of_sight = false;
  planner::Position ego_position = planner::Position::before;
  std::vector<PerceivedRival> rivals;  // ascending id
  std::vector<sim::SightRay> rays;     // filled only when asked
  sim::Eye eye;
};

class Perception {
 public:
  // References must outlive the Perception.
  Perception(const Scenario& scenario, const sim::World& world, const Traffic& traffic, const Ego& ego,
             int ego_id);
  planner::Position ego_position(const Ego& ego) const;
  // Draws noise from rng in a fixed order (ascending rival id).
  Percept sense(const Ego& ego, Rng& rng, bool want_rays) const;
  sim::Eye eye(const Ego& ego) const;
  const std::vector<sim::Vec2>& samples() const { return samples_; }
  const sim::Raycaster& raycaster() const { return raycaster_; }

 private:
  const PerceptionSettings* p_;
  const Traffic* traffic_;
  int ego_id_;
  sim::Raycaster raycaster_;
  std::vector<sim::Vec2> samples_;
  JunctionSpan ego_span_;
  double ego_at_from_ = 0;
  std::vector<JunctionSpan> rival_spans_;
};

}  // namespace efsim::agents
