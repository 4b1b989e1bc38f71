// Our Mandarin viseme classes mapped onto the standard sets (MODELS.md §5.1–5.2):
// Oculus/Meta OVRLipSync (15 visemes), Azure Speech / SAPI viseme IDs (22), and ARKit's 52
// blend shapes (the mouth and jaw shapes each class uses, with weights).
#pragma once

#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include "visemes/viseme_class.h"

namespace kouxing::visemes {

std::string_view oculusViseme(VisemeClass v);  // "PP", "aa", …
int azureVisemeId(VisemeClass v);              // 0–21

// The 52 ARKit blend shape names in Apple's order.
const std::array<std::string_view, 52>& arkitShapeNames();
// Non-zero ARKit weights for a class: (index into arkitShapeNames, weight).
std::vector<std::pair<int, float>> arkitWeights(VisemeClass v);

}  // namespace kouxing::visemes
