#include "cli/frame_workers.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include "kouxing/error.h"

namespace kouxing::cli {
namespace {

// What a worker tells the parent, a byte each, on its `ready` pipe.
constexpr char kFrameDone = 'F';  // its next frame is in its next slot
constexpr int kOutOfMemory = -2;  // a worker's error kind for std::bad_alloc
constexpr char kFailed = 'E';     // then the error's kind (an int, -1: not a kouxing::Error) and message, to EOF
constexpr char kTimings = 'T';    // then its PaintTimings, and it exits

// At most this much memory for the frames in flight, whatever their size.
constexpr std::size_t kSharedBudget = std::size_t{512} << 20;

bool readAll(int fd, void* to, std::size_t bytes) {
  auto* at = static_cast<char*>(to);
  while (bytes > 0) {
    const ssize_t n = ::read(fd, at, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += n, bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

bool writeAll(int fd, const void* from, std::size_t bytes) {
  const auto* at = static_cast<const char*>(from);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, at, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += n, bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

void sendError(int fd, int kind, const std::string& message) {
  writeAll(fd, &kFailed, 1);
  writeAll(fd, &kind, sizeof kind);
  writeAll(fd, message.data(), message.size());
}

// A worker: frames first, first + step, … of the performance, each into the next of its slots
// once the parent has freed it. Never returns.
[[noreturn]] void drawFrames(const pipeline::Performance& performance, std::shared_ptr<const muscle::FaceModel> model,
                             const pipeline::Picture& picture, std::size_t first, std::size_t step, int ready,
                             int release, unsigned char* slots, std::size_t slotCount, std::size_t frameBytes) {
  try {
    pipeline::Painter painter(std::move(model), picture);
    std::size_t local = 0;
    for (std::size_t i = first; i < performance.curves.frames.size(); i += step, ++local) {
      const render::Image image = painter.paint(performance.curves.frames[i]);
      KOUXING_ASSERT(image.rgba.size() == frameBytes, "every frame has the picture's size");
      char token = 0;
      if (!readAll(release, &token, 1)) _exit(3);  // the parent stopped
      std::memcpy(slots + (local % slotCount) * frameBytes, image.rgba.data(), frameBytes);
      if (!writeAll(ready, &kFrameDone, 1)) _exit(3);
    }
    const pipeline::PaintTimings timings = painter.timings();
    writeAll(ready, &kTimings, 1);
    writeAll(ready, &timings, sizeof timings);
    _exit(0);
  } catch (const Error& e) {
    sendError(ready, static_cast<int>(e.kind()), e.what());
  } catch (const std::bad_alloc&) {  // the system's limit, as in the parent (cli/main.cpp)
    sendError(ready, kOutOfMemory, "out of memory");
  } catch (const std::exception& e) {
    sendError(ready, -1, e.what());
  }
  _exit(1);
}

}  // namespace

FrameWorkers::FrameWorkers(const pipeline::Performance& performance, std::shared_ptr<const muscle::FaceModel> model,
                           const pipeline::Picture& picture, int count)
    : width_(picture.width()), height_(picture.height()) {
  frames_ = performance.curves.frames.size();
  frameBytes_ = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4;
  const auto n = static_cast<std::size_t>(std::max(count, 1));
  slots_ = std::clamp<std::size_t>(kSharedBudget / std::max<std::size_t>(1, n * frameBytes_), 1, 3);
  sharedBytes_ = std::max<std::size_t>(1, n * slots_ * frameBytes_);
  void* shared = ::mmap(nullptr, sharedBytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED)
    throw Error(ErrorKind::Limit, "cannot map " + std::to_string(sharedBytes_ >> 20) + " MB for the frame workers (" +
                                      std::strerror(errno) + "); try --jobs 1");
  shared_ = static_cast<unsigned char*>(shared);
  const pid_t parent = ::getpid();
  try {
    for (std::size_t k = 0; k < n; ++k) {
      int ready[2], release[2];
      if (::pipe2(ready, O_CLOEXEC) != 0) throw Error(ErrorKind::Limit, "cannot make a pipe for a frame worker");
      if (::pipe2(release, O_CLOEXEC) != 0) {
        ::close(ready[0]), ::close(ready[1]);
        throw Error(ErrorKind::Limit, "cannot make a pipe for a frame worker");
      }
      const pid_t pid = ::fork();
      if (pid < 0) {
        for (int fd : {ready[0], ready[1], release[0], release[1]}) ::close(fd);
        throw Error(ErrorKind::Limit, std::string("cannot start a frame worker (") + std::strerror(errno) + ")");
      }
      if (pid == 0) {
        // The worker: the parent's outputs are the parent's to remove; it dies with the parent.
        for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(s, SIG_DFL);
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) _exit(3);
        for (const Worker& w : workers_) ::close(w.ready), ::close(w.release);
        ::close(ready[0]), ::close(release[1]);
        ::setenv("LP_NUM_THREADS", "0", 0);  // llvmpipe on this thread, no rasterizer threads (unless set otherwise)
        drawFrames(performance, model, picture, k, n, ready[1], release[0], shared_ + k * slots_ * frameBytes_, slots_,
                   frameBytes_);
      }
      ::close(ready[1]), ::close(release[0]);
      workers_.push_back({pid, ready[0], release[1], false});
      for (std::size_t s = 0; s < slots_; ++s) writeAll(release[1], "x", 1);  // every slot free
    }
  } catch (...) {
    stop();
    throw;
  }
}

FrameWorkers::~FrameWorkers() { stop(); }

void FrameWorkers::stop() {
  for (Worker& w : workers_) {
    if (!w.finished && w.pid > 0) {
      ::kill(w.pid, SIGKILL);
      ::waitpid(w.pid, nullptr, 0);
      w.finished = true;
    }
    if (w.ready >= 0) ::close(w.ready);
    if (w.release >= 0) ::close(w.release);
    w.ready = w.release = -1;
  }
  if (shared_) ::munmap(shared_, sharedBytes_);
  shared_ = nullptr;
}

void FrameWorkers::failed(Worker& w, char first) {
  // its error, when it sent one (`first` is the message's first byte, 0 at the end of the pipe);
  // else how it ended
  std::string message;
  int kind = -1;
  if (first == kFailed && readAll(w.ready, &kind, sizeof kind)) {
    char chunk[4096];
    for (ssize_t n; (n = ::read(w.ready, chunk, sizeof chunk)) > 0;) message.append(chunk, static_cast<std::size_t>(n));
  }
  int status = 0;
  if (::waitpid(w.pid, &status, 0) == w.pid) w.finished = true;
  stop();
  if (message.empty())  // killed, or out of memory: not the input's fault
    throw Error(ErrorKind::Limit, "a frame worker stopped (" +
                                      (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                           : "exit " + std::to_string(WEXITSTATUS(status))) +
                                      "): killed, or out of memory?");
  if (kind == kOutOfMemory) throw std::bad_alloc();
  if (kind < 0) throw Error(ErrorKind::Internal, message);
  throw Error(static_cast<ErrorKind>(kind), message);
}

render::Image FrameWorkers::frame(std::size_t index) {
  const std::size_t n = workers_.size();
  KOUXING_ASSERT(n > 0 && index < frames_, "a frame the workers draw");
  Worker& w = workers_[index % n];
  char message = 0;
  if (!readAll(w.ready, &message, 1)) message = 0;
  if (message != kFrameDone) failed(w, message);
  const unsigned char* slot = shared_ + ((index % n) * slots_ + (index / n) % slots_) * frameBytes_;
  render::Image image;
  image.width = width_;
  image.height = height_;
  image.rgba.assign(slot, slot + frameBytes_);
  writeAll(w.release, "x", 1);
  return image;
}

pipeline::PaintTimings FrameWorkers::timings() {
  pipeline::PaintTimings sum;
  for (Worker& w : workers_) {
    if (w.finished) continue;
    char message = 0;
    pipeline::PaintTimings t;
    if (!readAll(w.ready, &message, 1) || message != kTimings || !readAll(w.ready, &t, sizeof t)) continue;
    ::waitpid(w.pid, nullptr, 0);
    w.finished = true;
    sum.deformMs += t.deformMs;
    sum.composeMs += t.composeMs;
    sum.render.subdivideMs += t.render.subdivideMs;
    sum.render.drawMs += t.render.drawMs;
    sum.render.readbackMs += t.render.readbackMs;
    sum.render.draws += t.render.draws;
  }
  return sum;
}

}  // namespace kouxing::cli
