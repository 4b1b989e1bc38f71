// Running the speech helper kouxing-speak (speech/kouxing_speak.cpp) as a separate process: the
// pinyin goes to its standard input, its output (speech/speech.h) comes back over a pipe.
#pragma once

#include <optional>
#include <string>

#include "speech/speech.h"

namespace kouxing::cli {

// The helper beside the kouxing executable, or $KOUXING_SPEAK. The speech, or nothing with the
// reason in `why` (no helper, espeak-ng missing, the helper failed or wrote something else).
std::optional<speech::Speech> speak(const std::string& pinyin, std::string& why);

// Speaks the track's syllables (tone-numbered pinyin with the surface tones, so that sandhi,
// polyphones and erhua are read as kouxing reads them) and retimes the track to the speech,
// keeping the duration model's leading and trailing silence. Nothing, with `why`, when there is
// no speech or it does not match the track.
std::optional<speech::Speech> speakTrack(frontend::PhoneTrack& track, const frontend::DurationModel& durations,
                                         std::string& why);

}  // namespace kouxing::cli
