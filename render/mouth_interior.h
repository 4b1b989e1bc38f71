// What lies behind the lips' slit, so that the renderer draws it only where the slit is.
//
// The skin's mouth cavity, the teeth, the gums and the tongue are enclosed by the cavity's skin
// and the slit between the lips: a ray from a camera outside the head that reaches any of them
// without first meeting the face's skin passes through the slit. Through a surface spanning the
// slit's rim, that is, and one that lies in the rim's convex hull can always be chosen; the
// picture of a convex hull is the convex hull of the pictures of its points. So those parts
// show only inside the rectangle around the projected rim, and drawing them with that
// rectangle as the scissor gives the same picture (with lips pressed together, a rectangle one
// or two pixels high) while llvmpipe rejects the rest of their triangles before rasterizing.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "muscle/landmarks.h"
#include "render/subdivision.h"

namespace kouxing::render {

// One flag per face of `faces`: inside the mouth, behind the slit. The faces are flooded from
// the top of the head without crossing the slit's rim (the rig's inner lip contours, upper and
// lower, joined along the cage's shortest edges where neighbouring contour points share none);
// the faces the flood does not reach are inside. All false when the rim does not cut the
// surface in two, or cuts off more than half of it (a rig that does not follow this mesh's
// mouth), so that nothing is drawn differently.
std::vector<bool> facesInsideTheMouth(const PolygonMesh& faces, const std::vector<glm::vec3>& cagePositions,
                                      const muscle::MouthLandmarks& mouth);

}  // namespace kouxing::render
