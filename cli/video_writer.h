// Video out through the ffmpeg program: RGBA frames fed over a pipe, encoded as H.264 in MP4
// (yuv420p, +faststart, bit-exact headers so the same frames give the same bytes). The file
// appears whole at its path when finish() succeeds, or not at all.
#pragma once

#include <sys/types.h>

#include <string>

#include "render/renderer.h"

namespace kouxing::cli {

class VideoWriter {
 public:
  // Starts ffmpeg; width and height must be even. Throws std::runtime_error when it cannot.
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();  // unfinished: stops ffmpeg and removes the partial file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const render::Image& frame);  // the size given at construction
  // Waits for ffmpeg and moves the file into place; throws with ffmpeg's message on failure.
  void finish();

 private:
  void abandon();
  int endChild(bool stop);  // closes the pipe, stops ffmpeg if asked, waits; its wait status

  std::string path_, partial_, log_;
  int width_, height_;
  int pipe_ = -1;
  pid_t child_ = -1;
};

}  // namespace kouxing::cli
