// Calibration to measured lips (see calibrate.h). Sizes and ranges: docs/lips-measured.md §2.
#include "muscle/calibrate.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>

#include "kouxing/error.h"
#include "muscle/face_model.h"
#include "muscle/measure.h"

namespace kouxing::muscle {
namespace {

constexpr std::array<std::string_view, 9> kQuantityNames = {
    "width",           "aperture",       "protrusion",   "protrusion_lower", "jaw",
    "protrusion_gain", "largest_gap_mm", "lip_teeth_mm", "round_ratio"};

bool inMillimetres(LipQuantity q) { return q == LipQuantity::LargestGapMm || q == LipQuantity::LipTeethMm; }

std::string fixed(float v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, static_cast<double>(v));
  std::string s = buf;
  return s == "-0.00" || s == "-0.000" || s == "-0.0" ? s.substr(1) : s;
}

// Where a fit's amplitude lives: a field of the amplitudes, or the contraction of the muscles
// of one name (both sides).
struct AmplitudeRef {
  float Amplitudes::*field = nullptr;
  std::string muscle;
};

AmplitudeRef findAmplitude(const FaceRig& rig, const std::string& name) {
  for (const auto& f : kAmplitudeFields)
    if (name == f.name) return {f.member, {}};
  for (const auto& m : rig.muscles)
    if (m.name == name || m.name == name + "_l" || m.name == name + "_r") return {nullptr, name};
  throw Error(ErrorKind::Input, "lip targets: a fit names '" + name +
                                    "', which is neither an amplitude of the rig nor one of its muscles");
}

float get(const FaceRig& rig, const AmplitudeRef& a) {
  if (a.field) return rig.amplitudes.*a.field;
  for (const auto& m : rig.muscles)
    if (m.name == a.muscle || m.name == a.muscle + "_l" || m.name == a.muscle + "_r") return m.contraction;
  return 0;
}

void set(FaceRig& rig, const AmplitudeRef& a, float v) {
  if (a.field) {
    rig.amplitudes.*a.field = v;
    return;
  }
  for (auto& m : rig.muscles)
    if (m.name == a.muscle || m.name == a.muscle + "_l" || m.name == a.muscle + "_r") m.contraction = v;
}

// Every target's measures on one rig.
class Evaluation {
 public:
  Evaluation(const Head& head, const FaceRig& rig) : model_(head, rig), meter_(model_) {}
  float value(const TargetPose& pose, LipQuantity q) const {
    const LipMeasures m = meter_.measure(model_.deform(pose.controls));
    if (q == LipQuantity::ProtrusionGain && pose.reference) {
      const LipMeasures reference = meter_.measure(model_.deform(*pose.reference));
      return lipQuantity(m, meter_.restWidthMm(), q, &reference);
    }
    return lipQuantity(m, meter_.restWidthMm(), q);
  }
  float restWidthMm() const { return meter_.restWidthMm(); }

 private:
  FaceModel model_;
  LipMeter meter_;
};

std::size_t targetIndex(const LipTargets& t, const std::string& name) {
  for (std::size_t i = 0; i < t.targets.size(); ++i)
    if (t.targets[i].name == name) return i;
  throw Error(ErrorKind::Input, "lip targets: no target named '" + name + "'");
}

// The amplitude in `bounds` that puts f at 0: a scan for the bracket nearest the current
// value, then bisection; where f keeps one sign, where |f| is least near the best scanned point.
template <typename F>
float solve(F f, Range bounds, float current) {
  constexpr int kScan = 12;
  std::array<float, kScan + 1> xs{}, fs{};
  for (int i = 0; i <= kScan; ++i) {
    xs[i] = bounds.lo + (bounds.hi - bounds.lo) * static_cast<float>(i) / kScan;
    fs[i] = f(xs[i]);
  }
  int bracket = -1;
  for (int i = 0; i < kScan; ++i)
    if ((fs[i] <= 0) != (fs[i + 1] <= 0)) {
      const float mid = (xs[i] + xs[i + 1]) / 2;
      if (bracket < 0 || std::fabs(mid - current) < std::fabs((xs[bracket] + xs[bracket + 1]) / 2 - current))
        bracket = i;
    }
  if (bracket < 0) {
    // no crossing (f keeps one sign, e.g. a distance whose least value is above the target):
    // the least |f| between the scanned neighbours of the best scanned point, by golden section
    int best = 0;
    for (int i = 1; i <= kScan; ++i)
      if (std::fabs(fs[i]) < std::fabs(fs[best])) best = i;
    float lo = xs[std::max(best - 1, 0)], hi = xs[std::min(best + 1, kScan)];
    constexpr float kGolden = 0.618034f;
    float a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
    float fa = std::fabs(f(a)), fb = std::fabs(f(b));
    for (int k = 0; k < 16; ++k) {
      if (fa < fb) {
        hi = b, b = a, fb = fa;
        a = hi - kGolden * (hi - lo), fa = std::fabs(f(a));
      } else {
        lo = a, a = b, fa = fb;
        b = lo + kGolden * (hi - lo), fb = std::fabs(f(b));
      }
    }
    const float refined = (lo + hi) / 2;
    return std::fabs(f(refined)) < std::fabs(fs[best]) ? refined : xs[best];
  }
  float lo = xs[bracket], hi = xs[bracket + 1], flo = fs[bracket];
  for (int k = 0; k < 18; ++k) {
    const float mid = (lo + hi) / 2, fm = f(mid);
    if ((fm <= 0) == (flo <= 0))
      lo = mid, flo = fm;
    else
      hi = mid;
  }
  return (lo + hi) / 2;
}

std::string describe(const LipTarget& t, LipQuantity q, float v, const Range& r, float w0) {
  const bool mm = inMillimetres(q);
  const std::string unit = mm ? " mm" : q == LipQuantity::RoundRatio ? "" : " W0";
  const bool below = v < r.lo;
  const float bound = below ? r.lo : r.hi;
  const float by = std::fabs(v - bound);
  std::string s = t.name + " " + std::string(quantityName(q)) + ": " + fixed(v, 3) + unit + ", " +
                  (below ? "below its range (at least " : "above its range (at most ") + fixed(bound, 3) + ") by " +
                  fixed(by, 3) + unit;
  if (!mm && q != LipQuantity::RoundRatio) s += " (" + fixed(by * w0, 1) + " mm)";
  return s;
}

}  // namespace

std::string_view quantityName(LipQuantity q) { return kQuantityNames[static_cast<std::size_t>(q)]; }

std::string_view quantityUnit(LipQuantity q) {
  return inMillimetres(q) ? "mm" : q == LipQuantity::RoundRatio ? "" : "W0";
}

float lipQuantity(const LipMeasures& m, float w0, LipQuantity q, const LipMeasures* reference) {
  switch (q) {
    case LipQuantity::Width: return m.widthMm / w0;
    case LipQuantity::Aperture: return m.apertureMm / w0;
    case LipQuantity::Protrusion: return m.protrusionUpperMm / w0;
    case LipQuantity::ProtrusionLower: return m.protrusionLowerMm / w0;
    case LipQuantity::Jaw: return m.jawMm / w0;
    case LipQuantity::ProtrusionGain:
      return (m.protrusionUpperMm - (reference ? reference->protrusionUpperMm : 0.0f)) / w0;
    case LipQuantity::LargestGapMm: return m.largestGapMm;
    case LipQuantity::LipTeethMm: return m.lipTeethMm;
    case LipQuantity::RoundRatio: return m.innerWidthMm / std::max(m.apertureMm, 0.1f);
  }
  return 0;
}

std::optional<LipQuantity> quantityFromName(std::string_view name) {
  for (std::size_t i = 0; i < kQuantityNames.size(); ++i)
    if (kQuantityNames[i] == name) return static_cast<LipQuantity>(i);
  return std::nullopt;
}

float Range::middle() const {
  if (std::isnan(lo)) return hi;
  if (std::isnan(hi)) return lo;
  return (lo + hi) / 2;
}

CalibrationResult calibrate(const Head& head, const FaceRig& start, const LipTargets& targets,
                            const std::vector<TargetPose>& poses) {
  if (poses.size() != targets.targets.size()) throw Error(ErrorKind::Input, "calibrate: one pose per target is needed");
  CalibrationResult result;
  result.rig = start;
  FaceRig& rig = result.rig;
  struct Bound {
    AmplitudeRef ref;
    std::size_t target;
    const LipFit* fit;
  };
  std::vector<Bound> fits;
  for (const auto& f : targets.fits)
    fits.push_back({findAmplitude(rig, f.amplitude), targetIndex(targets, f.target), &f});
  // Gauss–Seidel sweeps: each fit in turn, with the others at their latest values.
  for (int sweep = 0; sweep < 8; ++sweep) {
    float largestMove = 0;
    for (const auto& b : fits) {
      const float before = get(rig, b.ref);
      auto f = [&](float x) {
        set(rig, b.ref, x);
        return Evaluation(head, rig).value(poses[b.target], b.fit->quantity) - b.fit->value;
      };
      const float x = solve(f, b.fit->bounds, before);
      set(rig, b.ref, x);
      largestMove = std::max(largestMove, std::fabs(x - before) / (b.fit->bounds.hi - b.fit->bounds.lo));
    }
    if (largestMove < 1e-4f) break;
  }
  // Everything measured on the result.
  const Evaluation final(head, rig);
  const float w0 = final.restWidthMm();
  std::vector<std::vector<float>> values(targets.targets.size());
  for (std::size_t t = 0; t < targets.targets.size(); ++t) {
    const LipTarget& target = targets.targets[t];
    for (const auto& [q, range] : target.ranges) {
      const float v = final.value(poses[t], q);
      values[t].push_back(v);
      CalibrationResidual r;
      r.name = target.name + " " + std::string(quantityName(q));
      r.measured = v;
      r.target = range.middle();
      r.lo = range.lo;
      r.hi = range.hi;
      for (const auto& b : fits)
        if (b.target == t && b.fit->quantity == q) r.target = b.fit->value, r.fitted = b.fit->amplitude;
      result.residuals.push_back(r);
      if (!range.contains(v)) result.misses.push_back(describe(target, q, v, range, w0));
    }
  }
  for (const auto& o : targets.orderings) {
    auto valueOf = [&](const std::string& name) {
      const std::size_t t = targetIndex(targets, name);
      const auto& ranges = targets.targets[t].ranges;
      for (std::size_t k = 0; k < ranges.size(); ++k)
        if (ranges[k].first == o.quantity) return values[t][k];
      return final.value(poses[t], o.quantity);
    };
    for (std::size_t g = 0; g + 1 < o.groups.size(); ++g)
      for (const auto& above : o.groups[g])
        for (const auto& below : o.groups[g + 1]) {
          const float va = valueOf(above), vb = valueOf(below);
          if (!(va > vb))
            result.misses.push_back(std::string(quantityName(o.quantity)) + " order: " + above + " (" + fixed(va, 3) +
                                    ") is not above " + below + " (" + fixed(vb, 3) + ")");
        }
  }
  rig.calibration = result.residuals;
  rig.calibrationSource = targets.source;
  return result;
}

}  // namespace kouxing::muscle
