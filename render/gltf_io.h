// glTF 2.0 binary (GLB) import and export of head meshes, through tinygltf.
// Pure: bytes in, bytes out; the CLI and tools open the files.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "muscle/mesh.h"

namespace kouxing::render {

// Every triangle mesh primitive of the file, its node transforms applied, named after its
// mesh. Throws std::runtime_error naming the problem for a file that is not a valid GLB.
std::vector<muscle::Mesh> readGlbMeshes(std::string_view bytes);

// A head from a GLB written by writeHeadGlb (meshes named skin, eyes, upper_teeth,
// lower_teeth, tongue); a file with other names gives its first mesh as the skin.
muscle::Head readHeadGlb(std::string_view bytes);

// GLB with one node and mesh per non-empty part, positions, normals and indices.
std::string writeHeadGlb(const muscle::Head& head);

}  // namespace kouxing::render
