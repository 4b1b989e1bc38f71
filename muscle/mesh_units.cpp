#include "muscle/mesh_units.h"

#include <glm/geometric.hpp>

namespace kouxing::muscle {
float distanceMm(const glm::vec3& a, const glm::vec3& b) { return glm::distance(a, b) * kMillimetresPerMetre; }
}  // namespace kouxing::muscle
