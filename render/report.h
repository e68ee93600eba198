// The experiment's HTML report: one offline page with the results table and
// verdicts, charts of each metric against training effort per method (error
// bars = std), policy maps of the prior, Experience Filter and explicitly
// trained models, and snapshots of a sample episode per method. Reads only
// the files `efsim experiment` writes; pictures go in a folder beside the page.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "render/episode_plots.h"
#include "render/image.h"

namespace efsim::render {

// Renders snapshot frames of one evaluation episode (holdout env, seed, model
// file) for the report; supplied by the caller so render/ needs no world
// loader. Returns (caption, image) pairs; may return none.
// When `video` is not empty the caller also writes the whole episode there
// as an MP4. `trace` (optional) gets the episode's profile for the report's
// speed / position / visibility overlay of the methods.
struct SampleEpisode {
  std::vector<std::pair<std::string, Image>> frames;
  EpisodeTrace trace;
  bool goal_reached = false;
};
using EpisodeSnapshots = std::function<SampleEpisode(const std::string& env, std::uint64_t seed,
                                                     const std::filesystem::path& model_file,
                                                     const std::filesystem::path& video)>;

// The HTML of an interactive viewer page (efsim view) of the same sample
// episode; supplied by the caller (render/ knows no planner trace). Optional.
using EpisodeViewer = std::function<std::string(const std::string& env, std::uint64_t seed,
                                                const std::filesystem::path& model_file)>;

struct ReportOptions {
  std::filesystem::path results;  // the experiment's output folder
  std::filesystem::path html;     // the page; pictures go in <stem>_files/ beside it
  EpisodeSnapshots snapshots;     // optional
  EpisodeViewer viewer;           // optional: a viewer page per sample episode, linked under its snapshots
  std::uint64_t snapshot_seed = 0;
};

// Throws std::runtime_error naming the file when an input is missing or
// malformed. Returns every file written (the page first).
std::vector<std::filesystem::path> write_report(const ReportOptions& options);

}  // namespace efsim::render
