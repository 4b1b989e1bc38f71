// kouxing-speak as a child process (cli/speaker.h).
#include "cli/speaker.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "frontend/utterance.h"

extern char** environ;

namespace kouxing::cli {

namespace fs = std::filesystem;

namespace {

std::string readAllFrom(int fd) {
  std::string out;
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace

std::optional<speech::Speech> speak(const std::string& pinyin, std::string& why) {
  std::string helper;
  if (const char* env = std::getenv("KOUXING_SPEAK"); env && *env) {
    helper = env;
  } else {
    std::error_code ec;
    helper = (fs::read_symlink("/proc/self/exe", ec).parent_path() / "kouxing-speak").string();
  }
  if (::access(helper.c_str(), X_OK) != 0) {
    why = "no speech helper at " + helper + " (scripts/setup builds it with Debian's libespeak-ng-dev)";
    return std::nullopt;
  }
  int in[2], out[2], err[2];
  if (::pipe(in) != 0) return why = "cannot make a pipe", std::nullopt;
  if (::pipe(out) != 0) return ::close(in[0]), ::close(in[1]), why = "cannot make a pipe", std::nullopt;
  if (::pipe(err) != 0) {
    for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
    return why = "cannot make a pipe", std::nullopt;
  }
  for (int fd : {in[1], out[0], err[0]}) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  for (int fd : {in[0], out[1], err[1]}) posix_spawn_file_actions_addclose(&actions, fd);
  std::vector<char*> argv = {const_cast<char*>(helper.c_str()), nullptr};
  pid_t child = -1;
  const int failed = ::posix_spawn(&child, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  for (int fd : {in[0], out[1], err[1]}) ::close(fd);
  if (failed) {
    for (int fd : {in[1], out[0], err[0]}) ::close(fd);
    why = "cannot run " + helper;
    return std::nullopt;
  }
  // The pinyin is small (a pipe's buffer holds it), so write it all, then read.
  ::signal(SIGPIPE, SIG_IGN);
  std::size_t done = 0;
  while (done < pinyin.size()) {
    const ssize_t n = ::write(in[1], pinyin.data() + done, pinyin.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  const std::string output = readAllFrom(out[0]);
  const std::string message = readAllFrom(err[0]);
  ::close(out[0]), ::close(err[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    why = message.empty() ? helper + " failed" : message.substr(0, message.find('\n'));
    return std::nullopt;
  }
  try {
    return speech::parseSpeech(output);
  } catch (const speech::SpeechError& e) {
    why = helper + ": " + e.what();
    return std::nullopt;
  }
}

std::optional<speech::Speech> speakTrack(frontend::PhoneTrack& track, const frontend::DurationModel& durations,
                                         std::string& why) {
  std::vector<frontend::Spoken> spoken;
  for (const auto& s : track.syllables) spoken.push_back(s.spoken);
  auto speech = speak(frontend::formatPinyin(spoken, frontend::ToneKind::Surface), why);
  if (!speech) return std::nullopt;
  try {
    track = speech::followSpeech(track, *speech, durations.leadMs, durations.tailMs);
  } catch (const speech::SpeechError& e) {
    why = e.what();
    return std::nullopt;
  }
  return speech;
}

}  // namespace kouxing::cli
