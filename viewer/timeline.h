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
// gives it, with its syllable (index into the track's syllables, -1 for a pause), that
// syllable's pinyin and the text it was written with ("爸", or the pinyin typed).
struct TimelineItem {
  int startMs = 0, endMs = 0;
  std::string phone, viseme, syllable, written;
  int syllableIndex = -1;
};
std::vector<TimelineItem> timelineOf(const frontend::PhoneTrack& track, const visemes::VisemeTable& table);
// The item under `timeMs` (start inclusive, end exclusive), or -1.
int itemAt(const std::vector<TimelineItem>& items, double timeMs);

// The controls at `timeMs`: linear between the two frames around it, exact on a frame's time, the
// first or last frame outside them. Rest for empty curves.
muscle::Controls controlsAt(const coart::ControlCurves& curves, double timeMs);

// The sentence's length on screen: its last frame's time (0 when empty).
double durationMs(const coart::ControlCurves& curves);

// Where a live playback starts (milliseconds): at the last frame before the face first moves (1 %
// of a control's range), or a frame before the voice first sounds, whichever comes first, so that
// Enter is answered at once and the lead silence before a sentence is not waited through. 0
// when either begins at once. `samples` are at `sampleRate` from time 0 (none: silent).
double playbackStartMs(const coart::ControlCurves& curves, const std::vector<std::int16_t>* samples, int sampleRate);

// The controls worth plotting for a sentence: those whose values span more than 0.02 in its
// curves or in the comparison's, in the schema's order, at most `most`.
std::vector<int> movingControls(const coart::ControlCurves& curves, const coart::ControlCurves* compare,
                                std::size_t most);

// The curves as a picture (RGBA, top row first), drawn once a sentence and shown as a texture:
// under llvmpipe, the plot's thousands of line segments drawn every frame cost the viewer more
// than the head. Time runs from 0 to the curves' last frame across the width, values from
// min(0, lowest) to max(1, highest) up; each control in `controls` in its colour (0xRRGGBB),
// solid, and the comparison's dashed (every other frame's segment), as `curves --plot` draws it.
struct PlotImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};
PlotImage plotCurves(const coart::ControlCurves& curves, const coart::ControlCurves* compare,
                     const std::vector<int>& controls, const std::vector<std::uint32_t>& colours, int width,
                     int height);

// The Unicode code points of `utf8` (ill-formed bytes skipped), sorted, each once.
std::vector<char32_t> codePointsOf(std::string_view utf8);

// "kouxing pose jaw_open=0.3 lip_close=1 -o pose.png": the controls that are not at rest, in the
// schema's order, with three decimals (what a slider shows).
std::string poseCommand(const muscle::Controls& controls);

// A short digest of curves (FNV-1a of their values), for logs that say the curves changed.
std::uint64_t curvesDigest(const coart::ControlCurves& curves);

}  // namespace kouxing::viewer
