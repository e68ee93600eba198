// MODIA (SPEC §2): one decision component (DC) per perceived rival, each a
// belief over the stop-uncontrolled POMDP; the ego executes the safest
// (lowest-index) action any DC wants, "go" when there is no DC, and only
// "stop" until the stop-sign rule releases it. Each DC's wish comes from a
// BeliefPolicy (QMDP, point-based, ...: planner/solver_registry.h); a policy
// that needs no belief (always-go) gets no DCs and decides alone.
#pragma once
#include <map>
#include <span>
#include <vector>

#include "planner/belief.h"
#include "planner/modia_config.h"
#include "planner/belief_policy.h"
#include "planner/pomdp.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"

namespace efsim::planner {

// The stop-sign rule as a pure function: `stopped_at_line_s` is how long the
// ego has stood still at the stop line (0 when moving or elsewhere).
bool stop_sign_released(double stopped_at_line_s, double hold_s = 1.5);

struct DcInput {
  int rival_id = -1;
  int observation = -1;  // observation index (StateTuple::index())
};

// What one DC did in a step: enough for the debug trace.
struct DcStep {
  int rival_id = -1;
  bool created = false;       // new this step: started from the uniform belief
  bool observed = false;      // false: prediction-only update (rival briefly unseen)
  int observation = -1;
  bool fallback = false;      // zero normalizer: the prediction was used
  std::vector<double> values; // the policy's value per action, on the updated belief
  Action wanted = Action::go;
};

enum class DecisionReason { stop_sign_rule, decision_component, no_dc };
const char* reason_name(DecisionReason r);  // "stop-sign rule" | "decision component" | "no DC -> go"

struct ModiaDecision {
  Action action = Action::go;          // what the ego should execute
  DecisionReason reason = DecisionReason::no_dc;
  int deciding_rival = -1;             // the DC whose (safest) wish was taken, if any
  Action planned = Action::go;         // the arbitration's result before the stop-sign rule
  std::vector<DcStep> dcs;             // in rival-id order
  std::vector<int> dropped;            // rival ids whose DC was dropped this step
};

class Modia {
 public:
  // Keeps references: model and policy must outlive the agent. Actions are
  // indices in safety order (lowest = safest); the policy must have the
  // model's actions and (when it needs beliefs) states.
  Modia(const Pomdp& model, const BeliefPolicy& policy, ModiaConfig config = {});

  // One planner step at time t (s). `applied` is the action the ego actually
  // executed since the previous step (used to update existing DCs; a new DC
  // starts uniform and is updated with its first observation). `observed`
  // holds this step's observation of every perceived rival; a known rival
  // missing from it gets a prediction-only update until it has been unseen
  // for drop_after_unseen_s, then its DC is dropped. The policy's action of
  // each DC is taken on its *updated* belief.
  ModiaDecision step(double t, Action applied, std::span<const DcInput> observed,
                     bool stop_released);

  struct Component {
    std::vector<double> belief;
    double last_seen_t = 0;
    // The policy's values on `belief`, kept while the belief stays the same
    // bits (a nearly certain DC's update is often a fixed point); empty = to compute.
    std::vector<double> values;
  };
  const std::map<int, Component>& components() const { return dcs_; }
  void reset() { dcs_.clear(); }

 private:
  const Pomdp* model_;
  const BeliefPolicy* policy_;
  ModiaConfig config_;
  BeliefUpdater updater_;
  std::map<int, Component> dcs_;
  std::vector<double> scratch_;
};

}  // namespace efsim::planner
