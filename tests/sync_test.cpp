// Audio–visual sync on the mesh: for every b and p of two sentences spoken by espeak-ng through
// the helper, the moment the lips part (the posed mesh's aperture passing the seal threshold,
// interpolated between frames at 30 fps) against the burst in the audio (tests/bursts.h). Each
// must lie within ±40 ms of the other. SYNC_PRINT=1 prints every stop's offset (on the default
// head −10.9…+12.5 ms). The same on the rendered video's frames: tests/frame_sync.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "bursts.h"
#include "coart/blend.h"
#include "muscle/measure.h"
#include "speech/voice.h"
#include "test_data.h"
#include "visemes/assign.h"

using namespace kouxing;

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
      const double audio =
          test::burstMs(speech->samples, speech->sampleRate, test::durations().leadMs, p.startMs, p.endMs);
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
