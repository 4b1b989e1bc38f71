// The Ready Player Me armature (export/armature.h). Bone names and parents as RPM's avatars have
// them; positions from adult proportions (head height about 1/7.5 of stature, shoulders about two
// head heights wide), scaled to the head.
#include "export/armature.h"

#include <algorithm>
#include <glm/common.hpp>

namespace kouxing::exporting {

namespace {

class Builder {
 public:
  Armature armature;
  int add(const std::string& name, int parent, glm::vec3 position) {
    armature.bones.push_back({name, parent, position});
    return static_cast<int>(armature.bones.size() - 1);
  }
  glm::vec3 at(int bone) const { return armature.bones[static_cast<std::size_t>(bone)].position; }
};

}  // namespace

Armature readyPlayerMeArmature(const muscle::FaceModel& model) {
  const muscle::Head& rest = model.rest();
  const auto& rig = model.rig();
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : rest.skin.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const float midX = rig.mouth.p3Centre.x;
  const glm::vec3 joints = (rig.jawPivotLeft + rig.jawPivotRight) * 0.5f;
  // A head (chin to crown) is about 1.3 mouth widths … the skin's top above the mouth is a
  // steadier measure: the crown is some 0.13 m above the mouth on an adult.
  const float head = std::max(0.1f, (hi.y - rig.mouth.p3Centre.y) * 1.35f);  // chin to crown
  const float u = head / 0.23f;                                              // 1 on an adult

  Builder b;
  const glm::vec3 headJoint(midX, joints.y - 0.02f * u, joints.z - 0.015f * u);
  const glm::vec3 neck = headJoint + glm::vec3(0, -0.10f, -0.01f) * u;
  const glm::vec3 spine2 = neck + glm::vec3(0, -0.16f, 0.01f) * u;
  const glm::vec3 spine1 = spine2 + glm::vec3(0, -0.12f, 0) * u;
  const glm::vec3 spine = spine1 + glm::vec3(0, -0.12f, 0) * u;
  const glm::vec3 hipsAt = spine + glm::vec3(0, -0.10f, 0) * u;
  const int hips = b.add("Hips", -1, hipsAt);
  const int spineBone = b.add("Spine", hips, spine);
  const int spine1Bone = b.add("Spine1", spineBone, spine1);
  const int spine2Bone = b.add("Spine2", spine1Bone, spine2);
  const int neckBone = b.add("Neck", spine2Bone, neck);
  const int headBone = b.add("Head", neckBone, headJoint);
  b.add("HeadTop_End", headBone, glm::vec3(midX, hi.y, headJoint.z));
  // The eyes: each eyeball's centre (the face's left is +X).
  for (const auto& [name, side] : {std::pair{"LeftEye", 1.0f}, std::pair{"RightEye", -1.0f}}) {
    glm::vec3 sum(0);
    float count = 0;
    for (const auto& p : rest.eyes.positions)
      if ((p.x - midX) * side > 0) sum += p, count += 1;
    const glm::vec3 centre = count > 0 ? sum / count : headJoint + glm::vec3(0.032f * side, 0.07f, 0.07f) * u;
    b.add(name, headBone, centre);
  }
  for (const auto& [side, x] : {std::pair{std::string("Left"), 1.0f}, std::pair{std::string("Right"), -1.0f}}) {
    const int shoulder = b.add(side + "Shoulder", spine2Bone, spine2 + glm::vec3(0.06f * x, 0.09f, 0) * u);
    const int arm = b.add(side + "Arm", shoulder, spine2 + glm::vec3(0.17f * x, 0.08f, -0.01f) * u);
    const int forearm = b.add(side + "ForeArm", arm, b.at(arm) + glm::vec3(0.28f * x, 0, 0) * u);
    const int hand = b.add(side + "Hand", forearm, b.at(forearm) + glm::vec3(0.25f * x, 0, 0) * u);
    const struct {
      const char* name;
      float forward;
    } fingers[] = {{"Thumb", 0.035f}, {"Index", 0.025f}, {"Middle", 0.008f}, {"Ring", -0.01f}, {"Pinky", -0.027f}};
    for (const auto& finger : fingers) {
      int parent = hand;
      glm::vec3 at = b.at(hand) + glm::vec3((finger.name[0] == 'T' ? 0.025f : 0.09f) * x, 0, finger.forward) * u;
      for (int k = 1; k <= 3; ++k) {
        parent = b.add(side + "Hand" + finger.name + std::to_string(k), parent, at);
        at += glm::vec3(0.03f * x, 0, 0) * u;
      }
    }
    const int upLeg = b.add(side + "UpLeg", hips, hipsAt + glm::vec3(0.09f * x, -0.05f, 0) * u);
    const int leg = b.add(side + "Leg", upLeg, b.at(upLeg) + glm::vec3(0, -0.42f, 0) * u);
    const int foot = b.add(side + "Foot", leg, b.at(leg) + glm::vec3(0, -0.40f, -0.02f) * u);
    b.add(side + "ToeBase", foot, b.at(foot) + glm::vec3(0, -0.06f, 0.12f) * u);
  }
  b.armature.head = headBone;
  return b.armature;
}

}  // namespace kouxing::exporting
