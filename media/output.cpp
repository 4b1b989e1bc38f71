// The output writer (see output.h): temporary files beside the target, synced, checked and
// renamed; special files written through; temporary files removed on every way out.
#include "media/output.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "kouxing/error.h"

namespace kouxing::media {

namespace {

// The temporary files and folders to remove when a signal ends the process. A signal handler may
// only call async-signal-safe functions, so the paths live in fixed buffers and frame names are
// put together by hand.
struct TemporarySlot {
  char path[PATH_MAX];
  volatile std::sig_atomic_t used;
  volatile std::sig_atomic_t frames;      // -1: a file; else a staging folder holding frames 0…frames
  volatile std::sig_atomic_t madeParent;  // a staging folder's parent was made by this run: remove it too
};
constexpr int kSlots = 16;
TemporarySlot gSlots[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// "DIR/frame_NNNNN.png" into `out` without snprintf.
void frameName(const char* dir, long index, char* out, std::size_t size) {
  std::size_t n = 0;
  for (const char* p = dir; *p && n + 1 < size; ++p) out[n++] = *p;
  const char prefix[] = "/frame_";
  for (const char* p = prefix; *p && n + 1 < size; ++p) out[n++] = *p;
  char digits[20];
  int d = 0;
  do digits[d++] = static_cast<char>('0' + index % 10), index /= 10;
  while (index > 0 && d < 20);
  while (d < 5) digits[d++] = '0';
  while (d > 0 && n + 1 < size) out[n++] = digits[--d];
  for (const char* p = ".png"; *p && n + 1 < size; ++p) out[n++] = *p;
  out[n] = 0;
}

void removeTemporary(TemporarySlot& slot) {
  if (slot.frames < 0) {
    ::unlink(slot.path);
    return;
  }
  char name[PATH_MAX + 32];
  for (long i = 0; i <= slot.frames; ++i) {
    frameName(slot.path, i, name, sizeof name);
    ::unlink(name);
  }
  ::rmdir(slot.path);
  if (slot.madeParent) {  // the parent is the path up to its last '/'
    std::size_t n = 0;
    for (std::size_t i = 0; slot.path[i]; ++i)
      if (slot.path[i] == '/') n = i;
    if (n > 0 && n < sizeof name) {
      for (std::size_t i = 0; i < n; ++i) name[i] = slot.path[i];
      name[n] = 0;
      ::rmdir(name);  // only if empty
    }
  }
}

volatile std::sig_atomic_t gWriterProcess = 0;  // a program writing an output by its path (ffmpeg)

void removeTemporariesAndDie(int signal) {
  // the writer first: it could otherwise make the file again after it was removed
  if (const pid_t writer = static_cast<pid_t>(gWriterProcess); writer > 0) {
    ::kill(writer, SIGKILL);
    ::waitpid(writer, nullptr, 0);
  }
  for (auto& slot : gSlots)
    if (slot.used) removeTemporary(slot);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// Signals are held while a temporary file is made and listed, so that none is left unlisted.
struct HeldSignals {
  sigset_t old;
  HeldSignals() {
    sigset_t all;
    sigemptyset(&all);
    for (int s : kSignals) sigaddset(&all, s);
    pthread_sigmask(SIG_BLOCK, &all, &old);
  }
  ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &old, nullptr); }
};

int listTemporary(const std::string& path, long frames) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i)
    if (!gSlots[i].used) {
      std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
      gSlots[i].frames = static_cast<std::sig_atomic_t>(frames);
      gSlots[i].madeParent = 0;
      gSlots[i].used = 1;
      return i;
    }
  return -1;
}

void unlist(int& slot) {
  if (slot >= 0) gSlots[slot].used = 0;
  slot = -1;
}

std::string reason() { return std::strerror(errno); }

mode_t currentUmask() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return m;
}

void writeAll(int fd, std::string_view bytes, const std::string& name) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw Error(ErrorKind::Input, "cannot write (" + (n < 0 ? reason() : std::string("nothing written")) + ")", name);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

void removeTemporariesOnSignals() {
  for (int s : kSignals) std::signal(s, removeTemporariesAndDie);
  std::signal(SIGPIPE, SIG_IGN);  // a closed pipe is a write error, reported like any other
}

void listWriterProcess(pid_t process) { gWriterProcess = static_cast<std::sig_atomic_t>(process); }

pid_t startWriterProcess(const std::function<pid_t(const sigset_t& programMask)>& start) {
  HeldSignals held;
  const pid_t process = start(held.old);
  if (process > 0) listWriterProcess(process);
  return process;
}

namespace {
std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "host";
  std::string kept;
  for (const char* c = name; *c && kept.size() < 32; ++c)
    if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' || *c == '_') kept += *c;
  return kept.empty() ? "host" : kept;
}
}  // namespace

std::string temporaryPrefix() {
  static const std::string host = hostName();  // before any signal: not made in a handler
  return ".kouxing-" + host + "-" + std::to_string(::getpid()) + "-";
}

namespace {
// Whether process `pid` is gone: no such process, or a zombie (dead, not yet waited for: killed
// processes whose parent died are reaped by init, which in a container may never do it).
bool processGone(long pid) {
  if (pid <= 0 || pid > INT_MAX) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0) return errno == ESRCH;
  std::FILE* stat = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (!stat) return false;
  char line[512] = {};
  const bool read = std::fgets(line, sizeof line, stat) != nullptr;
  std::fclose(stat);
  const char* close = read ? std::strrchr(line, ')') : nullptr;  // "PID (NAME) STATE …"
  return close && close[1] == ' ' && close[2] == 'Z';
}
}  // namespace

std::size_t removeAbandonedTemporaries(const std::string& folder) {
  const std::string mine = ".kouxing-" + hostName() + "-";
  std::size_t removed = 0;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(mine)) continue;
    const std::string rest = name.substr(mine.size());
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (!processGone(pid)) continue;
    std::error_code gone;
    // not followed: a link of that name is removed, never what it points to
    if (it->is_symlink(gone) || !it->is_directory(gone))
      removed += std::filesystem::remove(it->path(), gone);
    else
      removed += std::filesystem::remove_all(it->path(), gone) > 0;
  }
  return removed;
}

void writeStdout(std::string_view bytes) { writeAll(1, bytes, "standard output"); }

Output::Output(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    stdout_ = true, fd_ = 1, writePath_ = "/dev/stdout";
    return;
  }
  if (path_.empty()) throw Error(ErrorKind::Argument, "an output is named by an empty path");
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (exists) {
    if (S_ISDIR(st.st_mode)) throw Error(ErrorKind::Input, "is a folder (name a file)", path_);
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {  // /dev/null, a terminal, a named pipe
      fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd_ < 0) throw Error(ErrorKind::Input, "cannot open (" + reason() + ")", path_);
      special_ = true, writePath_ = path_;
      return;
    }
    if (!S_ISREG(st.st_mode))
      throw Error(ErrorKind::Input, "a block device or socket, not a file kouxing writes", path_);
    if (::access(path_.c_str(), W_OK) != 0)  // as a shell's > would refuse it
      throw Error(ErrorKind::Input, "cannot write (" + reason() + "); kouxing does not replace a file you cannot write",
                  path_);
    char* real = ::realpath(path_.c_str(), nullptr);  // through symbolic links: the file they point to
    if (!real) throw Error(ErrorKind::Input, reason(), path_);
    target_ = real;
    std::free(real);
  } else if (errno == ENOENT || errno == ENOTDIR) {
    struct stat link {};
    if (::lstat(path_.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
      throw Error(ErrorKind::Input, "a symbolic link to a missing file (kouxing follows links to files only)", path_);
    target_ = path_;
  } else {
    throw Error(ErrorKind::Input, reason(), path_);
  }
  std::string folder = std::filesystem::path(target_).parent_path().string();
  if (folder.empty()) folder = ".";
  struct stat fst {};
  if (::stat(folder.c_str(), &fst) != 0 || !S_ISDIR(fst.st_mode))
    throw Error(ErrorKind::Input, "no such folder '" + folder + "'", path_);
  std::string temporary = folder + "/" + temporaryPrefix() + "XXXXXX";
  {
    HeldSignals held;
    fd_ = ::mkostemp(temporary.data(), O_CLOEXEC);
    if (fd_ < 0) throw Error(ErrorKind::Input, "cannot write in '" + folder + "' (" + reason() + ")", path_);
    slot_ = listTemporary(temporary, -1);
  }
  writePath_ = temporary;
  if (exists) {
    ::fchmod(fd_, st.st_mode & 07777);
    if (::geteuid() == 0 && ::fchown(fd_, st.st_uid, st.st_gid) != 0) {
      // the permissions are kept even where the owner cannot be
    }
  } else {
    ::fchmod(fd_, 0666 & ~currentUmask());
  }
}

Output::~Output() {
  if (fd_ >= 0 && !stdout_) ::close(fd_);
  if (!special_ && !stdout_ && !committed_ && !writePath_.empty()) ::unlink(writePath_.c_str());
  unlist(slot_);
}

void Output::write(std::string_view bytes) {
  if (fd_ < 0) throw Error(ErrorKind::Input, "written after it was closed", path_);
  writeAll(fd_, bytes, stdout_ ? "standard output" : path_);
}

void Output::sync() {
  if (synced_) return;
  synced_ = true;
  if (stdout_) return;
  const int fd = fd_;
  fd_ = -1;
  // A full disk can show only here: data written to the page cache fails at fsync or close.
  if (!special_ && ::fsync(fd) != 0) {
    const std::string why = reason();
    ::close(fd);
    throw Error(ErrorKind::Input, "cannot write (" + why + ")", path_);
  }
  if (::close(fd) != 0) throw Error(ErrorKind::Input, "cannot write (" + reason() + ")", path_);
}

void Output::commit() {
  if (committed_) return;
  sync();
  if (stdout_ || special_) {
    committed_ = true;
    return;
  }
  if (::rename(writePath_.c_str(), target_.c_str()) != 0)
    throw Error(ErrorKind::Input, "cannot replace it (" + reason() + ")", path_);
  committed_ = true;
  unlist(slot_);
}

Output& Outputs::prepare(const std::string& path) {
  for (auto& o : outputs_)
    if (o->path() == path) return *o;
  return *outputs_.emplace_back(std::make_unique<Output>(path));
}

void Outputs::commitAll() {
  for (auto& o : outputs_) o->sync();  // every output written and good before any replaces a file
  for (auto& o : outputs_) o->commit();
  outputs_.clear();
}

void Outputs::abandonAll() { outputs_.clear(); }

Outputs& outputs() {
  static Outputs all;
  return all;
}

OutputFolder::OutputFolder(const std::string& folder) : folder_(folder) {
  while (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();
  struct stat st {};
  if (::stat(folder_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw Error(ErrorKind::Input, "exists and is not a folder", folder);
  } else {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw Error(ErrorKind::Input, "cannot make the folder (" + ec.message() + ")", folder);
    made_ = true;
  }
  std::string staging = folder_ + "/" + temporaryPrefix() + "XXXXXX";
  HeldSignals held;
  if (!::mkdtemp(staging.data())) {
    const std::string why = reason();
    if (made_) ::rmdir(folder_.c_str());
    throw Error(ErrorKind::Input, "cannot write in it (" + why + ")", folder);
  }
  staging_ = staging;
  slot_ = listTemporary(staging_, 0);
  if (slot_ >= 0) gSlots[slot_].madeParent = made_;
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  if (slot_ >= 0) {
    removeTemporary(gSlots[slot_]);  // and the folder, if this run made it and it is empty
    unlist(slot_);
  } else {
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
  }
  if (made_) ::rmdir(folder_.c_str());  // only if empty
}

void OutputFolder::write(std::size_t index, std::string_view bytes) {
  char name[PATH_MAX + 32];
  frameName(staging_.c_str(), static_cast<long>(index), name, sizeof name);
  if (slot_ >= 0) gSlots[slot_].frames = static_cast<std::sig_atomic_t>(index);
  const int fd = ::open(name, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw Error(ErrorKind::Input, "cannot write a frame (" + reason() + ")", folder_ + "/");
  try {
    writeAll(fd, bytes, folder_ + "/");
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw Error(ErrorKind::Input, "cannot write a frame (" + reason() + ")", folder_ + "/");
  written_ = std::max(written_, index + 1);
}

void OutputFolder::commit() {
  char from[PATH_MAX + 32], to[PATH_MAX + 32];
  for (std::size_t i = 0; i < written_; ++i) {
    frameName(staging_.c_str(), static_cast<long>(i), from, sizeof from);
    frameName(folder_.c_str(), static_cast<long>(i), to, sizeof to);
    if (::rename(from, to) != 0)
      throw Error(ErrorKind::Input, "cannot move a frame into place (" + reason() + ")", folder_ + "/");
  }
  // the frames of an earlier, longer run
  if (DIR* dir = ::opendir(folder_.c_str())) {
    std::vector<std::string> stale;
    while (const dirent* e = ::readdir(dir)) {
      const std::string name = e->d_name;
      if (name.size() < 15 || !name.starts_with("frame_") || !name.ends_with(".png")) continue;
      const std::string digits = name.substr(6, name.size() - 10);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 12) continue;
      if (std::stoull(digits) >= written_) stale.push_back(folder_ + "/" + name);
    }
    ::closedir(dir);
    for (const auto& f : stale) ::unlink(f.c_str());
  }
  ::rmdir(staging_.c_str());
  unlist(slot_);
  committed_ = true;
}

}  // namespace kouxing::media
