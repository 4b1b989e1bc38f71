// Units of the face: glTF's metres, +Y up, face toward +Z. Measurements are reported in mm.
#pragma once

#include <glm/vec3.hpp>

namespace kouxing::muscle {

inline constexpr float kMillimetresPerMetre = 1000.0f;

// Distance between two points in millimetres.
float distanceMm(const glm::vec3& a, const glm::vec3& b);

}  // namespace kouxing::muscle
