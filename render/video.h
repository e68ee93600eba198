// MP4 video from rendered frames through FFmpeg's libraries (libavcodec,
// libavformat, libswscale): H.264 (libx264, one thread, so reruns give the
// same bytes) where that encoder exists, else FFmpeg's own MPEG-4 Part 2.
// Written to a temporary name beside the target and renamed by finish(); a
// writer destroyed before finish() removes it, so a failed run leaves
// nothing half-written behind.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"

namespace efsim::render {

struct VideoOptions {
  // Frames per second as the rational fps_num / fps_den (20 / 1 plays
  // 0.05 s steps in real time; 40 / 1 at twice the speed).
  int fps_num = 20, fps_den = 1;
  int crf = 23;             // H.264 constant rate factor (0..51, lower = better, larger)
  int mpeg4_bitrate = 4000000;  // bits per second for the MPEG-4 Part 2 fallback
  bool prefer_h264 = true;  // false: MPEG-4 Part 2 even when libx264 exists
  void validate() const;    // throws std::invalid_argument naming the field
};

class VideoWriter {
 public:
  // Width and height must be even (4:2:0 chroma). Throws
  // std::invalid_argument for a bad size or option, std::runtime_error
  // naming the path when the file or encoder cannot be set up.
  VideoWriter(const std::filesystem::path& path, int width, int height, const VideoOptions& options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame (must be width × height). Throws std::invalid_argument
  // for another size, std::runtime_error when encoding fails.
  void add(const Image& frame);
  // Flushes the encoder, writes the trailer and renames the file into place.
  // Throws std::runtime_error when there were no frames or writing fails.
  void finish();

  int frames() const;
  std::string codec_name() const;  // "libx264" or "mpeg4"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace efsim::render
