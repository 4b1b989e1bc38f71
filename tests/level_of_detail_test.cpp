// Coarser triangle lists for pictures of large pixels (render/level_of_detail.h), on the default
// head's refined skin: fewer triangles over the same vertices, the kept ones as they were, no new
// open edge (no crack where the coarse part meets the kept one), every vertex of the full surface
// within the bound of the coarse one, the same list every time.
#include "render/level_of_detail.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <set>
#include <utility>

#include "muscle/mesh.h"
#include "render/subdivision.h"
#include "test_data.h"

using namespace kouxing;

namespace {

muscle::Mesh refinedHead() {
  const auto& model = test::faceModel();
  const muscle::Mesh& cage = model.rest().skin;
  const render::SubdivisionSurface surface(cage, 1, render::levelsAroundTheMouth(&model.rig(), 1));
  return surface.refineMesh(cage.positions);
}

std::set<std::pair<std::uint32_t, std::uint32_t>> openEdges(const std::vector<glm::vec3>& positions,
                                                            const std::vector<std::uint32_t>& triangles) {
  muscle::Mesh m;
  m.positions = positions;
  m.indices = triangles;
  std::set<std::pair<std::uint32_t, std::uint32_t>> open;
  for (auto [a, b] : muscle::boundaryEdges(m)) open.insert({std::min(a, b), std::max(a, b)});
  return open;
}

// The distance from p to triangle abc (nearest point by the regions of the triangle's plane).
float distanceToTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::distance(p, a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::distance(p, b);
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::distance(p, c);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::distance(p, a + ab * (d1 / (d1 - d3)));
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::distance(p, a + ac * (d2 / (d2 - d6)));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return glm::distance(p, b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const float denominator = 1.0f / (va + vb + vc);
  return glm::distance(p, a + ab * (vb * denominator) + ac * (vc * denominator));
}

}  // namespace

TEST(LevelOfDetail, FewerTrianglesOverTheSameVerticesWithoutCracks) {
  const muscle::Mesh head = refinedHead();
  // the back of the head kept as it is (z below its middle), the face simplified
  float front = -1e9f, back = 1e9f;
  for (const auto& p : head.positions) front = std::max(front, p.z), back = std::min(back, p.z);
  std::vector<bool> keep(head.positions.size());
  for (std::size_t v = 0; v < keep.size(); ++v) keep[v] = head.positions[v].z < 0.5f * (front + back);
  constexpr float kBound = 0.0003f;
  const std::vector<std::uint32_t> coarse = render::coarserTriangles(head.positions, head.indices, keep, kBound);
  ASSERT_EQ(coarse.size() % 3, 0u);
  EXPECT_LT(coarse.size(), head.indices.size() * 3 / 4) << "a quarter of the triangles or more go";
  EXPECT_EQ(render::coarserTriangles(head.positions, head.indices, keep, kBound), coarse);  // deterministic
  // the kept triangles come first, as they were
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t < head.indices.size(); t += 3)
    if (keep[head.indices[t]] || keep[head.indices[t + 1]] || keep[head.indices[t + 2]])
      kept.insert(kept.end(), head.indices.begin() + static_cast<std::ptrdiff_t>(t),
                  head.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  ASSERT_GT(kept.size(), 0u);
  EXPECT_TRUE(std::equal(kept.begin(), kept.end(), coarse.begin()));
  // no edge opens: the open edges are the neck cut's, as before
  EXPECT_EQ(openEdges(head.positions, coarse), openEdges(head.positions, head.indices));
  // every vertex of the full surface lies within the bound of the coarse one (a little more: the
  // simplifier's error is a quadric's, near but not exactly a distance)
  float worst = 0;
  for (const auto& p : head.positions) {
    float nearest = 1e9f;
    for (std::size_t t = 0; t < coarse.size(); t += 3)
      nearest = std::min(nearest, distanceToTriangle(p, head.positions[coarse[t]], head.positions[coarse[t + 1]],
                                                     head.positions[coarse[t + 2]]));
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 2 * kBound);
}

TEST(LevelOfDetail, NothingToSimplifyGivesTheListBack) {
  const muscle::Mesh head = refinedHead();
  const std::vector<bool> all(head.positions.size(), true);
  EXPECT_EQ(render::coarserTriangles(head.positions, head.indices, all, 0.001f), head.indices);
  EXPECT_EQ(render::coarserTriangles(head.positions, head.indices, {}, 0.0f), head.indices);
}

TEST(LevelOfDetail, GrownByRings) {
  // a strip of four quads: vertices 0…4 along the bottom, 5…9 along the top
  std::vector<std::uint32_t> strip;
  for (std::uint32_t x = 0; x < 4; ++x) strip.insert(strip.end(), {x, x + 1, x + 6, x, x + 6, x + 5});
  std::vector<bool> seed(10);
  seed[0] = true;
  const auto one = render::grownBy(strip, seed, 1), two = render::grownBy(strip, seed, 2);
  EXPECT_EQ(std::count(one.begin(), one.end(), true), 4);  // 0 and its triangles' 1, 5, 6
  EXPECT_TRUE(one[1] && one[5] && one[6] && !one[2]);
  EXPECT_TRUE(two[2] && two[7] && !two[3]);
  EXPECT_EQ(render::grownBy(strip, seed, 0), seed);
}
