// The lips in speech, measured on the posed default head (docs/lips-measured.md §2–3):
// closures that seal on every bilabial of the regression corpus, CV syllables that reach their
// targets, sibilants that close the teeth between open vowels, utterances that start and end at
// rest with the face leading the voice, and an aperture that rises and falls with the syllables.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "coart/blend.h"
#include "coart/rhythm.h"
#include "gltf/gltf_io.h"
#include "muscle/face_model.h"
#include "muscle/measure.h"
#include "speech/voice.h"
#include "test_data.h"
#include "visemes/assign.h"
#include "visemes/table.h"

using namespace kouxing;
using muscle::Control;

namespace {
const visemes::VisemeTable& table() { return test::visemeTable(); }
const muscle::FaceModel& model() { return test::faceModel(); }
const muscle::LipMeter& meter() {
  static const muscle::LipMeter m(model());
  return m;
}
muscle::LipMeasures measure(const muscle::Controls& c) { return meter().measure(model().deform(c)); }
frontend::PhoneTrack phones(const std::string& text, double rate = 4.5) {
  return frontend::timePhones(test::frontend().analyse(text), test::durations(), rate);
}
}  // namespace

// Every bilabial of every text case in tests/cases/regression.yaml, at the case's rate, frame
// rate and strengths: each frame on which lip_close is full is sealed (no gap wider than 0.5 mm
// from corner to corner, the midline pressed at least 0.01 W0), and there are as many as LIPS.md
// §3 asks: two at 30 fps up to 3 syllables a second, two at 60 fps up to 4.5, one otherwise. In
// the duration model's timing and, where the helper is there, in the voice's; the cases that set
// no pace of their own at the default 4.5 and at 6 syllables a second (under the sanitizers, 4.5
// alone).
TEST(Lips, EveryBilabialOfTheCorpusSeals) {
  if (!std::getenv("KOUXING_SPEAK")) ::setenv("KOUXING_SPEAK", KOUXING_SPEAK_PATH, 1);
  const bool helper = ::access(std::getenv("KOUXING_SPEAK"), X_OK) == 0;
  const YAML::Node corpus = YAML::LoadFile(std::string(KOUXING_SOURCE_DIR) + "/tests/cases/regression.yaml");
  const float pressed = -0.01f * meter().restWidthMm();
  for (const bool voiced : {false, true})
    for (const double pace : {4.5, 6.0}) {
      if ((voiced && !helper) || (test::kSanitized && pace > 4.5)) continue;
      int bilabials = 0;
      for (const auto& c : corpus["cases"]) {
        if (!c["text"]) continue;
        const YAML::Node o = c["options"];
        coart::Options options;
        double rate = pace;
        if (o && o["rate"]) rate = o["rate"].as<double>();
        if (o && o["fps"]) options.fps = o["fps"].as<int>();
        if (o && o["jaw"]) options.jawStrength = o["jaw"].as<float>();
        if (o && o["lips"]) options.lipStrength = o["lips"].as<float>();
        if (o && o["coart"] && o["coart"].as<std::string>() == "linear") continue;  // no closure rule: the paper's
        auto timed = phones(c["text"].as<std::string>(), rate);
        const std::string name = c["name"].as<std::string>() + (voiced ? " (the voice's timing" : " (the model's") +
                                 " at " + std::to_string(rate) + " syll/s)";
        if (voiced) {
          speech::VoiceOptions voice;
          voice.rate = rate;
          std::string notInstalled;
          ASSERT_TRUE(speech::speakTrack(timed, test::durations(), voice, notInstalled)) << notInstalled;
        }
        const auto track = visemes::assignVisemes(timed, table());
        const auto curves = coart::sampleCurves(track, table(), options);
        for (const auto& s : track) {
          if (s.viseme != visemes::VisemeClass::BPM) continue;
          ++bilabials;
          int sealed = 0;
          for (std::size_t i = 0; i < curves.frames.size(); ++i) {
            if (curves.frames[i][static_cast<int>(Control::LipClose)] < 0.999f) continue;
            const int t = curves.timesMs[i];
            // the seal ends at the phone's end and may begin up to the longest closure before it
            if (t < s.endMs - 100 - 1000 / options.fps || t > s.endMs) continue;
            const auto m = measure(curves.frames[i]);
            EXPECT_LE(m.largestGapMm, muscle::kSealGapMm) << name << " at " << t << " ms";
            EXPECT_LE(m.apertureMm, pressed) << name << " at " << t << " ms";
            ++sealed;
          }
          const int wanted = (rate <= 3 && options.fps >= 30) || (rate <= 4.5 && options.fps >= 60) ? 2 : 1;
          EXPECT_GE(sealed, wanted) << name << ": the bilabial at " << s.startMs << " ms";
        }
      }
      EXPECT_GT(bilabials, 30);
    }
}

// ... and the check can fail: a rig that does not press the lips leaves the midline unpressed.
TEST(Lips, ARigWithoutPressFailsTheSeal) {
  auto rig = model().rig();
  rig.amplitudes.pressDepth = 0;
  rig.amplitudes.closeUpperShift = rig.amplitudes.closeLowerShift = 0;
  rig.amplitudes.closeUpperRadians = rig.amplitudes.closeLowerRadians = 0;
  const muscle::FaceModel weak(model().rest(), rig);
  const muscle::LipMeter weakMeter(weak);
  muscle::Controls c{};
  c[static_cast<int>(Control::LipClose)] = 1;
  c[static_cast<int>(Control::JawOpen)] = 0.3f;
  EXPECT_GT(weakMeter.measure(weak.deform(c)).apertureMm, -0.01f * weakMeter.restWidthMm());
  EXPECT_LE(measure(c).apertureMm, -0.01f * meter().restWidthMm());
}

// Jaw and lips reach at least 80 % of a vowel's target in CV syllables at the default rate.
TEST(Lips, CvSyllablesReachTheirVowelsTargets) {
  const std::string text =
      "ba1 da1 ta1 ga1 ka1 sa1 la1 ma1 fa1 zha1 bu4 du4 tu4 gu4 ku4 su4 lu4 mu4 fu4 "
      "bi4 di4 ti4 ji4 qi4 xi4 ge1 ke1 he1 de2 te4";
  const auto track = visemes::assignVisemes(phones(text), table());
  const auto curves = coart::sampleCurves(track, table(), coart::Options{});
  int vowels = 0;
  for (const auto& s : track) {
    Control control;
    if (s.viseme == visemes::VisemeClass::A || s.viseme == visemes::VisemeClass::E)
      control = Control::JawOpen;
    else if (s.viseme == visemes::VisemeClass::U)
      control = Control::LipProtrude;
    else if (s.viseme == visemes::VisemeClass::I)
      control = Control::RisoriusL;
    else
      continue;
    ++vowels;
    const float target = table().classes[static_cast<int>(s.viseme)].target[static_cast<int>(control)];
    float reached = 0;
    for (std::size_t i = 0; i < curves.frames.size(); ++i)
      if (curves.timesMs[i] >= s.startMs && curves.timesMs[i] < s.endMs)
        reached = std::max(reached, curves.frames[i][static_cast<int>(control)]);
    EXPECT_GE(reached, 0.8f * target) << muscle::controlName(control) << " in the vowel at " << s.startMs << " ms";
  }
  EXPECT_EQ(vowels, 30);
}

// Consonants with a jaw target raise the jaw between open vowels; sibilants nearly close the
// teeth (within 5 mm between two a's at the default rate, from about 12 mm).
TEST(Lips, ConsonantsRaiseTheJawBetweenOpenVowels) {
  for (const std::string c : {"s", "z", "c", "d", "t", "n", "l", "zh", "sh", "g"}) {
    const auto track = visemes::assignVisemes(phones("a1 " + c + "a1 a1"), table());
    const coart::Sampler sampler(track, table(), coart::Options{});
    const auto& consonant = track[2];
    const auto& vowel = track[1];
    const float jawAtConsonant = measure(sampler.at((consonant.startMs + consonant.endMs) / 2)).jawMm;
    const float jawAtVowel = measure(sampler.at((vowel.startMs + vowel.endMs) / 2)).jawMm;
    EXPECT_LT(jawAtConsonant, 0.6f * jawAtVowel) << c << "a";
    if (c == "s" || c == "z" || c == "c") {
      EXPECT_LT(jawAtConsonant, 5.0f) << c << "a";
    }
  }
}

// An utterance begins and ends with the lips together at rest, and the face starts moving
// 100–300 ms before the first sound. (An utterance-initial stop is silent until its release:
// its first sound is the burst at the end of its closure.)
TEST(Lips, UtterancesStartAndEndAtRestWithTheFaceLeading) {
  for (const std::string text : {"八", "啊", "中国科大", "我们走吧。"}) {
    const auto track = phones(text);
    const auto segments = visemes::assignVisemes(track, table());
    const auto curves = coart::sampleCurves(segments, table(), coart::Options{});
    EXPECT_EQ(curves.frames.front(), muscle::Controls{}) << text;
    EXPECT_EQ(curves.frames.back(), muscle::Controls{}) << text;
    const auto rest = measure({});
    int firstMove = -1;
    for (std::size_t i = 0; i < curves.frames.size() && firstMove < 0; ++i) {
      const auto m = measure(curves.frames[i]);
      if (std::fabs(m.jawMm - rest.jawMm) > 0.3f || std::fabs(m.widthMm - rest.widthMm) > 0.3f ||
          std::fabs(m.protrusionUpperMm) > 0.3f || std::fabs(m.apertureMm - rest.apertureMm) > 0.3f)
        firstMove = curves.timesMs[i];
    }
    const auto& first = track.phones[1];
    const auto cls = frontend::phoneClass(first.phone, first.role);
    const bool stop = cls == frontend::PhoneClass::UnaspiratedStop || cls == frontend::PhoneClass::AspiratedStop;
    const int voice = stop ? first.endMs : first.startMs;
    EXPECT_GE(voice - firstMove, 100) << text << ": moves at " << firstMove << " ms, voice at " << voice;
    EXPECT_LE(voice - firstMove, 300) << text;
    const auto last = measure(curves.frames.back());
    EXPECT_LE(last.largestGapMm, muscle::kSealGapMm) << text;
  }
}

// The aperture of running speech rises and falls with the syllables: at least 90 % of nuclei
// have their own peak, at least 0.5 mm above the aperture toward each neighbour (LIPS.md §3),
// over three sentences of 25 syllables and more, in the duration model's timing and in the
// voice's (72 of 77 in each). Those that do not are close vowels next to a consonant that keeps
// the lips as far apart as the vowel does (sh before u in 书: LIPS.md gives sh lips 2 mm or more
// apart, u 1.3–4.3 mm) or run into a neighbour with no consonant between (是一, 银, 了一).
TEST(Lips, ApertureRisesAndFallsWithTheSyllables) {
  if (!std::getenv("KOUXING_SPEAK")) ::setenv("KOUXING_SPEAK", KOUXING_SPEAK_PATH, 1);
  const bool voice = ::access(std::getenv("KOUXING_SPEAK"), X_OK) == 0;
  for (const bool voiced : {false, true}) {
    if (voiced && !voice) continue;  // no speech helper (libespeak-ng-dev): the model's timing only
    int own = 0, all = 0;
    for (const std::string text : {"中国科学技术大学是一所以理工科为主的综合性全国重点大学",
                                   "我们在银行门口等了一会儿他才慢慢地走过来跟我们打招呼",
                                   "今天天气很好我们一起去公园散步吧然后再去图书馆看书"}) {
      auto track = phones(text);
      std::string notInstalled;
      if (voiced) {
        ASSERT_TRUE(speech::speakTrack(track, test::durations(), {}, notInstalled)) << notInstalled;
      }
      const auto curves = coart::sampleCurves(visemes::assignVisemes(track, table()), table(), coart::Options{});
      std::vector<float> aperture;
      for (const auto& f : curves.frames) aperture.push_back(measure(f).apertureMm);
      const auto peaks = coart::nucleusPeaks(track, curves.timesMs, aperture, 0.5f);
      EXPECT_GE(peaks.size(), 25u) << text;
      own += static_cast<int>(std::count_if(peaks.begin(), peaks.end(), [](const auto& p) { return p.own; }));
      all += static_cast<int>(peaks.size());
    }
    EXPECT_GE(own * 100, all * 90) << own << " of " << all << (voiced ? " in the voice's timing" : "");
  }
}

// Every bilabial of 200 sentences of running text (30 under the sanitizers; fortunes-zh, tests/corpus_sentences.cpp),
// as espeak-ng speaks them at its own pace and at 6 syllables a second, seals on at least one frame at 30 fps up to its
// phone's end (the burst): each such frame sealed corner to corner and pressed at the midline (LIPS.md §3).
TEST(Lips, EveryBilabialOfRunningTextSealsInTheVoicesTiming) {
  if (!std::getenv("KOUXING_SPEAK")) ::setenv("KOUXING_SPEAK", KOUXING_SPEAK_PATH, 1);
  if (::access(std::getenv("KOUXING_SPEAK"), X_OK) != 0) GTEST_SKIP() << "no speech helper (libespeak-ng-dev)";
  const std::size_t count = test::kSanitized ? 30 : 200;
  const std::string command =
      std::string(KOUXING_CORPUS_SENTENCES) + " /usr/share/games/fortunes " + std::to_string(count);
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<std::string> sentences;
  for (char line[4096]; std::fgets(line, sizeof line, pipe);) {
    std::string s = line;
    if (!s.empty() && s.back() == '\n') s.pop_back();
    sentences.push_back(s);
  }
  ASSERT_EQ(::pclose(pipe), 0) << command << " (scripts/setup installs fortunes-zh)";
  ASSERT_EQ(sentences.size(), count);
  const float pressed = -0.01f * meter().restWidthMm();
  int bilabials = 0;
  for (const double rate : {0.0, 6.0})
    for (const std::string& text : sentences) {
      auto track = phones(text, rate > 0 ? rate : 4.5);
      std::string notInstalled;
      speech::VoiceOptions voice;
      voice.rate = rate;
      ASSERT_TRUE(speech::speakTrack(track, test::durations(), voice, notInstalled)) << notInstalled;
      const auto segments = visemes::assignVisemes(track, table());
      const auto curves = coart::sampleCurves(segments, table(), coart::Options{});
      for (const auto& s : segments) {
        if (s.viseme != visemes::VisemeClass::BPM) continue;
        ++bilabials;
        int sealed = 0;
        for (std::size_t i = 0; i < curves.frames.size(); ++i) {
          const int t = curves.timesMs[i];
          if (t < s.endMs - 100 || t > s.endMs || curves.frames[i][static_cast<int>(Control::LipClose)] < 0.999f)
            continue;
          const auto m = measure(curves.frames[i]);
          EXPECT_LE(m.largestGapMm, muscle::kSealGapMm) << text << " at " << t << " ms";
          EXPECT_LE(m.apertureMm, pressed) << text << " at " << t << " ms";
          ++sealed;
        }
        EXPECT_GE(sealed, 1) << text << ": the bilabial at " << s.startMs << "–" << s.endMs << " ms"
                             << (rate > 0 ? " at 6 syllables a second" : "");
      }
    }
  EXPECT_GT(bilabials, test::kSanitized ? 30 : 400);
}
