// say's frames drawn by worker processes. llvmpipe draws a frame on all the machine's cores, but
// only its rasterizer runs in parallel: the vertices and the binning run on the calling thread
// while the rasterizer waits, and the rasterizer's threads wait for the slowest tile, so `say`
// used 1.6 of two cores. N processes (forked before any GL context exists, the face model loaded
// and shared copy-on-write), each drawing every N-th frame with llvmpipe on one thread, keep every
// core busy; the frames come back through shared memory and go to the sink in order, the same
// bytes as one process draws (docs/corpus.md has the figures).
#pragma once

#include <sys/types.h>

#include <memory>
#include <vector>

#include "pipeline/pipeline.h"

namespace kouxing::cli {

class FrameWorkers {
 public:
  // Starts `count` (≥ 2) workers over the frames of `performance`, drawn as `picture` shows
  // them. Throws kouxing::Error (ErrorKind::Limit) when they cannot be started.
  FrameWorkers(const pipeline::Performance& performance, std::shared_ptr<const muscle::FaceModel> model,
               const pipeline::Picture& picture, int count);
  ~FrameWorkers();  // stops the workers that are still running
  FrameWorkers(const FrameWorkers&) = delete;
  FrameWorkers& operator=(const FrameWorkers&) = delete;

  // Frame `index` (asked for in order, from 0): waits for its worker. Rethrows a worker's error.
  render::Image frame(std::size_t index);
  // Where the workers' time went, summed over them (once every frame has been taken).
  pipeline::PaintTimings timings();
  int count() const { return static_cast<int>(workers_.size()); }

 private:
  struct Worker {
    pid_t pid = -1;
    int ready = -1;    // the worker's messages: a frame is in its next slot, its error, its timings
    int release = -1;  // the parent's: a slot may be written again
    bool finished = false;
  };
  void stop();
  [[noreturn]] void failed(Worker& worker, char first);
  std::vector<Worker> workers_;
  std::size_t frameBytes_ = 0, slots_ = 0, frames_ = 0;
  int width_ = 0, height_ = 0;
  unsigned char* shared_ = nullptr;  // workers × slots frames, mapped before the fork
  std::size_t sharedBytes_ = 0;
};

}  // namespace kouxing::cli
