// What the renderer paints on the skin, per vertex of the (refined) rest surface: the lips'
// vermilion and the line where they meet (from the rig's inner contours and lip heights), the
// eyebrows and the lash line (from the eyeballs), a skin tint that varies over the face, and
// how deep each point lies in the mouth cavity. Computed once per head from the rest pose; the
// values ride on their vertices when the face moves, so the paint follows the lips.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "muscle/mesh.h"
#include "muscle/rig.h"

namespace kouxing::render {

struct SkinPaint {
  // x vermilion (0 skin … 1 lip), y the lip line, z eyebrow hair, w the lash line; each 0…1
  std::vector<glm::vec4> marks;
  std::vector<glm::vec3> tint;  // multiplies the skin's albedo (≈1)
  std::vector<float> cavity;    // 0 at the face's front … 1 deep in the mouth
  // x the lids' margins (moist, pinker), y hair over the scalp (render/groom.h), z how much the
  // skin shines there (more on the forehead and nose), w how much of its fine detail shows
  // (fineDetailShown: set by paintSkin, and again by whoever changes the lips, margins, hair or
  // cavity); each 0…1
  std::vector<glm::vec4> marks2;
};

// How much of the skin's fine detail (its mottling and relief) shows at each vertex, 0 … 1:
// none on the lips, the lids' margins, under the hair or in the mouth. What the renderer draws
// and the glb's atlas bakes.
std::vector<float> fineDetailShown(const SkinPaint& paint);

// The lip and mouth marks need the rig (nullptr: none; the tint and the cavity remain); the
// brows and lashes need eyes (an empty mesh: none). `rest` is the refined rest skin with normals,
// `restCage` the rig's skin (its lip contours are cage vertex indices).
SkinPaint paintSkin(const muscle::Mesh& rest, const muscle::Mesh& restCage, const muscle::FaceRig* rig,
                    const muscle::Mesh& eyes);

// How deep each vertex lies behind the front of the face at its (x, y), mapped to 0…1, for
// surfaces around the mouth that do not face the viewer: the cavity seen through the lips.
struct MouthRegion {
  glm::vec3 centre;
  float halfWidth, halfHeight, depth;  // metres: the box in which the cavity is looked for
};
std::vector<float> cavityOcclusion(const muscle::Mesh& skin, const MouthRegion& mouth);

// Value noise on a unit lattice, 0 … 1, smooth (deterministic: an integer hash, no random state):
// the skin's painted variation and its baked detail (render/skin_bake.h).
float valueNoise(glm::vec3 p);

// The skin's and the hair's fine detail, as the renderer samples it and the glb's pictures are
// baked: value noise, two independent fields. Each field's lattice is a table of bytes that
// repeats every kDetailPlane cells, the layer z of it shifted by (37, 17) z, so that the renderer
// keeps both fields with their next layers in one RGBA texture and mixes a cell with one filtered
// fetch (render/shaders.cpp detailNoise); detailNoise is the same on the CPU.
constexpr int kDetailPlane = 256;
float detailNoise(glm::vec3 p, int field);
// The texture: R and G field 0 at (u, v) and at (u + 37, v + 17), B and A field 1 likewise; rows
// of u, kDetailPlane² texels.
std::vector<std::uint8_t> detailPlaneTexels();

}  // namespace kouxing::render
