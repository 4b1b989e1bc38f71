// What the viewer shows besides the head, as values: the sentence's phones and visemes on a
// timeline, the controls at any time between the curves' frames, the glyphs a text needs, and a
// pose as the `kouxing pose` command that renders it. No window here (viewer/viewer.h has it), so
// the tests can check all of it headless.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "coart/blend.h"
#include "frontend/track.h"
#include "muscle/controls.h"
#include "visemes/table.h"

namespace kouxing::viewer {

// One box of the timeline: a phone (its IPA, or "" for a pause) and the viseme class the table
// gives it, with the syllable's pinyin.
struct TimelineItem {
  int startMs = 0, endMs = 0;
  std::string phone, viseme, syllable;
};
std::vector<TimelineItem> timelineOf(const frontend::PhoneTrack& track, const visemes::VisemeTable& table);
// The item under `timeMs` (start inclusive, end exclusive), or -1.
int itemAt(const std::vector<TimelineItem>& items, double timeMs);

// The controls at `timeMs`: linear between the two frames around it, exact on a frame's time, the
// first or last frame outside them. Rest for empty curves.
muscle::Controls controlsAt(const coart::ControlCurves& curves, double timeMs);

// The sentence's length on screen: its last frame's time (0 when empty).
double durationMs(const coart::ControlCurves& curves);

// The Unicode code points of `utf8` (ill-formed bytes skipped), sorted, each once.
std::vector<char32_t> codePointsOf(std::string_view utf8);

// "kouxing pose jaw_open=0.3 lip_close=1 -o pose.png": the controls that are not at rest, in the
// schema's order, with three decimals (what a slider shows).
std::string poseCommand(const muscle::Controls& controls);

// A short digest of curves (FNV-1a of their values), for logs that say the curves changed.
std::uint64_t curvesDigest(const coart::ControlCurves& curves);

}  // namespace kouxing::viewer
