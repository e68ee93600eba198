// One closed-loop episode as an object, one 0.05 s step at a time, so that a
// caller (run_episode, the Python Env, a tool) can look at what the ego
// perceives and choose its action. A step has three phases, always in this
// order, and they draw from the episode's one RNG in the same order as
// run_episode does, so any caller reproduces its bytes:
//   observe()         sensing: traffic + occluders -> Percept (noisy tuples)
//   decide()          the built-in policy on that percept (MODIA or always-go);
//                     optional: an external agent skips it and picks an action
//   advance(action)   act + world: the ego executes the action, traffic moves,
//                     metrics, history and trace grow, the end test runs.
// The policy slot is decide(): MODIA asks the planner::BeliefPolicy it was
// given (QMDP, point-based: planner/solver_registry.h); EpisodeOptions::policy
// = always-go swaps in planner::ConstantPolicy (go) once, at construction.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>

#include "agents/episode.h"

namespace efsim::agents {

class EpisodeStepper {
 public:
  // Sets up the world, the ego and the initial traffic (episode_rng(seed,
  // env.name)). References must outlive the stepper. Throws
  // std::invalid_argument when the ego route misses the stop line.
  EpisodeStepper(const Scenario& scenario, const EnvSelection& env, std::uint64_t seed,
                 const planner::Pomdp& model, const planner::BeliefPolicy& policy,
                 const EpisodeOptions& options = {}, StepObserver* observer = nullptr);
  ~EpisodeStepper();
  EpisodeStepper(EpisodeStepper&&) noexcept;
  EpisodeStepper& operator=(EpisodeStepper&&) noexcept;

  // True once the episode has ended (goal, collision, deadlock, time limit).
  bool done() const;
  int step_index() const;  // steps advanced so far
  double time() const;     // s, at the start of the current step

  // What the ego perceives at the start of the current step. Senses once per
  // step (the first call draws the noise; later calls return the same).
  // Throws std::logic_error when done().
  const Percept& observe();
  // The built-in policy's decision for the current step (observes first if
  // needed). MODIA updates its DCs once per step; later calls return the same.
  const planner::ModiaDecision& decide();
  // The action the built-in policy executes this step: decide()'s action, or
  // a random one when training exploration (EpisodeOptions::exploration)
  // fires. Between planner steps (<modia decision_period_s>) decide() and
  // this hold the last planner step's choice.
  planner::Action policy_action();
  // Executes `wanted` (the ego may still hold it back: stop-sign rule, car
  // ahead) and moves the world one step; returns the action actually applied.
  // Throws std::logic_error when done().
  planner::Action advance(planner::Action wanted);

  // Views of the current state (valid until the next call that changes it).
  const Percept* last_percept() const;  // the percept of the last observe(), nullptr before
  const std::map<int, planner::Modia::Component>& components() const;  // MODIA's DCs
  const sim::BicycleState& ego_state() const;
  bool released() const;  // the stop-sign rule has released the ego
  const Traffic& traffic() const;
  sim::Snapshot snapshot() const;  // ego first, then rivals; rays/visibility of the last percept
  const sim::StaticScene& scene() const;

  // The result so far (metrics final once done()).
  const EpisodeResult& result() const;
  EpisodeResult take_result();  // moves the result out; the stepper is then spent

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace efsim::agents
