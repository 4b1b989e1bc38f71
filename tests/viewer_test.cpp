// The viewer's values (viewer/timeline.h), headless: the timeline of a sentence, the controls
// between frames, the glyphs a text needs, the pose command and the curves' digest.
#include <gtest/gtest.h>

#include "coart/blend.h"
#include "frontend/track.h"
#include "test_data.h"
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
  for (std::size_t i = 1; i < items.size(); ++i) EXPECT_EQ(items[i].startMs, items[i - 1].endMs);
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
