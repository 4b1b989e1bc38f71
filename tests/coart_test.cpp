// Visemes and coarticulation: the table, and properties of the blended curves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include "coart/blend.h"
#include "coart/plot.h"
#include "frontend/errors.h"
#include "test_data.h"
#include "visemes/assign.h"
#include "visemes/table.h"

using namespace kouxing;
using muscle::Control;

namespace {
const visemes::VisemeTable& table() { return test::visemeTable(); }
visemes::VisemeTrack track(const std::string& text, double rate = 4.5) {
  return visemes::assignVisemes(frontend::timePhones(test::frontend().analyse(text), test::durations(), rate), table());
}
float at(const visemes::VisemeTrack& t, int ms, Control c, coart::Method m = coart::Method::CohenMassaro) {
  coart::Options o;
  o.method = m;
  return coart::evaluate(t, table(), o, ms)[static_cast<int>(c)];
}
int lineOfError(const std::string& yaml) {
  try {
    visemes::parseVisemeTable(yaml);
  } catch (const InputError& e) {
    return e.line();
  }
  return 0;
}
}  // namespace

TEST(VisemeTable, LoadsAndCoversEveryPhoneAndClass) {
  EXPECT_EQ(table().classOfPhone[static_cast<int>(frontend::Phone::M)], visemes::VisemeClass::BPM);
  EXPECT_EQ(table().classOfPhone[static_cast<int>(frontend::Phone::CodaN)], visemes::VisemeClass::DTN);
  EXPECT_EQ(table().classOfPhone[static_cast<int>(frontend::Phone::ApicalR)], visemes::VisemeClass::API);
  EXPECT_EQ(table().classes[static_cast<int>(visemes::VisemeClass::BPM)].target[static_cast<int>(Control::LipClose)],
            1.0f);
}

TEST(VisemeTable, ErrorsNameTheLine) {
  const std::string good = test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/visemes.yaml");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_GT(lineOfError(edit("lip_close: 1, jaw_open: 0.05", "lip_closed: 1, jaw_open: 0.05")), 20);  // unknown control
  EXPECT_GT(lineOfError(edit("{jaw_open: 0.75}", "{jaw_open: 7.5}")), 20);                            // out of range
  EXPECT_GT(lineOfError(edit("  ʅ: API\n", "")), 1);                                                  // a phone missing
  EXPECT_GT(lineOfError(edit("  ʅ: API\n", "  ʅ: APIX\n")), 20);                                      // unknown class
  EXPECT_GT(lineOfError("source: x\nexponent: [1\n"), 0);                                             // broken YAML
  // the running-speech block: an unknown field, a value out of range, bounds the wrong way round
  const int runningLine = lineOfError(edit("  release_ms: 20\n", "  release_ms: 20\n  bogus: 1\n"));
  EXPECT_GT(runningLine, 20);
  EXPECT_EQ(lineOfError(edit("  closure_share: 0.3\n", "  closure_share: 3\n")), runningLine - 5);
  EXPECT_GT(lineOfError(edit("  closure_maximum_ms: 100\n", "  closure_maximum_ms: 10\n")), 20);
  EXPECT_EQ(
      visemes::parseVisemeTable(edit("  jaw_speed_per_s: 11\n", "  jaw_speed_per_s: 4\n")).runningSpeech.jawSpeedPerS,
      4.0f);
}

// Blended values stay inside the range the targets span (the rules' controls aside).
// The sampler's contract (coart/blend.h): a frame rate of 0 had divided by zero (SIGFPE), −5
// gave one frame, and an unsorted, overlapping track nine frames, all without a word.
TEST(Coarticulation, WhatTheSamplerCannotHandleIsRefused) {
  const auto t = track("八八");
  coart::Options o;
  for (int fps : {0, -5, 1001}) {
    o.fps = fps;
    EXPECT_THROW(coart::sampleCurves(t, table(), o), kouxing::Error) << fps;
  }
  o.fps = 30;
  o.jawStrength = 2;
  EXPECT_THROW(coart::sampleCurves(t, table(), o), kouxing::Error);
  o.jawStrength = 1;
  auto shuffled = t;
  std::swap(shuffled[1], shuffled[2]);
  EXPECT_THROW(coart::sampleCurves(shuffled, table(), o), kouxing::Error);
  auto backwards = t;
  backwards[1].endMs = backwards[1].startMs - 1;
  EXPECT_THROW(coart::sampleCurves(backwards, table(), o), kouxing::Error);
  EXPECT_NO_THROW(coart::sampleCurves(t, table(), o));
}

TEST(Coarticulation, BlendStaysInsideTheTargets) {
  const auto t = track("我们在银行门口等了一会儿，然后一起去长城。");
  for (int k = 0; k < muscle::kControlCount; ++k) {
    if (k == static_cast<int>(Control::LipClose) || k == static_cast<int>(Control::LipAdduct)) continue;
    float lo = 1e9f, hi = -1e9f;
    for (const auto& s : t) {
      const float v = table().classes[static_cast<int>(s.viseme)].target[k];
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    for (int ms = 0; ms <= t.back().endMs; ms += 7) {
      const float v = at(t, ms, static_cast<Control>(k));
      EXPECT_GE(v, lo - 1e-5f) << k << " at " << ms;
      EXPECT_LE(v, hi + 1e-5f) << k << " at " << ms;
    }
  }
}

TEST(Coarticulation, CurvesAreContinuous) {
  const auto t = track("八宝粥，不怕苦。");
  std::vector<int> everyMs(static_cast<std::size_t>(t.back().endMs) + 1);
  for (std::size_t i = 0; i < everyMs.size(); ++i) everyMs[i] = static_cast<int>(i);
  for (auto method : {coart::Method::CohenMassaro, coart::Method::Linear}) {
    coart::Options o;
    o.method = method;
    const auto values = coart::Sampler(t, table(), o).at(everyMs);
    for (int k = 0; k < muscle::kControlCount; ++k)
      for (std::size_t ms = 0; ms + 1 < values.size(); ++ms)
        // the fastest movement is a bilabial's release: the whole seal within 20 ms
        EXPECT_LE(std::fabs(values[ms + 1][k] - values[ms][k]), 0.05f + 1e-5f)
            << muscle::controlName(static_cast<Control>(k)) << " jumps at " << ms;
  }
}

namespace {
// Cohen & Massaro's weighted average written out directly, in double, over every segment: what
// the sampler's tabulated, windowed sum must reproduce.
// In running speech the distances (and the minimum hold) scale by the reference syllable over
// the segment's syllable when that is shorter; a pause takes the pace of the syllable before it.
float directBlend(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, int timeMs, int k) {
  std::map<int, std::pair<int, int>> syllables;
  for (const auto& s : track)
    if (s.syllable >= 0) {
      auto [it, added] = syllables.try_emplace(s.syllable, s.startMs, s.endMs);
      it->second.first = std::min(it->second.first, s.startMs),
      it->second.second = std::max(it->second.second, s.endMs);
    }
  double weighted = 0, weight = 0, pace = 1;
  for (const auto& s : track) {
    if (s.syllable >= 0) {
      const auto [start, end] = syllables[s.syllable];
      pace = std::max(1.0, table.runningSpeech.referenceSyllableMs / static_cast<double>(end - start));
    } else if (&s == &track.front()) {
      pace = 1;
      for (const auto& n : track)
        if (n.syllable >= 0) {
          const auto [start, end] = syllables[n.syllable];
          pace = std::max(1.0, table.runningSpeech.referenceSyllableMs / static_cast<double>(end - start));
          break;
        }
    }
    const bool edge = &s == &track.front() || &s == &track.back();
    const auto& entry = table.classes[static_cast<int>(s.viseme)];
    const double duration = s.endMs - s.startMs;
    const double hold = std::round(table.minimumHoldMs / pace);
    const double half = std::max(duration, hold) / 2;
    const double tau = (s.startMs + s.endMs) / 2.0 - timeMs;
    double d = std::max(0.0, std::fabs(tau) - half) * pace;
    // inside the opening and closing silences time counts at the calibration's pace
    const double plateauStart = (s.startMs + s.endMs) / 2.0 - half, plateauEnd = (s.startMs + s.endMs) / 2.0 + half;
    const double leadEnd = track.front().endMs, tailStart = track.back().startMs;
    if (tau > 0 && timeMs < leadEnd && plateauStart >= leadEnd)
      d = (plateauStart - leadEnd) * pace + (leadEnd - timeMs);
    if (tau < 0 && timeMs > tailStart && plateauEnd <= tailStart)
      d = (tailStart - plateauEnd) * pace + (timeMs - tailStart);
    const auto& dominance = entry.controlDominance[k];
    const bool resting = s.viseme == visemes::VisemeClass::SIL && duration >= table.restPauseMs && !edge;
    const double D = (resting ? 3.0 : dominance.alpha) *
                     std::exp(-(tau > 0 ? dominance.thetaBefore : dominance.thetaAfter) * std::pow(d, table.exponent));
    weighted += D * entry.target[k];
    weight += D;
  }
  // the utterance starts and ends at rest: 0 in the first quarter of the opening silence, up to
  // the blend by 60 % of it; down from 20 % of the closing silence to 0 at 60 %
  auto smooth = [](double a, double b, double x) {
    const double u = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return u * u * (3 - 2 * u);
  };
  const auto& lead = track.front();
  const auto& tail = track.back();
  const double l = lead.endMs - lead.startMs, r = tail.endMs - tail.startMs;
  const double fade = smooth(lead.startMs + 0.25 * l, lead.startMs + 0.6 * l, timeMs) *
                      (1 - smooth(tail.startMs + 0.2 * r, tail.startMs + 0.6 * r, timeMs));
  return static_cast<float>(weight > 0 ? weighted / weight * fade : 0);
}
std::string editedTable(const std::string& from, const std::string& to) {
  std::string text = test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/visemes.yaml");
  text.replace(text.find(from), from.size(), to);
  return text;
}
}  // namespace

// The sampler (tabulated dominance, only the segments within reach) agrees with the formula
// summed over every segment, for the default table, a steeper exponent, and per-control dominance.
TEST(Coarticulation, SamplerMatchesTheFormula) {
  const std::vector<visemes::VisemeTable> tables = {
      table(), visemes::parseVisemeTable(editedTable("exponent: 1 ", "exponent: 1.5 ")),
      visemes::parseVisemeTable(editedTable("tongue: [0.6, 0.025, 0.025]}\n  UE:",
                                            "tongue: [0.6, 0.025, 0.025], lip_protrude: [1.0, 0.005, 0.02]}\n  UE:"))};
  ASSERT_TRUE(tables[2].classes[static_cast<int>(visemes::VisemeClass::U)].perControl);
  for (auto tb : tables) {
    tb.runningSpeech.jawSpeedPerS = 0;  // the formula has no speed limit (JawMovesNoFasterThanItsLimit)
    const auto t = visemes::assignVisemes(
        frontend::timePhones(test::frontend().analyse("八宝粥，不怕苦。我们去上海吧。"), test::durations(), 4.5), tb);
    const auto curves = coart::sampleCurves(t, tb, coart::Options{});
    for (std::size_t i = 0; i < curves.frames.size(); ++i)
      for (int k = 0; k < muscle::kControlCount; ++k) {
        if (k == static_cast<int>(Control::LipClose) || k == static_cast<int>(Control::LipAdduct)) continue;  // rules
        // (the sampler interpolates its tables between half milliseconds)
        ASSERT_NEAR(curves.frames[i][k], directBlend(t, tb, curves.timesMs[i], k), 1e-4f)
            << muscle::controlName(static_cast<Control>(k)) << " at " << curves.timesMs[i] << " ms, exponent "
            << tb.exponent;
      }
  }
}

// Sampling frames and asking for single times give the same bytes.
TEST(Coarticulation, FramesAndSingleTimesAgree) {
  const auto t = track("不怕麻烦，慢慢来。");
  for (auto method : {coart::Method::CohenMassaro, coart::Method::Linear}) {
    coart::Options o;
    o.method = method;
    o.fps = 25;
    const coart::Sampler sampler(t, table(), o);
    const auto curves = sampler.sample();
    ASSERT_EQ(curves.timesMs.front(), 0);
    ASSERT_GE(curves.timesMs.back(), t.back().endMs);
    for (std::size_t i = 0; i < curves.frames.size(); ++i)
      ASSERT_EQ(curves.frames[i], sampler.at(curves.timesMs[i])) << curves.timesMs[i];
    const std::vector<int> some = {-50, 7, 333, 334, 1001, t.back().endMs + 5000};
    const auto values = sampler.at(some);
    for (std::size_t i = 0; i < some.size(); ++i) EXPECT_EQ(values[i], sampler.at(some[i])) << some[i];
    EXPECT_THROW(sampler.at(std::vector<int>{5, 4}), kouxing::Error);
  }
}

TEST(Coarticulation, LongerSegmentNeverShortensItsPlateau) {
  auto plateau = [](int vowelMs) {
    visemes::VisemeTrack t = {{0, 400, visemes::VisemeClass::SIL, frontend::Phone::Silence, -1},
                              {400, 400 + vowelMs, visemes::VisemeClass::A, frontend::Phone::A, 0},
                              {400 + vowelMs, 800 + vowelMs, visemes::VisemeClass::SIL, frontend::Phone::Silence, -1}};
    int above = 0;
    for (int ms = 0; ms < 800 + vowelMs; ++ms) above += at(t, ms, Control::JawOpen) > 0.95f * 0.75f;
    return above;
  };
  int previous = 0;
  for (int ms : {80, 150, 250, 400, 700}) {
    const int p = plateau(ms);
    EXPECT_GE(p, previous) << ms;
    previous = p;
  }
}

TEST(Coarticulation, SilenceReturnsToRestAndMethodsAgreeOnLongVowels) {
  visemes::VisemeTrack t = {{0, 600, visemes::VisemeClass::SIL, frontend::Phone::Silence, -1},
                            {600, 1600, visemes::VisemeClass::U, frontend::Phone::U, 0},
                            {1600, 2400, visemes::VisemeClass::SIL, frontend::Phone::Silence, -1}};
  for (int k = 0; k < muscle::kControlCount; ++k) {
    EXPECT_NEAR(at(t, 2000, static_cast<Control>(k)), 0.0f, 1e-3f) << k;  // rest in the long pause
    const float target = table().classes[static_cast<int>(visemes::VisemeClass::U)].target[k];
    EXPECT_NEAR(at(t, 1100, static_cast<Control>(k)), target, 1e-3f) << k;
    EXPECT_NEAR(at(t, 1100, static_cast<Control>(k), coart::Method::Linear), target, 1e-3f) << k;
  }
}

// b, p, m reach full closure on at least one frame, at any rate up to fast speech and any
// common frame rate (the muscle core closes the lips when lip_close is 1).
TEST(Coarticulation, BilabialsCloseOnAFrameAtAnyRate) {
  for (double rate : {2.0, 4.5, 7.0, 9.0})
    for (int fps : {24, 25, 30, 60}) {
      const auto t = track("爸爸买面包不怕麻烦", rate);
      coart::Options o;
      o.fps = fps;
      const auto curves = coart::sampleCurves(t, table(), o);
      for (const auto& s : t) {
        if (s.viseme != visemes::VisemeClass::BPM) continue;
        float best = 0;
        for (std::size_t i = 0; i < curves.frames.size(); ++i)
          if (std::abs(curves.timesMs[i] - (s.startMs + s.endMs) / 2) <= 1000 / fps)
            best = std::max(best, curves.frames[i][static_cast<int>(Control::LipClose)]);
        EXPECT_GE(best, 0.999f) << "rate " << rate << " fps " << fps << " at " << s.startMs;
      }
    }
}

// A stop as the voice times it (espeak-ng's p is the last 30 ms of the closure, the burst at its
// end): the seal holds up to the burst, for 0.3 of the syllable (at least 45 ms), and is gone
// 20 ms after it; the vowel before keeps its opening; lip_close never comes from the blend.
TEST(Coarticulation, TheSealEndsAtTheBurst) {
  using visemes::VisemeClass;
  const visemes::VisemeTrack t = {{0, 200, VisemeClass::SIL, frontend::Phone::Silence, -1},
                                  {200, 350, VisemeClass::A, frontend::Phone::A, 0},
                                  {350, 380, VisemeClass::BPM, frontend::Phone::P, 1},
                                  {380, 530, VisemeClass::A, frontend::Phone::A, 1},
                                  {530, 830, VisemeClass::SIL, frontend::Phone::Silence, -1}};
  // the second syllable lasts 180 ms: the seal 54 ms, from 326 to 380
  for (int ms : {328, 350, 365, 380}) EXPECT_FLOAT_EQ(at(t, ms, Control::LipClose), 1.0f) << ms;
  EXPECT_LT(at(t, 390, Control::LipClose), 0.55f);
  EXPECT_EQ(at(t, 400, Control::LipClose), 0.0f);
  EXPECT_EQ(at(t, 280, Control::LipClose), 0.0f);  // the vowel before: no closing yet
  EXPECT_GT(at(t, 280, Control::JawOpen), 0.6f);
  // a track without bilabials never closes the lips
  const visemes::VisemeTrack open = {{0, 200, VisemeClass::SIL, frontend::Phone::Silence, -1},
                                     {200, 400, VisemeClass::A, frontend::Phone::A, 0},
                                     {400, 700, VisemeClass::SIL, frontend::Phone::Silence, -1}};
  for (int ms = 0; ms < 700; ms += 10) EXPECT_EQ(at(open, ms, Control::LipClose), 0.0f) << ms;
}

// Short syllables reach their targets (LIPS.md §3): /a/ between bilabials keeps at least 90 %
// of its jaw target at 4.5 and 7 syllables a second, as at 2.
TEST(Coarticulation, RunningSpeechReachesItsTargets) {
  const float target =
      table().classes[static_cast<int>(visemes::VisemeClass::A)].target[static_cast<int>(Control::JawOpen)];
  for (double rate : {2.0, 4.5, 7.0}) {
    const auto t = track("八八八八八八", rate);
    for (const auto& s : t) {
      if (s.viseme != visemes::VisemeClass::A) continue;
      EXPECT_GT(at(t, (s.startMs + s.endMs) / 2, Control::JawOpen), 0.9f * target)
          << "rate " << rate << " at " << s.startMs;
    }
  }
}

// The jaw moves no faster than the table's limit (11 jaw_open a second: about 200 mm/s on the
// default head), even at 9 syllables a second; where it is limited, the openings are lowered and
// the constrictions kept: the jaw at each b is as the unlimited blend has it.
TEST(Coarticulation, JawMovesNoFasterThanItsLimit) {
  visemes::VisemeTable unlimited = table();
  unlimited.runningSpeech.jawSpeedPerS = 0;
  const auto t = track("八八八八八八", 9);
  std::vector<int> everyMs(static_cast<std::size_t>(t.back().endMs) + 1);
  for (std::size_t i = 0; i < everyMs.size(); ++i) everyMs[i] = static_cast<int>(i);
  const auto limited = coart::Sampler(t, table(), {}).at(everyMs);
  const auto free = coart::Sampler(t, unlimited, {}).at(everyMs);
  const int jaw = static_cast<int>(Control::JawOpen);
  float fastest = 0, fastestFree = 0;
  for (std::size_t ms = 1; ms < limited.size(); ++ms) {
    fastest = std::max(fastest, std::fabs(limited[ms][jaw] - limited[ms - 1][jaw]));
    fastestFree = std::max(fastestFree, std::fabs(free[ms][jaw] - free[ms - 1][jaw]));
    EXPECT_LE(limited[ms][jaw], free[ms][jaw] + 1e-6f) << ms;
  }
  EXPECT_LE(fastest, 0.011f * 1.01f);
  EXPECT_GT(fastestFree, 0.012f);  // the limit binds here
  for (const auto& s : t)
    if (s.viseme == visemes::VisemeClass::BPM) {
      const auto c = static_cast<std::size_t>((s.startMs + s.endMs) / 2);
      EXPECT_NEAR(limited[c][jaw], free[c][jaw], 0.02f) << s.startMs;
    }
}

// Rounding anticipates across a consonant with little lip dominance: in 苦 (k + u) the lips
// are already protruding during the k.
TEST(Coarticulation, RoundingAnticipatesAcrossVelars) {
  const auto t = track("ka1 ku1");
  const auto& k2 = t[3];  // silence, ka: k a, ku: k u
  ASSERT_EQ(k2.viseme, visemes::VisemeClass::GKH);
  const int mid = (k2.startMs + k2.endMs) / 2;
  const float beforeU = at(t, mid, Control::LipProtrude);
  EXPECT_GT(beforeU, 0.4f);
  // the k before a is hardly rounded
  EXPECT_LT(at(t, (t[1].startMs + t[1].endMs) / 2, Control::LipProtrude), beforeU / 3);
}

// A control named in a class's dominance overrides its group for that control only.
TEST(Coarticulation, PerControlDominanceOverridesItsGroup) {
  std::string text = test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/visemes.yaml");
  const std::string from =
      "    dominance: {lips: [1.0, 0.012, 0.02], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}\n  UE:";
  const auto at_ = text.find(from);
  ASSERT_NE(at_, std::string::npos);
  text.replace(at_, from.size(),
               "    dominance: {lips: [1.0, 0.012, 0.02], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025], "
               "lip_protrude: [1.0, 0.005, 0.02]}\n  UE:");
  const auto wide = visemes::parseVisemeTable(text);
  EXPECT_TRUE(wide.classes[static_cast<int>(visemes::VisemeClass::U)].perControl);
  const auto t = visemes::assignVisemes(
      frontend::timePhones(test::frontend().analyse("ta1 ta1 tu1"), test::durations(), 4.5), wide);
  coart::Options o;
  const int early = (t[2].startMs + t[2].endMs) / 2;  // the first a (after silence and t), well before u
  const auto withOverride = coart::evaluate(t, wide, o, early);
  const auto plain = coart::evaluate(
      visemes::assignVisemes(frontend::timePhones(test::frontend().analyse("ta1 ta1 tu1"), test::durations(), 4.5),
                             table()),
      table(), o, early);
  EXPECT_GT(withOverride[static_cast<int>(Control::LipProtrude)],
            plain[static_cast<int>(Control::LipProtrude)] + 0.01f);
  EXPECT_NEAR(withOverride[static_cast<int>(Control::LipRadial)], plain[static_cast<int>(Control::LipRadial)], 1e-6f);
}

// The plot: one lane per moving control (a left/right pair that moves alike shares one), a time
// axis, and a second series dashed with a legend.
TEST(Plot, LanesAxisAndComparison) {
  const auto phones = frontend::timePhones(test::frontend().analyse("八宝粥，慢慢来"), test::durations(), 4.5);
  const auto t = visemes::assignVisemes(phones, table());
  coart::Options linear;
  linear.method = coart::Method::Linear;
  const auto blended = coart::sampleCurves(t, table(), coart::Options{});
  const auto interpolated = coart::sampleCurves(t, table(), linear);
  auto count = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const std::string one = coart::plotSvg({{&blended, "a"}}, phones, "八宝粥 <1>");
  int lanes = 0;
  for (int k = 0; k < muscle::kControlCount; ++k) {
    const auto name = std::string(muscle::controlName(static_cast<Control>(k)));
    const bool moves =
        std::any_of(blended.frames.begin(), blended.frames.end(), [&](const auto& f) { return f[k] != 0; });
    const bool likeItsLeft = name.ends_with("_r") && std::all_of(blended.frames.begin(), blended.frames.end(),
                                                                 [&](const auto& f) { return f[k] == f[k - 1]; });
    lanes += moves && !likeItsLeft;
  }
  EXPECT_EQ(count(one, "<polyline"), lanes);
  EXPECT_NE(one.find(">risorius_l = _r</text>"), std::string::npos);
  EXPECT_NE(one.find("八宝粥 &lt;1&gt;"), std::string::npos);
  EXPECT_NE(one.find(">lip_close</text>"), std::string::npos);
  EXPECT_NE(one.find(">400</text>"), std::string::npos);  // the time axis
  EXPECT_EQ(one.find("stroke-dasharray"), std::string::npos);
  const std::string two = coart::plotSvg({{&blended, "cohen-massaro"}, {&interpolated, "linear"}}, phones, "x");
  EXPECT_EQ(count(two, "<polyline"), 2 * lanes);
  EXPECT_EQ(count(two, "stroke-dasharray"), lanes + 1);  // each lane's second curve, and the legend
  EXPECT_NE(two.find(">linear</text>"), std::string::npos);
}
