// Procedural teeth, gums and tongue for a head with a mouth cavity, sized and placed from the
// mouth landmarks: arched rows of teeth whose widths follow adult dental anatomy (central
// incisor to second molar), gum bands above (upper) and below (lower) them, and a tongue
// resting on the floor of the mouth inside the lower arch.
#pragma once

#include "muscle/landmarks.h"
#include "muscle/mesh.h"

namespace kouxing::muscle {

struct MouthParts {
  Mesh upperTeeth, lowerTeeth, upperGums, lowerGums, tongue;
};

MouthParts buildMouthParts(const Mesh& skin, const MouthLandmarks& landmarks);

}  // namespace kouxing::muscle
