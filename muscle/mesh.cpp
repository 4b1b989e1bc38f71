#include "muscle/mesh.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>

namespace kouxing::muscle {

void computeNormals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    // The cross product's length is twice the area: larger faces weigh more.
    const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    mesh.normals[a] += n;
    mesh.normals[b] += n;
    mesh.normals[c] += n;
  }
  for (auto& n : mesh.normals) {
    const float len = glm::length(n);
    n = len > 0 ? n / len : glm::vec3(0, 0, 1);
  }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> boundaryEdges(const Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      auto a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [edge, n] : count)
    if (n == 1) out.push_back(edge);
  return out;
}

Mesh weldByPosition(const Mesh& mesh) {
  Mesh out;
  out.name = mesh.name;
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    auto [it, inserted] =
        index.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<std::uint32_t>(out.positions.size()));
    if (inserted) out.positions.push_back(p);
    remap[i] = it->second;
  }
  for (auto i : mesh.indices) out.indices.push_back(remap[i]);
  return out;
}

}  // namespace kouxing::muscle
