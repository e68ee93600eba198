#include "tools/experiment/episode_frames.h"

#include <algorithm>
#include <cstdio>

#include "planner/stop_uncontrolled.h"

namespace efsim::experiment {

std::string frame_file_name(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "t%06.2f.png", t);
  return b;
}

FrameCapture::FrameCapture(std::vector<double> times, double every, render::FrameOptions options,
                           std::filesystem::path out)
    : times_(std::move(times)), every_(every), options_(std::move(options)), out_(std::move(out)),
      renderer_(options_.width, options_.height) {}

void FrameCapture::on_step(const agents::StepView& v) {
  if (!want(v.t)) return;
  render::FrameOptions o = options_;
  o.ego_action = planner::action_name(v.applied);
  if (v.decision && v.components) {
    const auto& space = planner::stop_uncontrolled_space();
    for (const auto& dc : v.decision->dcs) {
      render::DcBadge badge{dc.rival_id, planner::action_name(dc.wanted), ""};
      if (const auto it = v.components->find(dc.rival_id); it != v.components->end()) {
        const auto& b = it->second.belief;
        const auto best = std::max_element(b.begin(), b.end()) - b.begin();
        char p[16];
        std::snprintf(p, sizeof p, " %.2f", b[static_cast<std::size_t>(best)]);
        badge.text = space.name(static_cast<std::size_t>(best)) + p;
      }
      o.badges.push_back(badge);
    }
  }
  auto img = renderer_.render(*v.scene, *v.snapshot, o);
  if (!out_.empty()) {
    const auto path = out_ / frame_file_name(v.t);
    render::write_png(path, img);
    written_.push_back(path);
  }
  frames_.push_back(std::move(img));
  char cap[48];
  std::snprintf(cap, sizeof cap, "t = %.2f s  %s", v.t, o.ego_action.c_str());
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
