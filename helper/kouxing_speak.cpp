// kouxing-speak: the speech helper. Reads tone-numbered pinyin on standard input, speaks it
// with espeak-ng's cmn-latn-pinyin voice, and writes the audio and espeak-ng's phoneme events
// on standard output (the format in speech/speech.h).
//   kouxing-speak [--voice NAME[+VARIANT]] [--rate WORDS_PER_MINUTE] [--pitch 0-100]
// Exit status 2 when espeak-ng fails, 3 when it has no such voice or variant. A separate program because libespeak-ng
// is GPL-3.0-or-later: this executable, linked with it, is distributed under the GPL; kouxing
// itself only starts it and reads its output.
#include <espeak-ng/speak_lib.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

// A whole number from `lo` to `hi`, or -1.
int numberArgument(const char* text, int lo, int hi) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && value >= lo && value <= hi ? static_cast<int>(value) : -1;
}

// espeak-ng looks a variant up as a file of its voices/!v folder; it sets the base voice alone,
// without a word, when there is none.
bool variantExists(const std::string& voice) {
  const std::size_t plus = voice.find('+');
  if (plus == std::string::npos) return true;
  const std::string variant = voice.substr(plus + 1);
  if (variant.empty() || variant.find_first_not_of(
                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
    return false;
  const char* data = nullptr;
  espeak_Info(&data);
  if (!data) return false;
  std::FILE* file = std::fopen((std::string(data) + "/voices/!v/" + variant).c_str(), "r");
  if (!file) return false;
  std::fclose(file);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string voice = "cmn-latn-pinyin";
  int wordsPerMinute = 0, pitch = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return fail("'" + arg + "' needs a value");
    if (arg == "--voice") {
      voice = argv[++i];
    } else if (arg == "--rate") {
      if ((wordsPerMinute = numberArgument(argv[++i], 80, 450)) < 0) return fail("--rate must be 80 to 450");
    } else if (arg == "--pitch") {
      if ((pitch = numberArgument(argv[++i], 0, 100)) < 0) return fail("--pitch must be 0 to 100");
    } else {
      return fail("unknown option '" + arg + "'");
    }
  }
  const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  if (text.size() > (1u << 20)) return fail("input longer than 1 MiB");
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
  if (rate <= 0) return fail("espeak-ng could not start (is espeak-ng-data installed?)");
  if (!variantExists(voice) || espeak_SetVoiceByName(voice.c_str()) != EE_OK) {
    std::cerr << "kouxing-speak: espeak-ng has no voice '" << voice << "'\n";
    return 3;
  }
  if (wordsPerMinute > 0) espeak_SetParameter(espeakRATE, wordsPerMinute, 0);
  if (pitch >= 0) espeak_SetParameter(espeakPITCH, pitch, 0);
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
