// Mappings from MODELS.md §5.2 (columns Oculus, Azure ID). Standards: OpenXR
// XR_META_face_tracking_visemes / OVRLipSync order; Azure Speech viseme IDs = SAPI SPVISEMES;
// ARKit ARFaceAnchor.BlendShapeLocation (the names; the shapes themselves are poses in
// assets/shapes.yaml, export/shapes.h).
#include "visemes/standards.h"

namespace kouxing::visemes {
namespace {

struct Standard {
  std::string_view oculus;
  int azure;
};

const std::array<Standard, kVisemeClassCount>& standards() {
  static const std::array<Standard, kVisemeClassCount> table = {{
      {"sil", 0},  // SIL
      {"PP", 21},  // BPM
      {"FF", 18},  // F
      {"DD", 19},  // DTN
      {"nn", 14},  // L
      {"kk", 20},  // GKH
      {"CH", 16},  // JQX
      {"SS", 15},  // ZCS
      {"CH", 16},  // ZHCHSH
      {"RR", 13},  // R
      {"aa", 2},   // A
      {"oh", 8},   // O
      {"E", 1},    // E
      {"E", 4},    // EH
      {"ih", 6},   // I
      {"ou", 7},   // U
      {"ou", 7},   // UE
      {"RR", 5},   // ER
      {"SS", 15},  // API
  }};
  return table;
}

}  // namespace

std::string_view oculusViseme(VisemeClass v) { return standards()[static_cast<int>(v)].oculus; }
int azureVisemeId(VisemeClass v) { return standards()[static_cast<int>(v)].azure; }

const std::array<std::string_view, 52>& arkitShapeNames() {
  static const std::array<std::string_view, 52> names = {
      "eyeBlinkLeft",      "eyeLookDownLeft",    "eyeLookInLeft",
      "eyeLookOutLeft",    "eyeLookUpLeft",      "eyeSquintLeft",
      "eyeWideLeft",       "eyeBlinkRight",      "eyeLookDownRight",
      "eyeLookInRight",    "eyeLookOutRight",    "eyeLookUpRight",
      "eyeSquintRight",    "eyeWideRight",       "jawForward",
      "jawLeft",           "jawRight",           "jawOpen",
      "mouthClose",        "mouthFunnel",        "mouthPucker",
      "mouthLeft",         "mouthRight",         "mouthSmileLeft",
      "mouthSmileRight",   "mouthFrownLeft",     "mouthFrownRight",
      "mouthDimpleLeft",   "mouthDimpleRight",   "mouthStretchLeft",
      "mouthStretchRight", "mouthRollLower",     "mouthRollUpper",
      "mouthShrugLower",   "mouthShrugUpper",    "mouthPressLeft",
      "mouthPressRight",   "mouthLowerDownLeft", "mouthLowerDownRight",
      "mouthUpperUpLeft",  "mouthUpperUpRight",  "browDownLeft",
      "browDownRight",     "browInnerUp",        "browOuterUpLeft",
      "browOuterUpRight",  "cheekPuff",          "cheekSquintLeft",
      "cheekSquintRight",  "noseSneerLeft",      "noseSneerRight",
      "tongueOut"};
  return names;
}

}  // namespace kouxing::visemes
