// Episode profiles (paper Fig. 2b-d) from the files `efsim run` writes:
// DIR/trace.csv (one row per step, columns below) and, optionally,
// DIR/episode.json (its env / seed / outcome go into the chart titles).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace efsim::render {

// The columns plot needs, in any order; extra columns are ignored.
inline const std::vector<std::string> kTraceColumns = {
    "t", "x", "y", "yaw", "speed", "accel", "ego_pos", "action",
    "visibility", "num_dcs", "nearest_rival_distance"};

struct EpisodeTrace {
  std::vector<double> t, x, y, yaw, speed, accel, visibility, num_dcs, nearest_rival_distance;
  std::vector<int> ego_pos;  // 0 before, 1 at, 2 inside, 3 after
  std::vector<int> action;   // 0 stop, 1 edge, 2 go
};

// Parses trace CSV text. Errors: std::runtime_error "NAME:LINE: message" for
// a missing column, a wrong field count, a non-number, an unknown ego_pos or
// action (names "before".."after" / "stop".."go" or their indices), time not
// increasing, or no data rows.
EpisodeTrace parse_trace_csv(const std::string& text, const std::string& name);
EpisodeTrace read_trace_csv(const std::filesystem::path& path);

// Writes OUT/speed_profile.svg, time_profile.svg, visibility_profile.svg and
// action_timeline.svg for the episode folder DIR. Returns the written paths.
std::vector<std::filesystem::path> write_episode_plots(const std::filesystem::path& episode_dir,
                                                       const std::filesystem::path& out_dir);

}  // namespace efsim::render
