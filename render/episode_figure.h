// The paper's Fig. 2 as a vector figure: several episodes overlaid (e.g.
// before and after learning) in one multi-panel figure with a shared time
// axis: speed, the ego's position (before / at / inside / after) and
// visibility, one line style per episode, with events marked on each line:
// the stop-sign hold (the first time the ego stands at or before the line),
// crossing the line (the ego's position turns from at to inside or after)
// and the goal (the last step of an episode whose outcome is goal). Lines
// are neutral (black, grey; solid, dashed, dotted): the palette's colours
// keep their one meaning each.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "render/episode_plots.h"
#include "render/figure.h"

namespace efsim::render {

struct EpisodeEvents {
  double hold = -1, cross = -1, goal = -1;  // times in s; -1 = did not happen
};
// Speed below 0.1 m/s counts as standing. `goal_reached` from episode.json's outcome.
EpisodeEvents episode_events(const EpisodeTrace& trace, bool goal_reached);

struct EpisodeCurve {
  std::string label;  // legend text, e.g. "before learning"
  EpisodeTrace trace;
  bool goal_reached = false;
};

inline constexpr std::size_t kMaxEpisodeCurves = 6;  // line styles
// Writes DIR/NAME.{formats}. Throws std::invalid_argument for no episodes or
// more than kMaxEpisodeCurves (the line styles run out).
std::vector<std::filesystem::path> write_episode_figure(const std::vector<EpisodeCurve>& episodes,
                                                        const std::filesystem::path& dir, const std::string& name,
                                                        const std::vector<FigureFormat>& formats);

}  // namespace efsim::render
