// Lip geometry measured on a posed skin, in millimetres, the way a phonetician measures a
// speaker's lips (docs/lips-measured.md): inner-lip aperture at the midline (negative when
// the lips press together), mouth width corner to corner, upper and lower lip protrusion along
// +Z from rest, and the jaw's opening at the incisors; for the seal and the round opening, the
// widest gap between the inner lips anywhere from corner to corner and how wide the opening is;
// for /f/, how far the lower lip's inner edge is from the upper incisors' edges. Vertical
// distances are taken in the front view (as a camera in front of the face sees them).
#pragma once

#include <vector>

#include "muscle/face_model.h"

namespace kouxing::muscle {

struct LipMeasures {
  float apertureMm = 0, widthMm = 0, protrusionUpperMm = 0, protrusionLowerMm = 0, jawMm = 0;
  float largestGapMm = 0;  // the widest vertical gap between the inner contours, corner to corner
  float innerWidthMm = 0;  // the opening at the midline: how far across the lips stay more than 0.5 mm apart
  float lipTeethMm = 0;    // lower lip's inner edge (middle third) to the nearest upper incisal edge
};

// A gap up to this wide still counts as sealed (LIPS.md §2: no gap > 0.5 mm for b, p, m).
inline constexpr float kSealGapMm = 0.5f;

class LipMeter {
 public:
  explicit LipMeter(const FaceModel& model);
  LipMeasures measure(const Head& posed) const;
  float restWidthMm() const { return restWidthMm_; }  // W0: the rest mouth width

 private:
  const FaceModel& model_;
  std::uint32_t upperMargin_ = 0, lowerMargin_ = 0;    // inner contour vertices nearest the midline
  std::uint32_t upperFront_ = 0, lowerFront_ = 0;      // the lips' most protruding midline vertices
  std::uint32_t lowerIncisor_ = 0, upperIncisor_ = 0;  // incisal edges on the midline
  std::vector<std::uint32_t> upperIncisalEdge_;        // upper teeth vertices along the front incisal edges
  std::vector<std::uint32_t> lowerLipEdge_;            // lower inner contour, middle third
  glm::vec3 up_{0, 1, 0}, across_{1, 0, 0};            // the front view's vertical and horizontal
  float restJaw_ = 0, restWidthMm_ = 0;
};

}  // namespace kouxing::muscle
