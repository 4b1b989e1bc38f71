// kouxing-speak: the speech helper. Reads tone-numbered pinyin on standard input, speaks it
// with espeak-ng's cmn-latn-pinyin voice, and writes the audio and espeak-ng's phoneme events
// on standard output (the format in speech/speech.h). A separate program because libespeak-ng
// is GPL-3.0-or-later: this executable, linked with it, is distributed under the GPL; kouxing
// itself only starts it and reads its output.
#include <espeak-ng/speak_lib.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Collected {
  std::vector<std::int16_t> samples;
  std::ostringstream events;
};
Collected gCollected;

int collect(short* wav, int count, espeak_EVENT* events) {
  if (wav && count > 0) gCollected.samples.insert(gCollected.samples.end(), wav, wav + count);
  for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type == espeakEVENT_PHONEME) {
      std::string name(e->id.string, strnlen(e->id.string, sizeof e->id.string));
      gCollected.events << "event " << e->audio_position << " phoneme " << (name.empty() ? "-" : name) << "\n";
    } else if (e->type == espeakEVENT_WORD) {
      gCollected.events << "event " << e->audio_position << " word " << e->text_position << "\n";
    } else if (e->type == espeakEVENT_END || e->type == espeakEVENT_MSG_TERMINATED) {
      gCollected.events << "event " << e->audio_position << " end -\n";
    }
  }
  return 0;
}

int fail(const std::string& message) {
  std::cerr << "kouxing-speak: " << message << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string voice = argc > 1 ? argv[1] : "cmn-latn-pinyin";
  const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  if (text.size() > (1u << 20)) return fail("input longer than 1 MiB");
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
  if (rate <= 0) return fail("espeak-ng could not start (is espeak-ng-data installed?)");
  if (espeak_SetVoiceByName(voice.c_str()) != EE_OK) return fail("espeak-ng has no voice '" + voice + "'");
  espeak_SetSynthCallback(collect);
  if (espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr) != EE_OK)
    return fail("espeak-ng could not speak the text");
  espeak_Synchronize();
  espeak_Terminate();
  std::string out = "kouxing-speak 1\nrate " + std::to_string(rate) + "\n" + gCollected.events.str() + "samples " +
                    std::to_string(gCollected.samples.size()) + "\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  for (std::int16_t s : gCollected.samples) {  // little-endian, whatever the machine
    const unsigned char bytes[2] = {static_cast<unsigned char>(s & 0xff), static_cast<unsigned char>((s >> 8) & 0xff)};
    std::fwrite(bytes, 1, 2, stdout);
  }
  return std::fflush(stdout) == 0 ? 0 : fail("cannot write the speech");
}
