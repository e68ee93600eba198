// The planner debug trace: one record per planner step of an episode, saying
// what the ego did, which rule or decision component (DC) decided it, and for
// every DC what it observed, believed (marginals, top states), valued (b·α per
// action) and wanted. TraceRecorder is the agents::StepObserver that builds
// the records; to_json / parse_trace turn them into JSON Lines and back.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/episode.h"
#include "planner/belief_summary.h"
#include "planner/stop_uncontrolled.h"

namespace efsim::debug {

// Who decided the applied action.
struct DecidedBy {
  planner::DecisionReason reason = planner::DecisionReason::no_dc;
  int rival = -1;  // the deciding DC's rival id when reason == decision_component
  bool operator==(const DecidedBy&) const = default;
};

struct DcTrace {
  int rival = -1;
  bool perceived = false;  // observed this step (false: prediction-only update)
  bool created = false;    // new this step (started from the uniform belief)
  // (factor, value) of this step's observation; nullopt when unseen.
  std::optional<std::vector<std::pair<std::string, std::string>>> observation;
  std::vector<planner::FactorMarginal> marginals;  // of the updated belief
  std::vector<planner::StateProbability> top;      // the 3 most likely states
  std::array<double, planner::kNumActions> values{};  // b·alpha: stop, edge, go
  planner::Action wanted = planner::Action::go;
  bool fallback = false;   // zero normalizer: the prediction was used
};

struct TraceStep {
  int step = 0;
  double t = 0;  // s, time of the decision (start of the step)
  // The ego after executing this step's action (as trace.csv's row at t + dt).
  double x = 0, y = 0, yaw = 0, speed = 0;
  std::string position;  // the ego's position label this step: before | at | inside | after
  planner::Action applied = planner::Action::stop;
  planner::Action planned = planner::Action::go;  // the DCs' arbitration before the stop-sign rule
  DecidedBy decided_by;
  double visibility = 0;
  bool released = false;   // stop-sign rule released before this step
  std::vector<DcTrace> dcs;  // rival-id order
  std::vector<int> dropped;  // rival ids whose DC was dropped this step
};

// The DC that decided `action` under MODIA's rule: among the DCs whose wanted
// action equals `action`, the first in rival-id order (the list is sorted);
// -1 when none wants it.
int deciding_dc(const std::vector<DcTrace>& dcs, planner::Action action);

// Builds the record of one step (the model's states must be the
// stop-uncontrolled space's 192). Throws std::invalid_argument when the
// view is incomplete or MODIA's deciding rival disagrees with deciding_dc.
TraceStep trace_step(const agents::StepView& view);

// Fixed key order: t, step, ego {x, y, yaw, speed, position, applied, planned,
// decided_by}, visibility, released, dcs [{rival, perceived, created,
// observation, belief {marginals, top}, values {stop, edge, go}, wanted,
// fallback}], dropped. decided_by is "stop-sign rule", "no DC -> go" or
// {"dc": rival}. Numbers are printed round-trippably by nlohmann::json.
nlohmann::ordered_json to_json(const TraceStep& s);
// One JSON Lines line (no newline).
std::string trace_line(const TraceStep& s);

// Reads a trace back. Throws std::runtime_error "SOURCE:LINE: message" for
// a malformed line, a missing field or a field of the wrong type or value;
// blank lines are skipped; a trace with no step is an error.
std::vector<TraceStep> parse_trace(const std::string& text, const std::string& source);
std::vector<TraceStep> read_trace(const std::string& path);

// Records every step of an episode.
class TraceRecorder : public agents::StepObserver {
 public:
  void on_step(const agents::StepView& view) override { steps_.push_back(trace_step(view)); }
  const std::vector<TraceStep>& steps() const { return steps_; }
  std::string jsonl() const;  // one line per step, each ending in '\n'

 private:
  std::vector<TraceStep> steps_;
};

}  // namespace efsim::debug
