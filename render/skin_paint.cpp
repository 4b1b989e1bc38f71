// Skin paint from geometry (no texture image): the vermilion between borders drawn from the rig's
// inner contours and its P1/P2 heights (a Cupid's bow, a soft edge), the meeting line of
// the lips, eyebrows as a band over each eye shaped after average adult brows (medial head,
// arch at about two thirds of the length, thinning tail), a lash line around each eye opening,
// and a tint of smooth noise plus the usual flush of cheeks, nose and lips and a cooler beard
// area. The proportions are in eyeball radii and mouth widths, so any head scales.
#include "render/skin_paint.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <unordered_map>

namespace kouxing::render {
namespace {

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// Value noise on a unit lattice (deterministic: an integer hash, no random state).
float latticeValue(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u ^
                    static_cast<std::uint32_t>(z) * 83492791u;
  h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
  return static_cast<float>(h & 0xffffu) / 65535.0f;
}
struct Polyline {
  std::vector<float> us, vs;
  float at(float u) const { return muscle::polylineHeightAt(us, vs, u); }
};
Polyline contour(const muscle::Mesh& cage, const std::vector<std::uint32_t>& vertices) {
  Polyline line;
  for (auto v : vertices) line.us.push_back(cage.positions[v].x), line.vs.push_back(cage.positions[v].y);
  return line;
}

struct Eye {
  glm::vec3 centre{0};
  float radius = 0;
};
// The two eyeballs of the eye mesh, split at the midline.
std::vector<Eye> findEyes(const muscle::Mesh& eyes) {
  std::vector<Eye> out;
  for (float side : {1.0f, -1.0f}) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const auto& p : eyes.positions)
      if (p.x * side > 0) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo.x > hi.x) continue;
    Eye e;
    e.centre = (lo + hi) * 0.5f;
    e.radius = (hi.y - lo.y) * 0.5f;
    if (e.radius > 0) out.push_back(e);
  }
  return out;
}

// Eyebrow hair density at p over `eye`: the brow runs from above the inner corner of the eye
// (0) to beyond its outer corner (1), its lower edge rising to an arch and falling to the tail.
float browDensity(glm::vec3 p, const Eye& eye) {
  const float side = eye.centre.x > 0 ? 1.0f : -1.0f, r = eye.radius;
  if (p.z < eye.centre.z) return 0;
  const float t = (side * (p.x - eye.centre.x) + 1.05f * r) / (2.55f * r);
  if (t < -0.1f || t > 1.1f) return 0;
  const float tc = std::clamp(t, 0.0f, 1.0f);
  const float lower = eye.centre.y + r * (1.15f + 0.38f * std::sin(static_cast<float>(M_PI) * std::pow(tc, 0.75f)));
  const float thickness = r * (0.62f - 0.38f * tc);
  const float v = (p.y - lower) / thickness;  // 0 at the lower edge, 1 at the upper
  const float across = smoothstep(-0.15f, 0.12f, v) * (1 - smoothstep(0.85f, 1.1f, v));
  const float along = smoothstep(-0.1f, 0.06f, t) * (1 - smoothstep(0.82f, 1.06f, t));
  // hair grows in strands: streaks along the brow, denser at its head
  const float streaks = valueNoise(glm::vec3(p.x, p.y * 0.25f, p.z) * (1.0f / (0.06f * r)));
  return std::clamp(across * along * (0.95f + 0.45f * streaks) * (1.15f - 0.3f * tc), 0.0f, 1.0f);
}

// The lash line: the lid margins, where the skin near the eyeball's front half turns in toward
// it (its normal leaves the eyeball's radial direction; on the lids it follows it), heavier on
// the upper lid.
float lashDensity(glm::vec3 p, glm::vec3 normal, const Eye& eye) {
  const glm::vec3 d = p - eye.centre;
  if (d.z < 0.35f * eye.radius) return 0;
  const float gap = glm::length(d) - eye.radius;
  const float mm = eye.radius / 12.0f;  // a millimetre: an adult eyeball's radius is about 12 mm
  const float upper = d.y > -0.1f * eye.radius ? 1.0f : 0.35f;
  const float turning = 1 - smoothstep(0.35f, 0.8f, glm::dot(normal, glm::normalize(d)));
  return upper * turning * (1 - smoothstep(1.0f * mm, 2.5f * mm, gap)) * smoothstep(-2.0f * mm, 0.0f, gap);
}

// The lids' margins: the skin within about a millimetre of the eyeball's front half where it
// turns in toward it, upper and lower alike (their moist inner rims and the tear line).
float marginDensity(glm::vec3 p, glm::vec3 normal, const Eye& eye) {
  const glm::vec3 d = p - eye.centre;
  if (d.z < 0.35f * eye.radius) return 0;
  const float gap = glm::length(d) - eye.radius;
  const float mm = eye.radius / 12.0f;
  const float turning = 1 - smoothstep(0.2f, 0.7f, glm::dot(normal, glm::normalize(d)));
  return turning * (1 - smoothstep(0.5f * mm, 1.5f * mm, gap)) * smoothstep(-1.5f * mm, 0.0f, gap);
}

}  // namespace

float valueNoise(glm::vec3 p) {
  const glm::vec3 cell = glm::floor(p), f = p - cell, s = f * f * (3.0f - 2.0f * f);
  const int x = static_cast<int>(cell.x), y = static_cast<int>(cell.y), z = static_cast<int>(cell.z);
  float corners[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) corners[i][j][k] = latticeValue(x + i, y + j, z + k);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float x00 = lerp(corners[0][0][0], corners[1][0][0], s.x), x10 = lerp(corners[0][1][0], corners[1][1][0], s.x);
  const float x01 = lerp(corners[0][0][1], corners[1][0][1], s.x), x11 = lerp(corners[0][1][1], corners[1][1][1], s.x);
  return lerp(lerp(x00, x10, s.y), lerp(x01, x11, s.y), s.z);
}

namespace {
constexpr int kLayerShiftU = 37, kLayerShiftV = 17;
std::uint8_t detailPlaneByte(int u, int v, int field) {
  const int m = kDetailPlane - 1;  // a power of two: the table wraps
  return static_cast<std::uint8_t>(std::lround(255 * latticeValue((u & m) + kDetailPlane * field, v & m, 0)));
}
}  // namespace

float detailNoise(glm::vec3 p, int field) {
  const glm::vec3 cell = glm::floor(p), f = p - cell, s = f * f * (3.0f - 2.0f * f);
  const int x = static_cast<int>(cell.x), y = static_cast<int>(cell.y), z = static_cast<int>(cell.z);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  auto layer = [&](int k) {  // the lattice's layer z + k, mixed across the cell
    const int u = x + kLayerShiftU * (z + k), v = y + kLayerShiftV * (z + k);
    auto at = [&](int i, int j) { return detailPlaneByte(u + i, v + j, field) / 255.0f; };
    return lerp(lerp(at(0, 0), at(1, 0), s.x), lerp(at(0, 1), at(1, 1), s.x), s.y);
  };
  return lerp(layer(0), layer(1), s.z);
}

std::vector<std::uint8_t> detailPlaneTexels() {
  constexpr int n = kDetailPlane;
  std::vector<std::uint8_t> texels(std::size_t{4} * n * n);
  std::size_t at = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u)
      for (int field = 0; field < 2; ++field) {
        texels[at++] = detailPlaneByte(u, v, field);
        texels[at++] = detailPlaneByte(u + kLayerShiftU, v + kLayerShiftV, field);
      }
  return texels;
}

std::vector<float> cavityOcclusion(const muscle::Mesh& skin, const MouthRegion& mouth) {
  // A 1.5 mm height field of the front-most surface is enough (no ray casting); surfaces
  // outside the mouth (the nostrils, under the chin) are left alone.
  constexpr float kCell = 0.0015f;
  std::unordered_map<std::int64_t, float> front;
  auto key = [](int i, int j) { return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j); };
  for (const auto& p : skin.positions) {
    const int i = static_cast<int>(std::floor(p.x / kCell)), j = static_cast<int>(std::floor(p.y / kCell));
    auto [it, inserted] = front.emplace(key(i, j), p.z);
    if (!inserted) it->second = std::max(it->second, p.z);
  }
  std::vector<float> out(skin.positions.size(), 0.0f);
  for (std::size_t v = 0; v < skin.positions.size(); ++v) {
    const auto& p = skin.positions[v];
    if (std::fabs(p.x - mouth.centre.x) > mouth.halfWidth || std::fabs(p.y - mouth.centre.y) > mouth.halfHeight ||
        p.z < mouth.centre.z - mouth.depth)
      continue;
    const int i = static_cast<int>(std::floor(p.x / kCell)), j = static_cast<int>(std::floor(p.y / kCell));
    float top = p.z;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        if (auto it = front.find(key(i + di, j + dj)); it != front.end()) top = std::max(top, it->second);
    // Surfaces that face the viewer count only well behind the front (the back of the cavity),
    // not where the face merely slopes away within a cell or two.
    const bool facing = v < skin.normals.size() && skin.normals[v].z > 0.5f;
    const float start = facing ? 0.008f : 0.003f;
    out[v] = smoothstep(0.0f, 1.0f, (top - p.z - start) / 0.008f);
  }
  return out;
}

SkinPaint paintSkin(const muscle::Mesh& rest, const muscle::Mesh& restCage, const muscle::FaceRig* rig,
                    const muscle::Mesh& eyes) {
  SkinPaint paint;
  const std::size_t n = rest.positions.size();
  paint.marks.assign(n, glm::vec4(0));
  paint.tint.assign(n, glm::vec3(1));
  paint.marks2.assign(n, glm::vec4(0, 0, 0.4f, 0));
  const std::vector<Eye> eyeballs = findEyes(eyes);

  glm::vec3 mouth(0, -0.05f, 0.1f);
  float width = 0.05f, halfWidth = 0.025f, upperHeight = 0, lowerHeight = 0;
  Polyline upperInner, lowerInner;
  if (rig) {
    mouth = rig->mouth.p3Centre;
    width = rig->mouthWidth;
    halfWidth = 0.5f * std::fabs(restCage.positions[rig->mouth.p0LeftCorner].x -
                                 restCage.positions[rig->mouth.p4RightCorner].x);
    upperInner = contour(restCage, rig->mouth.upperInner);
    lowerInner = contour(restCage, rig->mouth.lowerInner);
    // Vermilion heights at the midline: the rig's P1 and P2, kept within adult norms (upper
    // 8–9 mm and lower 9.5–10.5 mm against a 50–54 mm mouth, Farkas' anthropometry: 0.16–0.17
    // and 0.18–0.20 of the width), allowing fuller lips up to 0.20 and 0.24.
    upperHeight = std::clamp(restCage.positions[rig->mouth.p1UpperLipTop].y - mouth.y, 0.14f * width, 0.20f * width);
    lowerHeight = std::clamp(mouth.y - restCage.positions[rig->mouth.p2LowerLipBottom].y, 0.16f * width, 0.24f * width);
  }
  paint.cavity = cavityOcclusion(rest, rig ? MouthRegion{mouth, 0.7f * width, 0.45f * width, 1.6f * width}
                                           : MouthRegion{glm::vec3(0, -0.05f, 0.1f), 0.03f, 0.03f, 0.1f});
  const float mm = width / 50.0f;  // a millimetre on a 50 mm mouth, in metres
  for (std::size_t v = 0; v < n; ++v) {
    const glm::vec3 p = rest.positions[v];
    glm::vec4& m = paint.marks[v];
    if (rig && p.z > mouth.z - 30 * mm) {
      // across the mouth, fading out just past the corners
      const float across = 1 - smoothstep(halfWidth + 0.5f * mm, halfWidth + 3.0f * mm, std::fabs(p.x - mouth.x));
      // The borders: the upper one in a Cupid's bow (peaks at a quarter of the half-width, a
      // dip at the philtrum), both falling to the corners.
      const float t = std::min(1.0f, std::fabs(p.x - mouth.x) / halfWidth);
      const float meet = 0.5f * (upperInner.at(p.x) + lowerInner.at(p.x));
      const float bow = std::pow(1 - t * t, 0.65f) * (1 + 0.10f * std::exp(-std::pow((t - 0.27f) / 0.16f, 2.0f)) -
                                                      0.05f * std::exp(-std::pow(t / 0.08f, 2.0f)));
      const float upperBorder = meet + upperHeight * bow, lowerBorder = meet - lowerHeight * std::pow(1 - t * t, 0.5f);
      const float border = 1.3f * mm;  // the soft edge of the vermilion
      const float below = smoothstep(upperBorder + border, upperBorder - border, p.y);
      const float above = smoothstep(lowerBorder - border, lowerBorder + border, p.y);
      m.x = across * below * above;
      const float dy = (p.y - meet) / (0.6f * mm);
      m.y = across * std::exp(-dy * dy) * (p.z > mouth.z - 4 * mm ? 1.0f : 0.0f);
    }
    glm::vec4& m2 = paint.marks2[v];
    for (const Eye& e : eyeballs) {
      m.z = std::max(m.z, browDensity(p, e));
      m.w = std::max(m.w, lashDensity(p, rest.normals[v], e));
      m2.x = std::max(m2.x, marginDensity(p, rest.normals[v], e));
    }
    // Tint: blotches of a few centimetres and finer mottling, a flush on the cheeks, the nose
    // and around the lips, a cooler and darker beard area (upper lip, chin, jaw).
    const float coarse = valueNoise(p * (1.0f / (12 * mm))) - 0.5f, fine = valueNoise(p * (1.0f / (2.5f * mm))) - 0.5f;
    glm::vec3 tint(1.0f + 0.07f * coarse + 0.035f * fine);
    auto bump = [&](glm::vec3 c, glm::vec3 radii) {
      const glm::vec3 d = (p - c) / radii;
      return std::exp(-glm::dot(d, d));
    };
    float flush = 0;
    if (!eyeballs.empty()) {
      for (const Eye& e : eyeballs)
        flush += bump(glm::vec3(e.centre.x * 1.1f, mouth.y + 0.45f * (e.centre.y - mouth.y), p.z),
                      glm::vec3(18 * mm, 14 * mm, 1e3f));
      const float noseY = mouth.y + 0.55f * (eyeballs.front().centre.y - mouth.y);
      flush += 0.6f * bump(glm::vec3(0, noseY, p.z), glm::vec3(9 * mm, 10 * mm, 1e3f)) * (p.z > mouth.z ? 1.0f : 0.0f);
    }
    tint *= glm::mix(glm::vec3(1), glm::vec3(1.04f, 0.93f, 0.92f), std::min(1.0f, flush));
    if (!eyeballs.empty()) {
      // the sheen: more on the forehead and down the nose (the T-zone), less on the cheeks
      const float eyesY = eyeballs.front().centre.y;
      const float tZone = std::max(bump(glm::vec3(0, eyesY + 32 * mm, p.z), glm::vec3(34 * mm, 18 * mm, 1e3f)),
                                   bump(glm::vec3(0, 0.5f * (eyesY + mouth.y), p.z), glm::vec3(7 * mm, 22 * mm, 1e3f)));
      m2.z = (0.35f + 0.65f * tZone) * (p.z > mouth.z - 40 * mm ? 1.0f : 0.6f);
    }
    const float beard = bump(glm::vec3(0, mouth.y - 8 * mm, mouth.z), glm::vec3(32 * mm, 26 * mm, 40 * mm)) *
                        (1 - m.x) * (p.z > mouth.z - 40 * mm ? 1.0f : 0.0f);
    tint *= glm::mix(glm::vec3(1), glm::vec3(0.94f, 0.95f, 0.98f), beard);
    paint.tint[v] = tint;
  }
  const std::vector<float> shown = fineDetailShown(paint);
  for (std::size_t v = 0; v < n; ++v) paint.marks2[v].w = shown[v];
  return paint;
}

std::vector<float> fineDetailShown(const SkinPaint& paint) {
  std::vector<float> shown(paint.marks.size());
  for (std::size_t v = 0; v < shown.size(); ++v)
    shown[v] = (1 - paint.marks[v].x) * (1 - paint.marks2[v].x) * (1 - paint.marks2[v].y) *
               (v < paint.cavity.size() && paint.cavity[v] > 0.01f ? 0.0f : 1.0f);
  return shown;
}

}  // namespace kouxing::render
