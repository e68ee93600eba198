// The closed-loop episode runner (see episode.h).
#include "agents/episode.h"

#include <stdexcept>

#include "agents/episode_stepper.h"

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

std::string collision_text(const Collision& c) {
  return c.vehicle + " " + std::to_string(c.vehicle_id) + " hit " + c.hit + " " + std::to_string(c.hit_id);
}

std::string outcome_text(const EpisodeResult& r) {
  std::string out = outcome_name(r.outcome);
  if (r.outcome == Outcome::collision) out += " (" + collision_text(r.collision) + ")";
  return out;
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

// The loop of one episode; the step itself (observe → decide → advance) is
// EpisodeStepper's, so a step-wise caller gets the same bytes.
EpisodeResult run_episode(const Scenario& sc, const EnvSelection& env, std::uint64_t seed,
                          const planner::Pomdp& model, const planner::BeliefPolicy& policy,
                          const EpisodeOptions& options, StepObserver* observer) {
  EpisodeStepper stepper(sc, env, seed, model, policy, options, observer);
  while (!stepper.done()) stepper.advance(stepper.policy_action());
  return stepper.take_result();
}

}  // namespace efsim::agents
