// Speech from espeak-ng, as kouxing sees it: the output of the helper program kouxing-speak
// (helper/kouxing_speak.cpp, GPL because it links libespeak-ng; this library does not) parsed
// into samples and phoneme events, and kouxing's phone track retimed to follow the audio, so
// that the face moves with the voice rather than the other way round.
//
// The helper's output: the line "kouxing-speak 1", "rate HZ", then "event MS KIND NAME" lines
// (KIND phoneme, word or end; MS from the start of the audio), "samples N", and N 16-bit
// little-endian mono samples.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/track.h"
#include "kouxing/error.h"

namespace kouxing::speech {

struct SpeechError : Error {
  explicit SpeechError(const std::string& message, ErrorKind kind = ErrorKind::Voice, int line = 0, int column = 0)
      : Error(kind, message, {}, line, column) {}
};

struct SpeechEvent {
  enum class Kind { Phoneme, Word, End };
  int ms = 0;
  Kind kind = Kind::Phoneme;
  std::string name;  // the phoneme's espeak-ng name ("_|" ends a syllable, "_:" a pause)
  friend bool operator==(const SpeechEvent&, const SpeechEvent&) = default;
};

struct Speech {
  int sampleRate = 0;
  std::vector<std::int16_t> samples;
  std::vector<SpeechEvent> events;
  int durationMs() const;
};

// Throws SpeechError saying what is wrong (and where) for anything but the format above.
Speech parseSpeech(std::string_view helperOutput);

struct Alignment;

// `track` (with its leading silence of `leadMs`) retimed to speech aligned to its syllables
// (speech/align.h) and placed after that silence: each syllable spans its spoken span, its
// initial ends where espeak-ng's first phoneme does, its other phones share the rest in their
// old proportions, the pauses fill the gaps, and the track ends `tailMs` after the speech's
// `speechMs`. Throws SpeechError when the alignment has another number of syllables.
frontend::PhoneTrack followSpeech(const frontend::PhoneTrack& track, const Alignment& alignment, int speechMs,
                                  int leadMs, int tailMs);

// The track with every time scaled so that it lasts `totalMs` (text spoken over a recording
// without an alignment: approximate).
frontend::PhoneTrack stretchTrack(const frontend::PhoneTrack& track, int totalMs);

// The speech's samples after `leadMs` of silence, padded with silence to `totalMs`, as 16-bit
// little-endian bytes (for ffmpeg's s16le input).
std::string pcmBytes(const Speech& speech, int leadMs, int totalMs);
// The samples of 16-bit little-endian bytes (pcmBytes' form) back; an odd last byte is dropped.
std::vector<std::int16_t> pcmSamples(std::string_view pcm);

}  // namespace kouxing::speech
