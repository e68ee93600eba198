// pomdp-solve's .alpha format for a QMDP policy: per alpha vector, a line
// with its action index, a line with its |S| values, then a blank line.
#pragma once
#include <string>

#include "planner/qmdp.h"

namespace efsim::planner {

std::string alpha_to_text(const QmdpPolicy& policy);  // values printed with %.17g
void write_alpha_file(const std::string& path, const QmdpPolicy& policy);  // atomic: tmp + rename

}  // namespace efsim::planner
