// An SVG plot of control curves for a linguist: each active control over time, one lane each
// with its range marked, a time axis, and the phones and syllables drawn underneath at their
// times. A second series (another table or method on the same phones) can be drawn over the
// first, dashed, to show what an edit changes. Pure: returns the text.
#pragma once

#include <string>
#include <vector>

#include "coart/blend.h"
#include "frontend/track.h"

namespace kouxing::coart {

struct PlotSeries {
  const ControlCurves* curves = nullptr;
  std::string label;  // shown in a legend when there is more than one series
};

// The first series is drawn solid, a second dashed; lanes are the controls that move in any series.
std::string plotSvg(const std::vector<PlotSeries>& series, const frontend::PhoneTrack& phones,
                    const std::string& title);

// The same drawing for any signals: lanes of values, each drawn between its lo (baseline) and hi
// (top), one series per timeline (a second dashed).
struct PlotLane {
  std::string name;
  float lo = 0, hi = 1;
  std::string loLabel, hiLabel;
  std::vector<std::vector<float>> values;  // per series, one per time of its timeline
};
struct PlotTimeline {
  const std::vector<int>* timesMs = nullptr;
  std::string label;
};
std::string plotLanesSvg(const std::vector<PlotLane>& lanes, const std::vector<PlotTimeline>& series,
                         const frontend::PhoneTrack& phones, const std::string& title);

}  // namespace kouxing::coart
