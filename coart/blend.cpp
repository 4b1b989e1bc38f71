// Coarticulation (see blend.h). Sources: Cohen & Massaro (1993) for the dominance model;
// JALI (Edwards et al. 2016) for the closure and labiodental rules and the jaw/lip strengths;
// MODELS.md §3.
#include "coart/blend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coart/sampling.h"
#include "kouxing/error.h"

namespace kouxing::coart {

using muscle::Control;
using visemes::VisemeClass;

Method methodFromName(std::string_view name) {
  if (name == "linear") return Method::Linear;
  if (name == "cohen-massaro") return Method::CohenMassaro;
  throw Error(ErrorKind::Argument, "the coarticulation method must be cohen-massaro or linear");
}

namespace {

constexpr double kNegligible = 1e-6;       // a dominance this far below its peak no longer counts
constexpr int kMaxReachMs = 3000;          // binds only for exponents below 1: θ ≥ 0.005 falls to 1e-6 within 2.8 s
constexpr int kMaxTimeMs = 1'000'000'000;  // twice this still fits an int (times count in half ms)
constexpr float kRestingPauseAlpha = 3;    // > any class's α ≤ 1: a long pause outweighs its neighbours
constexpr int kRuleRampMs = 25;            // the labiodental envelope ramps over this
constexpr float kShortestOnsetMs = 30;     // lips close in no less, at any pace
// lip_close comes from the closure rule alone (blend.h), never from the blend
constexpr int kLipClose = static_cast<int>(Control::LipClose);

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// 0 before `from`, rising smoothly to 1 at `holdStart`, 1 to `holdEnd`, falling linearly to 0 at `to`.
float envelope(float t, float from, float holdStart, float holdEnd, float to) {
  if (t < holdStart) return t <= from ? 0.0f : smoothstep(from, holdStart, t);
  if (t <= holdEnd) return 1.0f;
  return t >= to ? 0.0f : 1 - (t - holdEnd) / (to - holdEnd);
}

}  // namespace

int Sampler::kernelIndex(float theta) {
  const auto it = std::find(kernelThetas_.begin(), kernelThetas_.end(), theta);
  if (it != kernelThetas_.end()) return static_cast<int>(it - kernelThetas_.begin());
  kernelThetas_.push_back(theta);
  return static_cast<int>(kernelThetas_.size()) - 1;
}

Sampler::Sampler(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& options)
    : options_(options) {
  // The contract (coart/blend.h): what the sampling cannot handle is refused, never divided by.
  if (options.fps < 1 || options.fps > 1000)
    throw Error(ErrorKind::Argument,
                "a frame rate must be a whole number from 1 to 1000 (it is " + std::to_string(options.fps) + ")");
  for (const float s : {options.jawStrength, options.lipStrength})
    if (!(s >= 0 && s <= 1.5f)) throw Error(ErrorKind::Argument, "a strength must lie in [0, 1.5]");
  for (std::size_t k = 0; k < track.size(); ++k) {
    const auto& seg = track[k];
    if (seg.startMs < 0 || seg.endMs < seg.startMs)
      throw Error(ErrorKind::Argument, "viseme segment " + std::to_string(k) + " runs from " +
                                           std::to_string(seg.startMs) + " to " + std::to_string(seg.endMs) + " ms");
    if (k > 0 && seg.startMs < track[k - 1].endMs)
      throw Error(ErrorKind::Argument, "viseme segment " + std::to_string(k) + " starts at " +
                                           std::to_string(seg.startMs) + " ms, before the one before it ends (" +
                                           std::to_string(track[k - 1].endMs) +
                                           " ms): a track is in time order without overlaps");
    if (k > 0 && seg.startMs > track[k - 1].endMs)
      throw Error(ErrorKind::Argument,
                  "viseme segment " + std::to_string(k) + " starts at " + std::to_string(seg.startMs) + " ms, " +
                      std::to_string(seg.startMs - track[k - 1].endMs) +
                      " ms after the one before it ends: a track has no gaps (pauses are segments)");
  }
  for (int k = 0; k < muscle::kControlCount; ++k) {
    const auto g = visemes::groupOf(static_cast<Control>(k));
    strength_[k] = g == visemes::Group::Jaw ? options.jawStrength : g == visemes::Group::Lips ? options.lipStrength : 1;
    minimum_[k] = muscle::controlMinimum(static_cast<Control>(k));
    groupOfControl_[k] = static_cast<int>(g);
  }
  classes_.resize(visemes::kVisemeClassCount);
  for (int v = 0; v < visemes::kVisemeClassCount; ++v) {
    const auto& entry = table.classes[v];
    auto& c = classes_[v];
    c.target = entry.target;
    for (int k = 0; k < muscle::kControlCount; ++k)
      if (entry.target[k] != 0 && k != kLipClose) c.terms[c.termCount++] = {k, groupOfControl_[k], entry.target[k]};
    for (int g = 0; g < visemes::kGroupCount; ++g) {
      c.alpha[g] = entry.dominance[g].alpha;
      c.kernel[0][g] = kernelIndex(entry.dominance[g].thetaBefore);
      c.kernel[1][g] = kernelIndex(entry.dominance[g].thetaAfter);
    }
    c.perControl = entry.perControl;
    for (int k = 0; c.perControl && k < muscle::kControlCount; ++k) {
      c.controlAlpha[k] = entry.controlDominance[k].alpha;
      c.controlKernel[0][k] = kernelIndex(entry.controlDominance[k].thetaBefore);
      c.controlKernel[1][k] = kernelIndex(entry.controlDominance[k].thetaAfter);
    }
  }
  // Tabulate: each kernel up to where exp(−θ·d^c) falls below kNegligible (at most kMaxReachMs).
  std::vector<int> sizes;
  for (const float theta : kernelThetas_) {
    const double reach =
        std::min(std::pow(std::log(1 / kNegligible) / theta, 1.0 / table.exponent), double{kMaxReachMs});
    sizes.push_back(static_cast<int>(std::ceil(reach * 2)) + 1);
    kernelSize_ = std::max(kernelSize_, sizes.back() + 1);
  }
  kernels_.assign(kernelThetas_.size() * static_cast<std::size_t>(kernelSize_), 0.0f);
  for (std::size_t j = 0; j < kernelThetas_.size(); ++j) {
    float* values = kernels_.data() + j * static_cast<std::size_t>(kernelSize_);
    const double theta = kernelThetas_[j];
    if (table.exponent == 1) {
      // A geometric sequence, in double: eight interleaved runs, each one multiplication per value
      // (one run alone would wait on each multiplication in turn).
      constexpr int kRuns = 8;
      std::array<double, kRuns> run;
      for (int r = 0; r < kRuns; ++r) run[r] = std::exp(-theta * 0.5 * r);
      const double step = std::exp(-theta * 0.5 * kRuns);
      for (int i = 0; i < sizes[j]; i += kRuns)
        for (int r = 0; r < kRuns; ++r) {
          if (i + r < sizes[j]) values[i + r] = static_cast<float>(run[r]);
          run[r] *= step;
        }
    } else {
      for (int i = 0; i < sizes[j]; ++i)
        values[i] = static_cast<float>(std::exp(-theta * std::pow(i * 0.5, double{table.exponent})));
    }
  }
  // kernel indices become offsets; each class reaches as far as its longest kernel
  for (auto& c : classes_) {
    for (int side = 0; side < 2; ++side) {
      int& reach = side == 0 ? c.reachBefore2 : c.reachAfter2;
      for (int g = 0; g < visemes::kGroupCount; ++g) {
        reach = std::max(reach, sizes[static_cast<std::size_t>(c.kernel[side][g])]);
        c.kernel[side][g] *= kernelSize_;
      }
      for (int k = 0; c.perControl && k < muscle::kControlCount; ++k) {
        reach = std::max(reach, sizes[static_cast<std::size_t>(c.controlKernel[side][k])]);
        c.controlKernel[side][k] *= kernelSize_;
      }
    }
  }
  // Each syllable's length, for the pace of its segments; a pause takes the pace of the
  // syllable before it (or after, at the start).
  const visemes::RunningSpeech& running = table.runningSpeech;
  std::vector<std::pair<int, int>> syllableSpan;
  for (const auto& s : track) {
    if (s.syllable < 0 || static_cast<std::size_t>(s.syllable) >= track.size()) continue;  // a track's own indices
    const auto k = static_cast<std::size_t>(s.syllable);
    if (k >= syllableSpan.size()) syllableSpan.resize(k + 1, {s.startMs, s.endMs});
    syllableSpan[k].first = std::min(syllableSpan[k].first, s.startMs);
    syllableSpan[k].second = std::max(syllableSpan[k].second, s.endMs);
  }
  auto syllableMs = [&](int syllable) {
    const auto& [start, end] = syllableSpan[static_cast<std::size_t>(syllable)];
    return std::max(end - start, 1);
  };
  std::vector<float> paces(track.size(), 1.0f);
  for (std::size_t i = 0; i < track.size(); ++i)
    if (track[i].syllable >= 0 && static_cast<std::size_t>(track[i].syllable) < syllableSpan.size())
      paces[i] = std::max(
          1.0f, static_cast<float>(running.referenceSyllableMs) / static_cast<float>(syllableMs(track[i].syllable)));
  for (std::size_t i = 0; i < track.size(); ++i)
    if (track[i].syllable < 0) {
      std::size_t j = i;
      while (j > 0 && track[j].syllable < 0) --j;
      if (track[j].syllable < 0)
        for (j = i; j + 1 < track.size() && track[j].syllable < 0;) ++j;
      paces[i] = paces[j];
    }
  if (!track.empty() && track.front().viseme == VisemeClass::SIL)
    leadStartMs_ = track.front().startMs, leadEndMs_ = track.front().endMs;
  if (track.size() > 1 && track.back().viseme == VisemeClass::SIL)
    tailStartMs_ = track.back().startMs, tailEndMs_ = track.back().endMs;
  spans_.reserve(track.size());
  for (const auto& s : track) {
    if (s.startMs < -kMaxTimeMs || s.endMs > kMaxTimeMs || s.endMs < s.startMs)
      throw Error(ErrorKind::Argument, "coart::Sampler: a segment lies outside ±10^9 ms or ends before it starts");
    Span span;
    span.startMs = s.startMs;
    span.endMs = s.endMs;
    span.centreMs = (s.startMs + s.endMs) * 0.5f;
    span.viseme = static_cast<int>(s.viseme);
    const int duration = s.endMs - s.startMs;
    // The utterance's opening and closing silences are never resting pauses: their low
    // dominance lets the first sound's gesture start during the one (the face leads the voice)
    // and the last sound reach its target before the other; the edge fade brings them to rest.
    const bool edge = &s == &track.front() || &s == &track.back();
    span.restingPause = s.viseme == VisemeClass::SIL && duration >= table.restPauseMs && !edge;
    span.alpha = classes_[span.viseme].alpha;
    if (span.restingPause) span.alpha.fill(kRestingPauseAlpha);
    span.pace = paces[static_cast<std::size_t>(&s - track.data())];
    // plateau: the segment, widened symmetrically to the minimum hold (in half ms, exact), the
    // hold shortened with the pace
    const int hold = static_cast<int>(std::lround(static_cast<float>(table.minimumHoldMs) / span.pace));
    const int widen = std::max(0, hold - duration);
    span.plateauStart2 = 2 * s.startMs - widen;
    span.plateauEnd2 = 2 * s.endMs + widen;
    // how far the dominance reaches, counting the paced distance (pacedDistance2)
    auto reach = [&](int kernel2, int plateauEdge2, int silenceEdge2, bool silence, int direction) {
      const int paced = direction * (plateauEdge2 - silenceEdge2);  // the paced stretch up to the silence
      const float scaled = static_cast<float>(paced) * span.pace;
      if (!silence || paced < 0 || static_cast<float>(kernel2) <= scaled)
        return plateauEdge2 - direction * static_cast<int>(std::ceil(static_cast<float>(kernel2) / span.pace));
      return silenceEdge2 - direction * (kernel2 - static_cast<int>(std::floor(scaled)));
    };
    span.reachStart2 =
        reach(classes_[span.viseme].reachBefore2, span.plateauStart2, 2 * leadEndMs_, leadEndMs_ > leadStartMs_, 1);
    span.reachEnd2 =
        reach(classes_[span.viseme].reachAfter2, span.plateauEnd2, 2 * tailStartMs_, tailEndMs_ > tailStartMs_, -1);
    reachBackMs_ = std::max(reachBackMs_, span.reachEnd2 / 2 + 1 - s.endMs);
    reachAheadMs_ = std::max(reachAheadMs_, s.startMs - span.reachStart2 / 2 + 1);
    spans_.push_back(span);
  }
  // Bilabials seal up to the end of their phone (a stop's burst, a nasal's release into the
  // vowel) for a share of their syllable, at least the minimum (a frame at 24 fps and more), at
  // most the maximum, or for the whole phone when it is longer; the lips close over the onset
  // time and part within the release time (LIPS.md §3). f brings the lower lip in under the upper
  // teeth, held at least a frame period either side of its centre.
  const float frameHoldMs = 1000.0f / static_cast<float>(std::max(options.fps, 1)) + 1;
  const float labiodentalAdduct =
      table.classes[static_cast<int>(VisemeClass::F)].target[static_cast<int>(Control::LipAdduct)];
  const float sealValue = table.classes[static_cast<int>(VisemeClass::BPM)].target[kLipClose];
  for (const auto& s : track) {
    if (s.viseme != VisemeClass::BPM && s.viseme != VisemeClass::F) continue;
    Rule r;
    const float start = static_cast<float>(s.startMs), end = static_cast<float>(s.endMs);
    if (s.viseme == VisemeClass::BPM) {
      const float syllable = s.syllable >= 0 && static_cast<std::size_t>(s.syllable) < syllableSpan.size()
                                 ? static_cast<float>(syllableMs(s.syllable))
                                 : end - start;
      const float closure = std::max(
          end - start, std::clamp(running.closureShare * syllable, static_cast<float>(running.closureMinimumMs),
                                  static_cast<float>(running.closureMaximumMs)));
      r.holdStartMs = end - closure;
      r.holdEndMs = end;
      // the lips close over the onset time at the syllable's pace (at least kShortestOnsetMs);
      // out of the opening silence, from 40 % of the way through it (the face leads the voice
      // by 100 ms and more at any rate; the edge fade lets it move from 25 %)
      const float pace = paces[static_cast<std::size_t>(&s - track.data())];
      r.fromMs = r.holdStartMs - std::max(static_cast<float>(running.onsetMs) / pace,
                                          std::min(kShortestOnsetMs, static_cast<float>(running.onsetMs)));
      if (leadEndMs_ > leadStartMs_ && r.fromMs < static_cast<float>(leadEndMs_))
        r.fromMs = std::min(r.holdStartMs - static_cast<float>(running.onsetMs),
                            static_cast<float>(leadStartMs_) + 0.4f * static_cast<float>(leadEndMs_ - leadStartMs_));
      r.toMs = end + static_cast<float>(running.releaseMs);
      r.control = Control::LipClose;
      r.value = sealValue;
    } else {
      const float centre = (start + end) * 0.5f, hold = std::max((end - start) * 0.5f, frameHoldMs);
      r.holdStartMs = centre - hold;
      r.holdEndMs = centre + hold;
      r.fromMs = r.holdStartMs - kRuleRampMs;
      r.toMs = r.holdEndMs + kRuleRampMs;
      r.control = Control::LipAdduct;
      r.value = labiodentalAdduct;
    }
    rules_.push_back(r);
  }
  std::stable_sort(rules_.begin(), rules_.end(), [](const Rule& a, const Rule& b) { return a.fromMs < b.fromMs; });
  for (const auto& c : classes_) anyPerControl_ = anyPerControl_ || c.perControl;
  jawSpeedPerS_ = options.method == Method::CohenMassaro ? running.jawSpeedPerS : 0.0f;
}

// The jaw's speed limit (LIPS.md §3: jaw and lips peak at 100–200 mm/s): the blend's jaw
// opening replaced by its lower Lipschitz envelope, the largest curve at or below it that moves
// no faster than the limit, z(t) = min over u of x(u) + s·|t − u| (two passes over a 1 ms grid,
// as a distance transform). Minima (the consonants' constrictions) stay; openings between them
// that the jaw could not reach in time are lowered, as vowels undershoot when they shorten
// (Lindblom 1963). x lies within [0, maximum strength], so only u within that span / s of t can
// lower z(t): each run of asked times is done on a grid reaching that far beyond it.
void Sampler::limitJawSpeed(std::span<const int> times, std::vector<muscle::Controls>& out) const {
  const int jaw = static_cast<int>(Control::JawOpen);
  const float step = jawSpeedPerS_ / 1000.0f;  // per ms
  const float span = std::max(1.0f, strength_[jaw]);
  const int reach = static_cast<int>(std::ceil(span / step)) + 1;
  std::vector<int> grid;
  std::vector<muscle::Controls> values;
  for (std::size_t first = 0; first < times.size();) {
    std::size_t last = first;  // a run: times less than two reaches apart
    while (last + 1 < times.size() && static_cast<long long>(times[last + 1]) - times[last] <= 2LL * reach) ++last;
    const int from = times[first] - reach, to = times[last] + reach;
    // the grid in chunks (a long run is the whole track, sampled every millisecond)
    std::vector<float> x;
    x.reserve(static_cast<std::size_t>(to - from + 1));
    for (int chunkStart = from; chunkStart <= to; chunkStart += 4096) {
      grid.clear();
      for (int t = chunkStart; t <= std::min(to, chunkStart + 4095); ++t) grid.push_back(t);
      values.assign(grid.size(), muscle::Controls{});
      blend(grid, values);
      for (const auto& v : values) x.push_back(v[jaw]);
    }
    for (std::size_t i = 1; i < x.size(); ++i) x[i] = std::min(x[i], x[i - 1] + step);
    for (std::size_t i = x.size() - 1; i-- > 0;) x[i] = std::min(x[i], x[i + 1] + step);
    for (std::size_t i = first; i <= last; ++i) out[i][jaw] = x[static_cast<std::size_t>(times[i] - from)];
    first = last + 1;
  }
}

// An utterance starts and ends at rest (LIPS.md §3): every control is 0 in the first quarter of
// the opening silence, rising to its blended value by 60 % of the way through it, and falls
// from 20 % of the way through the closing silence to 0 at 60 % (the mouth comes back to rest
// in about 100 ms after the last sound, and stays there).
float Sampler::edgeFade(int timeMs) const {
  float f = 1;
  const float t = static_cast<float>(timeMs);
  if (leadEndMs_ > leadStartMs_) {
    const float d = static_cast<float>(leadEndMs_ - leadStartMs_);
    f *= smoothstep(leadStartMs_ + 0.25f * d, leadStartMs_ + 0.6f * d, t);
  }
  if (tailEndMs_ > tailStartMs_) {
    const float d = static_cast<float>(tailEndMs_ - tailStartMs_);
    f *= 1 - smoothstep(tailStartMs_ + 0.2f * d, tailStartMs_ + 0.6f * d, t);
  }
  return f;
}

muscle::Controls Sampler::linearAt(float t) const {
  // the last keyframe (segment centre) at or before t, and the next
  const auto after =
      std::upper_bound(spans_.begin(), spans_.end(), t, [](float x, const Span& s) { return x < s.centreMs; });
  if (after == spans_.begin()) return classes_[spans_.front().viseme].target;
  if (after == spans_.end()) return classes_[spans_.back().viseme].target;
  const auto before = after - 1;
  const float a = before->centreMs, b = after->centreMs;
  const float u = b > a ? (t - a) / (b - a) : 0.0f;
  const auto& ta = classes_[before->viseme].target;
  const auto& tb = classes_[after->viseme].target;
  muscle::Controls out{};
  for (int k = 0; k < muscle::kControlCount; ++k) out[k] = ta[k] + u * (tb[k] - ta[k]);
  return out;
}

// The distance of t (in half ms) from the span's plateau, counted at the span's pace, except
// inside the utterance's opening and closing silences, where time counts as at the calibration's
// pace: the face starts moving as far ahead of the voice at any rate (LIPS.md §3).
float Sampler::pacedDistance2(const Span& s, int side, int t2) const {
  if (side == 0) {
    const int lead2 = 2 * leadEndMs_;
    if (leadEndMs_ > leadStartMs_ && t2 < lead2 && s.plateauStart2 >= lead2)
      return static_cast<float>(s.plateauStart2 - lead2) * s.pace + static_cast<float>(lead2 - t2);
    return static_cast<float>(s.plateauStart2 - t2) * s.pace;
  }
  const int tail2 = 2 * tailStartMs_;
  if (tailEndMs_ > tailStartMs_ && t2 > tail2 && s.plateauEnd2 <= tail2)
    return static_cast<float>(tail2 - s.plateauEnd2) * s.pace + static_cast<float>(t2 - tail2);
  return static_cast<float>(std::max(0, t2 - s.plateauEnd2)) * s.pace;
}

// The tabulated dominance function at `offset` (a kernel's start) and a distance of d2 half ms,
// interpolated between its half-millisecond values (a paced distance falls between them).
float Sampler::kernelAt(int offset, float d2) const {
  const float clamped = std::min(d2, static_cast<float>(kernelSize_ - 1));
  const int i = std::min(static_cast<int>(clamped), kernelSize_ - 2 < 0 ? 0 : kernelSize_ - 2);
  const float f = clamped - static_cast<float>(i);
  const float a = kernels_[static_cast<std::size_t>(offset + i)];
  const float b = i + 1 < kernelSize_ ? kernels_[static_cast<std::size_t>(offset + i + 1)] : 0.0f;
  return a + (b - a) * f;
}

// Σ D·T and Σ D, span by span over the times each reaches (each span's class and side are
// fixed through its loop), then the weighted average.
void Sampler::blend(std::span<const int> times, std::vector<muscle::Controls>& out) const {
  std::vector<std::array<float, visemes::kGroupCount>> groupWeight(times.size());
  std::vector<muscle::Controls> controlWeight(anyPerControl_ ? times.size() : 0);
  const auto first = std::lower_bound(spans_.begin(), spans_.end(), times.front() - reachBackMs_,
                                      [](const Span& s, int t) { return s.endMs < t; });
  std::size_t earliest = 0;  // the first time a span could reach; spans start in order
  for (auto span = first; span != spans_.end() && span->startMs <= times.back() + reachAheadMs_; ++span) {
    const Span& s = *span;
    const ClassDominance& c = classes_[s.viseme];
    while (earliest < times.size() && times[earliest] < s.startMs - reachAheadMs_) ++earliest;
    std::size_t i = earliest;
    while (i < times.size() && 2 * times[i] <= s.reachStart2) ++i;
    const std::size_t n = times.size();
    if (c.perControl) {
      for (; i < n && 2 * times[i] < s.reachEnd2; ++i) {
        // distance from the plateau in half ms; before it the anticipation side counts
        const int t2 = 2 * times[i];
        const int side = t2 < s.plateauStart2 ? 0 : 1;
        const float d2 = pacedDistance2(s, side, t2);
        for (int k = 0; k < muscle::kControlCount; ++k) {
          if (k == kLipClose) continue;
          const float D =
              (s.restingPause ? kRestingPauseAlpha : c.controlAlpha[k]) * kernelAt(c.controlKernel[side][k], d2);
          out[i][k] += D * c.target[k];
          controlWeight[i][k] += D;
        }
      }
      continue;
    }
    // One dominance per articulator group: rising before the plateau, full on it, falling after.
    std::array<float, visemes::kGroupCount> D;
    auto add = [&](std::size_t frame) {
      for (int g = 0; g < visemes::kGroupCount; ++g) groupWeight[frame][g] += D[g];
      for (int j = 0; j < c.termCount; ++j) out[frame][c.terms[j].control] += D[c.terms[j].group] * c.terms[j].value;
    };
    auto fromKernels = [&](int side, int t2) {
      const float d2 = pacedDistance2(s, side, t2);
      for (int g = 0; g < visemes::kGroupCount; ++g) D[g] = s.alpha[g] * kernelAt(c.kernel[side][g], d2);
    };
    for (; i < n && 2 * times[i] < s.plateauStart2; ++i) fromKernels(0, 2 * times[i]), add(i);
    D = s.alpha;
    for (; i < n && 2 * times[i] <= s.plateauEnd2; ++i) add(i);
    for (; i < n && 2 * times[i] < s.reachEnd2; ++i) fromKernels(1, 2 * times[i]), add(i);
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    muscle::Controls weight;
    for (int k = 0; k < muscle::kControlCount; ++k)
      weight[k] = groupWeight[i][groupOfControl_[k]] + (anyPerControl_ ? controlWeight[i][k] : 0.0f);
    // Where nothing reaches, both sums are 0 and so is the control. Jaw and lip strength scale the result.
    for (int k = 0; k < muscle::kControlCount; ++k)
      out[i][k] = out[i][k] / std::max(weight[k], std::numeric_limits<float>::min()) * strength_[k];
  }
}

// Rules that take precedence over the blend (raise a control to at least the rule's value).
void Sampler::applyRules(std::span<const int> times, std::vector<muscle::Controls>& out) const {
  for (const Rule& r : rules_) {
    if (r.toMs < static_cast<float>(times.front()) || r.fromMs > static_cast<float>(times.back())) continue;
    auto i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), r.fromMs,
                                                       [](float t, int x) { return t < static_cast<float>(x); }) -
                                      times.begin());
    for (; i < times.size() && static_cast<float>(times[i]) < r.toMs; ++i) {
      float& v = out[i][static_cast<int>(r.control)];
      v = std::max(v, r.value * envelope(static_cast<float>(times[i]), r.fromMs, r.holdStartMs, r.holdEndMs, r.toMs));
    }
  }
}

std::vector<muscle::Controls> Sampler::at(std::span<const int> times) const {
  std::vector<muscle::Controls> out(times.size());
  if (times.empty() || spans_.empty()) return out;
  if (!std::is_sorted(times.begin(), times.end()) || times.front() < -kMaxTimeMs || times.back() > kMaxTimeMs)
    throw Error(ErrorKind::Argument, "coart::Sampler::at: times must ascend and lie within ±10^9 ms");
  const bool cohenMassaro = options_.method == Method::CohenMassaro;
  if (cohenMassaro) {
    blend(times, out);
    if (jawSpeedPerS_ > 0) limitJawSpeed(times, out);
  } else {
    for (std::size_t i = 0; i < times.size(); ++i) {
      out[i] = linearAt(static_cast<float>(times[i]));
      for (int k = 0; k < muscle::kControlCount; ++k) out[i][k] *= strength_[k];
    }
  }
  if (cohenMassaro) applyRules(times, out);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const float fade = edgeFade(times[i]);
    for (int k = 0; k < muscle::kControlCount; ++k) out[i][k] = std::clamp(out[i][k] * fade, minimum_[k], 1.0f);
  }
  return out;
}

muscle::Controls Sampler::at(int timeMs) const { return at(std::span<const int>(&timeMs, 1)).front(); }

ControlCurves Sampler::sample() const {
  ControlCurves c;
  c.fps = options_.fps;
  const int duration = spans_.empty() ? 0 : spans_.back().endMs;
  const auto frames = frameCount(duration, options_.fps);
  c.timesMs.reserve(static_cast<std::size_t>(frames));
  for (std::int64_t i = 0; i < frames; ++i) c.timesMs.push_back(static_cast<int>(frameTimeMs(i, options_.fps)));
  c.frames = at(c.timesMs);
  return c;
}

muscle::Controls evaluate(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& options,
                          int timeMs) {
  return Sampler(track, table, options).at(timeMs);
}

ControlCurves sampleCurves(const visemes::VisemeTrack& track, const visemes::VisemeTable& table,
                           const Options& options) {
  return Sampler(track, table, options).sample();
}

}  // namespace kouxing::coart
