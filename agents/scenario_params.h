// The world file's numeric settings, each declared once (issue 11 item 7):
// XML attribute, member, range, unit and meaning per settings struct of
// agents/scenario.h; the default is the struct's initializer. The world
// reader (worlds/world_file.cpp) reads every attribute of these elements from
// the tables, and worlds/README.md's tables are generated from them
// (worlds::world_params_markdown; a test fails when the doc is stale).
// Adding an attribute: a member in scenario.h plus one line here.
// Checks between parameters (speed_max_kmh >= speed_min_kmh, derived sizes)
// stay in the reader.
#pragma once
#include "agents/scenario.h"
#include "planner/param_table.h"

namespace efsim::agents {

using planner::Lower;
using planner::Param;
inline constexpr double kUnbounded = planner::kParamInf;

// <environments><behavior>
inline constexpr Param<BehaviorPreset> kBehaviorParams[] = {
    {"speed_min_kmh", &BehaviorPreset::speed_min_kmh, 0, 300, "km/h", "desired speed, lower end (drawn per rival)", Lower::open},
    {"speed_max_kmh", &BehaviorPreset::speed_max_kmh, 0, 300, "km/h", "desired speed, upper end (>= speed_min_kmh)", Lower::open},
    {"headway_s", &BehaviorPreset::headway_s, 0, 60, "s", "IDM time headway T"},
    {"min_gap_m", &BehaviorPreset::min_gap_m, 0, 100, "m", "IDM jam distance s0"},
    {"accel_mps2", &BehaviorPreset::accel_mps2, 0, 20, "m/s²", "IDM maximum acceleration a", Lower::open},
    {"comfortable_braking_mps2", &BehaviorPreset::comfortable_braking_mps2, 0, 20, "m/s²", "IDM comfortable deceleration b", Lower::open},
    {"max_braking_mps2", &BehaviorPreset::max_braking_mps2, 0, 20, "m/s²", "hard limit on deceleration", Lower::open},
    {"reaction_delay_s", &BehaviorPreset::reaction_delay_s, 0, 10, "s", "a new obstacle in the path is reacted to after this"},
    {"accel_exponent", &BehaviorPreset::accel_exponent, 0, 20, "", "IDM exponent δ", Lower::open},
    {"critical_gap_s", &BehaviorPreset::critical_gap_s, 0, 60, "s", "gap acceptance on stop/yield routes: go only if no priority vehicle reaches the junction within this"},
    {"stop_time_s", &BehaviorPreset::stop_time_s, 0, 60, "s", "standstill at a stop line before gap acceptance (rule stop)"},
};

// <traffic>
inline constexpr Param<TrafficSettings> kTrafficParams[] = {
    {"rival_length_m", &TrafficSettings::rival_length_m, 0, 30, "m", "rival footprint length", Lower::open},
    {"rival_width_m", &TrafficSettings::rival_width_m, 0, 10, "m", "rival footprint width", Lower::open},
    {"rival_height_m", &TrafficSettings::rival_height_m, 0, 10, "m", "rival height (occludes sight rays)", Lower::open},
    {"spawn_clearance_m", &TrafficSettings::spawn_clearance_m, 0, 100, "m", "free bumper-to-bumper space required around a spawn spot"},
    {"spawn_attempts", &TrafficSettings::spawn_attempts, 1, 1e6, "", "random tries per rival at episode start"},
    {"lookahead_m", &TrafficSettings::lookahead_m, 0, 1000, "m", "how far along its path a rival looks for obstacles", Lower::open},
    {"yield_ego_speed_mps", &TrafficSettings::yield_ego_speed_mps, 0, 100, "m/s", "rivals give way to an ego past the stop line moving at least this fast (0: also when it stands there)"},
    {"stop_speed_mps", &TrafficSettings::stop_speed_mps, 0, 10, "m/s", "a rival on a stop/yield route has stopped at its line at or below this speed ...", Lower::open},
    {"stop_window_m", &TrafficSettings::stop_window_m, 0, 100, "m", "... with its front at most this far before the line", Lower::open},
};

// <perception>
inline constexpr Param<PerceptionSettings> kPerceptionParams[] = {
    {"at_distance_m", &PerceptionSettings::at_distance_m, 0, 1000, "m", "rival \"at\" within this distance before its junction region (its conflict area with the ego route and the junction box)"},
    {"ego_at_distance_m", &PerceptionSettings::ego_at_distance_m, 0, 100, "m", "ego \"at\" when its front is within this of the stop line (or past it)"},
    {"cautious_max_kmh", &PerceptionSettings::cautious_max_kmh, 0, 300, "km/h", "measured speed <= this: cautious"},
    {"aggressive_min_kmh", &PerceptionSettings::aggressive_min_kmh, 0, 300, "km/h", "measured speed >= this: aggressive (>= cautious_max_kmh)"},
    {"visibility_threshold", &PerceptionSettings::visibility_threshold, 0, 1, "", "clr_line_of_sight = yes when the visible fraction is above this"},
    {"sensor_range_m", &PerceptionSettings::sensor_range_m, 0, 1000, "m", "rivals perceived within this distance (unobstructed ray)", Lower::open},
    {"sample_spacing_m", &PerceptionSettings::sample_spacing_m, 0.05, 100, "m", "sight samples along the through-road lanes, this far apart"},
    {"sample_range_m", &PerceptionSettings::sample_range_m, 0, 1000, "m", "... within this distance of the junction centre", Lower::open},
    {"eye_forward_m", &PerceptionSettings::eye_forward_m, -10, 10, "m", "driver's eye ahead of the ego's body centre"},
    {"eye_left_m", &PerceptionSettings::eye_left_m, -10, 10, "m", "driver's eye left of the ego's body centre"},
    {"eye_height_m", &PerceptionSettings::eye_height_m, 0, 10, "m", "driver's eye height", Lower::open},
    {"position_noise_m", &PerceptionSettings::position_noise_m, 0, 100, "m", "Gaussian σ of the measured rival position (per axis)"},
    {"speed_noise_mps", &PerceptionSettings::speed_noise_mps, 0, 100, "m/s", "Gaussian σ of the measured rival speed"},
};

// <ego> (its text attribute `route` is read apart)
inline constexpr Param<EgoSettings> kEgoParams[] = {
    {"start_before_line_m", &EgoSettings::start_before_line_m, 0, 1000, "m", "front bumper distance before the stop line at t = 0"},
    {"start_speed_kmh", &EgoSettings::start_speed_kmh, 0, 300, "km/h", "speed at t = 0"},
    {"go_speed_kmh", &EgoSettings::go_speed_kmh, 0, 300, "km/h", "target speed of go", Lower::open},
    {"creep_speed_kmh", &EgoSettings::creep_speed_kmh, 0, 300, "km/h", "target speed of edge", Lower::open},
    {"approach_braking_mps2", &EgoSettings::approach_braking_mps2, 0, 20, "m/s²", "comfortable stop at the line during the approach", Lower::open},
    {"speed_gain", &EgoSettings::speed_gain, 0, 100, "1/s", "P-gain of the speed controller", Lower::open},
    {"stopped_speed_mps", &EgoSettings::stopped_speed_mps, 0, 10, "m/s", "below this the ego counts as stopped at the line", Lower::open},
    {"stop_line_window_m", &EgoSettings::stop_line_window_m, 0, 100, "m", "... when its front is at most this far before the line", Lower::open},
    {"length_m", &EgoSettings::length_m, 0, 30, "m", "ego length", Lower::open},
    {"width_m", &EgoSettings::width_m, 0, 10, "m", "ego width", Lower::open},
    {"height_m", &EgoSettings::height_m, 0, 10, "m", "ego height", Lower::open},
    {"wheelbase_m", &EgoSettings::wheelbase_m, 0, 20, "m", "ego wheelbase", Lower::open},
    {"max_steer_rad", &EgoSettings::max_steer_rad, 0, 1.5, "rad", "steering limit", Lower::open},
    {"max_steer_rate", &EgoSettings::max_steer_rate, 0, 100, "rad/s", "steering rate limit", Lower::open},
    {"max_accel_mps2", &EgoSettings::max_accel_mps2, 0, 20, "m/s²", "acceleration limit", Lower::open},
    {"max_braking_mps2", &EgoSettings::max_braking_mps2, 0, 20, "m/s²", "braking limit (stop = full braking)", Lower::open},
    {"lookahead_base_m", &EgoSettings::lookahead_base_m, 0, 100, "m", "pure pursuit lookahead = base + gain × speed", Lower::open},
    {"lookahead_gain_s", &EgoSettings::lookahead_gain_s, 0, 60, "s", "pure pursuit lookahead gain"},
    {"follow_headway_s", &EgoSettings::follow_headway_s, 0, 60, "s", "car following after the stop (IDM T) behind same-direction rivals"},
    {"follow_min_gap_m", &EgoSettings::follow_min_gap_m, 0, 100, "m", "car following: jam distance"},
    {"follow_braking_mps2", &EgoSettings::follow_braking_mps2, 0, 20, "m/s²", "car following: comfortable deceleration", Lower::open},
    {"follow_heading_deg", &EgoSettings::follow_heading_deg, 0, 90, "°", "a rival counts as ahead, same way, within this heading difference"},
};

// <episode>
inline constexpr Param<EpisodeSettings> kEpisodeParams[] = {
    {"dt_s", &EpisodeSettings::dt_s, 1e-3, 1, "s", "simulation step"},
    {"max_time_s", &EpisodeSettings::max_time_s, 0, 3600, "s", "episode length limit (max_time_s / dt_s <= 1e6 steps)", Lower::open},
    {"deadlock_speed_mps", &EpisodeSettings::deadlock_speed_mps, 0, 10, "m/s", "the ego slower than this ..."},
    {"deadlock_time_s", &EpisodeSettings::deadlock_time_s, 0, 3600, "s", "... for this long after the release is a deadlock", Lower::open},
    {"goal_radius_m", &EpisodeSettings::goal_radius_m, 0, 100, "m", "goal: ego centre within this of the route's last point", Lower::open},
};

// <modia>: planner::kModiaParams (planner/modia_config.h).

}  // namespace efsim::agents
