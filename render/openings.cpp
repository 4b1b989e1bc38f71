// The skin behind the lips' slit and round the eyes (render/openings.h): floods over the cage's
// faces, stopped by the slit's rim (its contour points joined by Dijkstra's shortest paths,
// Dijkstra 1959), and by the socket's turning away from the eye; the cornea's test in the
// gnomonic projection (straight lines through the centre onto a plane: great circles map to
// lines), with the even–odd rule for points in a polygon and the orientation test for crossing
// segments (O'Rourke, Computational Geometry in C, 1998, ch. 1 and 7).
#include "render/openings.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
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

// Each face's edges and their faces, each vertex's neighbours.
struct Adjacency {
  std::map<Edge, std::vector<std::size_t>> facesOfEdge;
  std::vector<std::vector<std::uint32_t>> neighbours;
  std::vector<std::size_t> firstCorner;
  bool valid = true;

  Adjacency(const PolygonMesh& faces, std::size_t vertexCount)
      : neighbours(vertexCount), firstCorner(faces.sizes.size()) {
    for (std::size_t f = 0, at = 0; f < faces.sizes.size(); at += static_cast<std::size_t>(faces.sizes[f]), ++f) {
      firstCorner[f] = at;
      const auto n = static_cast<std::size_t>(faces.sizes[f]);
      for (std::size_t k = 0; k < n; ++k) {
        const auto a = static_cast<std::uint32_t>(faces.corners[at + k]),
                   b = static_cast<std::uint32_t>(faces.corners[at + (k + 1) % n]);
        if (a >= vertexCount || b >= vertexCount) {
          valid = false;
          return;
        }
        auto& on = facesOfEdge[edgeOf(a, b)];
        if (on.empty()) neighbours[a].push_back(b), neighbours[b].push_back(a);
        on.push_back(f);
      }
    }
  }

  // The faces round the highest vertex (the top of the head: outside the mouth and the eyes).
  std::vector<std::size_t> facesAroundTheTop(const std::vector<glm::vec3>& positions) const {
    const auto top =
        static_cast<std::uint32_t>(std::max_element(positions.begin(), positions.end(),
                                                    [](const glm::vec3& a, const glm::vec3& b) { return a.y < b.y; }) -
                                   positions.begin());
    std::vector<std::size_t> faces;
    for (std::uint32_t w : neighbours[top])
      for (std::size_t f : facesOfEdge.at(edgeOf(top, w))) faces.push_back(f);
    return faces;
  }

  // The faces reached from `seeds` across edges `crosses` lets through, onto faces `enters` lets in.
  template <typename Crosses, typename Enters>
  std::vector<bool> flood(const PolygonMesh& faces, const std::vector<std::size_t>& seeds, Crosses crosses,
                          Enters enters) const {
    std::vector<bool> reached(faces.sizes.size(), false);
    std::vector<std::size_t> frontier;
    for (std::size_t f : seeds)
      if (!reached[f]) reached[f] = true, frontier.push_back(f);
    while (!frontier.empty()) {
      const std::size_t f = frontier.back();
      frontier.pop_back();
      const auto n = static_cast<std::size_t>(faces.sizes[f]);
      for (std::size_t k = 0; k < n; ++k) {
        const Edge e = edgeOf(static_cast<std::uint32_t>(faces.corners[firstCorner[f] + k]),
                              static_cast<std::uint32_t>(faces.corners[firstCorner[f] + (k + 1) % n]));
        if (!crosses(e)) continue;
        for (std::size_t g : facesOfEdge.at(e))
          if (!reached[g] && enters(g)) reached[g] = true, frontier.push_back(g);
      }
    }
    return reached;
  }
};

}  // namespace

std::vector<bool> facesInsideTheMouth(const PolygonMesh& faces, const std::vector<glm::vec3>& cagePositions,
                                      const muscle::MouthLandmarks& mouth) {
  const std::size_t faceCount = faces.sizes.size();
  std::vector<bool> none(faceCount, false);
  if (mouth.upperInner.size() < 2 || mouth.lowerInner.size() < 2 || cagePositions.empty()) return none;

  const Adjacency adjacency(faces, cagePositions.size());
  if (!adjacency.valid) return none;

  // The rim: the upper contour left to right, the lower one back, closed.
  std::vector<std::uint32_t> loop = mouth.upperInner;
  loop.insert(loop.end(), mouth.lowerInner.rbegin(), mouth.lowerInner.rend());
  std::set<Edge> rim;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    if (a == b) continue;
    if (a >= cagePositions.size() || b >= cagePositions.size()) return none;
    const std::vector<std::uint32_t> path = shortestPath(adjacency.neighbours, cagePositions, a, b);
    if (path.empty()) return none;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) rim.insert(edgeOf(path[k], path[k + 1]));
  }

  // Flood from the faces around the top of the head.
  const std::vector<std::size_t> seeds = adjacency.facesAroundTheTop(cagePositions);
  auto anyFace = [](std::size_t) { return true; };
  // Inside: connected to the face, but only across the rim (other pieces of the mesh, if any,
  // are not the mouth).
  const std::vector<bool> outside = adjacency.flood(
                              faces, seeds, [&](const Edge&e) { return !rim.count(e); }, anyFace),
                          connected = adjacency.flood(
                              faces, seeds, [](const Edge&) { return true; }, anyFace);
  std::vector<bool> inside(faceCount);
  std::size_t insideCount = 0;
  for (std::size_t f = 0; f < faceCount; ++f) insideCount += (inside[f] = connected[f] && !outside[f]);
  if (insideCount == 0 || 2 * insideCount > faceCount) return none;
  return inside;
}

std::vector<bool> facesOfTheEyeSocket(const PolygonMesh& faces, const std::vector<glm::vec3>& cagePositions,
                                      glm::vec3 eyeCentre, float eyeRadius) {
  const std::size_t faceCount = faces.sizes.size();
  std::vector<bool> none(faceCount, false);
  const Adjacency adjacency(faces, cagePositions.size());
  if (!adjacency.valid || eyeRadius <= 0) return none;
  // Each face's centroid and whether it faces the eye (Newell's normal: any polygon).
  std::vector<bool> facing(faceCount, false);
  std::vector<std::size_t> seeds;
  for (std::size_t f = 0; f < faceCount; ++f) {
    const auto n = static_cast<std::size_t>(faces.sizes[f]);
    glm::vec3 centroid(0), normal(0);
    for (std::size_t k = 0; k < n; ++k) {
      const glm::vec3
          a = cagePositions[static_cast<std::size_t>(faces.corners[adjacency.firstCorner[f] + k])],
          b = cagePositions[static_cast<std::size_t>(faces.corners[adjacency.firstCorner[f] + (k + 1) % n])];
      centroid += a / static_cast<float>(n);
      normal += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const glm::vec3 toCentre = eyeCentre - centroid;
    facing[f] = glm::length(toCentre) < 1.6f * eyeRadius && glm::dot(normal, toCentre) > 0;
    if (facing[f] && centroid.z < eyeCentre.z) seeds.push_back(f);
  }
  if (seeds.empty()) return none;
  std::vector<bool> socket = adjacency.flood(
      faces, seeds, [](const Edge&) { return true; }, [&](std::size_t f) { return facing[f]; });
  // Skin the socket surrounds (where it turns from the eye for a while) is the socket's too: all
  // but what connects to the top of the head.
  std::vector<std::size_t> outerSeeds;
  for (std::size_t f : adjacency.facesAroundTheTop(cagePositions))
    if (!socket[f]) outerSeeds.push_back(f);
  const std::vector<bool> outside = adjacency.flood(
      faces, outerSeeds, [](const Edge&) { return true; }, [&](std::size_t f) { return !socket[f]; });
  for (std::size_t f = 0; f < faceCount; ++f) socket[f] = !outside[f];
  if (10 * static_cast<std::size_t>(std::count(socket.begin(), socket.end(), true)) > faceCount) return none;
  return socket;
}

std::vector<std::uint32_t> rimOf(const std::vector<std::uint32_t>& indices, const std::vector<bool>& inside,
                                 std::size_t vertexCount) {
  std::vector<std::uint8_t> side(vertexCount, 0);  // bit 1: a triangle outside, bit 2: inside
  for (std::size_t t = 0; t < inside.size() && 3 * t + 2 < indices.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      if (indices[3 * t + k] < vertexCount) side[indices[3 * t + k]] |= inside[t] ? 2 : 1;
  std::vector<std::uint32_t> rim;
  for (std::uint32_t v = 0; v < side.size(); ++v)
    if (side[v] == 3) rim.push_back(v);
  return rim;
}

std::vector<std::uint32_t> rimLoop(const std::vector<std::uint32_t>& indices, const std::vector<bool>& inside) {
  // The rim's edges: those of an inside triangle not shared with another inside triangle (the
  // directed edge's reverse is another's).
  std::map<Edge, int> uses;
  for (std::size_t t = 0; t < inside.size() && 3 * t + 2 < indices.size(); ++t)
    if (inside[t])
      for (std::size_t k = 0; k < 3; ++k) ++uses[edgeOf(indices[3 * t + k], indices[3 * t + (k + 1) % 3])];
  std::map<std::uint32_t, std::vector<std::uint32_t>> next;
  for (const auto& [e, n] : uses)
    if (n == 1) next[e.first].push_back(e.second), next[e.second].push_back(e.first);
  for (const auto& [v, ends] : next)
    if (ends.size() != 2) return {};
  std::vector<std::uint32_t> longest;
  std::set<std::uint32_t> walked;
  for (const auto& [start, ends] : next) {
    if (walked.count(start)) continue;
    std::vector<std::uint32_t> loop{start};
    walked.insert(start);
    for (std::uint32_t previous = start, at = ends.front(); at != start;) {
      loop.push_back(at);
      walked.insert(at);
      const auto& n = next[at];
      const std::uint32_t onward = n.front() != previous ? n.front() : n.back();
      previous = at;
      at = onward;
    }
    if (loop.size() > longest.size()) longest = std::move(loop);
  }
  return longest;
}

void addEyeOpening(const std::vector<glm::vec3>& rim, const std::vector<glm::vec3>& eyes,
                   const std::vector<std::uint32_t>& corners, const std::vector<std::uint32_t>& triangles,
                   std::vector<glm::vec3>& bounds) {
  bounds.insert(bounds.end(), rim.begin(), rim.end());
  if (corners.empty()) return;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (std::uint32_t v : corners) lo = glm::min(lo, eyes[v]), hi = glm::max(hi, eyes[v]);
  const glm::vec3 centre = (lo + hi) * 0.5f;
  bounds.push_back(centre);
  glm::vec3 mean(0);
  for (const glm::vec3& p : rim) mean += glm::normalize(p - centre);
  const float meanLength = glm::length(mean);
  bool inFront = rim.size() >= 3 && meanLength > 1e-6f;
  const glm::vec3 forward = inFront ? mean / meanLength : glm::vec3(0, 0, 1);
  for (const glm::vec3& p : rim) inFront = inFront && glm::dot(glm::normalize(p - centre), forward) > 0.05f;
  if (!inFront) {
    for (std::uint32_t v : corners) bounds.push_back(eyes[v]);
    return;
  }
  // Seen from the centre, straight lines through it onto the plane across `forward` (the
  // gnomonic projection: great circles become lines, a triangle in front of the centre a
  // triangle), the rim is a polygon; a triangle reaches into the cone when its picture there
  // meets the polygon. Behind the centre's plane across `forward` nothing is in the cone (every
  // direction through the rim is in front), so a triangle is first cut to its part in front.
  const glm::vec3 across =
      glm::normalize(glm::cross(forward, std::fabs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
  const glm::vec3 up = glm::cross(forward, across);
  const float nearPlane = 1e-4f * glm::distance(lo, hi);
  using Point = glm::vec2;
  auto onPlane = [&](const glm::vec3& d) { return Point(glm::dot(d, across), glm::dot(d, up)) / glm::dot(d, forward); };
  std::vector<Point> polygon;
  Point polygonLo(1e30f), polygonHi(-1e30f);
  for (const glm::vec3& p : rim) {
    polygon.push_back(onPlane(p - centre));
    polygonLo = glm::min(polygonLo, polygon.back()), polygonHi = glm::max(polygonHi, polygon.back());
  }
  auto inside = [](const std::vector<Point>& shape, Point q) {  // even–odd, a ray toward +u
    bool in = false;
    for (std::size_t k = 0, j = shape.size() - 1; k < shape.size(); j = k++)
      if ((shape[k].y > q.y) != (shape[j].y > q.y) &&
          q.x < shape[k].x + (q.y - shape[k].y) * (shape[j].x - shape[k].x) / (shape[j].y - shape[k].y))
        in = !in;
    return in;
  };
  auto cross2 = [](Point a, Point b) { return a.x * b.y - a.y * b.x; };
  auto segmentsMeet = [&](Point a, Point b, Point c, Point d) {
    const float d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a), d3 = cross2(d - c, a - c),
                d4 = cross2(d - c, b - c);
    return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0);
  };
  std::vector<Point> piece;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    // the triangle's part in front of the centre, on the plane
    piece.clear();
    for (std::size_t k = 0; k < 3; ++k) {
      const glm::vec3 a = eyes[triangles[t + k]] - centre, b = eyes[triangles[t + (k + 1) % 3]] - centre;
      const float alongA = glm::dot(a, forward) - nearPlane, alongB = glm::dot(b, forward) - nearPlane;
      if (alongA > 0) piece.push_back(onPlane(a));
      if ((alongA > 0) != (alongB > 0)) piece.push_back(onPlane(a + (b - a) * (alongA / (alongA - alongB))));
    }
    if (piece.size() < 3) continue;
    Point pieceLo(1e30f), pieceHi(-1e30f);
    for (Point q : piece) pieceLo = glm::min(pieceLo, q), pieceHi = glm::max(pieceHi, q);
    if (pieceHi.x < polygonLo.x || pieceLo.x > polygonHi.x || pieceHi.y < polygonLo.y || pieceLo.y > polygonHi.y)
      continue;
    bool meets = std::any_of(piece.begin(), piece.end(), [&](Point q) { return inside(polygon, q); }) ||
                 inside(piece, polygon.front());
    for (std::size_t k = 0, j = piece.size() - 1; k < piece.size() && !meets; j = k++)
      for (std::size_t m = 0, n = polygon.size() - 1; m < polygon.size() && !meets; n = m++)
        meets = segmentsMeet(piece[j], piece[k], polygon[n], polygon[m]);
    if (meets)
      for (std::size_t k = 0; k < 3; ++k) bounds.push_back(eyes[triangles[t + k]]);
  }
}

}  // namespace kouxing::render
