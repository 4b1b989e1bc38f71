// Coarticulation (see blend.h). Sources: Cohen & Massaro (1993) for the dominance model;
// JALI (Edwards et al. 2016) for the closure and labiodental rules and the jaw/lip strengths;
// MODELS.md §3.
#include "coart/blend.h"

#include <algorithm>
#include <array>
#include <cmath>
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

constexpr int kWindowMs = 800;  // beyond this a dominance is below e^-9 of its peak at the widest θ

float centre(const visemes::VisemeSegment& s) { return (s.startMs + s.endMs) * 0.5f; }

muscle::Controls linear(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, float t) {
  if (track.empty()) return {};
  // the last keyframe at or before t, and the next
  auto after = std::upper_bound(track.begin(), track.end(), t, [](float x, const auto& s) { return x < centre(s); });
  if (after == track.begin()) return table.classes[static_cast<int>(track.front().viseme)].target;
  if (after == track.end()) return table.classes[static_cast<int>(track.back().viseme)].target;
  const auto before = after - 1;
  const float a = centre(*before), b = centre(*after);
  const float u = b > a ? (t - a) / (b - a) : 0.0f;
  const auto& ta = table.classes[static_cast<int>(before->viseme)].target;
  const auto& tb = table.classes[static_cast<int>(after->viseme)].target;
  muscle::Controls out{};
  for (int k = 0; k < muscle::kControlCount; ++k) out[k] = ta[k] + u * (tb[k] - ta[k]);
  return out;
}

// A hold of full value over [centre − h, centre + h], falling linearly to 0 over `ramp` ms.
float envelope(float t, float c, float h, float ramp) {
  const float d = std::fabs(t - c) - h;
  return d <= 0 ? 1.0f : std::max(0.0f, 1 - d / ramp);
}

}  // namespace

muscle::Controls evaluate(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& o,
                          int timeMs) {
  const float t = static_cast<float>(timeMs);
  muscle::Controls out{};
  if (track.empty()) return out;
  if (o.method == Method::Linear) {
    out = linear(track, table, t);
  } else {
    muscle::Controls weightSum{};
    muscle::Controls weighted{};
    static const std::array<int, muscle::kControlCount> groupOfControl = [] {
      std::array<int, muscle::kControlCount> g{};
      for (int k = 0; k < muscle::kControlCount; ++k)
        g[k] = static_cast<int>(visemes::groupOf(static_cast<Control>(k)));
      return g;
    }();
    const bool linearExponent = table.exponent == 1.0f;
    // segments whose influence reaches t
    auto first =
        std::lower_bound(track.begin(), track.end(), t - kWindowMs, [](const auto& s, float x) { return s.endMs < x; });
    for (auto it = first; it != track.end() && it->startMs <= t + kWindowMs; ++it) {
      const auto& entry = table.classes[static_cast<int>(it->viseme)];
      const float duration = static_cast<float>(it->endMs - it->startMs);
      const bool restingPause = it->viseme == VisemeClass::SIL && duration >= static_cast<float>(table.restPauseMs);
      const float half = std::max(duration, static_cast<float>(table.minimumHoldMs)) / 2;
      const float tau = centre(*it) - t;  // > 0: t is before the segment (anticipation)
      const float d = std::max(0.0f, std::fabs(tau) - half);
      const float dc = linearExponent ? d : std::pow(d, table.exponent);
      // A long pause outweighs its neighbours (α = 3 > any class's α ≤ 1): the mouth returns to rest.
      auto dominance = [&](const visemes::Dominance& dom) {
        return (restingPause ? 3.0f : dom.alpha) * std::exp(-(tau > 0 ? dom.thetaBefore : dom.thetaAfter) * dc);
      };
      if (!entry.perControl) {  // one exponential per articulator group
        std::array<float, visemes::kGroupCount> D;
        for (int g = 0; g < visemes::kGroupCount; ++g) D[g] = dominance(entry.dominance[g]);
        for (int k = 0; k < muscle::kControlCount; ++k) {
          weighted[k] += D[groupOfControl[k]] * entry.target[k];
          weightSum[k] += D[groupOfControl[k]];
        }
      } else {
        for (int k = 0; k < muscle::kControlCount; ++k) {
          const float D = dominance(entry.controlDominance[k]);
          weighted[k] += D * entry.target[k];
          weightSum[k] += D;
        }
      }
    }
    for (int k = 0; k < muscle::kControlCount; ++k) out[k] = weightSum[k] > 0 ? weighted[k] / weightSum[k] : 0.0f;
  }
  // jaw and lip strengths
  for (int k = 0; k < muscle::kControlCount; ++k) {
    const auto g = visemes::groupOf(static_cast<Control>(k));
    if (g == visemes::Group::Jaw)
      out[k] *= o.jawStrength;
    else if (g == visemes::Group::Lips)
      out[k] *= o.lipStrength;
  }
  if (o.method == Method::CohenMassaro) {
    // Rules that take precedence. Bilabials close fully, held at least one frame period so that
    // a frame falls inside at any frame rate; f brings the lower lip in under the upper teeth.
    const float frameHold = 1000.0f / static_cast<float>(std::max(o.fps, 1)) / 2 + 1;
    auto first =
        std::lower_bound(track.begin(), track.end(), t - 100.0f, [](const auto& s, float x) { return s.endMs < x; });
    for (auto it = first; it != track.end() && it->startMs <= t + 100; ++it) {
      const float h = std::max((it->endMs - it->startMs) * 0.5f, frameHold);
      if (it->viseme == VisemeClass::BPM) {
        auto& close = out[static_cast<int>(Control::LipClose)];
        close = std::max(close, envelope(t, centre(*it), h, 25));
      } else if (it->viseme == VisemeClass::F) {
        const float target =
            table.classes[static_cast<int>(VisemeClass::F)].target[static_cast<int>(Control::LipAdduct)];
        auto& adduct = out[static_cast<int>(Control::LipAdduct)];
        adduct = std::max(adduct, target * envelope(t, centre(*it), h, 25));
      }
    }
  }
  muscle::clampControls(out);
  return out;
}

ControlCurves sampleCurves(const visemes::VisemeTrack& track, const visemes::VisemeTable& table, const Options& o) {
  ControlCurves c;
  c.fps = o.fps;
  const int duration = track.empty() ? 0 : track.back().endMs;
  const auto frames = frameCount(duration, o.fps);
  c.timesMs.reserve(static_cast<std::size_t>(frames));
  c.frames.reserve(static_cast<std::size_t>(frames));
  for (std::int64_t i = 0; i < frames; ++i) {
    const int t = static_cast<int>(frameTimeMs(i, o.fps));
    c.timesMs.push_back(t);
    c.frames.push_back(evaluate(track, table, o, t));
  }
  return c;
}

}  // namespace kouxing::coart
