// .alpha writer (pomdp-solve's policy format), one vector per action.
#include "planner/atomic_file.h"
#include "planner/alpha_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace efsim::planner {

std::string alpha_to_text(const QmdpPolicy& policy) {
  std::string out;
  char buf[40];
  for (std::size_t a = 0; a < policy.alpha.size(); ++a) {
    out += std::to_string(a) + "\n";
    for (std::size_t s = 0; s < policy.alpha[a].size(); ++s) {
      // pomdp-solve and SARSOP read numbers with strtod/atof: "inf"/"nan"
      // would be misread or refused there, so they are refused here.
      if (!std::isfinite(policy.alpha[a][s]))
        throw std::invalid_argument(".alpha: cannot write the non-finite value " +
                                    std::string(std::isnan(policy.alpha[a][s]) ? "nan" : policy.alpha[a][s] > 0 ? "inf" : "-inf") +
                                    " (vector " + std::to_string(a) + ", state " + std::to_string(s) + ")");
      std::snprintf(buf, sizeof buf, "%.17g", policy.alpha[a][s]);
      if (s) out += ' ';
      out += buf;
    }
    out += "\n\n";
  }
  return out;
}

void write_alpha_file(const std::string& path, const QmdpPolicy& policy) {
  write_file_atomic(path, alpha_to_text(policy));
}

}  // namespace efsim::planner
