#include "tools/experiment/episode_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/belief_summary.h"
#include "planner/stop_uncontrolled.h"

namespace efsim::experiment {

std::string badge_belief_text(const std::vector<planner::FactorMarginal>& marginals) {
  // Short names for the three factors a reader needs to see why a DC wants
  // what it wants; the ego's own position and the rival's aggressiveness are
  // left out to keep the badge on one short line.
  static const std::pair<const char*, const char*> shown[] = {
      {"rival_pos", "rv"}, {"rival_blocking", "blk"}, {"clr_line_of_sight", "los"}};
  std::string out;
  for (const auto& [factor_name, label] : shown) {
    // A plain copy for the lambda: clang 14 cannot capture structured bindings.
    const char* factor = factor_name;
    const auto m = std::find_if(marginals.begin(), marginals.end(),
                                [&](const auto& f) { return f.factor == factor; });
    if (m == marginals.end()) continue;
    const auto& [value, p] = m->leading();
    char prob[8];
    // ".62": two decimals without the leading zero; a certain value shows "1.0".
    if (p >= 0.995) std::snprintf(prob, sizeof prob, "1.0");
    else std::snprintf(prob, sizeof prob, ".%02d", static_cast<int>(std::lround(p * 100)));
    if (!out.empty()) out += ' ';
    out += std::string(label) + "=" + value + " " + prob;
  }
  return out;
}

std::string ego_activity(planner::Action applied, double speed, double accel, bool released) {
  constexpr double kStopped = 0.1, kBraking = -0.3, kAccelerating = 0.3;  // m/s, m/s², m/s²
  std::string what;
  if (speed < kStopped && accel > kBraking) what = released ? "stopped" : "holding at the line";
  else if (accel < kBraking) what = released ? "braking" : "braking for the line";
  else if (accel > kAccelerating) what = "accelerating";
  else what = "cruising";
  return std::string(planner::action_name(applied)) + " (" + what + ")";
}

namespace {
std::string fixed2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
}  // namespace

std::string episode_outcome_text(const agents::EpisodeResult& r) {
  return std::string("outcome: ") + agents::outcome_name(r.outcome) + " at " + fixed2(r.metrics.total_time) + " s";
}

std::string frame_file_name(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "t%06.2f.png", t);
  return b;
}

FrameCapture::FrameCapture(std::vector<double> times, double every, render::FrameOptions options,
                           std::filesystem::path out)
    : times_(std::move(times)), every_(every), options_(std::move(options)), out_(std::move(out)),
      renderer_(options_.width, options_.height) {}

void FrameCapture::set_end(double dt, int last_step, std::string outcome) {
  dt_ = dt;
  last_step_ = last_step;
  end_outcome_ = std::move(outcome);
}

void FrameCapture::on_step(const agents::StepView& v) {
  const double speed = v.ego ? v.ego->speed : 0;
  const double accel = prev_t_ >= 0 && v.t > prev_t_ ? (speed - prev_speed_) / (v.t - prev_t_) : 0;
  prev_t_ = v.t;
  prev_speed_ = speed;
  // The snapshot holds the poses after this step: the frame's time.
  const double t = dt_ > 0 ? (v.step + 1) * dt_ : v.t;
  const bool collided = v.collided_with >= 0;
  const bool last = collided || v.step == last_step_;
  bool wanted = want(t);
  // The colliding step is always captured; with --every the last step too,
  // so a contact sheet ends with the outcome. (A requested time past the
  // end stays missed: render says so and captures no stand-in.)
  if (collided || (last && every_ > 0)) wanted = true;
  if (!wanted && !video_) return;
  render::FrameOptions o = options_;
  o.ego_action = ego_activity(v.applied, speed, accel, v.released);
  if (v.percept) o.eye = v.percept->eye.p;
  if (collided) {
    o.collided_with = v.collided_with;
    o.outcome = "collision with rival " + std::to_string(v.collided_with) + " at " + fixed2(t) +
                " s (the episode ends here)";
  } else if (v.step == last_step_) {
    o.outcome = end_outcome_;
  }
  if (v.decision && v.components) {
    const auto& space = planner::stop_uncontrolled_space();
    for (const auto& dc : v.decision->dcs) {
      render::DcBadge badge{dc.rival_id, planner::action_name(dc.wanted), "",
                            dc.rival_id == v.decision->deciding_rival};
      if (const auto it = v.components->find(dc.rival_id); it != v.components->end())
        badge.text = badge_belief_text(planner::marginals(space, it->second.belief));
      o.badges.push_back(badge);
    }
  }
  const sim::Snapshot* snap = v.snapshot;
  sim::Snapshot at_t;
  if (snap->t != t) {  // the header's time is the frame's
    at_t = *snap;
    at_t.t = t;
    snap = &at_t;
  }
  auto img = renderer_.render(*v.scene, *snap, o);
  if (video_) video_->add(img);
  if (!wanted) return;
  if (!out_.empty()) {
    const auto path = out_ / frame_file_name(t);
    render::write_png(path, img);
    written_.push_back(path);
  }
  frames_.push_back(std::move(img));
  char cap[96];
  std::snprintf(cap, sizeof cap, "t = %.2f s  %s%s", t, o.ego_action.c_str(),
                collided ? "  COLLISION" : last ? ("  " + end_outcome_).c_str() : "");
  captions_.push_back(cap);
}

std::vector<double> FrameCapture::missed() const {
  return {times_.begin() + static_cast<std::ptrdiff_t>(next_), times_.end()};
}

// The first step at or after each requested time (steps are 0.05 s apart).
bool FrameCapture::want(double t) {
  constexpr double eps = 1e-6;
  if (every_ > 0) {
    if (t + eps >= next_every_) {
      while (next_every_ <= t + eps) next_every_ += every_;
      return true;
    }
    return false;
  }
  bool hit = false;
  while (next_ < times_.size() && t + eps >= times_[next_]) ++next_, hit = true;
  return hit;
}

}  // namespace efsim::experiment
