// Coarticulation: viseme segments → control curves. Two methods:
//  - linear: keyframes at the segment centres holding the class targets, linearly
//    interpolated (Zhou & Wang 2008's own method, kept as the baseline);
//  - cohen-massaro (default): dominance functions per segment and articulator group,
//    D = α·exp(−θ·d^c) with d the distance from the segment's plateau (at least the minimum
//    hold long), and the weighted average F = Σ D·T / Σ D (Cohen & Massaro 1993), with rules
//    that take precedence: bilabials close fully for at least one frame at any rate, f brings the
//    lower lip to the upper teeth, long pauses return the mouth to rest; jaw and lip strength
//    scale the two parts (JA and LI of JALI, Edwards et al. 2016).
#pragma once

#include <string_view>
#include <vector>

#include "muscle/controls.h"
#include "visemes/assign.h"
#include "visemes/table.h"

namespace kouxing::coart {

enum class Method { Linear, CohenMassaro };
// "linear" or "cohen-massaro"; throws std::invalid_argument otherwise.
Method methodFromName(std::string_view name);

struct Options {
  Method method = Method::CohenMassaro;
  int fps = 30;
  float jawStrength = 1;  // JA: 0 mumbles, 1 as the table says, up to 1.5 exaggerates
  float lipStrength = 1;  // LI
};

struct ControlCurves {
  int fps = 30;
  std::vector<int> timesMs;
  std::vector<muscle::Controls> frames;
};

// Every control at time t (ms).
muscle::Controls evaluate(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& options,
                          int timeMs);

// Frames at options.fps from 0 to the end of the track (time = index × 1000 / fps).
ControlCurves sampleCurves(const visemes::VisemeTrack& track, const visemes::VisemeTable& table,
                           const Options& options);

}  // namespace kouxing::coart
