// The FaceRig: what the muscle core needs to know about a head besides its mesh. Landmarks
// (Zhou & Wang 2008 §3: P0–P4, the lip contours, upper/lower lip tags), the jaw's joint axis,
// Waters' (1987) linear muscles placed on this head for each side, the orbicularis oris
// sphincter, and smooth weight regions. Stored as YAML (rig_yaml.cpp; docs/formats.md).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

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
  friend bool operator==(const LinearMuscle&, const LinearMuscle&) = default;
};

// Waters' sphincter (MODELS.md §1.5): an ellipse in the mouth plane, made larger than the lips
// so that the corners move.
struct Sphincter {
  glm::vec3 centre{0};
  float semiAxisX = 0, semiAxisY = 0, depth = 0;
  friend bool operator==(const Sphincter&, const Sphincter&) = default;
};

// A smooth weight region: weight 1 inside the inner ellipsoid, falling smoothly to 0 at the outer.
struct WeightRegion {
  std::string name;  // "jaw", "lips", "cheek_l", "cheek_r"
  glm::vec3 centre{0};
  glm::vec3 innerRadii{0}, outerRadii{0};
  friend bool operator==(const WeightRegion&, const WeightRegion&) = default;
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
  std::vector<WeightRegion> regions;
  float mouthWidth = 0;  // |P0 − P4|, metres
  friend bool operator==(const FaceRig&, const FaceRig&) = default;
};

// Derives everything else from the mouth landmarks and the skin.
FaceRig deriveRig(const Mesh& skin, const MouthLandmarks& mouth);

// YAML text of a rig; deterministic.
std::string writeRigYaml(const FaceRig& rig);

// Reads a rig written by writeRigYaml (or edited by hand) for `skin`. Throws RigError naming
// the part that is missing or inconsistent (and its line and column when the YAML says).
struct RigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
FaceRig parseRigYaml(std::string_view text, const Mesh& skin);

// Reads marked mouth points (p0_left_corner, p1_upper_lip_top, p2_lower_lip_bottom, each
// [x, y, z] in metres or a vertex index) for `skin`. A point more than 3 mm from the mesh, or
// points in the wrong order, are a RigError naming the point.
MarkedMouthPoints parseMarkedPoints(std::string_view text, const Mesh& skin);

}  // namespace kouxing::muscle
