// What shows only through an opening of the skin, so that the renderer draws it only where the
// opening is: the mouth's inside through the slit between the lips, each eyeball through its
// lids.
//
// The skin's mouth cavity, the teeth, the gums and the tongue are enclosed by the cavity's skin
// and the slit between the lips: a ray from a camera outside the head that reaches any of them
// without first meeting the face's skin passes through the slit. Through a surface spanning the
// slit's rim, that is, and one that lies in the rim's convex hull can always be chosen; the
// picture of a convex hull is the convex hull of the pictures of its points. So those parts
// show only inside the rectangle around the projected rim, and drawing them with that
// rectangle as the scissor gives the same picture (with lips pressed together, a rectangle one
// or two pixels high) while llvmpipe rejects the rest of their triangles before rasterizing.
//
// An eye is the same but for its cornea: the socket's skin wraps the eyeball, open between the
// lids, but the eyeball's front bulges out past the opening. Take as the surface spanning the
// rim the cone from the eyeball's centre: what of the eyeball lies outside that cone is in the
// socket (the eyeball never passes through the skin: the lids keep outside it, muscle/eyes.h)
// and shows only through the cone, whose picture lies within the pictures of the rim and the
// centre; what lies inside the cone (the cornea between the lids) is taken as it falls. So the
// rectangle is the one round the projected rim, the centre and the triangles of the eyeball
// that reach into the cone.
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

// One flag per face of `faces`: the socket round the eyeball of this centre and radius, the
// faces that face the eye's centre, from those behind it, flooded as far as they go within 1.6
// radii (the lids' inner side to their margins). All false when there are none, or when they
// come to more than a tenth of the skin (no socket: the skin does not wrap the eye).
std::vector<bool> facesOfTheEyeSocket(const PolygonMesh& faces, const std::vector<glm::vec3>& cagePositions,
                                      glm::vec3 eyeCentre, float eyeRadius);

// The rim of a set of triangles (`inside`: one flag per triangle of `indices`) walked round:
// its vertices in order along its longest loop. Empty when the rim is not a loop (a vertex on
// more than two of its edges).
std::vector<std::uint32_t> rimLoop(const std::vector<std::uint32_t>& indices, const std::vector<bool>& inside);

// What an eyeball may show through its opening, as points whose pictures bound it (added to
// `bounds`): the opening's rim (`rim`, in order round it), the eyeball's centre (that of the box
// round its `corners`, indices into `eyes`), and the corners of every triangle of the eyeball
// (`triangles`) that reaches into the cone from the centre through the rim (the cornea between
// the lids, outside the socket: the cone spans the opening). All the eyeball's corners when the
// rim is not all in front of the centre.
void addEyeOpening(const std::vector<glm::vec3>& rim, const std::vector<glm::vec3>& eyes,
                   const std::vector<std::uint32_t>& corners, const std::vector<std::uint32_t>& triangles,
                   std::vector<glm::vec3>& bounds);

// The drawn vertices round a set of faces: those of a triangle in the set and of one outside it
// (`inside`: one flag per triangle of `indices`).
std::vector<std::uint32_t> rimOf(const std::vector<std::uint32_t>& indices, const std::vector<bool>& inside,
                                 std::size_t vertexCount);

}  // namespace kouxing::render
