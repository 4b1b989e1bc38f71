// The FaceRig: what the muscle core needs to know about a head besides its mesh. Landmarks
// (Zhou & Wang 2008 §3: P0–P4, the lip contours, upper/lower lip tags), the jaw's joint axis,
// Waters' (1987) linear muscles placed on this head for each side, the orbicularis oris
// sphincter, and smooth weight regions. Stored as YAML (rig_yaml.cpp; docs/formats.md).
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kouxing/error.h"
#include "muscle/landmarks.h"
#include "muscle/mesh.h"

namespace kouxing::muscle {

// A Waters linear muscle: it pulls skin within a cone around tail→head toward the tail.
struct LinearMuscle {
  std::string name;  // the control's canonical name: "zygomatic_major_l"
  std::uint32_t headVertex = 0;
  glm::vec3 head{0};                       // insertion in the skin (V2)
  glm::vec3 tail{0};                       // bony attachment, fixed (V1)
  float zoneDegrees = 45;                  // Ω, the cone's half-angle
  float falloffStart = 0, falloffEnd = 0;  // Rs, Rf (metres from the tail)
  float contraction = 0.14f;               // Waters K at value 1, × the mouth width
  friend bool operator==(const LinearMuscle&, const LinearMuscle&) = default;
};

// The orbicularis oris region: an ellipse in the mouth plane, larger than the lips; the ring's
// contraction along the lip line (docs/lips.md §1, in place of Waters' point sphincter of
// MODELS.md §1.5) fades out toward it.
struct Sphincter {
  glm::vec3 centre{0};
  float semiAxisX = 0, semiAxisY = 0, depth = 0;
  friend bool operator==(const Sphincter&, const Sphincter&) = default;
};

// How far the face model's weights reach (muscle/face_model.cpp), as rig data: the `regions` of
// the rig file. A ramp is {where its weight is 0, where it is 1}, smooth (smoothstep) between.
struct WeightRegions {
  // The jaw carries a vertex by the product of three ramps: across the slit, in mouth widths
  // along the mouth's vertical axis from P3 (the lower lip and chin go, the upper lip stays);
  std::array<float, 2> jawAcrossSlitW{0.15f, -0.15f};
  // ahead of the jaw joints, in metres along +Z from the pivots' depth (the neck stays);
  std::array<float, 2> jawAheadOfPivotsM{-0.01f, 0.03f};
  // above the throat, in mouth widths along +Y from P2 (the throat stays).
  std::array<float, 2> jawAboveThroatW{-1.6f, -1.0f};
  // Eq. (2)'s orbicularis region (Zhou & Wang 2008): the lip ellipse scaled by `lipReach` (it
  // reaches past the red lips), and at most `lipDepthM` behind the mouth centre.
  float lipReach = 1.3f;
  float lipDepthM = 0.015f;
  friend bool operator==(const WeightRegions&, const WeightRegions&) = default;
};

// Maxima reached at control value 1. Distances as fractions of the mouth width W, so that
// they scale with the head. The paper's section-4 values (in a unit it never defines) keep
// their role as signs and as starting points; `kouxing rig --calibrate` fits the ones that
// set the visible sizes to the measured lips of docs/lips-measured.md (muscle/calibrate.h).
struct Amplitudes {
  float jawRadians = 0.21f;                   // ≈12°: open /a/ (MODELS.md §1.7)
  float closeUpperRadians = 0.15f;            // paper: closure, upper lip, inward
  float closeUpperShift = 0.05f / 3.14f;      // paper: −0.05 unit, down
  float closeLowerRadians = 0.15f;            // not in the paper: as the upper [MODELS.md §2.5]
  float closeLowerShift = 0.05f / 3.14f;      // up
  float adductLowerRadians = 0.25f;           // paper: adduction, lower lip, inward
  float adductLowerShift = 0.05f;             // paper: +0.06 unit, up; 0.05 W brings the lower lip up to the
                                              // upper incisors for f (0.06/3.14 W, 0.8 mm, fell 2 mm short)
  float adductUpperRadians = 0.25f;           // not in the paper [MODELS.md §2.5]
  float adductUpperShift = 0.06f / 3.14f;     // down
  float protrudeRadians = 0.20f;              // paper: both lips, outward
  float protrudeContraction = 0.17f / 3.14f;  // C_Ptr: each corner's travel along the lip line
  float protrudeShift = 0.10f / 3.14f;        // not in the paper: T_Ptr outward [MODELS.md §2.5]
  float tiltRadians = 0.35f;                  // paper: both lips, outward
  float radialContraction = 0.17f / 3.14f;    // D_Rad (lip_radial): each corner's travel along the lip line
  float muscleContraction = 0.14f;            // Waters K at 1, × W, for muscles without their own
  float pressDepth = 0.012f;                  // closure presses the lips past contact
  float tongueTipRise = 0.22f, tongueBackRise = 0.18f, tongueForward = 0.25f;  // × W
  friend bool operator==(const Amplitudes&, const Amplitudes&) = default;
};

// The amplitudes' YAML names, in file order.
struct AmplitudeField {
  const char* name;
  float Amplitudes::*member;
};
inline constexpr AmplitudeField kAmplitudeFields[] = {
    {"jaw_rad", &Amplitudes::jawRadians},
    {"close_upper_rad", &Amplitudes::closeUpperRadians},
    {"close_upper_shift_w", &Amplitudes::closeUpperShift},
    {"close_lower_rad", &Amplitudes::closeLowerRadians},
    {"close_lower_shift_w", &Amplitudes::closeLowerShift},
    {"adduct_lower_rad", &Amplitudes::adductLowerRadians},
    {"adduct_lower_shift_w", &Amplitudes::adductLowerShift},
    {"adduct_upper_rad", &Amplitudes::adductUpperRadians},
    {"adduct_upper_shift_w", &Amplitudes::adductUpperShift},
    {"protrude_rad", &Amplitudes::protrudeRadians},
    {"protrude_contraction_w", &Amplitudes::protrudeContraction},
    {"protrude_shift_w", &Amplitudes::protrudeShift},
    {"tilt_rad", &Amplitudes::tiltRadians},
    {"radial_contraction_w", &Amplitudes::radialContraction},
    {"muscle_contraction_w", &Amplitudes::muscleContraction},
    {"press_depth_w", &Amplitudes::pressDepth},
    {"tongue_tip_rise_w", &Amplitudes::tongueTipRise},
    {"tongue_back_rise_w", &Amplitudes::tongueBackRise},
    {"tongue_forward_w", &Amplitudes::tongueForward},
};

// One line of a calibration report: a measure of a class's pose, in fractions of the rest
// mouth width W0, against its range (lo, hi; NaN where open). `fitted` names the amplitude
// that was solved to put it at `target`; otherwise the measure is only checked.
struct CalibrationResidual {
  std::string name;    // "U width"
  float measured = 0;  // × W0
  float target = 0;    // the fit's value, or the middle of the range
  float lo = 0, hi = 0;
  std::string fitted;  // the amplitude solved from it, or empty
  // equal when every number is equal or both are NaN (an open end reads back as NaN)
  friend bool operator==(const CalibrationResidual& a, const CalibrationResidual& b) {
    auto same = [](float x, float y) { return x == y || (x != x && y != y); };
    return a.name == b.name && same(a.measured, b.measured) && same(a.target, b.target) && same(a.lo, b.lo) &&
           same(a.hi, b.hi) && a.fitted == b.fitted;
  }
};

struct FaceRig {
  std::string source;
  std::size_t vertexCount = 0;  // of the skin it was made for
  MouthLandmarks mouth;
  std::vector<std::uint32_t> upperOuter, lowerOuter;  // vermilion borders, left to right
  std::vector<std::uint32_t> upperLip, lowerLip;      // lip tags
  glm::vec3 jawPivotLeft{0}, jawPivotRight{0};        // the temporomandibular joints
  std::vector<LinearMuscle> muscles;
  Sphincter orbicularis;
  WeightRegions regions;
  float mouthWidth = 0;   // |P0 − P4|, metres
  Amplitudes amplitudes;  // the muscle core's maxima for this head
  // Written by kouxing rig --calibrate: what the calibration measured, and against which targets.
  std::string calibrationSource;
  std::vector<CalibrationResidual> calibration;
  friend bool operator==(const FaceRig&, const FaceRig&) = default;
};

// Derives everything else from the mouth landmarks and the skin.
FaceRig deriveRig(const Mesh& skin, const MouthLandmarks& mouth);

// The rig file's format, written as `kouxing_rig: 2`. Format 2 made `regions` what the face model
// reads (WeightRegions); format 1's are ignored (the defaults).
inline constexpr int kRigFormat = 2;

// YAML text of a rig; deterministic.
std::string writeRigYaml(const FaceRig& rig);

// Reads a rig written by writeRigYaml (or edited by hand) for `skin`, checked by validateRig.
// Throws RigError naming the part that is missing or inconsistent, with its line and column
// (fields of kouxing::Error) when the YAML says.
struct RigError : Error {
  explicit RigError(const std::string& message, int line = 0, int column = 0)
      : Error(ErrorKind::Input, message, {}, line, column) {}
};
FaceRig parseRigYaml(std::string_view text, const Mesh& skin);

// The rig fits `skin`: made for its vertex count, every vertex it names (landmarks, contours,
// lip tags, muscles' head vertices) inside the mesh, a mouth width above 0, finite pivots.
// Throws RigError naming the first part that does not; used by parseRigYaml's callers and by
// FaceModel, which would otherwise read outside the mesh.
void validateRig(const FaceRig& rig, const Mesh& skin);

// Reads marked mouth points (p0_left_corner, p1_upper_lip_top, p2_lower_lip_bottom, each
// [x, y, z] in metres or a vertex index) for `skin`. A point more than 3 mm from the mesh, or
// points in the wrong order, are a RigError naming the point.
MarkedMouthPoints parseMarkedPoints(std::string_view text, const Mesh& skin);

}  // namespace kouxing::muscle
