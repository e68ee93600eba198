// .alpha writer and reader (pomdp-solve's policy format).
#include "planner/atomic_file.h"
#include "planner/alpha_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace efsim::planner {

std::string alpha_to_text(const AlphaPolicy& policy) {
  std::string out;
  char buf[40];
  for (std::size_t k = 0; k < policy.alpha.size(); ++k) {
    out += std::to_string(policy.action_of(k)) + "\n";
    for (std::size_t s = 0; s < policy.alpha[k].size(); ++s) {
      // pomdp-solve and SARSOP read numbers with strtod/atof: "inf"/"nan"
      // would be misread or refused there, so they are refused here.
      if (!std::isfinite(policy.alpha[k][s]))
        throw std::invalid_argument(".alpha: cannot write the non-finite value " +
                                    std::string(std::isnan(policy.alpha[k][s]) ? "nan" : policy.alpha[k][s] > 0 ? "inf" : "-inf") +
                                    " (vector " + std::to_string(k) + ", state " + std::to_string(s) + ")");
      std::snprintf(buf, sizeof buf, "%.17g", policy.alpha[k][s]);
      if (s) out += ' ';
      out += buf;
    }
    out += "\n\n";
  }
  return out;
}

void write_alpha_file(const std::string& path, const AlphaPolicy& policy) {
  write_file_atomic(path, alpha_to_text(policy));
}

AlphaPolicy parse_alpha(const std::string& text, const std::string& name, std::size_t num_states,
                        std::size_t num_actions) {
  AlphaPolicy p;
  p.action_count = num_actions;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool want_action = true;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(name + ":" + std::to_string(lineno) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    if (want_action) {
      char* end = nullptr;
      errno = 0;
      const long a = std::strtol(tok[0].c_str(), &end, 10);
      if (tok.size() != 1 || *end != '\0' || errno != 0) fail("want an action index on its own line, got '" + line + "'");
      if (a < 0 || static_cast<std::size_t>(a) >= num_actions)
        fail("action " + tok[0] + " out of range (the model has " + std::to_string(num_actions) + " actions)");
      p.vector_action.push_back(static_cast<int>(a));
      want_action = false;
      continue;
    }
    if (tok.size() != num_states)
      fail("vector has " + std::to_string(tok.size()) + " values, want " + std::to_string(num_states) +
           " (one per state)");
    std::vector<double> v(num_states);
    for (std::size_t s = 0; s < num_states; ++s) {
      char* end = nullptr;
      v[s] = std::strtod(tok[s].c_str(), &end);
      if (*end != '\0' || !std::isfinite(v[s])) fail("value " + std::to_string(s + 1) + " '" + tok[s] + "' is not a finite number");
    }
    p.alpha.push_back(std::move(v));
    want_action = true;
  }
  if (!want_action) fail("the last vector's values are missing");
  if (p.alpha.empty()) throw std::runtime_error(name + ": no alpha vectors");
  return p;
}

AlphaPolicy read_alpha_file(const std::string& path, std::size_t num_states, std::size_t num_actions) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_alpha(ss.str(), path, num_states, num_actions);
}

}  // namespace efsim::planner
