// Fuzz target: the speech helper's output (speech::parseSpeech), aligned to a script of as many
// syllables as the input's first byte says (speech::alignSpeech), and a phone track retimed to it.
#include <cstdint>

#include "speech/align.h"
#include "speech/speech.h"

using namespace kouxing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t count = data[0] % 48;
  try {
    const auto speech = speech::parseSpeech(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1));
    // A script of `count` syllables: ba1 and a1 by turns (with and without an initial).
    std::vector<frontend::Spoken> syllables(count);
    for (std::size_t i = 0; i < count; ++i) {
      syllables[i].syllable = {i % 2 ? frontend::Initial::None : frontend::Initial::B, frontend::Final::A, 1, false};
      syllables[i].surfaceTone = 1;
      if (i % 5 == 4) syllables[i].pauseAfter = frontend::Pause::Comma;
    }
    const auto script = speech::makeScript(syllables);
    frontend::PhoneTrack track;
    track.phones.push_back({0, 200, frontend::Phone::Silence, frontend::PhoneRole::Pause, -1});
    for (std::size_t i = 0; i < count; ++i) {
      track.syllables.push_back({});
      const int at = 200 + static_cast<int>(i) * 100;
      track.phones.push_back({at, at + 40, frontend::Phone::P, frontend::PhoneRole::Initial, static_cast<int>(i)});
      track.phones.push_back(
          {at + 40, at + 100, frontend::Phone::A, frontend::PhoneRole::Nucleus, static_cast<int>(i)});
    }
    const auto aligned = speech::alignSpeech(speech, script);
    if (aligned.syllables.size() != count) __builtin_trap();
    for (std::size_t i = 1; i < count; ++i)
      if (aligned.syllables[i].startMs < aligned.syllables[i - 1].startMs) __builtin_trap();
    const auto followed = speech::followSpeech(track, aligned, speech.durationMs(), 200, 300);
    for (std::size_t p = 1; p < followed.phones.size(); ++p)
      if (followed.phones[p].startMs != followed.phones[p - 1].endMs) __builtin_trap();
    (void)speech::pcmBytes(speech, 200, speech.durationMs() + 500);
  } catch (const speech::SpeechError&) {
  }
  return 0;
}
