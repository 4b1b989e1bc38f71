// Fuzz target: the speech helper's output (speech::parseSpeech), and a phone track retimed to
// whatever it parses into.
#include <cstdint>

#include "speech/speech.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto speech = kouxing::speech::parseSpeech(std::string_view(reinterpret_cast<const char*>(data), size));
    const auto syllables = kouxing::speech::spokenSyllables(speech);
    kouxing::frontend::PhoneTrack track;
    track.phones.push_back({0, 200, kouxing::frontend::Phone::Silence, kouxing::frontend::PhoneRole::Pause, -1});
    for (std::size_t i = 0; i < syllables.size() && i < 64; ++i) {
      track.syllables.push_back({});
      const int at = 200 + static_cast<int>(i) * 100;
      track.phones.push_back(
          {at, at + 40, kouxing::frontend::Phone::P, kouxing::frontend::PhoneRole::Initial, static_cast<int>(i)});
      track.phones.push_back(
          {at + 40, at + 100, kouxing::frontend::Phone::A, kouxing::frontend::PhoneRole::Nucleus, static_cast<int>(i)});
    }
    if (syllables.size() <= 64) (void)kouxing::speech::followSpeech(track, speech, 200, 300);
    (void)kouxing::speech::pcmBytes(speech, 200, speech.durationMs() + 500);
  } catch (const kouxing::speech::SpeechError&) {
  }
  return 0;
}
