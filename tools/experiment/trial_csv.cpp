#include "tools/experiment/trial_csv.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace efsim::experiment {

std::string metrics_csv_columns() {
  return "outcome,collisions,min_distance,collision_risk,discomfort,time_taken,total_time,min_ttc,min_pet";
}

std::string format_double(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string metrics_csv_fields(const TrialMetrics& m) {
  // parse_metrics_fields refuses nan (a cached stage must read back exactly).
  for (const auto& [name, v] : {std::pair{"min_distance", m.min_distance}, {"collision_risk", m.collision_risk},
                                {"discomfort", m.discomfort}, {"time_taken", m.time_taken}, {"total_time", m.total_time},
                                {"min_ttc", m.min_ttc}, {"min_pet", m.min_pet}})
    if (std::isnan(v)) throw std::invalid_argument(std::string("trial metrics: cannot write ") + name + " = nan");
  if (m.outcome.empty() || m.outcome.find_first_of(",\n\r") != std::string::npos)
    throw std::invalid_argument("trial metrics: cannot write the outcome '" + m.outcome + "' (empty, or a comma or line break)");
  return m.outcome + "," + std::to_string(m.collisions) + "," + format_double(m.min_distance) + "," +
         format_double(m.collision_risk) + "," + format_double(m.discomfort) + "," +
         format_double(m.time_taken) + "," + format_double(m.total_time) + "," + format_double(m.min_ttc) + "," +
         format_double(m.min_pet);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TrialMetrics parse_metrics_fields(const std::vector<std::string>& f, std::size_t first,
                                  const std::string& source, std::size_t line) {
  const auto fail = [&](const std::string& msg) {
    return std::runtime_error(source + ":" + std::to_string(line) + ": " + msg);
  };
  if (f.size() < first + 9) throw fail("expected " + std::to_string(first + 9) + " fields");
  const auto num = [&](std::size_t i) {
    char* end = nullptr;
    const double x = std::strtod(f[first + i].c_str(), &end);
    if (f[first + i].empty() || *end != '\0' || std::isnan(x)) throw fail("bad number '" + f[first + i] + "'");
    return x;
  };
  TrialMetrics m;
  m.outcome = f[first];
  const double collisions = num(1);
  if (!(collisions >= 0 && collisions <= 1e9 && collisions == std::floor(collisions)))
    throw fail("bad collision count '" + f[first + 1] + "' (want a whole number from 0 to 1e9)");
  m.collisions = static_cast<int>(collisions);
  m.min_distance = num(2);
  m.collision_risk = num(3);
  m.discomfort = num(4);
  m.time_taken = num(5);
  m.total_time = num(6);
  m.min_ttc = num(7);
  m.min_pet = num(8);
  return m;
}

}  // namespace efsim::experiment
