// kouxing-speak as a child process, and its speech aligned to the track (speech/voice.h).
#include "speech/voice.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "speech/align.h"
#include "speech/warp.h"

extern char** environ;

namespace kouxing::speech {

namespace fs = std::filesystem;

namespace {

// The helper's exit status for a voice espeak-ng does not have (speech/kouxing_speak.cpp).
constexpr int kNoSuchVoice = 3;

// Reads the child's standard output and error together (either may fill its pipe first).
void readBoth(int outFd, int errFd, std::string& out, std::string& err) {
  pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
  std::string* sinks[2] = {&out, &err};
  char buffer[65536];
  int open = 2;
  while (open > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fds[k].fd = -1;
        --open;
        continue;
      }
      if (k == 1 && err.size() > (1u << 16)) continue;  // keep the start of a long complaint
      sinks[k]->append(buffer, static_cast<std::size_t>(n));
    }
  }
}

}  // namespace

std::string helperPath() {
  if (const char* env = std::getenv("KOUXING_SPEAK"); env && *env) return env;
  std::error_code ec;
  return (fs::read_symlink("/proc/self/exe", ec).parent_path() / "kouxing-speak").string();
}

int espeakRate(double syllablesPerSecond) {
  // The pace espeak-ng 1.51's cmn-latn-pinyin voice speaks at each rate (words a minute), in
  // syllables a second without pauses, the median over nine sentences (bench/voice-rate). Its
  // own rate, 175, is about 3.8; past 400 it speaks no faster.
  struct Pace {
    int wordsPerMinute;
    double syllablesPerSecond;
  };
  static constexpr Pace kPaces[] = {{80, 1.739},  {100, 2.068}, {125, 2.605}, {150, 3.179}, {175, 3.812},
                                    {200, 4.444}, {250, 5.694}, {300, 7.138}, {350, 8.112}, {400, 9.386}};
  if (syllablesPerSecond <= kPaces[0].syllablesPerSecond) return kPaces[0].wordsPerMinute;
  for (std::size_t k = 1; k < std::size(kPaces); ++k) {
    const Pace &lo = kPaces[k - 1], &hi = kPaces[k];
    if (syllablesPerSecond <= hi.syllablesPerSecond)
      return static_cast<int>(std::lround(lo.wordsPerMinute + (hi.wordsPerMinute - lo.wordsPerMinute) *
                                                                  (syllablesPerSecond - lo.syllablesPerSecond) /
                                                                  (hi.syllablesPerSecond - lo.syllablesPerSecond)));
  }
  return kPaces[std::size(kPaces) - 1].wordsPerMinute;
}

std::optional<Speech> speak(const std::string& text, const VoiceOptions& options, std::string& notInstalled) {
  const bool named = std::getenv("KOUXING_SPEAK") && *std::getenv("KOUXING_SPEAK");
  const std::string helper = helperPath();
  if (::access(helper.c_str(), X_OK) != 0) {
    if (named) throw VoiceError("KOUXING_SPEAK names " + helper + ", which is not a program that can be run");
    notInstalled = "no speech helper at " + helper + " (scripts/setup builds it with Debian's libespeak-ng-dev)";
    return std::nullopt;
  }
  std::vector<std::string> args = {helper, "--voice",
                                   "cmn-latn-pinyin" + (options.variant.empty() ? "" : "+" + options.variant)};
  if (options.pitch >= 0) args.insert(args.end(), {"--pitch", std::to_string(options.pitch)});
  if (options.rate > 0) args.insert(args.end(), {"--rate", std::to_string(espeakRate(options.rate))});

  int in[2], out[2], err[2];
  if (::pipe(in) != 0) throw VoiceError("cannot make a pipe for the speech helper");
  if (::pipe(out) != 0) {
    ::close(in[0]), ::close(in[1]);
    throw VoiceError("cannot make a pipe for the speech helper");
  }
  if (::pipe(err) != 0) {
    for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
    throw VoiceError("cannot make a pipe for the speech helper");
  }
  for (int fd : {in[1], out[0], err[0]}) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  for (int fd : {in[0], out[1], err[1]}) posix_spawn_file_actions_addclose(&actions, fd);
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t child = -1;
  const int failed = ::posix_spawn(&child, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  for (int fd : {in[0], out[1], err[1]}) ::close(fd);
  if (failed) {
    for (int fd : {in[1], out[0], err[0]}) ::close(fd);
    throw VoiceError("cannot run the speech helper " + helper);
  }
  // The script is small (a pipe's buffer holds it), so write it all, then read.
  ::signal(SIGPIPE, SIG_IGN);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(in[1], text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  std::string output, message;
  readBoth(out[0], err[0], output, message);
  ::close(out[0]), ::close(err[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string said = message.substr(0, message.find('\n'));
  if (WIFEXITED(status) && WEXITSTATUS(status) == kNoSuchVoice) throw UnknownVoice(said);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw VoiceError(said.empty() ? helper + " failed" : said);
  try {
    return parseSpeech(output);
  } catch (const SpeechError& e) {
    throw VoiceError(helper + ": " + e.what());
  }
}

namespace {

// The track's script aligned to the voice's reading of it; VoiceError naming the syllable when
// the reading does not align.
Alignment alignReading(const frontend::PhoneTrack& track, const Script& script, const Speech& speech) {
  try {
    return alignSpeech(speech, script);
  } catch (const AlignmentError& e) {
    const auto& at = track.syllables[static_cast<std::size_t>(e.syllable)].spoken;
    throw VoiceError(std::string(e.what()) + " (from '" + at.text + "', read " +
                         frontend::toNumbered(script.syllables[static_cast<std::size_t>(e.syllable)].syllable) + ")",
                     at.line, at.column);
  }
}

std::vector<frontend::Spoken> syllablesOf(const frontend::PhoneTrack& track) {
  std::vector<frontend::Spoken> spoken;
  for (const auto& s : track.syllables) spoken.push_back(s.spoken);
  return spoken;
}

}  // namespace

bool followRecording(frontend::PhoneTrack& track, const frontend::DurationModel& durations, const Speech& recording,
                     std::string& notInstalled) {
  const Script script = makeScript(syllablesOf(track));
  const auto reading = speak(script.text, {}, notInstalled);
  if (!reading) return false;
  const Alignment spoken = alignReading(track, script, *reading);
  const TimeWarp warp(mfcc(reading->samples, reading->sampleRate), mfcc(recording.samples, recording.sampleRate));
  track = followSpeech(track, warpAlignment(spoken, warp), recording.durationMs(), durations.leadMs, durations.tailMs);
  return true;
}

std::optional<Speech> speakTrack(frontend::PhoneTrack& track, const frontend::DurationModel& durations,
                                 const VoiceOptions& options, std::string& notInstalled, Alignment* aligned) {
  const Script script = makeScript(syllablesOf(track));
  auto speech = speak(script.text, options, notInstalled);
  if (!speech) return std::nullopt;
  Alignment alignment = alignReading(track, script, *speech);
  track = followSpeech(track, alignment, speech->durationMs(), durations.leadMs, durations.tailMs);
  if (aligned) *aligned = std::move(alignment);
  return speech;
}

}  // namespace kouxing::speech
