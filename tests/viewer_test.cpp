// The viewer's values (viewer/timeline.h), headless: the timeline of a sentence, the controls
// between frames, the glyphs a text needs, the pose command and the curves' digest.
#include <gtest/gtest.h>

#include "coart/blend.h"
#include "frontend/track.h"
#include "kouxing/error.h"
#include "test_data.h"
#include "viewer/script.h"
#include "viewer/timeline.h"

using namespace kouxing;

namespace {

frontend::PhoneTrack track(const char* text) {
  return frontend::timePhones(test::frontend().analyse(text), test::durations(), 4.5);
}

TEST(ViewerTimeline, NamesEachPhoneItsVisemeAndSyllable) {
  const auto items = viewer::timelineOf(track("ba1 fu4"), test::visemeTable());
  std::vector<std::string> phones, visemes, syllables;
  for (const auto& item : items)
    if (!item.phone.empty())
      phones.push_back(item.phone), visemes.push_back(item.viseme), syllables.push_back(item.syllable);
  EXPECT_EQ(phones, (std::vector<std::string>{"p", "a", "f", "u"}));
  EXPECT_EQ(visemes, (std::vector<std::string>{"BPM", "A", "F", "U"}));
  EXPECT_EQ(syllables, (std::vector<std::string>{"ba1", "ba1", "fu4", "fu4"}));
  const auto han = viewer::timelineOf(track("八"), test::visemeTable());
  ASSERT_GE(han.size(), 2u);
  EXPECT_EQ(han[1].written, "八");
  EXPECT_EQ(han[1].syllableIndex, 0);
  for (std::size_t i = 1; i < items.size(); ++i) EXPECT_EQ(items[i].startMs, items[i - 1].endMs);
}

// The timeline names each syllable with the tone it is spoken in, as phones does (issue 39: 一起's
// 一 was labelled yi1, its dictionary tone, where phones and the voice have yi4; 你好's 你 ni3).
TEST(ViewerTimeline, SyllablesInTheTonesTheyAreSpokenIn) {
  std::vector<std::string> syllables;
  for (const auto& item : viewer::timelineOf(track("一起你好"), test::visemeTable()))
    if (!item.phone.empty() && (syllables.empty() || syllables.back() != item.syllable))
      syllables.push_back(item.syllable);
  EXPECT_EQ(syllables, (std::vector<std::string>{"yi4", "qi3", "ni2", "hao3"}));
}

TEST(ViewerTimeline, FindsTheItemUnderATime) {
  const auto items = viewer::timelineOf(track("ba1"), test::visemeTable());
  ASSERT_GE(items.size(), 2u);
  EXPECT_EQ(viewer::itemAt(items, items[1].startMs), 1);
  EXPECT_EQ(viewer::itemAt(items, items[1].endMs - 0.5), 1);
  EXPECT_EQ(viewer::itemAt(items, -1), -1);
  EXPECT_EQ(viewer::itemAt(items, items.back().endMs), -1);
}

TEST(ViewerControls, ExactOnFramesLinearBetween) {
  coart::ControlCurves c;
  c.timesMs = {0, 33, 67};
  c.frames.resize(3);
  c.frames[0][0] = 0;
  c.frames[1][0] = 1;
  c.frames[2][0] = 0.5f;
  EXPECT_FLOAT_EQ(viewer::controlsAt(c, 33)[0], 1);
  EXPECT_FLOAT_EQ(viewer::controlsAt(c, 16.5)[0], 0.5f);
  EXPECT_FLOAT_EQ(viewer::controlsAt(c, 50)[0], 0.75f);
  EXPECT_FLOAT_EQ(viewer::controlsAt(c, 1000)[0], 0.5f);  // the last frame past the end
  EXPECT_FLOAT_EQ(viewer::controlsAt(coart::ControlCurves{}, 10)[0], 0);
  EXPECT_DOUBLE_EQ(viewer::durationMs(c), 67);
}

TEST(ViewerFonts, CodePointsSortedOnceIllFormedSkipped) {
  EXPECT_EQ(viewer::codePointsOf("大中中a\xff"), (std::vector<char32_t>{U'a', U'中', U'大'}));
}

TEST(ViewerPose, CommandNamesTheControlsAwayFromRest) {
  muscle::Controls c{};
  EXPECT_EQ(viewer::poseCommand(c), "kouxing pose -o pose.png");
  c[static_cast<std::size_t>(muscle::Control::JawOpen)] = 0.30001f;
  c[static_cast<std::size_t>(muscle::Control::LipClose)] = 1;
  c[static_cast<std::size_t>(muscle::Control::LipTilt)] = -0.25f;
  EXPECT_EQ(viewer::poseCommand(c), "kouxing pose jaw_open=0.3 lip_close=1 lip_tilt=-0.25 -o pose.png");
}

TEST(ViewerCurves, DigestChangesWithAValue) {
  coart::ControlCurves c;
  c.timesMs = {0, 33};
  c.frames.resize(2);
  const auto before = viewer::curvesDigest(c);
  c.frames[1][3] = 0.01f;
  EXPECT_NE(viewer::curvesDigest(c), before);
}

}  // namespace

namespace {

coart::ControlCurves rampCurves() {
  coart::ControlCurves c;
  c.fps = 30;
  for (int f = 0; f < 10; ++f) {
    c.timesMs.push_back(f * 100);
    c.frames.emplace_back();
    c.frames.back()[0] = f >= 3 ? 1.0f : 0.0f;  // jaw_open moves at the fourth frame
  }
  return c;
}

TEST(ViewerPlayback, StartsWhereTheFaceMovesOrAFrameBeforeTheVoiceSounds) {
  const auto c = rampCurves();
  EXPECT_NEAR(viewer::playbackStartMs(c, nullptr, 0), 200, 1e-9);  // the last frame at rest
  std::vector<std::int16_t> samples(1000, 0);
  samples[100] = 5;  // sound at 100 ms (1 kHz), before the face moves
  EXPECT_NEAR(viewer::playbackStartMs(c, &samples, 1000), 100 - 1000.0 / 30, 1e-9);
  samples.assign(1000, 0);
  EXPECT_NEAR(viewer::playbackStartMs(c, &samples, 1000), 200, 1e-9);  // silence: the face
  EXPECT_EQ(viewer::playbackStartMs(coart::ControlCurves{}, nullptr, 0), 0);
}

TEST(ViewerPlot, OnlyMovingControlsAreDrawnInTheirColours) {
  auto c = rampCurves();
  EXPECT_EQ(viewer::movingControls(c, nullptr, 8), std::vector<int>{0});
  auto other = c;
  for (auto& f : other.frames) f[2] = 0.5f;  // lip_close in the comparison only (a constant 0.5 from 0)
  EXPECT_EQ(viewer::movingControls(c, &other, 8), (std::vector<int>{0, 2}));
  EXPECT_EQ(viewer::movingControls(c, &other, 1), std::vector<int>{0});

  const auto plot = viewer::plotCurves(c, nullptr, {0}, {0xff0000}, 100, 50);
  ASSERT_EQ(plot.rgba.size(), 100u * 50u * 4u);
  const auto pixel = [&](int x, int y) { return &plot.rgba[(static_cast<std::size_t>(y) * 100 + x) * 4]; };
  // jaw_open at 0 runs along the bottom on the left, at 1 along the top on the right
  int redBottomLeft = 0, redTopRight = 0, redTopLeft = 0;
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 50; ++y) {
      const bool red = pixel(x, y)[0] > 200 && pixel(x, y)[1] < 100;
      redBottomLeft += red && y > 40, redTopLeft += red && y < 10;
    }
  for (int x = 60; x < 100; ++x)
    for (int y = 0; y < 10; ++y) redTopRight += pixel(x, y)[0] > 200 && pixel(x, y)[1] < 100;
  EXPECT_GT(redBottomLeft, 10);
  EXPECT_GT(redTopRight, 20);
  EXPECT_EQ(redTopLeft, 0);
  EXPECT_EQ(pixel(50, 25)[3], 255);  // opaque everywhere
}

// The script is checked whole when it is read: its steps in frame order, and a wrong argument an
// error at its line.
TEST(ViewerScript, StepsInFrameOrderAndEveryArgumentChecked) {
  const auto steps =
      viewer::parseScript("# c\n8 enter\n4 type ba1 ba4\n4 zoom 2.5\n9 pose jaw_open=0.5 lip_tilt=-1\n", "s");
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[0].command, "type");
  EXPECT_EQ(steps[0].argument, "ba1 ba4");
  EXPECT_EQ(steps[1].command, "zoom");  // the file's order within a frame
  EXPECT_EQ(steps[2].line, 2);
  for (const char* bad : {"zoom nan", "zoom 9", "orbit 1", "orbit nan 2", "pose bogus=1", "pose jaw_open=1.5",
                          "pose lip_tilt=-2", "view sideways", "screenshot a.jpg", "speed 3", "seek -1", "loop 2",
                          "enter now", "type", "seek 0x10", "zoom 1e999"}) {
    try {
      viewer::parseScript(std::string("0 play\n1 ") + bad + "\n", "s");
      ADD_FAILURE() << bad << " was taken";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      EXPECT_EQ(std::string(e.what()).rfind("s:2: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
