// Mappings from MODELS.md §5.2 (columns Oculus, Azure ID, ARKit main shapes). Standards:
// OpenXR XR_META_face_tracking_visemes / OVRLipSync order; Azure Speech viseme IDs = SAPI
// SPVISEMES; ARKit ARFaceAnchor.BlendShapeLocation.
#include "visemes/standards.h"

#include <algorithm>

namespace kouxing::visemes {
namespace {

struct Standard {
  std::string_view oculus;
  int azure;
  std::vector<std::pair<std::string_view, float>> arkit;
};

const std::array<Standard, kVisemeClassCount>& standards() {
  static const std::array<Standard, kVisemeClassCount> table = {{
      {"sil", 0, {}},                                                                           // SIL
      {"PP", 21, {{"mouthClose", 1.0f}, {"mouthPressLeft", 0.5f}, {"mouthPressRight", 0.5f}}},  // BPM
      {"FF",
       18,
       {{"mouthRollLower", 0.6f}, {"mouthUpperUpLeft", 0.3f}, {"mouthUpperUpRight", 0.3f}, {"jawOpen", 0.1f}}},
      {"DD", 19, {{"jawOpen", 0.15f}}},                                                           // DTN (n: nn)
      {"nn", 14, {{"jawOpen", 0.2f}}},                                                            // L
      {"kk", 20, {{"jawOpen", 0.2f}}},                                                            // GKH
      {"CH", 16, {{"mouthStretchLeft", 0.4f}, {"mouthStretchRight", 0.4f}, {"jawOpen", 0.05f}}},  // JQX
      {"SS", 15, {{"mouthStretchLeft", 0.2f}, {"mouthStretchRight", 0.2f}}},                      // ZCS
      {"CH", 16, {{"mouthFunnel", 0.3f}, {"mouthPucker", 0.2f}}},                                 // ZHCHSH
      {"RR", 13, {{"mouthFunnel", 0.4f}, {"mouthPucker", 0.3f}}},                                 // R
      {"aa", 2, {{"jawOpen", 0.7f}}},                                                             // A
      {"oh", 8, {{"mouthFunnel", 0.5f}, {"jawOpen", 0.35f}}},                                     // O
      {"E", 1, {{"jawOpen", 0.35f}}},                                                             // E
      {"E", 4, {{"jawOpen", 0.3f}, {"mouthStretchLeft", 0.15f}, {"mouthStretchRight", 0.15f}}},   // EH
      {"ih",
       6,
       {{"mouthStretchLeft", 0.4f},
        {"mouthStretchRight", 0.4f},
        {"mouthSmileLeft", 0.2f},
        {"mouthSmileRight", 0.2f},
        {"jawOpen", 0.1f}}},
      {"ou", 7, {{"mouthPucker", 0.8f}, {"mouthFunnel", 0.4f}}},  // U
      {"ou", 7, {{"mouthPucker", 0.6f}}},                         // UE
      {"RR", 5, {{"mouthFunnel", 0.3f}, {"jawOpen", 0.25f}}},     // ER
      {"SS", 15, {{"jawOpen", 0.05f}}},                           // API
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

std::vector<std::pair<int, float>> arkitWeights(VisemeClass v) {
  std::vector<std::pair<int, float>> out;
  const auto& names = arkitShapeNames();
  for (const auto& [name, w] : standards()[static_cast<int>(v)].arkit)
    out.emplace_back(static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin()), w);
  return out;
}

}  // namespace kouxing::visemes
