#include "cli/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace kouxing::cli {

namespace fs = std::filesystem;

namespace {

// Interrupted (Ctrl-C, kill): remove the partial video and the log, then die as asked. The
// paths live in fixed buffers because a signal handler may only call async-signal-safe code.
char gPartialPath[4096], gLogPath[4096];

void removePartialAndDie(int signal) {
  if (gPartialPath[0]) ::unlink(gPartialPath);
  if (gLogPath[0]) ::unlink(gLogPath);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void guard(const std::string& partial, const std::string& log) {
  std::snprintf(gPartialPath, sizeof gPartialPath, "%s", partial.c_str());
  std::snprintf(gLogPath, sizeof gLogPath, "%s", log.c_str());
  std::signal(SIGINT, removePartialAndDie);
  std::signal(SIGTERM, removePartialAndDie);
  std::signal(SIGHUP, removePartialAndDie);
}

void unguard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGHUP, SIG_DFL);
  gPartialPath[0] = gLogPath[0] = 0;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps, const Audio* audio)
    : path_(path), width_(width), height_(height) {
  if (width % 2 || height % 2) throw std::invalid_argument("video frames need an even width and height");
  partial_ = path + ".tmp" + std::to_string(::getpid());
  log_ = (fs::temp_directory_path() / ("kouxing-ffmpeg-" + std::to_string(::getpid()) + ".log")).string();
  const std::string size = std::to_string(width) + "x" + std::to_string(height), rate = std::to_string(fps);
  // Fixed threads and bit-exact flags: the same frames give the same bytes on any machine with
  // the same ffmpeg. No metadata (encoder versions, times) goes into the file.
  // clang-format off
  std::vector<std::string> args = {
      "ffmpeg", "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "pipe:0"};
  // The audio, when there is some, comes on a second pipe (ffmpeg's fd 3) as 16-bit mono PCM
  // and goes into the file as AAC.
  if (audio)
    args.insert(args.end(), {"-f", "s16le", "-ar", std::to_string(audio->sampleRate), "-ac", "1", "-i", "pipe:3",
                             "-c:a", "aac", "-b:a", "96k", "-flags:a", "+bitexact"});
  args.insert(args.end(), {
      "-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-threads", "1",
      "-movflags", "+faststart", "-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact",
      "-f", "mp4", partial_});
  // clang-format on
  int fds[2], audioFds[2] = {-1, -1};
  if (::pipe(fds) != 0) throw std::runtime_error("cannot make a pipe for ffmpeg");
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  if (audio) {
    if (::pipe(audioFds) != 0) {
      ::close(fds[0]), ::close(fds[1]);
      throw std::runtime_error("cannot make a pipe for ffmpeg");
    }
    ::fcntl(audioFds[1], F_SETFD, FD_CLOEXEC);
  }
  // ffmpeg reads the pipe on stdin and writes its messages to the log.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  if (audio) {
    posix_spawn_file_actions_adddup2(&actions, audioFds[0], 3);
    posix_spawn_file_actions_addclose(&actions, audioFds[0]);
  }
  posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  const int failed = ::posix_spawnp(&child_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed) {
    ::close(fds[0]), ::close(fds[1]);
    if (audio) ::close(audioFds[0]), ::close(audioFds[1]);
    child_ = -1;
    throw std::runtime_error("cannot run ffmpeg (scripts/setup installs it)");
  }
  ::close(fds[0]);
  pipe_ = fds[1];
  if (audio) {
    ::close(audioFds[0]);
    // its own thread: ffmpeg reads the two inputs as it needs them
    audioFeeder_ = std::thread([fd = audioFds[1], bytes = audio->pcm] {
      std::size_t done = 0;
      while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // ffmpeg stopped: its own message says why
        done += static_cast<std::size_t>(n);
      }
      ::close(fd);
    });
  }
  // A pipe of a megabyte (the most an unprivileged process may ask for) holds most of a frame:
  // the renderer waited 0.6 ms a frame for ffmpeg with it, 0.95 ms with the default 64 KiB.
  ::fcntl(pipe_, F_SETPIPE_SZ, 1 << 20);
  guard(partial_, log_);
  ::signal(SIGPIPE, SIG_IGN);  // a failed ffmpeg shows as a write error, not a dead kouxing
  feeder_ = std::thread([this] { feed(); });
}

VideoWriter::~VideoWriter() { abandon(); }

void VideoWriter::write(const render::Image& frame) {
  if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("a video frame changed size");
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !hasPending_; });
    if (!failed_) {
      pending_.assign(frame.rgba.begin(), frame.rgba.end());
      hasPending_ = true;
    }
  }
  changed_.notify_all();
  if (failed_) {
    finish();  // reports ffmpeg's own message
    throw std::runtime_error("ffmpeg stopped reading frames");
  }
}

// The feeder thread: writes each handed-over frame into ffmpeg's pipe, so that the next frame
// is rendered while ffmpeg takes this one.
void VideoWriter::feed() {
  std::vector<std::uint8_t> frame;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return hasPending_ || stopping_; });
      if (!hasPending_) return;
      frame.swap(pending_);
    }
    const std::uint8_t* data = frame.data();
    std::size_t left = frame.size();
    bool ok = true;
    while (left > 0) {
      const ssize_t n = ::write(pipe_, data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ok = false;
        break;
      }
      data += n, left -= static_cast<std::size_t>(n);
    }
    {
      std::lock_guard lock(mutex_);
      hasPending_ = false;
      if (!ok) failed_ = true;
    }
    changed_.notify_all();
  }
}

int VideoWriter::endChild(bool stop) {
  if (stop) ::kill(child_, SIGTERM);  // a write blocked on a full pipe fails, and the feeder ends
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (feeder_.joinable()) feeder_.join();  // the last frame is in the pipe
  ::close(pipe_);                          // before waiting for the audio: ffmpeg may wait for the video's end first
  pipe_ = -1;
  if (audioFeeder_.joinable()) audioFeeder_.join();
  int status = 0;
  while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  unguard();
  return status;
}

void VideoWriter::finish() {
  if (child_ < 0) return;
  const int status = endChild(false);
  std::ifstream logFile(log_);
  std::stringstream message;
  message << logFile.rdbuf();
  std::error_code ec;
  fs::remove(log_, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(partial_, ec);
    std::string text = message.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    throw std::runtime_error("ffmpeg failed" + (text.empty() ? std::string() : ": " + text));
  }
  fs::rename(partial_, path_, ec);
  if (ec) {
    fs::remove(partial_, ec);
    throw std::runtime_error(path_ + ": cannot write");
  }
}

void VideoWriter::abandon() {
  if (child_ < 0) return;
  endChild(true);
  std::error_code ec;
  fs::remove(partial_, ec);
  fs::remove(log_, ec);
}

}  // namespace kouxing::cli
