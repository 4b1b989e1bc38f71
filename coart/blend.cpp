// Coarticulation (see blend.h). Sources: Cohen & Massaro (1993) for the dominance model;
// JALI (Edwards et al. 2016) for the closure and labiodental rules and the jaw/lip strengths;
// MODELS.md §3.
#include "coart/blend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coart/sampling.h"

namespace kouxing::coart {

using muscle::Control;
using visemes::VisemeClass;

Method methodFromName(std::string_view name) {
  if (name == "linear") return Method::Linear;
  if (name == "cohen-massaro") return Method::CohenMassaro;
  throw std::invalid_argument("--coart must be cohen-massaro or linear");
}

namespace {

constexpr double kNegligible = 1e-6;       // a dominance this far below its peak no longer counts
constexpr int kMaxReachMs = 3000;          // binds only for exponents below 1: θ ≥ 0.005 falls to 1e-6 within 2.8 s
constexpr int kMaxTimeMs = 1'000'000'000;  // twice this still fits an int (times count in half ms)
constexpr float kRestingPauseAlpha = 3;    // > any class's α ≤ 1: a long pause outweighs its neighbours
constexpr int kRuleRampMs = 25;            // the closure and labiodental envelopes ramp over this

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// A hold of full value over [centre − h, centre + h], falling linearly to 0 over `ramp` ms.
float envelope(float t, float c, float h, float ramp) {
  const float d = std::fabs(t - c) - h;
  return d <= 0 ? 1.0f : std::max(0.0f, 1 - d / ramp);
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
      if (entry.target[k] != 0) c.terms[c.termCount++] = {k, groupOfControl_[k], entry.target[k]};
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
  spans_.reserve(track.size());
  for (const auto& s : track) {
    if (s.startMs < -kMaxTimeMs || s.endMs > kMaxTimeMs || s.endMs < s.startMs)
      throw std::invalid_argument("coart::Sampler: a segment lies outside ±10^9 ms or ends before it starts");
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
    // plateau: the segment, widened symmetrically to the minimum hold (in half ms, exact)
    const int widen = std::max(0, table.minimumHoldMs - duration);
    span.plateauStart2 = 2 * s.startMs - widen;
    span.plateauEnd2 = 2 * s.endMs + widen;
    span.reachStart2 = span.plateauStart2 - classes_[span.viseme].reachBefore2;
    span.reachEnd2 = span.plateauEnd2 + classes_[span.viseme].reachAfter2;
    reachBackMs_ = std::max(reachBackMs_, span.reachEnd2 / 2 + 1 - s.endMs);
    reachAheadMs_ = std::max(reachAheadMs_, s.startMs - span.reachStart2 / 2 + 1);
    spans_.push_back(span);
  }
  // Bilabials close fully, held at least a frame period either side of the centre, so that two
  // frames fall inside at any frame rate and speech rate (LIPS.md §2: the seal on ≥ 2 frames); f
  // brings the lower lip in under the upper teeth.
  const float frameHoldMs = 1000.0f / static_cast<float>(std::max(options.fps, 1)) + 1;
  const float labiodentalAdduct =
      table.classes[static_cast<int>(VisemeClass::F)].target[static_cast<int>(Control::LipAdduct)];
  for (const auto& s : track) {
    if (s.viseme != VisemeClass::BPM && s.viseme != VisemeClass::F) continue;
    Rule r;
    r.centreMs = (s.startMs + s.endMs) * 0.5f;
    r.holdMs = std::max((s.endMs - s.startMs) * 0.5f, frameHoldMs);
    r.control = s.viseme == VisemeClass::BPM ? Control::LipClose : Control::LipAdduct;
    r.value = s.viseme == VisemeClass::BPM ? 1.0f : labiodentalAdduct;
    ruleReachMs_ = std::max(ruleReachMs_, r.holdMs + kRuleRampMs);
    rules_.push_back(r);
  }
  for (const auto& c : classes_) anyPerControl_ = anyPerControl_ || c.perControl;
  if (!spans_.empty() && spans_.front().viseme == static_cast<int>(VisemeClass::SIL))
    leadStartMs_ = spans_.front().startMs, leadEndMs_ = spans_.front().endMs;
  if (spans_.size() > 1 && spans_.back().viseme == static_cast<int>(VisemeClass::SIL))
    tailStartMs_ = spans_.back().startMs, tailEndMs_ = spans_.back().endMs;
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
        const int d2 = std::min(side == 0 ? s.plateauStart2 - t2 : std::max(0, t2 - s.plateauEnd2), kernelSize_ - 1);
        for (int k = 0; k < muscle::kControlCount; ++k) {
          const float D = (s.restingPause ? kRestingPauseAlpha : c.controlAlpha[k]) *
                          kernels_[static_cast<std::size_t>(c.controlKernel[side][k] + d2)];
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
    auto fromKernels = [&](int side, int d2) {
      d2 = std::min(d2, kernelSize_ - 1);
      for (int g = 0; g < visemes::kGroupCount; ++g)
        D[g] = s.alpha[g] * kernels_[static_cast<std::size_t>(c.kernel[side][g] + d2)];
    };
    for (; i < n && 2 * times[i] < s.plateauStart2; ++i) fromKernels(0, s.plateauStart2 - 2 * times[i]), add(i);
    D = s.alpha;
    for (; i < n && 2 * times[i] <= s.plateauEnd2; ++i) add(i);
    for (; i < n && 2 * times[i] < s.reachEnd2; ++i) fromKernels(1, 2 * times[i] - s.plateauEnd2), add(i);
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
  const auto first = std::lower_bound(rules_.begin(), rules_.end(), static_cast<float>(times.front()) - ruleReachMs_,
                                      [](const Rule& r, float t) { return r.centreMs < t; });
  std::size_t earliest = 0;  // the first time a rule could reach; rules come by centre
  for (auto r = first; r != rules_.end() && r->centreMs <= static_cast<float>(times.back()) + ruleReachMs_; ++r) {
    const float from = r->centreMs - r->holdMs - kRuleRampMs, to = r->centreMs + r->holdMs + kRuleRampMs;
    while (earliest < times.size() && static_cast<float>(times[earliest]) < r->centreMs - ruleReachMs_) ++earliest;
    std::size_t i = earliest;
    while (i < times.size() && static_cast<float>(times[i]) <= from) ++i;
    for (; i < times.size() && static_cast<float>(times[i]) < to; ++i) {
      float& v = out[i][static_cast<int>(r->control)];
      v = std::max(v, r->value * envelope(static_cast<float>(times[i]), r->centreMs, r->holdMs, kRuleRampMs));
    }
  }
}

std::vector<muscle::Controls> Sampler::at(std::span<const int> times) const {
  std::vector<muscle::Controls> out(times.size());
  if (times.empty() || spans_.empty()) return out;
  if (!std::is_sorted(times.begin(), times.end()) || times.front() < -kMaxTimeMs || times.back() > kMaxTimeMs)
    throw std::invalid_argument("coart::Sampler::at: times must ascend and lie within ±10^9 ms");
  const bool cohenMassaro = options_.method == Method::CohenMassaro;
  if (cohenMassaro) {
    blend(times, out);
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
