// Coarser triangle lists (level_of_detail.h), by meshoptimizer's simplifier (meshopt_simplify:
// edge collapses bounded by an error relative to the mesh's extent, which meshopt_simplifyScale
// turns a distance into).
#include "render/level_of_detail.h"

#include <meshoptimizer.h>

#include "kouxing/error.h"

namespace kouxing::render {

std::vector<std::uint32_t> coarserTriangles(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& triangles, const std::vector<bool>& keep,
                                            float maxErrorM) {
  std::vector<std::uint32_t> kept, free;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    bool held = false;
    for (std::size_t c = 0; c < 3; ++c) held = held || (triangles[t + c] < keep.size() && keep[triangles[t + c]]);
    (held ? kept : free)
        .insert((held ? kept : free).end(), triangles.begin() + static_cast<std::ptrdiff_t>(t),
                triangles.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  if (free.empty() || positions.empty() || maxErrorM <= 0) return triangles;
  const float* xyz = &positions[0].x;
  const float scale = meshopt_simplifyScale(xyz, positions.size(), sizeof(glm::vec3));
  std::vector<std::uint32_t> simplified(free.size());
  // the border with the kept triangles is this part's own border: locked, so no crack opens
  const std::size_t n = meshopt_simplify(simplified.data(), free.data(), free.size(), xyz, positions.size(),
                                         sizeof(glm::vec3), 0, maxErrorM / scale, meshopt_SimplifyLockBorder, nullptr);
  KOUXING_ASSERT(n % 3 == 0 && n <= free.size(), "the simplifier gives whole triangles, no more than it was given");
  simplified.resize(n);
  kept.insert(kept.end(), simplified.begin(), simplified.end());
  return kept;
}

std::vector<bool> grownBy(const std::vector<std::uint32_t>& triangles, std::vector<bool> seeds, int rings) {
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<bool> grown = seeds;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
      bool touches = false;
      for (std::size_t c = 0; c < 3; ++c)
        touches = touches || (triangles[t + c] < seeds.size() && seeds[triangles[t + c]]);
      if (touches)
        for (std::size_t c = 0; c < 3; ++c)
          if (triangles[t + c] < grown.size()) grown[triangles[t + c]] = true;
    }
    seeds = std::move(grown);
  }
  return seeds;
}

}  // namespace kouxing::render
