// The Fig. 2 overlay: events found on hand-made traces, the figure written in
// every format with one panel per profile, and its bad inputs.
#include <doctest/doctest.h>

#include <filesystem>

#include "render/episode_figure.h"
#include "render/image.h"

using namespace efsim::render;

namespace {
// Approach (before), stop at the line (at, speed 0 from t = 0.3), go, cross
// into the junction at t = 0.6, leave it at 0.8.
EpisodeTrace trace() {
  EpisodeTrace tr;
  const double speed[] = {5, 4, 2, 0.05, 0, 0, 1, 2, 3, 4};
  const int pos[] = {0, 0, 1, 1, 1, 1, 2, 2, 3, 3};
  for (int i = 0; i < 10; ++i) {
    tr.t.push_back(0.1 * i);
    tr.speed.push_back(speed[i]);
    tr.ego_pos.push_back(pos[i]);
    tr.visibility.push_back(0.1 * i);
    tr.action.push_back(2);
  }
  return tr;
}
}  // namespace

TEST_CASE("episode events: the stop-sign hold, crossing the line, the goal") {
  const auto e = episode_events(trace(), true);
  CHECK(e.hold == doctest::Approx(0.3));   // first standing step at or before the line
  CHECK(e.cross == doctest::Approx(0.6));  // at -> inside
  CHECK(e.goal == doctest::Approx(0.9));   // the last step
  CHECK(episode_events(trace(), false).goal == -1);
  EpisodeTrace never = trace();
  for (auto& s : never.speed) s = 3;
  for (auto& p : never.ego_pos) p = 0;
  const auto n = episode_events(never, false);
  CHECK(n.hold == -1);
  CHECK(n.cross == -1);
}

TEST_CASE("episode figure: two episodes overlaid in SVG, PDF and PNG, bad inputs named") {
  const auto dir = std::filesystem::temp_directory_path() / "efsim_episode_figure_test";
  std::filesystem::remove_all(dir);
  auto later = trace();
  for (auto& t : later.t) t *= 2;
  const std::vector<EpisodeCurve> eps = {{"before", trace(), true}, {"after", later, true}};
  const auto written = write_episode_figure(eps, dir, "fig2", parse_formats("png,svg,pdf"));
  REQUIRE(written.size() == 3);
  for (const auto& p : written) CHECK(std::filesystem::file_size(p) > 1000);
  const Image png = read_png(dir / "fig2.png");
  // 64 + 420 + 150 points wide, 16 + 3 × 110 + 2 × 14 + 40 high, 2 px per point.
  CHECK(png.width == 2 * 634);
  CHECK(png.height == 2 * 414);
  // The first episode's speed line: solid black at t = 0 (x = 64 pt), speed 5
  // of 6 (the axis top rounds 5 up to 6): y = 16 + 110 (1 - 5/6).
  int dark = 0;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = 0; dx <= 3; ++dx) dark += png.at(2 * 64 + dx, static_cast<int>(2 * (16 + 110.0 / 6)) + dy).r < 80;
  CHECK(dark > 0);
  std::filesystem::remove_all(dir);
  CHECK_THROWS_WITH(write_episode_figure({}, dir, "x", parse_formats("svg")), doctest::Contains("no episodes"));
  const std::vector<EpisodeCurve> seven(7, eps[0]);
  CHECK_THROWS_WITH(write_episode_figure(seven, dir, "x", parse_formats("svg")), doctest::Contains("at most 6"));
}
