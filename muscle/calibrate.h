// Calibration of a head's muscle-core maxima to measured lips (docs/lips-measured.md).
//
// The targets (assets/lip_targets.yaml) say, for each viseme class, which syllable shows it,
// which phone is measured at its centre, and the ranges its lip measures must fall in, as
// fractions of the head's rest mouth width W0 (so that any head scales); fits pair one
// amplitude of the rig with one measure of one class and the value to put it at; orderings
// say which classes must measure more than which.
//
// calibrate() solves the fits one amplitude at a time (a bracketed 1-D search on the posed
// mesh), sweeping until no fit moves, then measures every target: the rig comes back with
// the residuals, or with the list of what it could not reach and by how much.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kouxing/error.h"
#include "muscle/controls.h"
#include "muscle/mesh.h"
#include "muscle/rig.h"

namespace kouxing::muscle {

// What is measured. Width, aperture, protrusion (the upper lip's), lower-lip protrusion, jaw and
// protrusion gain (over a reference phone) in W0; the largest gap and lip–teeth distance in mm;
// the opening's inner width over its aperture as a ratio.
enum class LipQuantity {
  Width,
  Aperture,
  Protrusion,
  ProtrusionLower,
  Jaw,
  ProtrusionGain,
  LargestGapMm,
  LipTeethMm,
  RoundRatio
};
std::string_view quantityName(LipQuantity q);  // its YAML name: "width", "largest_gap_mm", …
std::optional<LipQuantity> quantityFromName(std::string_view name);

struct LipMeasures;
// One quantity of measured lips: `w0` is the rest mouth width (mm); protrusion_gain needs the
// measures of the reference pose (without one it is the protrusion itself).
float lipQuantity(const LipMeasures& m, float w0, LipQuantity q, const LipMeasures* reference = nullptr);
// "W0", "mm" or "" (round_ratio): the unit a quantity is given in.
std::string_view quantityUnit(LipQuantity q);

struct Range {
  float lo = std::numeric_limits<float>::quiet_NaN(), hi = std::numeric_limits<float>::quiet_NaN();
  bool contains(float v) const { return !(v < lo) && !(v > hi) && std::isfinite(v); }
  float middle() const;  // of a closed range; the closed end of a half-open one
  friend bool operator==(const Range&, const Range&) = default;
};

struct LipTarget {
  std::string name;            // the class: "U", or "rest"
  std::string syllable;        // "wu3"; empty for the rest pose
  std::string phone;           // IPA of the phone measured at its centre
  std::string referencePhone;  // for protrusion_gain: the neighbour it is compared with
  std::vector<std::pair<LipQuantity, Range>> ranges;
  // where the syllable, the phone and the reference phone are written (line, column from 1)
  std::pair<int, int> syllablePlace{0, 0}, phonePlace{0, 0}, referencePlace{0, 0};
};

struct LipFit {
  std::string amplitude;  // a rig amplitude ("jaw_rad") or a muscle by name without its side ("risorius")
  std::string target;     // a target's name
  LipQuantity quantity{};
  float value = 0;
  Range bounds{0, 1};  // where the amplitude is searched
};

struct LipOrdering {
  LipQuantity quantity{};
  std::vector<std::vector<std::string>> groups;  // descending: every class of a group above every one of the next
};

struct LipTargets {
  std::string source;
  float rate = 2;  // syllables per second of the sustained syllables
  std::vector<LipTarget> targets;
  std::vector<LipFit> fits;
  std::vector<LipOrdering> orderings;
};

// Reads assets/lip_targets.yaml (docs/formats.md). Throws RigError with line:column.
LipTargets parseLipTargetsYaml(std::string_view text);

// The pose of each target (in the order of LipTargets::targets): the controls at the centre of
// its phone, and at its reference phone's centre when it has one.
struct TargetPose {
  Controls controls{};
  std::optional<Controls> reference;
};

struct CalibrationResult {
  FaceRig rig;                                 // the amplitudes solved, residuals filled in
  std::vector<CalibrationResidual> residuals;  // every measure of every target
  std::vector<std::string> misses;             // what lies outside its range, or out of order
  bool ok() const { return misses.empty(); }
};

// Solves the fits on `head` (its skin, teeth) starting from `rig`. `poses` has one entry per
// target. Throws kouxing::Error (ErrorKind::Input) for a fit naming an amplitude, muscle or target that
// does not exist.
CalibrationResult calibrate(const Head& head, const FaceRig& rig, const LipTargets& targets,
                            const std::vector<TargetPose>& poses);

}  // namespace kouxing::muscle
