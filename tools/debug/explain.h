// Human-readable accounts of a planner trace (efsim explain): why the ego did
// what it did at one step, or how one rival's decision component (DC)
// evolved over the episode.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "tools/debug/trace.h"

namespace efsim::debug {

// Index of the step whose t is nearest to `t` (ties -> the earlier step).
// Throws std::invalid_argument on an empty trace.
std::size_t nearest_step(const std::vector<TraceStep>& steps, double t);

// Differences that explain moves: a belief marginal counts as shifted when
// one of its values moves by more than this.
inline constexpr double kBeliefShiftThreshold = 0.2;

// The account of the step nearest to `t`: time, what the ego did, which
// rule or DC decided (for a DC: its rival, whether it was perceived, its
// observation), what that DC believed (the top value of each factor), its
// action values and the margin between the best and the next, the other
// DCs' wishes, and what changed since the previous step. Says so when `t`
// lies outside the episode. Each line ends in '\n'.
std::string explain_at(const std::vector<TraceStep>& steps, double t);

// One rival's DC over time as a table: t, perceived, observation (value
// names joined by '-'), the leading rival_pos / rival_blocking /
// clr_line_of_sight values with p, the action values, the DC's wish and the
// applied action ('*' where this DC decided). Throws std::runtime_error
// "rival ID: no DC in SOURCE ..." when the rival never had a DC.
std::string explain_rival(const std::vector<TraceStep>& steps, int rival, const std::string& source);

}  // namespace efsim::debug
