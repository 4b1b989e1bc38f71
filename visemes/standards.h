// Our Mandarin viseme classes mapped onto the standard sets (MODELS.md §5.1–5.2):
// Oculus/Meta OVRLipSync (15 visemes) and Azure Speech / SAPI viseme IDs (22); and the names of
// ARKit's 52 blend shapes (what each is made of is data: assets/shapes.yaml).
#pragma once

#include <array>
#include <string_view>

#include "visemes/viseme_class.h"

namespace kouxing::visemes {

std::string_view oculusViseme(VisemeClass v);  // "PP", "aa", …
int azureVisemeId(VisemeClass v);              // 0–21

// The 52 ARKit blend shape names in Apple's order.
const std::array<std::string_view, 52>& arkitShapeNames();

}  // namespace kouxing::visemes
