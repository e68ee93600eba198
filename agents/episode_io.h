// Reusable file pieces of the episode commands: seed ranges, episode.json,
// trace.csv and metrics.csv, each written atomically (temporary name in the
// same folder, then rename).
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "agents/episode.h"

namespace efsim::agents {

// At most this many seeds in one range or list.
inline constexpr std::uint64_t kMaxSeeds = 10'000'000;

// "A..B" (inclusive), "A,B,C" or "A". Throws std::invalid_argument
// "bad seed range '...': REASON" for anything else (empty, B < A, negative,
// junk, overflow, a seed listed twice, more than kMaxSeeds seeds).
std::vector<std::uint64_t> parse_seed_range(const std::string& text);

// Writes `text` to `path` via a temporary file in the same folder + rename
// (planner::write_file_atomic).
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

// {"world":..,"env":..,"seed":..,"model":..,"policy":..,"outcome":..,
//  "metrics":{"min_distance","collision_risk","discomfort","time_taken","total_time","collisions"}}
std::string episode_json(const EpisodeResult& r, const std::string& world, const std::string& model,
                         EgoPolicy policy);
// Header + one row per step: t,x,y,yaw,speed,accel,ego_pos,action,visibility,num_dcs,nearest_rival_distance
std::string trace_csv(const EpisodeResult& r);
// env,seed,outcome,min_distance,collision_risk,discomfort,time_taken,total_time,collisions
std::string metrics_csv_header();
std::string metrics_csv_row(const EpisodeResult& r);
std::string metrics_csv(std::span<const EpisodeResult> results);

}  // namespace efsim::agents
