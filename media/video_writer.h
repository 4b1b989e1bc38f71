// Video out through the ffmpeg program: RGBA frames fed over a pipe, encoded as H.264 in MP4
// (yuv420p, +faststart, bit-exact headers so the same frames give the same bytes), into an
// Output (media/output.h): the file replaces its path only when it is whole and the command done.
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "media/output.h"
#include "render/renderer.h"

namespace kouxing::media {

// Throws kouxing::Error (ErrorKind::Input) naming `name` unless the file at `path` is an MP4 whose top-level boxes tile
// it whole, with ftyp, moov and mdat (what ffmpeg's exit status does not promise).
void checkMp4File(const std::string& path, const std::string& name);

class VideoWriter {
 public:
  // Audio to mux: 16-bit little-endian mono samples, as long as the video.
  struct Audio {
    int sampleRate = 0;
    std::string pcm;
    std::string voice;  // who speaks, written as the file's comment ("kouxing voice: …"); none when empty
  };
  // Starts ffmpeg writing into `output`; width and height must be even. Throws an Error when
  // ffmpeg is not there.
  VideoWriter(Output& output, int width, int height, int fps, const Audio* audio = nullptr);
  ~VideoWriter();  // unfinished: stops ffmpeg (the Output removes the partial file)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // The size given at construction. Returns once the frame is handed to the feeder thread (it
  // waits while the previous frame is still going into ffmpeg's pipe).
  void write(const render::Image& frame);
  // Waits for ffmpeg and checks what it wrote (synced, a whole MP4); throws an Error with
  // ffmpeg's message on failure.
  void finish();

 private:
  void abandon();
  void feed();
  int endChild(bool stop);  // stops ffmpeg if asked, ends the feeder, closes the pipe, waits; its wait status

  Output& output_;
  std::string messages_;  // ffmpeg's, read by messageReader_
  int width_, height_;
  int pipe_ = -1;
  pid_t child_ = -1;
  std::thread feeder_, audioFeeder_, messageReader_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::uint8_t> pending_;
  bool hasPending_ = false, stopping_ = false, failed_ = false;
};

}  // namespace kouxing::media
