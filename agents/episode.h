// One closed-loop episode (SPEC §5): traffic, perception, MODIA (or the
// always-go baseline) and the ego, every 0.05 s until the goal, a collision,
// a deadlock or the time limit. A pure function of (scenario, env, seed,
// model): one std::mt19937_64 seeded from (seed, env name), nothing global.
// Step by step: agents/episode_stepper.h (run_episode loops over it).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "agents/exploration.h"
#include "agents/perception.h"
#include "agents/scenario.h"
#include "agents/traffic.h"
#include "planner/belief_policy.h"
#include "planner/history.h"
#include "planner/modia.h"
#include "planner/pomdp.h"
#include "planner/qmdp.h"
#include "sim/kinematic_bicycle.h"
#include "sim/snapshot.h"

namespace efsim::agents {

enum class Outcome { goal, collision, deadlock, timeout };
const char* outcome_name(Outcome o);  // "goal" | "collision" | "deadlock" | "timeout"

enum class EgoPolicy { modia, always_go };
EgoPolicy parse_ego_policy(const std::string& name);  // "modia" | "always-go"; throws std::invalid_argument
const char* ego_policy_name(EgoPolicy p);

struct EpisodeMetrics {
  double min_distance = 0;    // m, centre-to-centre, ego to the nearest rival, over the episode
  double collision_risk = 0;  // 1 / max(min_distance, 1 cm) (0 with no rival ever)
  double discomfort = 0;      // ∫|a| dt of the ego, m/s
  double time_taken = 0;      // s, release at the stop sign -> goal (or -> episode end)
  double total_time = 0;      // s
  int collisions = 0;         // collision events (the episode ends at the first)
  // Conflict safety (agents/conflict_metrics.h) against rivals whose path
  // crosses or joins the ego's; capped at ConflictSettings::cap_s (10 s).
  double min_ttc = 0;         // s, minimum time-to-collision
  double min_pet = 0;         // s, minimum post-encroachment time
  int conflict_rivals = 0;    // crossing rivals with a TTC below the cap
};

// One row of trace.csv.
struct TraceRow {
  double t = 0, x = 0, y = 0, yaw = 0, speed = 0, accel = 0;
  planner::Position ego_pos = planner::Position::before;
  planner::Action action = planner::Action::stop;  // applied in this step
  double visibility = 0;
  int num_dcs = 0;
  double nearest_rival_distance = 0;  // centre-to-centre; inf when there is no rival
};

// What an episode that ended in a collision ran into (issue 12: occluders
// are solid). `vehicle` hit `hit`: the ego a rival, the ego a parked car or
// building, or a rival a parked car or building (that also ends the episode).
struct Collision {
  std::string vehicle;  // "ego" | "rival"
  int vehicle_id = -1;  // sim::World body id
  std::string hit;      // "rival" | "parked_car" | "building"
  int hit_id = -1;      // sim::World body id
};
std::string collision_text(const Collision& c);  // e.g. "ego 1 hit parked_car 0"

struct EpisodeResult {
  std::string env;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::timeout;
  Collision collision;  // set when outcome == collision
  EpisodeMetrics metrics;
  planner::EpisodeHistory history;
  std::vector<TraceRow> trace;
};
// outcome_name, and for a collision what was hit: "collision (ego 1 hit parked_car 0)".
std::string outcome_text(const EpisodeResult& r);

struct EpisodeOptions {
  // modia: MODIA over the policy passed to run_episode; always-go: that
  // policy is replaced by planner::ConstantPolicy(go) (no DCs).
  EgoPolicy policy = EgoPolicy::modia;
  bool record_rays = false;  // fill StepView::snapshot.rays (costs a little)
  Exploration exploration;   // training only: ε-random planner actions (agents/exploration.h)
};

// Everything an observer may want to see of one step.
struct StepView {
  int step = 0;
  double t = 0;                              // time at the start of the step
  const sim::StaticScene* scene = nullptr;   // never changes during an episode
  bool first = false;                        // the first step (scene worth copying once)
  const sim::Snapshot* snapshot = nullptr;   // vehicles (ego first), sight rays, visibility
  const sim::BicycleState* ego = nullptr;
  planner::Position ego_position = planner::Position::before;
  const Percept* percept = nullptr;          // perceived rivals with their tuples
  const planner::ModiaDecision* decision = nullptr;  // every DC's observation/values/wanted action
  const std::map<int, planner::Modia::Component>* components = nullptr;  // beliefs after the update
  bool released = false;                     // stop-sign rule released before this step
  bool planner_step = true;                  // MODIA decided at this step (every <modia decision_period_s>);
                                             // otherwise percept/decision are the last planner step's
  planner::Action applied = planner::Action::stop;  // what the ego actually did this step
  const Traffic* traffic = nullptr;          // rivals after the step (routes, progress, what they react to)
  // The rival whose box overlaps the ego's after this step, -1 = none. When
  // set, this is the last step (the episode ends in a collision), so an
  // observer can mark it and render the colliding step itself.
  int collided_with = -1;
};

struct StepObserver {
  virtual ~StepObserver() = default;
  virtual void on_step(const StepView& view) = 0;
};

sim::StaticScene static_scene(const Scenario& scenario, const std::string& visibility);

EpisodeResult run_episode(const Scenario& scenario, const EnvSelection& env, std::uint64_t seed,
                          const planner::Pomdp& model, const planner::BeliefPolicy& policy,
                          const EpisodeOptions& options = {}, StepObserver* observer = nullptr);

}  // namespace efsim::agents
