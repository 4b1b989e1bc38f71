// Coarticulation: viseme segments → control curves. Two methods:
//  - linear: keyframes at the segment centres holding the class targets, linearly
//    interpolated (Zhou & Wang 2008's own method, kept as the baseline);
//  - cohen-massaro (default): dominance functions per segment and articulator group,
//    D = α·exp(−θ·d^c) with d the distance from the segment's plateau (at least the minimum
//    hold long), and the weighted average F = Σ D·T / Σ D (Cohen & Massaro 1993), with rules
//    that take precedence: bilabials seal up to their release (the closure is a rule alone: a
//    seal is all or nothing), f brings the lower lip to the upper teeth, long pauses return the
//    mouth to rest; jaw and lip strength scale the two parts (JA and LI of JALI, Edwards et al.
//    2016). In running speech d (and the minimum hold) scale with the syllable's length, so that
//    short syllables reach their targets as people's do (Lindblom 1963; LIPS.md §3).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "kouxing/error.h"
#include "muscle/controls.h"
#include "visemes/assign.h"
#include "visemes/table.h"

namespace kouxing::coart {

enum class Method { Linear, CohenMassaro };
// "linear" or "cohen-massaro"; throws kouxing::Error (ErrorKind::Argument) otherwise.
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

// A track made ready for sampling: each segment's plateau and dominance parameters, and the
// dominance functions tabulated at half-millisecond steps (segment edges fall on half
// milliseconds, times on whole ones), so that a time costs no exp(). Sampling goes segment by
// segment, adding each into the times it reaches: no search per time, and each segment's class
// and side of its plateau stay fixed through its loop. A dominance stops counting where it
// falls below 1e-6 of its peak, or 3 s from the plateau, whichever is nearer. Holds copies:
// the track and the table may go away. Contract: fps from 1 to 1000, strengths in [0, 1.5],
// segments in time order without overlaps or gaps (pauses are segments), each from 0 ms or later
// and no shorter than 0; anything else is a kouxing::Error (ErrorKind::Argument).
class Sampler {
 public:
  // kouxing::Error for a segment outside ±10^9 ms or ending before it starts.
  Sampler(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& options);

  // Every control at time t (ms).
  muscle::Controls at(int timeMs) const;
  // Every control at each of these times (ms, ascending, within ±10^9; kouxing::Error otherwise).
  std::vector<muscle::Controls> at(std::span<const int> timesMs) const;
  // Frames at the options' fps from 0 to the end of the track (time = index × 1000 / fps).
  ControlCurves sample() const;

 private:
  struct ClassDominance {
    muscle::Controls target{};
    // The target's nonzero controls: zeros add nothing to Σ D·T, and most classes move 1 to 5 controls.
    struct Term {
      int control = 0, group = 0;
      float value = 0;
    };
    std::array<Term, muscle::kControlCount> terms{};
    int termCount = 0;
    std::array<float, visemes::kGroupCount> alpha{};
    // Dominance functions by side (0 before the plateau, 1 after) and group: offsets into kernels_.
    std::array<std::array<int, visemes::kGroupCount>, 2> kernel{};
    bool perControl = false;
    std::array<float, muscle::kControlCount> controlAlpha{};
    std::array<std::array<int, muscle::kControlCount>, 2> controlKernel{};
    int reachBefore2 = 0, reachAfter2 = 0;  // where the longest of its kernels ends, in half ms
  };
  struct Span {
    int startMs = 0, endMs = 0;
    int plateauStart2 = 0, plateauEnd2 = 0;  // the dominance plateau, in half milliseconds
    int reachStart2 = 0, reachEnd2 = 0;      // its dominance is 0 at and outside these
    float centreMs = 0;
    int viseme = 0;
    bool restingPause = false;
    std::array<float, visemes::kGroupCount> alpha{};  // the class's, or the resting pause's
    // Distances from the plateau count this many times over: the reference syllable over the
    // segment's syllable when that is shorter (running speech keeps the dominance's shape).
    float pace = 1;
  };
  // A bilabial's closure or an f's lower lip: `value` on `control`, rising from `fromMs` to full
  // at `holdStartMs`, held to `holdEndMs`, gone at `toMs`.
  struct Rule {
    float fromMs = 0, holdStartMs = 0, holdEndMs = 0, toMs = 0;
    muscle::Control control{};
    float value = 0;
  };

  int kernelIndex(float theta);
  float pacedDistance2(const Span& s, int side, int t2) const;
  float kernelAt(int offset, float d2) const;
  void blend(std::span<const int> timesMs, std::vector<muscle::Controls>& out) const;
  void applyRules(std::span<const int> timesMs, std::vector<muscle::Controls>& out) const;
  muscle::Controls linearAt(float timeMs) const;
  float edgeFade(int timeMs) const;

  Options options_;
  // The jaw's speed limit in jaw_open per second (0: none, and for the linear method).
  float jawSpeedPerS_ = 0;
  void limitJawSpeed(std::span<const int> timesMs, std::vector<muscle::Controls>& out) const;
  std::vector<Span> spans_;
  std::vector<Rule> rules_;  // by fromMs
  bool anyPerControl_ = false;
  std::vector<ClassDominance> classes_;
  // Dominance functions exp(−θ·(i/2)^c) for the distance i in half ms, one per distinct θ, each
  // kernelSize_ long and 0 from where it falls below the threshold, the last value always 0.
  std::vector<float> kernelThetas_;
  std::vector<float> kernels_;
  int kernelSize_ = 1;
  // How far a span's dominance may reach past its end, and ahead of its start.
  int reachBackMs_ = 0, reachAheadMs_ = 0;
  muscle::Controls strength_{}, minimum_{};
  // the opening and closing silences of the utterance (equal ends: none)
  int leadStartMs_ = 0, leadEndMs_ = 0, tailStartMs_ = 0, tailEndMs_ = 0;
  std::array<int, muscle::kControlCount> groupOfControl_{};
};

// Every control at time t (ms). Prepares a Sampler for one time: to sample many, keep one.
muscle::Controls evaluate(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& options,
                          int timeMs);

// Frames at options.fps from 0 to the end of the track (time = index × 1000 / fps).
ControlCurves sampleCurves(const visemes::VisemeTrack& track, const visemes::VisemeTable& table,
                           const Options& options);

}  // namespace kouxing::coart
