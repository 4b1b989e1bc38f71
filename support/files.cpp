// Bounded reading of inputs (support/files.h).
#include "support/files.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "kouxing/error.h"

namespace kouxing::support {

namespace {
[[noreturn]] void cannotRead(const std::string& name) {
  throw Error(ErrorKind::Input, std::string("cannot read (") + std::strerror(errno) + ")", name);
}
}  // namespace

std::string readDescriptor(int fd, const std::string& name, std::size_t sizeHint) {
  std::string data;
  // a regular file's size, read straight into one buffer (the 9.6 MB lexicon: growing the string
  // by appends touched twice the memory, a third of kouxing's start-up)
  if (sizeHint > 0 && sizeHint <= kMaxInputBytes) {
    data.resize(sizeHint);
    std::size_t got = 0;
    while (got < sizeHint) {
      const ssize_t n = ::read(fd, data.data() + got, sizeHint - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) cannotRead(name);
      if (n == 0) break;  // the file shrank
      got += static_cast<std::size_t>(n);
    }
    data.resize(got);
  }
  char buf[65536];
  while (true) {  // the rest, if the file grew, or all of a pipe
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) cannotRead(name);
    if (n == 0) return data;
    data.append(buf, static_cast<std::size_t>(n));
    if (data.size() > kMaxInputBytes) throw Error(ErrorKind::Limit, "input larger than 16 MiB", name);
  }
}

const char* kindOfFile(mode_t mode) {
  if (S_ISREG(mode)) return "a file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

std::string readFile(const std::string& path) {
  if (path == "-") return readDescriptor(0, "<stdin>");
  // Opened without blocking: a FIFO with no writer would otherwise hold the open for ever.
  // only standard input ("-") is read as a stream; a named input must be a file
  auto notAFile = [&](mode_t mode) {
    return Error(ErrorKind::Input,
                 std::string("is ") + kindOfFile(mode) + ", not a file (only - reads standard input as a stream)",
                 path);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    const int why = errno;
    struct stat st {};
    if (why == ENXIO && ::stat(path.c_str(), &st) == 0) throw notAFile(st.st_mode);  // a socket
    throw Error(ErrorKind::Input, std::string("cannot open (") + std::strerror(why) + ")", path);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const mode_t mode = st.st_mode;
    ::close(fd);
    throw notAFile(mode);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  try {
    std::string data = readDescriptor(fd, path, static_cast<std::size_t>(st.st_size));
    ::close(fd);
    return data;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

InputLines::InputLines(const std::string& path, std::size_t maxLineBytes, double waitSeconds)
    : name_(path == "-" ? "<stdin>" : path),
      maxLineBytes_(maxLineBytes),
      waitMs_(static_cast<int>(std::min(waitSeconds, 86400.0) * 1000)) {
  if (path == "-") {
    fd_ = 0;
  } else {
    // without blocking: opening a FIFO with no writer would wait for one for ever
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) {
      const int why = errno;
      struct stat st {};
      if (why == ENXIO && ::stat(path.c_str(), &st) == 0)  // a socket
        throw Error(ErrorKind::Input, std::string("is ") + kindOfFile(st.st_mode) + ", not a file, a pipe or a FIFO",
                    name_);
      throw Error(ErrorKind::Input, std::string("cannot open (") + std::strerror(why) + ")", name_);
    }
    ownFd_ = true;
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int why = errno;
    if (ownFd_) ::close(fd_);
    errno = why;
    cannotRead(name_);
  }
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) {
    if (ownFd_) ::close(fd_);
    throw Error(ErrorKind::Input, std::string("is ") + kindOfFile(st.st_mode) + ", not a file, a pipe or a FIFO",
                name_);
  }
  stream_ = S_ISFIFO(st.st_mode);
}

InputLines::~InputLines() {
  if (ownFd_) ::close(fd_);
}

bool InputLines::fill() {
  if (ended_) return false;
  for (;;) {
    if (stream_) {  // wait for the writer, at most waitMs_ (a FIFO with none yet waits here too)
      pollfd p{fd_, POLLIN, 0};
      const int ready = ::poll(&p, 1, waitMs_);
      if (ready < 0 && errno == EINTR) continue;
      if (ready < 0) cannotRead(name_);
      if (ready == 0) {
        char waited[32];
        std::snprintf(waited, sizeof waited, "%g", waitMs_ / 1000.0);
        throw Error(ErrorKind::Input,
                    std::string("nothing came for ") + waited + " s" +
                        (number_ ? " after line " + std::to_string(number_) : std::string()) +
                        " (a FIFO with no writer, or a writer that stalled)",
                    name_);
      }
    }
    char chunk[65536];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) cannotRead(name_);
    if (n == 0) return !(ended_ = true);
    buffer_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
}

bool InputLines::next(std::string& line) {
  for (;;) {
    const auto end = buffer_.find('\n', at_);
    if (end != std::string::npos || (ended_ && at_ < buffer_.size())) {
      const auto stop = end == std::string::npos ? buffer_.size() : end;
      ++number_;
      if (stop - at_ > maxLineBytes_) break;
      line.assign(buffer_, at_, stop - at_);
      at_ = end == std::string::npos ? buffer_.size() : end + 1;
      if (at_ > 65536) buffer_.erase(0, at_), at_ = 0;
      return true;
    }
    if (buffer_.size() - at_ > maxLineBytes_) {
      ++number_;
      break;
    }
    if (!fill() && at_ >= buffer_.size()) return false;  // at the end, a last line without its end is read above
  }
  throw Error(ErrorKind::Input,
              "the line is longer than " + std::to_string(maxLineBytes_ >> 20) + " MiB (the most a line may hold)",
              name_, static_cast<int>(number_));
}

std::filesystem::path codeFolder() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&codeFolder), &info) != 0 && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    const auto path = std::filesystem::canonical(info.dli_fname, ec);
    if (!ec) return path.parent_path();
  }
  std::error_code ec;
  return std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
}

std::filesystem::path installedPath(const std::filesystem::path& besideCode, const std::filesystem::path& underPrefix) {
  const auto folder = codeFolder();
  std::error_code ec;
  if (std::filesystem::exists(folder / besideCode, ec)) return folder / besideCode;
  // PREFIX/bin or PREFIX/lib, and PREFIX/lib/<multiarch> (Debian's libdir under /usr)
  const auto prefix = folder.parent_path();
  for (const auto& p : {prefix, prefix.parent_path()})
    if (std::filesystem::exists(p / underPrefix, ec)) return p / underPrefix;
  return {};
}

}  // namespace kouxing::support
