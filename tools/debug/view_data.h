// What an efsim view page embeds: one or two version-2 traces turned into
// compact JSON (floats quantized: positions to 1 cm, angles to 1 mrad,
// speeds to 1 cm/s, probabilities to 0.001 — belief marginals as integer
// permille — action values to 0.01), plus
// the exact text `efsim explain --t` prints for every step and
// `efsim explain --rival` prints for every rival with a DC, so the page's
// side panel is the CLI's account, not a re-implementation of it.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/debug/trace.h"

namespace efsim::debug {

struct ViewRun {
  std::string label;   // shown above the scene (e.g. "prior", "learned")
  std::string source;  // where the trace came from (a file name), for explain's messages
  Trace trace;         // must have a version-2 header
};

// Quantization steps of the embedded numbers (one place, documented above).
inline constexpr double kViewPositionStep = 0.01;     // m
inline constexpr double kViewAngleStep = 0.001;       // rad
inline constexpr double kViewSpeedStep = 0.01;        // m/s
inline constexpr double kViewProbabilityStep = 0.001;
inline constexpr double kViewValueStep = 0.01;        // b·alpha

// x rounded to the nearest multiple of step.
double quantize(double x, double step);

// The first step at which the ego's front bumper is past the stop line (on
// the far side from where the episode started); -1 when it never crosses.
int line_crossing_step(const Trace& trace);
// The stop-sign hold: the steps [first, last] the ego stood at the line
// before the release (the stop_hold_s / dt steps before the first released
// step); nullopt when it was never released.
std::optional<std::pair<int, int>> stop_hold_steps(const Trace& trace);
// The first step index at which the two runs' applied actions differ; when
// one run is a prefix of the other, the shorter one's length; -1 when they
// are the same length and agree at every step.
int first_differing_step(const Trace& a, const Trace& b);

// One run's data. Throws std::invalid_argument "SOURCE: ..." when the trace
// has no version-2 header. Keys are documented at the top of
// tools/view/viewer.js, which reads them.
nlohmann::json view_run_data(const ViewRun& run);
// The whole page's data: {"version": 1, "runs": [...], "first_diff": i}
// (first_diff only with two runs). Throws std::invalid_argument for no run
// or more than two.
nlohmann::json view_data(const std::vector<ViewRun>& runs);

// The page: tools/view/viewer.html with viewer.css, viewer.js and the data
// inlined (embedded into the binary at build time), one self-contained file
// that loads nothing from anywhere.
std::string view_page(const std::vector<ViewRun>& runs);

}  // namespace efsim::debug
