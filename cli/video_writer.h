// Video out through the ffmpeg program: RGBA frames fed over a pipe, encoded as H.264 in MP4
// (yuv420p, +faststart, bit-exact headers so the same frames give the same bytes). The file
// appears whole at its path when finish() succeeds, or not at all.
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/renderer.h"

namespace kouxing::cli {

class VideoWriter {
 public:
  // Audio to mux: 16-bit little-endian mono samples, as long as the video.
  struct Audio {
    int sampleRate = 0;
    std::string pcm;
  };
  // Starts ffmpeg; width and height must be even. Throws std::runtime_error when it cannot.
  VideoWriter(const std::string& path, int width, int height, int fps, const Audio* audio = nullptr);
  ~VideoWriter();  // unfinished: stops ffmpeg and removes the partial file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // The size given at construction. Returns once the frame is handed to the feeder thread (it
  // waits while the previous frame is still going into ffmpeg's pipe).
  void write(const render::Image& frame);
  // Waits for ffmpeg and moves the file into place; throws with ffmpeg's message on failure.
  void finish();

 private:
  void abandon();
  void feed();
  int endChild(bool stop);  // stops ffmpeg if asked, ends the feeder, closes the pipe, waits; its wait status

  std::string path_, partial_, log_;
  int width_, height_;
  int pipe_ = -1;
  pid_t child_ = -1;
  std::thread feeder_, audioFeeder_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::uint8_t> pending_;
  bool hasPending_ = false, stopping_ = false, failed_ = false;
};

}  // namespace kouxing::cli
