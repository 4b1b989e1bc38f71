// Fewer, larger triangles for pictures whose pixels are large. llvmpipe shades a whole 4×4 block
// of pixels for every triangle that touches one, so a portrait's head of two-pixel triangles
// costs its fragment shaders seven times its pixels; a coarser list of the same vertices draws
// the same surface to within a fraction of a pixel. The vertices stay as they are (only which
// triangles join them changes), so everything that rides on them (the posed skin, its paint,
// the hair's roots) is the same at every level.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace kouxing::render {

// `triangles` (indices into `positions`) simplified by meshoptimizer's edge collapses until the
// next would move the surface more than `maxErrorM` metres; triangles with a vertex in `keep` are
// left as they are, and so are the borders between them and the rest and the mesh's own borders
// (no cracks open at either). The kept triangles come first, in their order. Deterministic.
std::vector<std::uint32_t> coarserTriangles(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& triangles, const std::vector<bool>& keep,
                                            float maxErrorM);

// Every vertex within `rings` edges of a vertex in `seeds` (the seeds included).
std::vector<bool> grownBy(const std::vector<std::uint32_t>& triangles, std::vector<bool> seeds, int rings);

}  // namespace kouxing::render
