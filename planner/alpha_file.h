// pomdp-solve's .alpha format for a QMDP policy: per alpha vector, a line
// with its action index, a line with its |S| values, then a blank line.
#pragma once
#include <string>

#include "planner/qmdp.h"

namespace efsim::planner {

// Values printed with %.17g; a non-finite value throws std::invalid_argument
// ".alpha: cannot write the non-finite value inf (vector A, state S)".
std::string alpha_to_text(const QmdpPolicy& policy);
void write_alpha_file(const std::string& path, const QmdpPolicy& policy);  // atomic: tmp + rename

}  // namespace efsim::planner
