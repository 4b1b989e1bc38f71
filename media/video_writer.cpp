#include "media/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "kouxing/error.h"

namespace kouxing::media {

namespace {

// (the system's limit: out of file descriptors, most likely)
Error noPipe() {
  return Error(ErrorKind::Limit, std::string("cannot make a pipe for ffmpeg: ") + std::strerror(errno));
}

std::uint64_t bigEndian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = v << 8 | p[i];
  return v;
}

}  // namespace

// ffmpeg can exit 0 after a failed write (a full disk): the file must be an MP4 whose top-level
// boxes (ISO/IEC 14496-12: 32-bit size, type; size 1: a 64-bit size follows) tile it exactly,
// starting with ftyp and holding moov and mdat.
void checkMp4File(const std::string& path, const std::string& name) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw Error(ErrorKind::Input, std::string("ffmpeg wrote nothing readable (") + std::strerror(errno) + ")", name);
  struct stat st {};
  ::fstat(fd, &st);
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  std::uint64_t at = 0;
  bool ftyp = false, moov = false, mdat = false;
  std::string problem;
  while (at < size && problem.empty()) {
    unsigned char head[16];
    if (size - at < 8 || ::pread(fd, head, 16, static_cast<off_t>(at)) < 8) {
      problem = "a box cut short at byte " + std::to_string(at);
      break;
    }
    std::uint64_t boxSize = bigEndian(head, 4);
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (boxSize == 1) boxSize = size - at >= 16 ? bigEndian(head + 8, 8) : 0;
    if (boxSize == 0 && bigEndian(head, 4) == 0) boxSize = size - at;  // to the end of the file
    if (boxSize < 8 || boxSize > size - at)
      problem = "box '" + type + "' at byte " + std::to_string(at) + " is cut short";
    if (at == 0 && type != "ftyp") problem = "it does not start with an ftyp box";
    ftyp |= type == "ftyp", moov |= type == "moov", mdat |= type == "mdat";
    at += boxSize;
  }
  ::close(fd);
  if (problem.empty() && !(ftyp && moov && mdat))
    problem = "it lacks its " + std::string(!moov ? "moov" : "mdat") + " box";
  if (!problem.empty())
    throw Error(ErrorKind::Input,
                "the video ffmpeg wrote is not whole (" + problem + "; a full disk?); nothing replaced", name);
}

// The path of `program` on $PATH, or empty.
std::string onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', at), dirs.size());
    const std::string candidate = (colon == at ? std::string(".") : dirs.substr(at, colon - at)) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    at = colon + 1;
  }
  return {};
}

VideoWriter::VideoWriter(Output& output, int width, int height, int fps, const Audio* audio)
    : output_(output), width_(width), height_(height) {
  if (width % 2 || height % 2) throw Error(ErrorKind::Argument, "video frames need an even width and height");
  if (onPath("ffmpeg").empty()) throw Error(ErrorKind::Data, "not found on PATH (scripts/setup installs it)", "ffmpeg");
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
  // The voice, named without version strings (the same options give the same bytes).
  if (audio && !audio->voice.empty()) args.insert(args.end(), {"-metadata", "comment=kouxing voice: " + audio->voice});
  args.insert(args.end(), {
      "-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-threads", "1",
      "-movflags", "+faststart", "-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact",
      "-f", "mp4", output.writePath()});
  // clang-format on
  int fds[2], audioFds[2] = {-1, -1}, errFds[2];
  if (::pipe2(errFds, O_CLOEXEC) != 0 || ::pipe(fds) != 0) throw noPipe();
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  if (audio) {
    if (::pipe(audioFds) != 0) {
      ::close(fds[0]), ::close(fds[1]);
      throw noPipe();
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
  // its messages come back on a pipe (no log file to leave behind)
  posix_spawn_file_actions_adddup2(&actions, errFds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, errFds[1], 2);
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  // started and listed with the signals held (ffmpeg itself gets this thread's own mask)
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  const pid_t started = startWriterProcess([&](const sigset_t& programMask) {
    posix_spawnattr_setsigmask(&attributes, &programMask);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    return ::posix_spawnp(&pid, "ffmpeg", &actions, &attributes, argv.data(), environ) == 0 ? pid : -1;
  });
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(errFds[1]);
  const bool failed = started < 0;
  child_ = failed ? -1 : started;
  if (failed) {
    ::close(errFds[0]);
    ::close(fds[0]), ::close(fds[1]);
    if (audio) ::close(audioFds[0]), ::close(audioFds[1]);
    child_ = -1;
    throw Error(ErrorKind::Data, "cannot run ffmpeg (scripts/setup installs it)");
  }
  ::close(fds[0]);
  pipe_ = fds[1];
  messageReader_ = std::thread([this, fd = errFds[0]] {
    char buf[4096];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) != 0) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      if (messages_.size() < 65536) messages_.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
  });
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
  ::signal(SIGPIPE, SIG_IGN);  // a failed ffmpeg shows as a write error, not a dead kouxing
  feeder_ = std::thread([this] { feed(); });
}

VideoWriter::~VideoWriter() { abandon(); }

void VideoWriter::write(const render::Image& frame) {
  KOUXING_ASSERT(frame.width == width_ && frame.height == height_, "every frame has the video's size");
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
    throw Error(ErrorKind::Internal, "ffmpeg stopped reading frames and yet exited 0", output_.path());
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
  listWriterProcess(0);
  if (messageReader_.joinable()) messageReader_.join();
  return status;
}

void VideoWriter::finish() {
  if (child_ < 0) return;
  const int status = endChild(false);
  std::string text = messages_;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(ErrorKind::Input, "ffmpeg failed" + (text.empty() ? std::string() : ": " + text), output_.path());
  output_.sync();  // ffmpeg wrote the file by its path; a write error it kept to itself shows here
  if (!output_.throughSpecialFile()) checkMp4File(output_.writePath(), output_.path());
}

void VideoWriter::abandon() {
  if (child_ < 0) return;
  endChild(true);
}

}  // namespace kouxing::media
