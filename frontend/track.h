// Timed phones: the frontend's output. Times are integer milliseconds; the phone list is
// gap-free from 0 (pauses are Phone::Silence rows) and each phone points at its syllable.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/phones.h"
#include "frontend/utterance.h"
#include "kouxing/error.h"

namespace kouxing::frontend {

struct TimedSyllable {
  int startMs = 0, endMs = 0;
  Spoken spoken;
  int pauseAfterMs = 0;
  friend bool operator==(const TimedSyllable&, const TimedSyllable&) = default;
};

struct TimedPhone {
  int startMs = 0, endMs = 0;
  Phone phone = Phone::Silence;
  PhoneRole role = PhoneRole::Pause;
  int syllable = -1;  // index into PhoneTrack::syllables; -1 for a pause
  friend bool operator==(const TimedPhone&, const TimedPhone&) = default;
};

struct PhoneTrack {
  std::vector<TimedSyllable> syllables;
  std::vector<TimedPhone> phones;
  int durationMs() const { return phones.empty() ? 0 : phones.back().endMs; }
  int speechMs() const;  // total duration without pauses
  friend bool operator==(const PhoneTrack&, const PhoneTrack&) = default;
};

// The duration model's parameters (assets/durations.yaml). Intrinsic durations hold at the
// reference rate; the model scales them so that speech runs at the requested rate.
struct DurationModel {
  std::string source;
  double referenceRate = 4.5;                          // syllables per second
  std::array<double, kPhoneClassCount> phoneMs{};      // intrinsic duration per phone class
  std::array<double, 6> toneFactor{1, 1, 1, 1, 1, 1};  // index = tone 1–5 (0 unused)
  double phraseFinalFactor = 1.4;                      // last syllable before a pause
  std::array<int, static_cast<int>(Pause::Count)> pauseMs{};
  bool pausesScaleWithRate = true;
  // Silence before the first sound and after the last: the face starts from rest and moves
  // before the voice (LIPS.md §3: it leads by 100–300 ms at utterance onset), and comes back.
  int leadMs = 200, tailMs = 300;
};

// Parses a duration table; throws InputError with the line and column of the bad field.
DurationModel parseDurationModel(std::string_view yamlText);

inline constexpr double kMinRate = 0.5, kMaxRate = 20.0;

// Times the utterance at `rate` syllables per second (pauses excluded). Throws
// kouxing::Error (ErrorKind::Argument) for a rate outside [kMinRate, kMaxRate].
PhoneTrack timePhones(const Utterance& utterance, const DurationModel& model, double rate);

// Builds a track from given syllable durations (a syllable table, an aligner's output):
// each syllable's phones share its duration by the model's intrinsic weights.
struct GivenSyllable {
  Spoken spoken;
  int durationMs = 0;
  int pauseAfterMs = 0;
};
PhoneTrack timeGivenSyllables(const std::vector<GivenSyllable>& syllables, const DurationModel& model);

}  // namespace kouxing::frontend
