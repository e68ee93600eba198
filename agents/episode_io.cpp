// Episode files (see episode_io.h).
#include "agents/episode_io.h"
#include "planner/atomic_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>
#include <system_error>
#include <unordered_map>

namespace efsim::agents {
namespace {

std::uint64_t parse_u64(const std::string& s, const std::string& whole) {
  std::uint64_t v = 0;
  const auto* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || p != end)
    throw std::invalid_argument("bad seed range '" + whole + "': '" + s +
                                "' is not a seed (a whole number from 0 to 18446744073709551615)");
  return v;
}

// Fixed formatting: the same number always gives the same bytes. NaN is
// refused (the CSV readers refuse it: render/episode_plots.h,
// tools/experiment/trial_csv.h), naming the file and the field; a value that
// prints as zero is written without its sign ("-0.0000" -> "0.0000").
std::string num(double v, int digits, const char* file, const char* field) {
  if (std::isnan(v)) throw std::invalid_argument(std::string(file) + ": cannot write " + field + " = nan");
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[400];  // %.6f of 1e300 is 308 characters
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// Step times with 2 decimals (the 0.05 s steps of the shipped worlds) when
// that is exact to 1e-9, else with 6: a world with dt_s = 0.001 would
// otherwise write repeated times, which the trace.csv reader refuses.
std::string time_num(double t) {
  const double scaled = t * 100;
  return num(t, std::abs(scaled - std::round(scaled)) < 1e-7 ? 2 : 6, "trace.csv", "t");
}

}  // namespace

std::vector<std::uint64_t> parse_seed_range(const std::string& text) {
  std::vector<std::uint64_t> out;
  const auto dots = text.find("..");
  if (dots != std::string::npos) {
    const std::uint64_t a = parse_u64(text.substr(0, dots), text), b = parse_u64(text.substr(dots + 2), text);
    if (b < a) throw std::invalid_argument("bad seed range '" + text + "': the last seed is below the first");
    if (b - a >= kMaxSeeds)
      throw std::invalid_argument("bad seed range '" + text + "': " + std::to_string(b - a) + " + 1 seeds, more than the limit of " +
                                  std::to_string(kMaxSeeds));
    for (std::uint64_t s = a; s <= b; ++s) out.push_back(s);
    return out;
  }
  std::size_t start = 0;
  std::unordered_map<std::uint64_t, std::size_t> seen;  // seed -> 1-based position
  while (true) {
    const auto comma = text.find(',', start);
    out.push_back(parse_u64(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), text));
    if (!seen.emplace(out.back(), out.size()).second)
      throw std::invalid_argument("bad seed range '" + text + "': seed " + std::to_string(out.back()) + " is listed twice (items " +
                                  std::to_string(seen[out.back()]) + " and " + std::to_string(out.size()) + ")");
    if (out.size() > kMaxSeeds)
      throw std::invalid_argument("bad seed range '" + text + "': more than the limit of " + std::to_string(kMaxSeeds) + " seeds");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  planner::write_file_atomic(path, text);
}

std::string episode_json(const EpisodeResult& r, const std::string& world, const std::string& model,
                         EgoPolicy policy) {
  nlohmann::ordered_json j;
  j["world"] = world;
  j["env"] = r.env;
  j["seed"] = r.seed;
  j["model"] = model;
  j["policy"] = ego_policy_name(policy);
  j["outcome"] = outcome_name(r.outcome);
  if (r.outcome == Outcome::collision)  // what was hit (issue 12: occluders are solid)
    j["collision"] = {{"vehicle", r.collision.vehicle}, {"vehicle_id", r.collision.vehicle_id},
                      {"hit", r.collision.hit}, {"hit_id", r.collision.hit_id}};
  auto& m = j["metrics"];
  // JSON has no inf/nan (nlohmann would write null silently): min_distance is
  // null when no rival was ever seen (inf), and any other non-finite metric
  // is refused here rather than written as something else.
  for (const auto& [name, v] : {std::pair{"collision_risk", r.metrics.collision_risk}, {"discomfort", r.metrics.discomfort},
                                {"time_taken", r.metrics.time_taken}, {"total_time", r.metrics.total_time},
                                {"min_ttc", r.metrics.min_ttc}, {"min_pet", r.metrics.min_pet}})
    if (!std::isfinite(v)) throw std::invalid_argument(std::string("episode.json: cannot write metrics.") + name + " = " + std::to_string(v));
  if (std::isnan(r.metrics.min_distance)) throw std::invalid_argument("episode.json: cannot write metrics.min_distance = nan");
  const auto finite = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  m["min_distance"] = finite(r.metrics.min_distance);
  m["collision_risk"] = r.metrics.collision_risk;
  m["discomfort"] = r.metrics.discomfort;
  m["time_taken"] = r.metrics.time_taken;
  m["total_time"] = r.metrics.total_time;
  m["collisions"] = r.metrics.collisions;
  m["min_ttc"] = r.metrics.min_ttc;
  m["min_pet"] = r.metrics.min_pet;
  m["conflict_rivals"] = r.metrics.conflict_rivals;
  return j.dump(2) + "\n";
}

std::string trace_csv(const EpisodeResult& r) {
  std::string out = "t,x,y,yaw,speed,accel,ego_pos,action,visibility,num_dcs,nearest_rival_distance\n";
  static const char* pos[] = {"before", "at", "inside", "after"};
  for (const auto& row : r.trace) {
    const auto f = [](double v, const char* field) { return num(v, 4, "trace.csv", field); };
    out += time_num(row.t) + "," + f(row.x, "x") + "," + f(row.y, "y") + "," + f(row.yaw, "yaw") + "," +
           f(row.speed, "speed") + "," + f(row.accel, "accel") + "," + pos[static_cast<int>(row.ego_pos)] + "," +
           planner::action_name(row.action) + "," + f(row.visibility, "visibility") + "," + std::to_string(row.num_dcs) +
           "," + f(row.nearest_rival_distance, "nearest_rival_distance") + "\n";
  }
  return out;
}

std::string metrics_csv_header() {
  return "env,seed,outcome,min_distance,collision_risk,discomfort,time_taken,total_time,collisions,min_ttc,min_pet,conflict_rivals\n";
}

std::string metrics_csv_row(const EpisodeResult& r) {
  const auto f = [](double v, int digits, const char* field) { return num(v, digits, "metrics.csv", field); };
  return r.env + "," + std::to_string(r.seed) + "," + outcome_name(r.outcome) + "," +
         f(r.metrics.min_distance, 6, "min_distance") + "," + f(r.metrics.collision_risk, 6, "collision_risk") + "," +
         f(r.metrics.discomfort, 6, "discomfort") + "," + f(r.metrics.time_taken, 2, "time_taken") + "," +
         f(r.metrics.total_time, 2, "total_time") + "," + std::to_string(r.metrics.collisions) + "," +
         f(r.metrics.min_ttc, 3, "min_ttc") + "," + f(r.metrics.min_pet, 3, "min_pet") + "," +
         std::to_string(r.metrics.conflict_rivals) + "\n";
}

std::string metrics_csv(std::span<const EpisodeResult> results) {
  std::string out = metrics_csv_header();
  for (const auto& r : results) out += metrics_csv_row(r);
  return out;
}

}  // namespace efsim::agents
