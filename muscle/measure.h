// Lip geometry measured on a posed skin, in millimetres, the way a phonetician measures a
// speaker's lips: inner-lip aperture at the midline (negative when the lips press together),
// mouth width corner to corner, upper and lower lip protrusion along +Z from rest, and the
// jaw's opening at the incisors.
#pragma once

#include <vector>

#include "muscle/face_model.h"

namespace kouxing::muscle {

struct LipMeasures {
  float apertureMm = 0, widthMm = 0, protrusionUpperMm = 0, protrusionLowerMm = 0, jawMm = 0;
};

class LipMeter {
 public:
  explicit LipMeter(const FaceModel& model);
  LipMeasures measure(const Head& posed) const;

 private:
  const FaceModel& model_;
  std::uint32_t upperMargin_ = 0, lowerMargin_ = 0;    // inner contour vertices nearest the midline
  std::uint32_t upperFront_ = 0, lowerFront_ = 0;      // the lips' most protruding midline vertices
  std::uint32_t lowerIncisor_ = 0, upperIncisor_ = 0;  // incisal edges on the midline
  float restJaw_ = 0;
};

}  // namespace kouxing::muscle
