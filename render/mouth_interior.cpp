// The skin behind the lips' slit (render/mouth_interior.h): a flood over the cage's faces that
// stops at the slit's rim.
#include "render/mouth_interior.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <glm/geometric.hpp>
#include <map>
#include <queue>
#include <set>
#include <utility>

namespace kouxing::render {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;
Edge edgeOf(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

// Neighbouring contour points are joined by the shortest way along the cage's edges, within a
// few edges (contour points a rig picked between vertices a face apart); none: an empty path.
constexpr int kMostEdgesBetweenContourPoints = 6;

std::vector<std::uint32_t> shortestPath(const std::vector<std::vector<std::uint32_t>>& neighbours,
                                        const std::vector<glm::vec3>& positions, std::uint32_t from, std::uint32_t to) {
  std::map<std::uint32_t, std::pair<float, int>> reached;  // vertex → (length, edges)
  std::map<std::uint32_t, std::uint32_t> previous;
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  reached[from] = {0.0f, 0};
  open.push({0.0f, from});
  while (!open.empty()) {
    const auto [length, v] = open.top();
    open.pop();
    if (length > reached[v].first) continue;
    if (v == to) break;
    const int edges = reached[v].second;
    if (edges >= kMostEdgesBetweenContourPoints) continue;
    for (std::uint32_t w : neighbours[v]) {
      const float through = length + glm::distance(positions[v], positions[w]);
      auto it = reached.find(w);
      if (it != reached.end() && it->second.first <= through) continue;
      reached[w] = {through, edges + 1};
      previous[w] = v;
      open.push({through, w});
    }
  }
  if (!reached.count(to)) return {};
  std::vector<std::uint32_t> path{to};
  while (path.back() != from) path.push_back(previous[path.back()]);
  return path;
}

}  // namespace

std::vector<bool> facesInsideTheMouth(const PolygonMesh& faces, const std::vector<glm::vec3>& cagePositions,
                                      const muscle::MouthLandmarks& mouth) {
  const std::size_t faceCount = faces.sizes.size();
  std::vector<bool> none(faceCount, false);
  if (mouth.upperInner.size() < 2 || mouth.lowerInner.size() < 2 || cagePositions.empty()) return none;

  // The faces on each edge, and each vertex's neighbours.
  std::map<Edge, std::vector<std::size_t>> facesOfEdge;
  std::vector<std::vector<std::uint32_t>> neighbours(cagePositions.size());
  std::vector<std::size_t> firstCorner(faceCount);
  for (std::size_t f = 0, at = 0; f < faceCount; at += static_cast<std::size_t>(faces.sizes[f]), ++f) {
    firstCorner[f] = at;
    const auto n = static_cast<std::size_t>(faces.sizes[f]);
    for (std::size_t k = 0; k < n; ++k) {
      const auto a = static_cast<std::uint32_t>(faces.corners[at + k]),
                 b = static_cast<std::uint32_t>(faces.corners[at + (k + 1) % n]);
      if (a >= cagePositions.size() || b >= cagePositions.size()) return none;
      auto& on = facesOfEdge[edgeOf(a, b)];
      if (on.empty()) neighbours[a].push_back(b), neighbours[b].push_back(a);
      on.push_back(f);
    }
  }

  // The rim: the upper contour left to right, the lower one back, closed.
  std::vector<std::uint32_t> loop = mouth.upperInner;
  loop.insert(loop.end(), mouth.lowerInner.rbegin(), mouth.lowerInner.rend());
  std::set<Edge> rim;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    if (a == b) continue;
    if (a >= cagePositions.size() || b >= cagePositions.size()) return none;
    const std::vector<std::uint32_t> path = shortestPath(neighbours, cagePositions, a, b);
    if (path.empty()) return none;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) rim.insert(edgeOf(path[k], path[k + 1]));
  }

  // Flood from the faces around the top of the head.
  const auto top =
      static_cast<std::uint32_t>(std::max_element(cagePositions.begin(), cagePositions.end(),
                                                  [](const glm::vec3& a, const glm::vec3& b) { return a.y < b.y; }) -
                                 cagePositions.begin());
  auto flood = [&](bool crossingTheRim) {
    std::vector<bool> reached(faceCount, false);
    std::vector<std::size_t> frontier;
    for (std::uint32_t w : neighbours[top])
      for (std::size_t f : facesOfEdge[edgeOf(top, w)])
        if (!reached[f]) reached[f] = true, frontier.push_back(f);
    while (!frontier.empty()) {
      const std::size_t f = frontier.back();
      frontier.pop_back();
      const auto n = static_cast<std::size_t>(faces.sizes[f]);
      for (std::size_t k = 0; k < n; ++k) {
        const Edge e = edgeOf(static_cast<std::uint32_t>(faces.corners[firstCorner[f] + k]),
                              static_cast<std::uint32_t>(faces.corners[firstCorner[f] + (k + 1) % n]));
        if (!crossingTheRim && rim.count(e)) continue;
        for (std::size_t g : facesOfEdge[e])
          if (!reached[g]) reached[g] = true, frontier.push_back(g);
      }
    }
    return reached;
  };
  // Inside: connected to the face, but only across the rim (other pieces of the mesh, if any,
  // are not the mouth).
  const std::vector<bool> outside = flood(false), connected = flood(true);
  std::vector<bool> inside(faceCount);
  std::size_t insideCount = 0;
  for (std::size_t f = 0; f < faceCount; ++f) insideCount += (inside[f] = connected[f] && !outside[f]);
  if (insideCount == 0 || 2 * insideCount > faceCount) return none;
  return inside;
}

}  // namespace kouxing::render
