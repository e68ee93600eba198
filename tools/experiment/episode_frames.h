// Rendered frames of an episode while it runs: a StepObserver that renders
// the first step at or after each requested time (or every DT seconds) with
// the scene renderer, including each decision component's badge. Used by
// `efsim render` and by the report's sample-episode snapshots.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "agents/episode.h"
#include "planner/belief_summary.h"
#include "render/image.h"
#include "render/scene_renderer.h"
#include "render/video.h"

namespace efsim::experiment {

class FrameCapture : public agents::StepObserver {
 public:
  // `out` empty: keep frames in memory only; else also write OUT/tNNN.NN.png.
  // options.header (environment, seed, model, policy) is drawn on every
  // frame; the rest of the header, the ego's label and the eye come from
  // each step. A frame shows the world after its step, so it carries that
  // time (step + 1) * dt, as trace.csv does: the colliding step's frame says
  // the time of the contact. Times are matched against it. The colliding
  // step is always captured (it ends the episode) and marked, with the
  // outcome in its header.
  FrameCapture(std::vector<double> times, double every, render::FrameOptions options,
               std::filesystem::path out = {});
  void on_step(const agents::StepView& v) override;
  // The step length (s) and how the episode ends, known from a first run of
  // the same (deterministic) episode: its last step's frame (result.trace.size()
  // - 1; the video's last frame) then says `outcome` in its header, e.g.
  // episode_outcome_text(result), and with `every` that step is always
  // captured. Without it frames carry their step's start time and only a
  // collision is named.
  void set_end(double dt, int last_step, std::string outcome);
  // Also render every step into `video` (not owned; nullptr = none), with
  // the same overlays, header and labels as the snapshots.
  void set_video(render::VideoWriter* video) { video_ = video; }

  const std::vector<render::Image>& frames() const { return frames_; }
  const std::vector<std::string>& captions() const { return captions_; }
  const std::vector<std::filesystem::path>& written() const { return written_; }
  std::vector<double> missed() const;  // requested times the episode did not reach

 private:
  bool want(double t);
  double dt_ = 0;
  int last_step_ = -1;
  std::string end_outcome_;
  double prev_t_ = -1, prev_speed_ = 0;  // the previous step, for the ego's acceleration
  std::vector<double> times_;
  std::size_t next_ = 0;
  double every_ = 0, next_every_ = 0;
  render::FrameOptions options_;
  std::filesystem::path out_;
  render::SceneRenderer renderer_;
  render::VideoWriter* video_ = nullptr;
  std::vector<render::Image> frames_;
  std::vector<std::string> captions_;
  std::vector<std::filesystem::path> written_;
};

// A badge's belief text from a DC's marginals: the leading value of the
// rival's position, blocking and line of sight with two-decimal
// probabilities, e.g. "rv=at .62 blk=yes .81 los=no .55".
std::string badge_belief_text(const std::vector<planner::FactorMarginal>& marginals);

// What the ego does, for its label: the applied action and, in brackets,
// its motion: "go (braking for the line)", "stop (holding at the line)",
// "go (accelerating)", "edge (cruising)". accel in m/s² (from the speed
// change over the last step); braking / accelerating beyond ±0.3 m/s²,
// stopped below 0.1 m/s. "for the line" / "at the line" while the stop-sign
// rule has not released the ego.
std::string ego_activity(planner::Action applied, double speed, double accel, bool released);

// The header's outcome line for a finished episode: "outcome: goal at
// 14.30 s", "outcome: collision at 6.90 s", "outcome: deadlock at 40.00 s",
// "outcome: timeout at 60.00 s".
std::string episode_outcome_text(const agents::EpisodeResult& result);

// "t006.30.png": frames sort by time.
std::string frame_file_name(double t);

}  // namespace efsim::experiment
