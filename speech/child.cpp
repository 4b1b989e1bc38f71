// The supervised child process (speech/child.h).
#include "speech/child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace kouxing::speech {

namespace {

constexpr std::array<int, 4> kEndingSignals = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
// How long the pipes may stay open after the child has exited (a grandchild that left its own
// group and holds them is not waited for).
constexpr int kDrainMs = 500;

// The child's process group, for the signal handler (0: none running).
volatile sig_atomic_t gChildGroup = 0;
struct sigaction gPrevious[kEndingSignals.size()];

std::size_t signalIndex(int signal) {
  for (std::size_t k = 0; k < kEndingSignals.size(); ++k)
    if (kEndingSignals[k] == signal) return k;
  return 0;
}

// kouxing is told to stop: the child's group is ended and reaped, then the signal goes on to
// what was there before (the CLI removes its temporary files and dies). Async-signal-safe.
void endChildAndPassOn(int signal) {
  if (const pid_t group = static_cast<pid_t>(gChildGroup); group > 0) {
    ::kill(-group, SIGKILL);
    ::waitpid(group, nullptr, 0);
    gChildGroup = 0;
  }
  ::sigaction(signal, &gPrevious[signalIndex(signal)], nullptr);
  ::raise(signal);  // delivered when this handler returns, to the previous disposition
}

long long nowMs() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<long long>(t.tv_sec) * 1000 + t.tv_nsec / 1000000;
}

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

// Everything a run holds, let go on every way out: the child's group ended and reaped, the
// pipes closed, the signal handlers as they were.
struct Supervision {
  pid_t child = -1;
  bool reaped = false;
  int status = 0;
  int in = -1, out = -1, err = -1;
  bool handlersSet = false;

  void endGroup() const {
    if (child > 0) ::kill(-child, SIGKILL);
  }
  void reap() {
    if (child <= 0 || reaped) return;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    reaped = true;
  }
  static void closeFd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  ~Supervision() {
    if (child > 0 && !reaped) {
      endGroup();
      reap();
    }
    gChildGroup = 0;
    if (handlersSet)
      for (std::size_t k = 0; k < kEndingSignals.size(); ++k) ::sigaction(kEndingSignals[k], &gPrevious[k], nullptr);
    closeFd(in), closeFd(out), closeFd(err);
  }
};

// Whether the child has exited, without reaping it (so that its group can still be ended).
bool hasExited(pid_t child) {
  siginfo_t info{};
  info.si_pid = 0;
  if (::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return errno == ECHILD;
  return info.si_pid == child;
}

}  // namespace

int deadlineMs(const char* variable, int baseMs, int perItemMs, std::size_t items) {
  if (const char* given = std::getenv(variable); given && *given) {
    char* end = nullptr;
    const double seconds = std::strtod(given, &end);
    // decimal only ("0x10" is not ten seconds, nor sixteen)
    const bool decimal = std::strspn(given, "0123456789.") == std::strlen(given);
    if (decimal && end && *end == 0 && seconds > 0 && seconds <= 86400)
      return static_cast<int>(std::lround(seconds * 1000));
    throw ChildError(std::string(variable) + " must be a number of seconds above 0 (it is '" + given + "')");
  }
  const long long ms = baseMs + static_cast<long long>(perItemMs) * static_cast<long long>(items);
  return static_cast<int>(std::min<long long>(ms, 86400LL * 1000));
}

ChildResult runChild(const std::vector<std::string>& argv, std::string_view input, const ChildLimits& limits) {
  // One child at a time in a process: the signal handler knows one group (threads that speak at
  // once take turns).
  static std::mutex oneAtATime;
  const std::lock_guard lock(oneAtATime);
  if (argv.empty()) throw ChildError("no program to run");
  Supervision run;
  int in[2], out[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw ChildError(std::string("cannot make a pipe: ") + std::strerror(errno));
  run.in = in[1];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    throw ChildError(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  run.out = out[0];
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(in[0]), ::close(out[1]);
    throw ChildError(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  run.err = err[0];
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  // The ending signals are held from before the fork until the handlers are in place, so that
  // none finds a child the handler does not know of.
  sigset_t ending, before;
  sigemptyset(&ending);
  for (int s : kEndingSignals) sigaddset(&ending, s);
  ::pthread_sigmask(SIG_BLOCK, &ending, &before);
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child == 0) {
    // In the child only async-signal-safe calls: its own process group, death with kouxing,
    // the pipes as its standard streams, signals as a new program expects them.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(in[0], 0), ::dup2(out[1], 1), ::dup2(err[1], 2);
    struct sigaction deflt {};
    deflt.sa_handler = SIG_DFL;
    for (int s : kEndingSignals) ::sigaction(s, &deflt, nullptr);
    ::sigaction(SIGPIPE, &deflt, nullptr);
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  const int forkErrno = errno;
  ::close(in[0]), ::close(out[1]), ::close(err[1]);
  if (child < 0) {
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    throw ChildError(std::string("cannot start ") + argv[0] + ": " + std::strerror(forkErrno));
  }
  ::setpgid(child, child);  // as the child does, whichever comes first
  run.child = child;
  gChildGroup = child;
  struct sigaction handler {};
  handler.sa_handler = endChildAndPassOn;
  sigemptyset(&handler.sa_mask);
  for (std::size_t k = 0; k < kEndingSignals.size(); ++k) ::sigaction(kEndingSignals[k], &handler, &gPrevious[k]);
  run.handlersSet = true;
  ::pthread_sigmask(SIG_SETMASK, &before, nullptr);

  setNonBlocking(run.in), setNonBlocking(run.out), setNonBlocking(run.err);
  struct sigaction ignorePipe {
  }, previousPipe{};
  ignorePipe.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignorePipe, &previousPipe);  // a child that stops reading is a short write

  ChildResult result;
  const long long start = nowMs(), deadline = start + limits.deadlineMs;
  long long drainUntil = -1;  // set when the child has exited
  std::size_t written = 0;
  if (input.empty()) Supervision::closeFd(run.in);
  char buffer[65536];
  auto fail = [&](const std::string& why) {
    ::sigaction(SIGPIPE, &previousPipe, nullptr);
    throw ChildError(why);
  };
  while (true) {
    if (drainUntil < 0 && hasExited(child)) {
      run.endGroup();  // what it left running (a grandchild holding its pipes)
      run.reap();
      Supervision::closeFd(run.in);
      drainUntil = nowMs() + kDrainMs;
    }
    if (drainUntil >= 0 && run.out < 0 && run.err < 0) break;
    const long long now = nowMs();
    if (drainUntil >= 0 && now >= drainUntil) break;
    if (drainUntil < 0 && now >= deadline) {
      run.endGroup();
      run.reap();
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.1f", limits.deadlineMs / 1000.0);
      fail(std::string(argv[0]) + " did not finish within " + seconds + " s (ended)");
    }
    pollfd fds[3] = {{run.in, POLLOUT, 0}, {run.out, POLLIN, 0}, {run.err, POLLIN, 0}};
    const long long until = drainUntil >= 0 ? drainUntil : std::min(deadline, now + 50);
    if (::poll(fds, 3, static_cast<int>(std::max(0LL, until - now))) < 0 && errno != EINTR)
      fail(std::string("cannot wait for ") + argv[0] + ": " + std::strerror(errno));
    if (run.in >= 0 && (fds[0].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(run.in, input.data() + written, std::min<std::size_t>(input.size() - written, 65536));
      if (n > 0) written += static_cast<std::size_t>(n);
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) Supervision::closeFd(run.in);
    }
    for (int k = 1; k <= 2; ++k) {
      int& fd = k == 1 ? run.out : run.err;
      if (fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n <= 0) {
        Supervision::closeFd(fd);
        continue;
      }
      if (k == 2) {
        const std::size_t room = limits.maxMessageBytes - std::min(limits.maxMessageBytes, result.message.size());
        result.message.append(buffer, std::min(room, static_cast<std::size_t>(n)));
        continue;
      }
      result.output.append(buffer, static_cast<std::size_t>(n));
      std::size_t cap = limits.maxOutputBytes;
      if (limits.announcedBytes) {
        std::size_t announced = 0;
        try {
          announced = limits.announcedBytes(result.output);
        } catch (...) {
          ::sigaction(SIGPIPE, &previousPipe, nullptr);
          throw;  // the child is ended by the supervision
        }
        if (announced > 0) cap = std::min(cap, announced);
      }
      if (result.output.size() > cap)
        fail(std::string(argv[0]) + " wrote more than " +
             (cap < limits.maxOutputBytes ? "its header announced (" + std::to_string(cap) + " bytes)"
                                          : std::to_string(cap) + " bytes") +
             " (ended)");
    }
  }
  ::sigaction(SIGPIPE, &previousPipe, nullptr);
  result.exited = WIFEXITED(run.status);
  result.status = result.exited ? WEXITSTATUS(run.status) : WTERMSIG(run.status);
  return result;
}

}  // namespace kouxing::speech
