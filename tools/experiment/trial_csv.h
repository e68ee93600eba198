// Trial metrics as CSV rows with round-trippable numbers (%.17g), so a cached
// stage read back gives exactly the values it was written with.
#pragma once
#include <string>
#include <vector>

#include "tools/experiment/trial.h"

namespace efsim::experiment {

// "outcome,collisions,min_distance,collision_risk,discomfort,time_taken,total_time"
std::string metrics_csv_columns();
std::string metrics_csv_fields(const TrialMetrics& m);
// Parses the fields written by metrics_csv_fields; throws "SOURCE:LINE: message".
TrialMetrics parse_metrics_fields(const std::vector<std::string>& fields, std::size_t first,
                                  const std::string& source, std::size_t line);
std::vector<std::string> split_csv_line(const std::string& line);  // no quoting needed here
std::string format_double(double x);                                // %.17g, "inf" for infinity

}  // namespace efsim::experiment
