// Audio–visual sync, measured: for every b and p of two sentences spoken by espeak-ng through
// the helper, the moment the lips part (the posed mesh's aperture passing the seal threshold,
// interpolated between frames at 30 fps) against the burst in the audio (the first sharp rise
// of energy after the stop's silence). Each must lie within ±40 ms of the other. SYNC_PRINT=1
// prints every stop's offset (on the default head they are 12–34 ms, the lips parting after
// the burst).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "coart/blend.h"
#include "muscle/measure.h"
#include "speech/voice.h"
#include "test_data.h"
#include "visemes/assign.h"

using namespace kouxing;

namespace {

// Energy of the speech in 2 ms windows from `fromMs` to `toMs` (track time = audio time after the lead).
std::vector<double> energy(const speech::Speech& s, int leadMs, int fromMs, int toMs) {
  std::vector<double> out;
  const int window = s.sampleRate / 500;
  for (int t = fromMs; t < toMs; t += 2) {
    const long long first = static_cast<long long>(t - leadMs) * s.sampleRate / 1000;
    double sum = 0;
    for (long long i = first; i < first + window; ++i)
      if (i >= 0 && i < static_cast<long long>(s.samples.size())) sum += double(s.samples[i]) * s.samples[i];
    out.push_back(sum / window);
  }
  return out;
}

// The burst of a stop whose phone spans [startMs, endMs): after the quietest stretch of the
// closure, the first window whose energy rises past a hundredth of the loudest that follows.
double burstMs(const speech::Speech& s, int leadMs, int startMs, int endMs) {
  const int from = startMs - 20, to = endMs + 60;
  const auto e = energy(s, leadMs, from, to);
  std::size_t quietest = 0;
  for (std::size_t k = 0; k < e.size() / 2 + 1 && k < e.size(); ++k)
    if (e[k] < e[quietest]) quietest = k;
  double loudest = 0;
  for (std::size_t k = quietest; k < e.size(); ++k) loudest = std::max(loudest, e[k]);
  for (std::size_t k = quietest; k < e.size(); ++k)
    if (e[k] > loudest / 100 && e[k] > 4 * e[quietest] + 1) return from + 2.0 * static_cast<double>(k);
  return NAN;
}

}  // namespace

TEST(Sync, BilabialReleasesMeetTheirBursts) {
  if (!std::getenv("KOUXING_SPEAK")) ::setenv("KOUXING_SPEAK", KOUXING_SPEAK_PATH, 1);
  if (!std::filesystem::exists(std::getenv("KOUXING_SPEAK"))) GTEST_SKIP() << "no speech helper (libespeak-ng-dev)";
  const auto& model = test::faceModel();
  const muscle::LipMeter meter(model);
  int releases = 0;
  for (const char* text :
       {"爸爸不怕麻烦。", "爸爸不怕麻烦，每天帮妈妈搬东西，朋友们都夸他是个好宝宝，别人碰到困难他也马上帮忙。"}) {
    frontend::PhoneTrack track = frontend::timePhones(test::frontend().analyse(text), test::durations(), 4.5);
    std::string why;
    const auto speech = speech::speakTrack(track, test::durations(), {}, why);
    ASSERT_TRUE(speech) << why;
    const auto curves =
        coart::sampleCurves(visemes::assignVisemes(track, test::visemeTable()), test::visemeTable(), coart::Options{});
    std::vector<float> aperture;
    for (const auto& frame : curves.frames) aperture.push_back(meter.measure(model.deform(frame)).apertureMm);
    for (const auto& p : track.phones) {
      if (p.phone != frontend::Phone::P && p.phone != frontend::Phone::Ph) continue;
      // the lips part: the first frame after the phone's centre above the seal threshold
      double visual = NAN;
      for (std::size_t f = 1; f < aperture.size(); ++f)
        if (curves.timesMs[f] >= (p.startMs + p.endMs) / 2 && aperture[f] > muscle::kSealGapMm &&
            aperture[f - 1] <= muscle::kSealGapMm) {
          const double t = (muscle::kSealGapMm - aperture[f - 1]) / (aperture[f] - aperture[f - 1]);
          visual = curves.timesMs[f - 1] + t * (curves.timesMs[f] - curves.timesMs[f - 1]);
          break;
        }
      const double audio = burstMs(*speech, test::durations().leadMs, p.startMs, p.endMs);
      ASSERT_FALSE(std::isnan(visual)) << text << " at " << p.startMs << " ms: the lips never part";
      ASSERT_FALSE(std::isnan(audio)) << text << " at " << p.startMs << " ms: no burst found";
      EXPECT_NEAR(visual, audio, 40.0) << text << ": the stop at " << p.startMs << " ms";
      if (std::getenv("SYNC_PRINT"))
        std::printf("stop %d–%d ms: lips part at %.1f ms, burst at %.1f ms, offset %+.1f ms\n", p.startMs, p.endMs,
                    visual, audio, visual - audio);
      ++releases;
    }
  }
  EXPECT_GE(releases, 12);
}
