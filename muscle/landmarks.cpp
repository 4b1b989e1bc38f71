// Mouth landmarks from geometry.
//
// 1. The nose tip is the front-most vertex; the mouth lies in a box below it.
// 2. An orthographic depth buffer of the skin seen from the front (0.25 mm cells) tells which
//    vertices are visible from the front and which are hidden behind other surface: the mouth
//    cavity is the hidden part of the box.
// 3. The rim of the mouth slit is the visible vertices with an edge to a hidden cavity vertex.
//    The corners are its extremes in x; rim vertices above the slit's mean line form the upper
//    inner contour, those below the lower.
// 4. P1 and P2, the top of the upper lip and the bottom of the lower lip on the midline, are
//    taken where the midline profile, moving away from the slit, has fallen 2.5 mm behind the
//    lip's most protruding point: the vermilion border is where the lip's bulge turns into the
//    philtrum above and the mentolabial fold below. P3 is the middle of the slit on the midline.
#include "muscle/landmarks.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <set>

namespace kouxing::muscle {
namespace {

constexpr float kCell = 0.00025f;

struct DepthBuffer {
  float x0, y0;
  int w, h;
  std::vector<float> z;
  float at(float x, float y) const {
    const int i = static_cast<int>((x - x0) / kCell), j = static_cast<int>((y - y0) / kCell);
    if (i < 0 || j < 0 || i >= w || j >= h) return -std::numeric_limits<float>::infinity();
    return z[static_cast<std::size_t>(j) * w + i];
  }
};

DepthBuffer rasterise(const Mesh& m, glm::vec3 lo, glm::vec3 hi) {
  // Cells on a fixed grid (multiples of kCell), so that any box sees the same depths.
  lo.x = std::floor(lo.x / kCell) * kCell;
  lo.y = std::floor(lo.y / kCell) * kCell;
  DepthBuffer d{
      lo.x, lo.y, static_cast<int>((hi.x - lo.x) / kCell) + 1, static_cast<int>((hi.y - lo.y) / kCell) + 1, {}};
  d.z.assign(static_cast<std::size_t>(d.w) * d.h, -std::numeric_limits<float>::infinity());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const float minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
    const float minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
    if (maxX < lo.x || minX > hi.x || maxY < lo.y || minY > hi.y) continue;
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::fabs(area) < 1e-14f) continue;
    const int i0 = std::max(0, static_cast<int>((minX - lo.x) / kCell)),
              i1 = std::min(d.w - 1, static_cast<int>((maxX - lo.x) / kCell));
    const int j0 = std::max(0, static_cast<int>((minY - lo.y) / kCell)),
              j1 = std::min(d.h - 1, static_cast<int>((maxY - lo.y) / kCell));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const float x = lo.x + (i + 0.5f) * kCell, y = lo.y + (j + 0.5f) * kCell;
        const float w0 = ((b.x - x) * (c.y - y) - (c.x - x) * (b.y - y)) / area;
        const float w1 = ((c.x - x) * (a.y - y) - (a.x - x) * (c.y - y)) / area;
        const float w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        float& cell = d.z[static_cast<std::size_t>(j) * d.w + i];
        cell = std::max(cell, w0 * a.z + w1 * b.z + w2 * c.z);
      }
  }
  return d;
}

// Shortest distances along mesh edges from `source`, over vertices that are inside the box
// and not hidden.
template <typename InBox>
std::vector<float> surfaceDistances(const Mesh& m, std::uint32_t source, const std::vector<char>& hidden, InBox inBox) {
  std::vector<std::vector<std::uint32_t>> next(m.positions.size());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const auto a = m.indices[t + k], b = m.indices[t + (k + 1) % 3];
      next[a].push_back(b);
      next[b].push_back(a);
    }
  std::vector<float> dist(m.positions.size(), std::numeric_limits<float>::infinity());
  std::multimap<float, std::uint32_t> queue;
  dist[source] = 0;
  queue.emplace(0.0f, source);
  while (!queue.empty()) {
    auto [d, v] = *queue.begin();
    queue.erase(queue.begin());
    if (d > dist[v]) continue;
    for (auto u : next[v]) {
      if (hidden[u] || !inBox(m.positions[u])) continue;
      const float nd = d + glm::distance(m.positions[v], m.positions[u]);
      if (nd < dist[u]) {
        dist[u] = nd;
        queue.emplace(nd, u);
      }
    }
  }
  return dist;
}

}  // namespace

namespace {

struct Search {
  float midX;
  glm::vec3 lo, hi;
  bool inBox(const glm::vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

std::uint32_t nearestVertex(const Mesh& m, const glm::vec3& p) {
  std::uint32_t best = 0;
  float bestDistance = std::numeric_limits<float>::infinity();
  for (std::uint32_t i = 0; i < m.positions.size(); ++i)
    if (float d = glm::distance(m.positions[i], p); d < bestDistance) bestDistance = d, best = i;
  return best;
}

// Steps 2–4 of the file comment inside the search box; `marked` overrides what it gives.
MouthLandmarks findIn(const Mesh& skin, const Search& box, const MarkedMouthPoints* marked) {
  auto inBox = [&](const glm::vec3& p) { return box.inBox(p); };
  const DepthBuffer depth = rasterise(skin, box.lo, box.hi);
  constexpr float kHiddenBy = 0.001f;  // hidden: another surface lies 1 mm or more in front
  std::vector<char> hidden(skin.positions.size(), 0);
  for (std::size_t i = 0; i < skin.positions.size(); ++i) {
    const auto& p = skin.positions[i];
    if (inBox(p)) hidden[i] = depth.at(p.x, p.y) > p.z + kHiddenBy;
  }
  const float halfWidth = (box.hi.x - box.lo.x) / 2 - 0.005f;
  // Rim: visible vertices next to a hidden one, in the middle of the box (not its sides).
  std::set<std::uint32_t> rim;
  for (std::size_t t = 0; t + 2 < skin.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const auto a = skin.indices[t + k], b = skin.indices[t + (k + 1) % 3];
      for (auto [v, u] : {std::pair{a, b}, std::pair{b, a}})
        if (inBox(skin.positions[v]) && !hidden[v] && hidden[u] &&
            std::fabs(skin.positions[v].x - box.midX) < halfWidth)
          rim.insert(v);
    }
  // Keep the rim that runs across the midline: the mouth slit (nostrils and folds are elsewhere).
  std::vector<std::uint32_t> slit;
  float slitY = 0;
  {
    std::vector<std::uint32_t> midline;
    for (auto v : rim)
      if (std::fabs(skin.positions[v].x - box.midX) < 0.004f) midline.push_back(v);
    if (midline.size() < 2) throw NoMouthFound("findMouthLandmarks: no mouth opening crosses the midline");
    // the slit is the frontmost pair of rim vertices on the midline
    std::sort(midline.begin(), midline.end(),
              [&](auto a, auto b) { return skin.positions[a].z > skin.positions[b].z; });
    slitY = (skin.positions[midline[0]].y + skin.positions[midline[1]].y) * 0.5f;
    for (auto v : rim)
      if (std::fabs(skin.positions[v].y - slitY) < 0.012f) slit.push_back(v);
  }
  if (slit.size() < 6) throw NoMouthFound("findMouthLandmarks: the mouth opening is too small to find its corners");

  // Midline profile of visible vertices above and below the slit.
  auto midlineVertex = [&](bool above) {
    std::vector<std::uint32_t> profile;
    for (std::uint32_t i = 0; i < skin.positions.size(); ++i) {
      const auto& p = skin.positions[i];
      if (std::fabs(p.x - box.midX) < 0.0015f && inBox(p) && !hidden[i] && (above ? p.y > slitY : p.y < slitY))
        profile.push_back(i);
    }
    std::sort(profile.begin(), profile.end(), [&](auto a, auto b) {
      return above ? skin.positions[a].y < skin.positions[b].y : skin.positions[a].y > skin.positions[b].y;
    });
    if (profile.empty()) throw NoMouthFound("findMouthLandmarks: no lip on the midline");
    float front = -1e9f;
    std::uint32_t chosen = profile.back();
    for (auto v : profile) {
      front = std::max(front, skin.positions[v].z);
      if (skin.positions[v].z < front - 0.0025f) {
        chosen = v;
        break;
      }
    }
    return chosen;
  };
  MouthLandmarks m;
  auto byX = [&](auto a, auto b) { return skin.positions[a].x > skin.positions[b].x; };  // left (+x) first
  std::sort(slit.begin(), slit.end(), byX);
  if (marked) {
    // The marked points win; the right corner mirrors the left across the midline.
    m.p0LeftCorner = nearestVertex(skin, marked->p0LeftCorner);
    m.p1UpperLipTop = nearestVertex(skin, marked->p1UpperLipTop);
    m.p2LowerLipBottom = nearestVertex(skin, marked->p2LowerLipBottom);
    glm::vec3 mirrored = skin.positions[m.p0LeftCorner];
    mirrored.x = 2 * box.midX - mirrored.x;
    m.p4RightCorner = nearestVertex(skin, mirrored);
    // the slit between the corners only
    const float left = skin.positions[m.p0LeftCorner].x, right = skin.positions[m.p4RightCorner].x;
    std::erase_if(slit, [&](auto v) {
      return v == m.p0LeftCorner || v == m.p4RightCorner || skin.positions[v].x > left || skin.positions[v].x < right;
    });
    slit.insert(slit.begin(), m.p0LeftCorner);
    slit.push_back(m.p4RightCorner);
  } else {
    m.p1UpperLipTop = midlineVertex(true);
    m.p2LowerLipBottom = midlineVertex(false);
    m.p0LeftCorner = slit.front();
    m.p4RightCorner = slit.back();
  }
  // The lips touch only at the corners, so over the visible surface a rim vertex is nearer
  // (along the skin) to the lip it belongs to: upper if nearer to P1 than to P2.
  const auto fromUpper = surfaceDistances(skin, m.p1UpperLipTop, hidden, inBox);
  const auto fromLower = surfaceDistances(skin, m.p2LowerLipBottom, hidden, inBox);
  for (auto v : slit) {
    if (v == m.p0LeftCorner || v == m.p4RightCorner) continue;
    (fromUpper[v] < fromLower[v] ? m.upperInner : m.lowerInner).push_back(v);
  }
  m.upperInner.insert(m.upperInner.begin(), m.p0LeftCorner);
  m.upperInner.push_back(m.p4RightCorner);
  m.lowerInner.insert(m.lowerInner.begin(), m.p0LeftCorner);
  m.lowerInner.push_back(m.p4RightCorner);
  if (m.upperInner.size() < 3 || m.lowerInner.size() < 3)
    throw NoMouthFound("findMouthLandmarks: the lips are not separated (no upper and lower inner contour)");
  // P3: the centre of the slit on the midline, between the inner contours' midline vertices.
  auto nearestToMidline = [&](const std::vector<std::uint32_t>& contour) {
    return *std::min_element(contour.begin() + 1, contour.end() - 1, [&](auto a, auto b) {
      return std::fabs(skin.positions[a].x - box.midX) < std::fabs(skin.positions[b].x - box.midX);
    });
  };
  m.p3Centre = (skin.positions[nearestToMidline(m.upperInner)] + skin.positions[nearestToMidline(m.lowerInner)]) * 0.5f;
  return m;
}

}  // namespace

MouthLandmarks findMouthLandmarks(const Mesh& skin) {
  if (skin.positions.empty() || skin.indices.size() < 3) throw NoMouthFound("findMouthLandmarks: the mesh is empty");
  std::size_t nose = 0;
  for (std::size_t i = 0; i < skin.positions.size(); ++i)
    if (skin.positions[i].z > skin.positions[nose].z) nose = i;
  const glm::vec3 tip = skin.positions[nose];
  // The mouth box: 1.2–7 cm below the nose tip, 4 cm either side, 4 cm deep.
  const Search box{tip.x, glm::vec3(tip.x - 0.04f, tip.y - 0.07f, tip.z - 0.04f),
                   glm::vec3(tip.x + 0.04f, tip.y - 0.012f, tip.z + 0.01f)};
  return findIn(skin, box, nullptr);
}

MouthLandmarks findMouthLandmarks(const Mesh& skin, const MarkedMouthPoints& marked) {
  if (skin.positions.empty() || skin.indices.size() < 3) throw NoMouthFound("findMouthLandmarks: the mesh is empty");
  const float midX = (marked.p1UpperLipTop.x + marked.p2LowerLipBottom.x) / 2;
  // A box as roomy as the automatic one: the lips' surface paths around the corners must fit.
  const float half = std::fabs(marked.p0LeftCorner.x - midX) + 0.018f;
  const float front = std::max(marked.p1UpperLipTop.z, marked.p2LowerLipBottom.z);
  const Search box{midX, glm::vec3(midX - half, marked.p2LowerLipBottom.y - 0.02f, front - 0.05f),
                   glm::vec3(midX + half, marked.p1UpperLipTop.y + 0.008f, front + 0.01f)};
  return findIn(skin, box, &marked);
}

}  // namespace kouxing::muscle
