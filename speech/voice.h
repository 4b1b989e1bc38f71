// The voice: the speech helper kouxing-speak (helper/kouxing_speak.cpp, GPL, espeak-ng) run as a
// separate process. The script goes to its standard input; its output (speech/speech.h) comes
// back over a pipe and is aligned to the script (speech/align.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "frontend/track.h"
#include "speech/speech.h"

namespace kouxing::speech {

struct VoiceOptions {
  std::string variant;  // one of espeak-ng's voice variants ("f2", "m3", "klatt"); empty: none
  int pitch = -1;       // espeak-ng's pitch, 0–100; -1: the voice's own (50)
  double rate = 0;      // about this many syllables a second; 0: the voice's own pace
};

// The voice was asked for and could not speak: the helper that $KOUXING_SPEAK names is missing
// or failed, wrote something that is not speech, or spoke something that does not align to the
// text. `line` and `column` place the first syllable to blame in the text (0 when none is).
struct VoiceError : SpeechError {
  explicit VoiceError(const std::string& message, int atLine = 0, int atColumn = 0)
      : SpeechError(message, ErrorKind::Voice, atLine, atColumn) {}
};
// espeak-ng has no such voice variant (the user's option, not the voice's failure).
struct UnknownVoice : SpeechError {
  explicit UnknownVoice(const std::string& message) : SpeechError(message, ErrorKind::Argument) {}
};

// The variant a voice's name asks for: "espeak" → "" (none), "espeak+f2" → "f2"; nothing for a
// name that is not espeak's ("none" is the caller's to handle).
std::optional<std::string> espeakVariant(std::string_view voice);

// The helper: $KOUXING_SPEAK, or kouxing-speak beside the running executable, or the one installed
// with the library (PREFIX/bin/kouxing-speak).
std::string helperPath();

// Speaks `text` (tone-numbered pinyin). Nothing, with the reason in `notInstalled`, only when
// $KOUXING_SPEAK is unset and there is no helper beside the executable (an installation without
// espeak-ng); every other failure throws VoiceError (or UnknownVoice).
std::optional<Speech> speak(const std::string& text, const VoiceOptions& options, std::string& notInstalled);

// Speaks the track's syllables (their surface tones, so that sandhi, polyphones and erhua are
// read as kouxing reads them), aligns the speech to them and retimes the track to it, keeping
// the duration model's leading and trailing silence. Nothing only as for speak(). `alignment`,
// when given, gets how the speech was aligned (speech/align.h).
struct Alignment;
std::optional<Speech> speakTrack(frontend::PhoneTrack& track, const frontend::DurationModel& durations,
                                 const VoiceOptions& options, std::string& notInstalled,
                                 Alignment* alignment = nullptr);

// The track retimed to a recording of its text without a forced aligner: the voice speaks the
// text, and dynamic time warping of the two signals' MFCCs maps the voice's syllable times onto
// the recording (speech/warp.h; approximate). The recording is placed after the duration model's
// leading silence, as the voice is. False, with `notInstalled`, as speak(); throws VoiceError as
// speakTrack, and SpeechError for a recording that cannot be warped (too long, no sound).
bool followRecording(frontend::PhoneTrack& track, const frontend::DurationModel& durations, const Speech& recording,
                     std::string& notInstalled);

// espeak-ng's rate (words a minute; for cmn-latn-pinyin every syllable is a word) that speaks
// about `syllablesPerSecond` (pauses excluded), from a measured table: 80 to 400.
int espeakRate(double syllablesPerSecond);

}  // namespace kouxing::speech
