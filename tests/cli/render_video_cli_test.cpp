// efsim render --video: an MP4 that ffprobe reads with one frame per episode
// step, at the real-time frame rate (or --speed times it), the same bytes on
// a rerun; a bad size is an error that leaves no file behind.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/cli/cli_runner.h"

using efsim::test::run_efsim;
using efsim::test::TempDir;

namespace {

// "codec,width,height,rate,frames" of the first video stream, decoding every frame.
std::string probe(const std::filesystem::path& file) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,width,height,r_frame_rate,nb_read_frames -of csv=p=0 '" +
                          file.string() + "' 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("render --video writes an MP4 with one frame per step that ffprobe reads") {
  REQUIRE_MESSAGE(std::system("command -v ffprobe >/dev/null 2>&1") == 0,
                  "ffprobe is missing: sh tools/setup --tests installs ffmpeg");
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  TempDir tmp;
  // always-go into a collision at 6.9 s: 138 steps of 0.05 s, the last the colliding one.
  const std::string base = "render --world '" + world + "' --env no-high-aggressive --seed 4 --policy always-go "
                           "--size 320x180 --overlays dcs";
  const auto video = tmp.path / "v" / "a.mp4";
  const auto r = run_efsim(base + " --video '" + video.string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.err.find("138 frames (libx264)") != std::string::npos);
  CHECK(probe(video) == "h264,320,180,20/1,138");
  // Twice the speed: the same frames at 40 per second.
  const auto fast = tmp.path / "fast.mp4";
  REQUIRE(run_efsim(base + " --speed 2 --video '" + fast.string() + "'").status == 0);
  CHECK(probe(fast) == "h264,320,180,40/1,138");
  // A rerun gives the same bytes.
  const auto again = tmp.path / "again.mp4";
  REQUIRE(run_efsim(base + " --video '" + again.string() + "'").status == 0);
  CHECK(bytes(again) == bytes(video));
  // Snapshots alongside: --at with --out still works in the same run.
  const auto both = run_efsim(base + " --at 3 --out '" + (tmp.path / "f").string() + "' --video '" +
                              (tmp.path / "b.mp4").string() + "'");
  REQUIRE_MESSAGE(both.status == 0, both.err);
  CHECK(std::filesystem::exists(tmp.path / "f" / "t003.00.png"));
  CHECK(probe(tmp.path / "b.mp4") == "h264,320,180,20/1,138");
}

TEST_CASE("render --video: an odd size is an error naming it, and nothing is left behind") {
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  TempDir tmp;
  const auto video = tmp.path / "odd.mp4";
  const auto r = run_efsim("render --world '" + world + "' --env no-low-normal --seed 1 --size 321x180 --video '" +
                           video.string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: video: width and height must be even and at least 16 (got 321x180)\n");
  CHECK(std::filesystem::is_empty(tmp.path));
  // --at without --out: the folder for the snapshots is required.
  CHECK(run_efsim("render --world '" + world + "' --env no-low-normal --seed 1 --at 1").status == 2);
  CHECK(run_efsim("render --world '" + world + "' --env no-low-normal --seed 1 --speed 0 --video '" +
                  video.string() + "'").status == 2);
}
