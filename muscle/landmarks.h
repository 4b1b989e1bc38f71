// Finding the mouth on a head mesh: the paper's feature points (Zhou & Wang 2008, §3, after
// Moubaraki & Ohya: P0 left corner, P1 top of the upper lip, P2 bottom of the lower lip, P3 the
// lip centre, P4 the right corner; MODELS.md §2.2) and the inner lip contours, from geometry.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <vector>

#include "kouxing/error.h"
#include "muscle/mesh.h"

namespace kouxing::muscle {

struct MouthLandmarks {
  // Vertex indices into the skin; P3 is a point (the slit's midline centre), not a vertex.
  std::uint32_t p0LeftCorner = 0, p1UpperLipTop = 0, p2LowerLipBottom = 0, p4RightCorner = 0;
  glm::vec3 p3Centre{0};
  // The mouth slit's rim, each contour ordered from the left corner to the right.
  std::vector<std::uint32_t> upperInner, lowerInner;
  friend bool operator==(const MouthLandmarks&, const MouthLandmarks&) = default;
};

struct NoMouthFound : Error {
  explicit NoMouthFound(const std::string& message) : Error(ErrorKind::Input, message) {}
};

// The mesh must look down +Z with +Y up, in metres, and have a mouth cavity behind the lips
// (the opening is found as the rim between surface seen from the front and surface hidden
// behind the lips). Throws NoMouthFound saying what is missing.
MouthLandmarks findMouthLandmarks(const Mesh& skin);

// Points a user marked on their own head (metres, the same space as the mesh), as the paper
// does: the left corner, the top of the upper lip and the bottom of the lower lip. The right
// corner comes by symmetry, the centre and the contours from the geometry around them.
struct MarkedMouthPoints {
  glm::vec3 p0LeftCorner, p1UpperLipTop, p2LowerLipBottom;
};
MouthLandmarks findMouthLandmarks(const Mesh& skin, const MarkedMouthPoints& marked);

}  // namespace kouxing::muscle
