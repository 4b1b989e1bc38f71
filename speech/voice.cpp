// kouxing-speak as a child process, and its speech aligned to the track (speech/voice.h).
#include "speech/voice.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "speech/align.h"
#include "speech/child.h"
#include "speech/warp.h"
#include "support/files.h"

namespace kouxing::speech {

namespace fs = std::filesystem;

namespace {

// The helper's exit status for a voice espeak-ng does not have (helper/kouxing_speak.cpp).
constexpr int kNoSuchVoice = 3;
// The helper's deadline: 10 s and 0.2 s a syllable (espeak-ng speaks a syllable in about 3 ms, 20
// under the sanitizers on two cores), or KOUXING_SPEAK_TIMEOUT seconds.
constexpr int kDeadlineBaseMs = 10000, kDeadlinePerSyllableMs = 200;
// The most speech taken from the helper: an hour (kouxing's longest run), and its output in
// all, events included.
constexpr double kMaxSpeechSeconds = 3600;
constexpr std::size_t kMaxOutputBytes = std::size_t{1} << 30;

}  // namespace

std::optional<std::string> espeakVariant(std::string_view voice) {
  if (voice == "espeak") return std::string();
  if (voice.starts_with("espeak+") && voice.size() > 7) return std::string(voice.substr(7));
  return std::nullopt;
}

std::string helperPath() {
  if (const char* env = std::getenv("KOUXING_SPEAK"); env && *env) return env;
  std::error_code ec;
  const fs::path besideProgram = fs::read_symlink("/proc/self/exe", ec).parent_path() / "kouxing-speak";
  if (fs::exists(besideProgram, ec)) return besideProgram.string();
  // a program linking libkouxing: the helper installed with it (PREFIX/bin), or in its build tree
  const fs::path installed = support::installedPath("kouxing-speak", "bin/kouxing-speak");
  return (installed.empty() ? besideProgram : installed).string();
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

  // The output announces its size ("samples N" after the events); more than an hour of
  // speech is refused as soon as it is announced.
  std::size_t scanned = 0, announced = 0;
  int rate = 0;
  ChildLimits limits;
  try {
    limits.deadlineMs = deadlineMs("KOUXING_SPEAK_TIMEOUT", kDeadlineBaseMs, kDeadlinePerSyllableMs,
                                   static_cast<std::size_t>(std::count(text.begin(), text.end(), ' ')) + 1);
  } catch (const ChildError& e) {
    throw VoiceError(e.what());
  }
  limits.maxOutputBytes = kMaxOutputBytes;
  limits.announcedBytes = [&](std::string_view output) -> std::size_t {
    while (announced == 0) {
      const std::size_t end = output.find('\n', scanned);
      if (end == std::string_view::npos) break;
      const std::string_view line = output.substr(scanned, end - scanned);
      scanned = end + 1;
      if (line.starts_with("rate ")) rate = std::atoi(std::string(line.substr(5)).c_str());
      if (!line.starts_with("samples ")) continue;
      const double count = std::strtod(std::string(line.substr(8)).c_str(), nullptr);
      if (rate <= 0 || !(count >= 0) || count > kMaxSpeechSeconds * static_cast<double>(rate))
        throw VoiceError(helper + " announces " + std::string(line.substr(8, 24)) + " samples at " +
                         std::to_string(rate) + " Hz: more than the hour of speech kouxing takes (ended)");
      announced = scanned + static_cast<std::size_t>(count) * 2;
    }
    return announced;
  };
  ChildResult ran;
  try {
    ran = runChild(args, text, limits);
  } catch (const ChildError& e) {
    throw VoiceError(std::string("the speech helper: ") + e.what());
  }
  const std::string& output = ran.output;
  const std::string& message = ran.message;
  const std::string said = message.substr(0, message.find('\n'));
  if (ran.exited && ran.status == kNoSuchVoice) throw UnknownVoice(said);
  if (!ran.exited)
    throw VoiceError(helper + " was ended by signal " + std::to_string(ran.status) + " (" + strsignal(ran.status) +
                     ")" + (said.empty() ? "" : ": " + said));
  if (ran.status != 0)
    throw VoiceError(said.empty() ? helper + " failed (exit status " + std::to_string(ran.status) + ")" : said);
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
