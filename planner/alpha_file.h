// pomdp-solve's .alpha format: per alpha vector, a line with its action
// index, a line with its |S| values, then a blank line. QMDP writes one
// vector per action; the point-based solver many per action.
#pragma once
#include <string>

#include "planner/alpha_policy.h"

namespace efsim::planner {

// Values printed with %.17g; a non-finite value throws std::invalid_argument
// ".alpha: cannot write the non-finite value inf (vector K, state S)".
std::string alpha_to_text(const AlphaPolicy& policy);
void write_alpha_file(const std::string& path, const AlphaPolicy& policy);  // atomic: tmp + rename

// Reads vectors for a model with `num_states` states and `num_actions`
// actions (the labels are kept as written, so any solver's file reads).
// Throws std::runtime_error "NAME:LINE: ..." on a malformed line, a wrong
// vector length, an action out of range, or a file without vectors.
AlphaPolicy parse_alpha(const std::string& text, const std::string& name, std::size_t num_states,
                        std::size_t num_actions);
AlphaPolicy read_alpha_file(const std::string& path, std::size_t num_states, std::size_t num_actions);

}  // namespace efsim::planner
