// A Ready Player Me armature around kouxing's head, for players that expect one: TalkingHead
// refuses an avatar without RPM's bones by name (Hips, Spine … Head, LeftEye, the arms with their
// fingers, the legs and toes). The head is skinned wholly to `Head`; the other bones are there,
// placed as a standing adult's from the head's own size and position, and move nothing.
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "muscle/face_model.h"

namespace kouxing::exporting {

struct ArmatureBone {
  std::string name;
  int parent = -1;        // index into the list; -1 for the root bone (Hips)
  glm::vec3 position{0};  // metres, in the head's space (the bind pose: no rotations)
};

struct Armature {
  std::vector<ArmatureBone> bones;  // parents before their children
  int head = 0;                     // the bone the head is skinned to
};

// RPM's bone names and hierarchy (as its avatars and Mixamo's skeletons name them), placed on
// `model`'s head: Head at the top of the neck (below and behind the jaw joints), the eyes at the
// eyeballs' centres, the spine and limbs by a standing adult's proportions scaled with the head.
Armature readyPlayerMeArmature(const muscle::FaceModel& model);

}  // namespace kouxing::exporting
