// The planner debug trace: one record per planner step of an episode, saying
// what the ego did, which rule or decision component (DC) decided it, and for
// every DC what it observed, believed (marginals, top states), valued (b·α per
// action) and wanted. TraceRecorder is the agents::StepObserver that builds
// the records; to_json / parse_trace turn them into JSON Lines and back.
//
// Trace format version 2 (written since efsim view): the first line is a
// header {"efsim_trace": 2, world, env, seed, policy, model, outcome, [collision],
// total_time, dt, stop_hold_s, geometry {...}} ("collision": what was hit, only
// when the outcome is one) with the static scene (lanes, stop line,
// junction box, occluders, ego route and size, sight sample points), and
// every step line also carries the ground truth the viewer draws: "rivals"
// (true poses, sizes, speeds, behaviors after the step), "eye" (the ego's
// eye when it sensed) and "sight" (one '1' visible / '0' hidden per sight
// sample). Version 1 traces (no header, no truth) still parse, and efsim
// explain reads both: the accounts use only the version-1 fields.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/episode.h"
#include "planner/belief_summary.h"
#include "planner/stop_uncontrolled.h"
#include "sim/snapshot.h"

namespace efsim::debug {

inline constexpr int kTraceVersion = 2;  // the version trace_header_line writes

// A rival as it really was (not as perceived), after the step.
struct RivalTruth {
  int id = -1;
  double x = 0, y = 0, yaw = 0;  // m, m, rad: centre of the footprint
  double length = 0, width = 0;  // m
  double speed = 0;              // m/s
  std::string behavior;          // the behavior preset's name (world file)
  bool perceived = false;        // seen by the ego this step
  bool operator==(const RivalTruth&) const = default;
};

struct TraceOccluder {
  std::string role;  // parked_car | building
  sim::OrientedBox box;
  double height = 0;  // m
};

// The static scene of a traced episode (version 2 header).
struct TraceGeometry {
  std::vector<sim::LaneSnapshot> lanes;
  sim::Vec2 stop_line_a, stop_line_b;
  sim::OrientedBox junction;
  std::vector<TraceOccluder> occluders;  // of the episode's visibility level
  std::vector<sim::Vec2> ego_route;
  double ego_length = 0, ego_width = 0;  // m
  std::vector<sim::Vec2> sight_samples;  // the points "sight" refers to, in order
};

struct TraceHeader {
  int version = kTraceVersion;
  std::string world, env, policy, model;  // model: "" = the prior
  std::string solver;  // MODIA's solver; "" = qmdp (written only when another one ran)
  std::uint64_t seed = 0;
  std::string outcome;     // goal | collision | deadlock | timeout
  std::string collision;   // what was hit, e.g. "ego 1 hit parked_car 0" (optional field; "" unless a collision)
  double total_time = 0;   // s
  double dt = 0;           // s, one planner step
  double stop_hold_s = 0;  // s the ego must stand at the stop line before the release
  TraceGeometry geometry;
};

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
  // Version 2 only (has_truth): the ground truth of the step.
  bool has_truth = false;
  std::vector<RivalTruth> rivals;  // every rival alive after the step, ascending id
  sim::Vec2 eye;                   // the ego's eye when it sensed this step
  std::string sight;               // per header sight sample: '1' visible, '0' hidden
};

struct Trace {
  std::optional<TraceHeader> header;  // absent in a version-1 trace
  std::vector<TraceStep> steps;
};

// The DC that decided `action` under MODIA's rule: among the DCs whose wanted
// action equals `action`, the first in rival-id order (the list is sorted);
// -1 when none wants it.
int deciding_dc(const std::vector<DcTrace>& dcs, planner::Action action);

// Builds the record of one step (the model's states must be the
// stop-uncontrolled space's 192). Throws std::invalid_argument when the
// view is incomplete or MODIA's deciding rival disagrees with deciding_dc.
// With the snapshot's rivals and the percept's eye and sight rays (when
// recorded) it also fills the truth (has_truth); behavior_names as in
// TraceRecorder ("unknown" for an index it lacks).
TraceStep trace_step(const agents::StepView& view, const std::vector<std::string>& behavior_names = {});

// Fixed key order: t, step, ego {x, y, yaw, speed, position, applied, planned,
// decided_by}, visibility, released, dcs [{rival, perceived, created,
// observation, belief {marginals, top}, values {stop, edge, go}, wanted,
// fallback}], dropped, then with has_truth: rivals [{id, x, y, yaw, length,
// width, speed, behavior, perceived}], eye [x, y], sight. decided_by is
// "stop-sign rule", "no DC -> go" or {"dc": rival}. Numbers are printed
// round-trippably by nlohmann::json.
nlohmann::ordered_json to_json(const TraceStep& s);
// One JSON Lines line (no newline).
std::string trace_line(const TraceStep& s);

// The header line (no newline); key order as in TraceHeader, geometry
// {lanes [{width, centerline [[x, y]...]}], stop_line [[x, y], [x, y]],
// junction {x, y, yaw, length, width}, occluders [{role, x, y, yaw, length,
// width, height}], ego_route [[x, y]...], ego {length, width},
// sight_samples [[x, y]...]}.
std::string trace_header_line(const TraceHeader& h);
// Header (when present) and step lines, each ending in '\n': the file's bytes.
std::string trace_text(const Trace& t);

// Reads a trace back (either version). Throws std::runtime_error
// "SOURCE:LINE: message" for a malformed line, a missing field or a field of
// the wrong type or value; blank lines are skipped; a trace with no step is
// an error. A header, if any, must be the first line and says the version:
// a version other than 1 or 2 is an error; with a version-2 header every
// step must carry rivals, eye and sight (as many sight flags as samples).
Trace parse_trace_file(const std::string& text, const std::string& source);
Trace read_trace_file(const std::string& path);
// The steps only (what efsim explain needs), of either version.
std::vector<TraceStep> parse_trace(const std::string& text, const std::string& source);
std::vector<TraceStep> read_trace(const std::string& path);

// Records every step of an episode. behavior_names maps the snapshot's
// behavior index to the preset's name (the world file's order).
class TraceRecorder : public agents::StepObserver {
 public:
  TraceRecorder() = default;
  explicit TraceRecorder(std::vector<std::string> behavior_names) : behavior_names_(std::move(behavior_names)) {}
  void on_step(const agents::StepView& view) override { steps_.push_back(trace_step(view, behavior_names_)); }
  const std::vector<TraceStep>& steps() const { return steps_; }
  std::string jsonl() const;  // one line per step, each ending in '\n'

 private:
  std::vector<std::string> behavior_names_;
  std::vector<TraceStep> steps_;
};

}  // namespace efsim::debug
