// How well a recording is aligned to its text without a forced aligner (speech/warp.h), measured
// where the truth is known: "recordings" made by the voice itself at other paces, pitches and
// variants, with noise and silence added, each aligned against the default voice's reading of
// the same text. The truth is the recording voice's own phoneme events (aligned to the script,
// speech/align.h); the error is each syllable boundary's (every start and end) distance from it.
// Voice against voice overstates the accuracy on a human speaker.
//   recording_align SENTENCES_FILE [COUNT]   (bench/recording-align makes the sentences)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "bench_data.h"
#include "frontend/lexicon.h"
#include "frontend/utterance.h"
#include "speech/align.h"
#include "speech/voice.h"
#include "speech/warp.h"

using namespace kouxing;

namespace {

struct Condition {
  const char* name;
  speech::VoiceOptions voice;
  double snrDb = 0;  // white noise at this signal-to-noise ratio; 0: none
  int silenceBeforeMs = 0, silenceAfterMs = 0;
};

// Deterministic white noise at `snrDb` below the signal's power.
void addNoise(std::vector<std::int16_t>& samples, double snrDb) {
  double power = 0;
  for (auto s : samples) power += static_cast<double>(s) * s;
  power /= static_cast<double>(std::max<std::size_t>(samples.size(), 1));
  const double amplitude = std::sqrt(power / std::pow(10, snrDb / 10) * 3);  // uniform noise: variance a²/3
  std::uint32_t state = 12345;
  for (auto& s : samples) {
    state = state * 1664525u + 1013904223u;
    const double u = static_cast<double>(state) / 4294967296.0 * 2 - 1;
    s = static_cast<std::int16_t>(std::clamp(s + amplitude * u, -32768.0, 32767.0));
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: recording_align SENTENCES_FILE [COUNT]\n";
    return 2;
  }
  if (!std::getenv("KOUXING_SPEAK")) ::setenv("KOUXING_SPEAK", KOUXING_SPEAK_PATH, 1);
  const std::size_t count = argc > 2 ? static_cast<std::size_t>(std::atol(argv[2])) : 40;
  std::vector<std::string> sentences;
  std::ifstream in(argv[1]);
  for (std::string line; std::getline(in, line) && sentences.size() < count;)
    if (!line.empty()) sentences.push_back(line);
  const frontend::Frontend fe(frontend::Lexicon::fromBytes(bench::readData("lexicon.bin")));

  const std::vector<Condition> conditions = {
      {"pace 3 syll/s", {"", -1, 3.0}},
      {"pace 6 syll/s", {"", -1, 6.0}},
      {"pitch 25", {"", 25, 0}},
      {"pitch 80", {"", 80, 0}},
      {"variant f2", {"f2", -1, 0}},
      {"variant m3", {"m3", -1, 0}},
      {"silence 600 ms before, 900 after", {"", -1, 0}, 0, 600, 900},
      {"noise 20 dB", {"", -1, 0}, 20},
      {"f4 at 5 syll/s, noise 15 dB, silence", {"f4", -1, 5.0}, 15, 400, 400},
  };
  std::vector<std::vector<double>> errors(conditions.size());
  std::string notInstalled;
  for (const std::string& text : sentences) {
    const auto utterance = fe.analyse(text);
    if (utterance.syllables.empty()) continue;
    const speech::Script script = speech::makeScript(utterance.syllables);
    const auto reference = speech::speak(script.text, {}, notInstalled);
    if (!reference) {
      std::cerr << "recording_align: " << notInstalled << "\n";
      return 2;
    }
    const auto referenceAlignment = speech::alignSpeech(*reference, script);
    const auto referenceFeatures = speech::mfcc(reference->samples, reference->sampleRate);
    for (std::size_t c = 0; c < conditions.size(); ++c) {
      const Condition& condition = conditions[c];
      speech::Speech recording = *speech::speak(script.text, condition.voice, notInstalled);
      const auto truth = speech::alignSpeech(recording, script);
      const auto rate = static_cast<std::size_t>(recording.sampleRate);
      recording.samples.insert(recording.samples.begin(),
                               rate * static_cast<std::size_t>(condition.silenceBeforeMs) / 1000, 0);
      recording.samples.insert(recording.samples.end(),
                               rate * static_cast<std::size_t>(condition.silenceAfterMs) / 1000, 0);
      if (condition.snrDb > 0) addNoise(recording.samples, condition.snrDb);
      const speech::TimeWarp warp(referenceFeatures, speech::mfcc(recording.samples, recording.sampleRate));
      const auto warped = speech::warpAlignment(referenceAlignment, warp);
      for (std::size_t i = 0; i < truth.syllables.size(); ++i) {
        errors[c].push_back(
            std::abs(warped.syllables[i].startMs - (truth.syllables[i].startMs + condition.silenceBeforeMs)));
        errors[c].push_back(
            std::abs(warped.syllables[i].endMs - (truth.syllables[i].endMs + condition.silenceBeforeMs)));
      }
    }
  }
  std::printf("%zu sentences; syllable boundary error against the recording voice's own events, ms\n",
              sentences.size());
  std::printf("%-40s %9s %7s %7s %7s\n", "recording", "boundaries", "median", "p95", "max");
  std::vector<double> all;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    all.insert(all.end(), errors[c].begin(), errors[c].end());
    std::printf("%-40s %9zu %7.0f %7.0f %7.0f\n", conditions[c].name, errors[c].size(), percentile(errors[c], 0.5),
                percentile(errors[c], 0.95), percentile(errors[c], 1.0));
  }
  std::printf("%-40s %9zu %7.0f %7.0f %7.0f\n", "all", all.size(), percentile(all, 0.5), percentile(all, 0.95),
              percentile(all, 1.0));
  return 0;
}
