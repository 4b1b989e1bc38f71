// Deriving a FaceRig from the mouth landmarks.
//
// Muscles: Waters' (1987) standard muscle table (MODELS.md §1.4) gives the zygomatic major and
// the depressor anguli oris relative to the mouth corner in units where the mouth is 3.14 wide;
// we scale those offsets by this head's mouth width and mirror them for the other side (Waters'
// face has its left at −x, ours at +x). The muscles the table lacks for speech (risorius,
// buccinator, levator labii superioris on the upper lip, depressor labii inferioris, mentalis)
// are placed by the anatomy they are named for, with the same proportions [proposal]; zone
// angles follow the table's (zygomatic 45°, depressor 65°); fall-off radii are our own (below).
// The sphincter ellipse is 1.6 × the lip ellipse: the orbicularis ring's contraction (lip_radial,
// face_model.cpp) acts fully inside the lips and fades to 0 at this ellipse. The jaw pivots sit
// in front of the ears, about 2 cm inside the skin: the temporomandibular joints [proposal: an
// anatomical approximation, to be tuned on the mesh].
#include "muscle/rig.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <map>

namespace kouxing::muscle {
namespace {

constexpr float kWatersMouthWidth = 3.14f;  // corners at x = ±1.57 in Waters' face units

std::uint32_t nearest(const Mesh& m, const glm::vec3& p) {
  std::uint32_t best = 0;
  float d = 1e30f;
  for (std::uint32_t i = 0; i < m.positions.size(); ++i)
    if (float e = glm::distance(m.positions[i], p); e < d) d = e, best = i;
  return best;
}

// The vermilion border above (or below) the inner contour at x: the first front-facing vertex,
// moving away from the slit, that lies 2.5 mm behind the lip's most protruding point so far.
std::uint32_t outerPointAt(const Mesh& skin, float x, float slitY, float frontZ, bool above, std::uint32_t fallback,
                           float band = 0.0015f) {
  std::vector<std::uint32_t> column;
  for (std::uint32_t i = 0; i < skin.positions.size(); ++i) {
    const auto& p = skin.positions[i];
    if (std::fabs(p.x - x) > band || p.z < frontZ - 0.025f || std::fabs(p.y - slitY) > 0.03f) continue;
    if (i < skin.normals.size() && skin.normals[i].z < 0.2f) continue;  // inner (mucosal) surfaces
    if (above ? p.y > slitY : p.y < slitY) column.push_back(i);
  }
  std::sort(column.begin(), column.end(), [&](auto a, auto b) {
    return above ? skin.positions[a].y < skin.positions[b].y : skin.positions[a].y > skin.positions[b].y;
  });
  float front = -1e30f;
  for (auto v : column) {
    front = std::max(front, skin.positions[v].z);
    if (skin.positions[v].z < front - 0.0025f) return v;
  }
  // A sparse column (coarse mesh): look wider before giving up.
  if (band < 0.005f) return outerPointAt(skin, x, slitY, frontZ, above, fallback, band * 2);
  return column.empty() ? fallback : column.back();
}

// Piecewise-linear y of a contour (ordered by decreasing x) at x.
float contourY(const Mesh& skin, const std::vector<std::uint32_t>& contour, float x) {
  for (std::size_t i = 1; i < contour.size(); ++i) {
    const glm::vec3 a = skin.positions[contour[i - 1]], b = skin.positions[contour[i]];
    if ((x <= a.x && x >= b.x) || (x >= a.x && x <= b.x)) {
      const float t = a.x == b.x ? 0.5f : (x - a.x) / (b.x - a.x);
      return a.y + t * (b.y - a.y);
    }
  }
  return skin.positions[contour.front()].y;
}

}  // namespace

FaceRig deriveRig(const Mesh& skin, const MouthLandmarks& mouth) {
  FaceRig rig;
  rig.source =
      "kouxing deriveRig: landmarks from the geometry (muscle/landmarks.cpp); muscles from Waters (1987) "
      "scaled to the mouth width, with the speech muscles Waters lacks placed by anatomy (muscle/rig.cpp)";
  rig.vertexCount = skin.positions.size();
  rig.mouth = mouth;
  const glm::vec3 p0 = skin.positions[mouth.p0LeftCorner], p4 = skin.positions[mouth.p4RightCorner];
  const glm::vec3 p1 = skin.positions[mouth.p1UpperLipTop], p2 = skin.positions[mouth.p2LowerLipBottom];
  const glm::vec3 p3 = mouth.p3Centre;
  const float width = glm::distance(p0, p4);
  rig.mouthWidth = width;
  const float unit = width / kWatersMouthWidth;  // one Waters unit in metres
  const float midX = p3.x;

  // Outer contours at eleven positions across the mouth, corners included.
  constexpr int kColumns = 11;
  rig.upperOuter.push_back(mouth.p0LeftCorner);
  rig.lowerOuter.push_back(mouth.p0LeftCorner);
  for (int k = 1; k < kColumns - 1; ++k) {
    const float x = p0.x + (p4.x - p0.x) * static_cast<float>(k) / (kColumns - 1);
    const bool middle = k == kColumns / 2;
    const float slitY = contourY(skin, mouth.upperInner, x);
    rig.upperOuter.push_back(middle ? mouth.p1UpperLipTop
                                    : outerPointAt(skin, x, slitY, p3.z, true, mouth.p1UpperLipTop));
    rig.lowerOuter.push_back(
        middle ? mouth.p2LowerLipBottom
               : outerPointAt(skin, x, contourY(skin, mouth.lowerInner, x), p3.z, false, mouth.p2LowerLipBottom));
  }
  rig.upperOuter.push_back(mouth.p4RightCorner);
  rig.lowerOuter.push_back(mouth.p4RightCorner);

  // Lip tags: the vertices inside the lip ellipse of MODELS.md §2.2 (two half-ellipses through
  // the corners and P1 or P2, grown by 15 % to take in the rims) and in front of a plane 12 mm
  // behind the slit. Each belongs to the lip whose contours (inner and outer, corners left
  // out) are nearer along the skin: the slit keeps the lips apart on the surface, and inside
  // the mouth each lip's lining is reached from its own rim. (Heights alone cannot split them:
  // MakeHuman's inner contours cross in y.)
  {
    const glm::vec3 ex = glm::normalize(p0 - p4);
    const glm::vec3 ey = glm::normalize((p1 - p2) - glm::dot(p1 - p2, ex) * ex);
    const float a = width / 2, bU = glm::dot(p1 - p3, ey), bL = glm::dot(p3 - p2, ey);
    constexpr float kGrow = 1.15f;
    const std::size_t n = skin.positions.size();
    std::vector<char> region(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
      const auto& p = skin.positions[i];
      if (p.z < p3.z - 0.012f) continue;
      const float u = glm::dot(p - p3, ex), v = glm::dot(p - p3, ey);
      const float b = std::max(v >= 0 ? bU : bL, 1e-4f);
      region[i] = (u / a) * (u / a) + (v / b) * (v / b) <= kGrow * kGrow;
    }
    std::vector<std::vector<std::uint32_t>> next(n);
    for (std::size_t t = 0; t + 2 < skin.indices.size(); t += 3)
      for (int k = 0; k < 3; ++k) {
        const auto x = skin.indices[t + k], y = skin.indices[t + (k + 1) % 3];
        if (region[x] && region[y]) next[x].push_back(y), next[y].push_back(x);
      }
    std::vector<float> dist(n, std::numeric_limits<float>::infinity());
    std::vector<char> label(n, 0);  // 1 upper, 2 lower
    std::multimap<float, std::uint32_t> queue;
    auto seed = [&](const std::vector<std::uint32_t>& contour, char l) {
      for (std::size_t i = 1; i + 1 < contour.size(); ++i) {
        const auto v = contour[i];
        if (!region[v] || v == mouth.p0LeftCorner || v == mouth.p4RightCorner) continue;
        dist[v] = 0;
        label[v] = l;
        queue.emplace(0.0f, v);
      }
    };
    seed(mouth.upperInner, 1);
    seed(rig.upperOuter, 1);
    seed(mouth.lowerInner, 2);
    seed(rig.lowerOuter, 2);
    while (!queue.empty()) {
      auto [d, v] = *queue.begin();
      queue.erase(queue.begin());
      if (d > dist[v]) continue;
      for (auto u : next[v]) {
        const float nd = d + glm::distance(skin.positions[v], skin.positions[u]);
        if (nd < dist[u]) {
          dist[u] = nd;
          label[u] = label[v];
          queue.emplace(nd, u);
        }
      }
    }
    // the corners belong to both lips: neither tag (the jaw moves them by half)
    label[mouth.p0LeftCorner] = label[mouth.p4RightCorner] = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      if (label[i] == 1)
        rig.upperLip.push_back(i);
      else if (label[i] == 2)
        rig.lowerLip.push_back(i);
  }

  // Jaw pivots: in front of the ears. The ears are the skin's lateral extremes between the
  // mouth's height and 8 cm above it, behind the face.
  float earX = 0, earY = 0, earFrontZ = -1e30f;
  int earCount = 0;
  float maxX = 0;
  for (const auto& p : skin.positions)
    if (p.y > p3.y - 0.01f && p.y < p3.y + 0.08f && p.z < p3.z - 0.05f) maxX = std::max(maxX, p.x - midX);
  for (const auto& p : skin.positions)
    if (p.x - midX > 0.85f * maxX && p.y > p3.y - 0.01f && p.y < p3.y + 0.08f && p.z < p3.z - 0.05f) {
      earX += p.x - midX, earY += p.y, ++earCount;
      earFrontZ = std::max(earFrontZ, p.z);
    }
  if (earCount == 0) throw NoMouthFound("deriveRig: no ears found to place the jaw joints");
  earX /= earCount;
  earY /= earCount;
  rig.jawPivotLeft = glm::vec3(midX + earX - 0.02f, earY - 0.005f, earFrontZ + 0.01f);
  rig.jawPivotRight = glm::vec3(midX - earX + 0.02f, earY - 0.005f, earFrontZ + 0.01f);

  // Muscles: offsets in Waters units from a reference point, for the face's left side.
  const float upperLipY = (p1.y + p3.y) / 2, lowerLipY = (p2.y + p3.y) / 2;
  const glm::vec3 upperLipPoint(midX + 0.3f * (p0.x - midX), upperLipY, p3.z);
  const glm::vec3 lowerLipPoint(midX + 0.3f * (p0.x - midX), lowerLipY, p3.z);
  // Fall-off: Waters' table starts the fall-off 0.1 units from the bone (fs), which puts a
  // muscle's largest pull next to its attachment and leaves the insertion (a mouth corner)
  // with a quarter of it. Here the radial factor rises from the bone to the insertion
  // (Rs = 0.95 × the muscle's length) and falls to 0 `reach` mouth widths past it, so that the
  // skin the muscle is named for moves most, as in the anatomy [proposal; MODELS.md §1.2 form].
  auto place = [&](const std::string& name, glm::vec3 reference, glm::vec3 headOffset, glm::vec3 tailOffset, float zone,
                   float reach, float side) {
    LinearMuscle m;
    m.name = name;
    auto toHead = [&](glm::vec3 o) { return glm::vec3(o.x * side, o.y, o.z) * unit; };
    glm::vec3 ref = reference;
    if (side < 0) ref.x = 2 * midX - ref.x;
    m.headVertex = nearest(skin, ref + toHead(headOffset));
    m.head = skin.positions[m.headVertex];
    m.tail = ref + toHead(tailOffset);
    m.zoneDegrees = zone;
    const float length = glm::distance(m.head, m.tail);
    m.falloffStart = 0.95f * length;
    m.falloffEnd = length + reach * width;
    m.contraction = rig.amplitudes.muscleContraction;
    rig.muscles.push_back(m);
  };
  for (float side : {1.0f, -1.0f}) {
    const std::string s = side > 0 ? "_l" : "_r";
    // Waters' table, relative to its mouth corner (−1.57, −2.221, 7.82), x mirrored.
    place("zygomatic_major" + s, p0, {0, 0, 0}, {2.235f, 3.089f, -1.22f}, 45, 0.45f, side);
    place("depressor_anguli" + s, p0, {0, 0, 0.205f}, {0.989f, -2.056f, -2.674f}, 65, 0.45f, side);
    // Speech muscles by anatomy [proposal]: risorius pulls the corner sideways and a little
    // back; buccinator straight back against the teeth; levator labii superioris raises the
    // upper lip from below the eye; depressor labii inferioris lowers the lower lip toward the
    // chin.
    place("risorius" + s, p0, {0, 0, 0}, {2.6f, 0.15f, -1.9f}, 30, 0.5f, side);
    place("buccinator" + s, p0, {0, 0, 0}, {1.4f, 0.0f, -3.2f}, 35, 0.45f, side);
    place("levator_labii" + s, upperLipPoint, {0, 0, 0}, {0.36f, 1.87f, -0.8f}, 35, 0.35f, side);
    place("depressor_labii" + s, lowerLipPoint, {0, 0, 0}, {0.35f, -1.5f, -0.5f}, 40, 0.35f, side);
  }
  // Mentalis (one, on the midline): from the chin skin up and back to the mandible below the
  // incisors; it raises the chin and pushes the lower lip out.
  place("mentalis", glm::vec3(midX, p2.y, p2.z), {0, -0.35f, 0}, {0, 0.25f, -0.9f}, 40, 0.4f, 1.0f);

  rig.orbicularis = Sphincter{p3 - glm::vec3(0, 0, 0.005f), 0.8f * width, 0.8f * (p1.y - p2.y), 0.3f * width};

  rig.regions = WeightRegions{};  // the reaches measured on the default head (face_model.cpp)
  return rig;
}

}  // namespace kouxing::muscle
