// Hair grown on a head (groom.h). Choices, and where their numbers come from:
//  - Placement is measured from the head itself: the eyes' opening (muscle/eyes.h: the pupils,
//    the fissure's corners and margins), the ears (the skin's widest points at the height of the
//    eyes) and the skin's shape round the head (a map of its radius in every direction from a
//    point inside it). The face table (assets/face.yaml) gives the brows' height, arch and extent
//    and the hairline's height above the brows, in millimetres.
//  - Brows: a band whose lower edge rises from the head to the arch and falls to the tail at the
//    head's height, thick at its head and body and thin at its tail; the hairs grow upward at the
//    head of the brow and turn to run toward the tail, those of the upper half slanting down and
//    those of the lower half up, so that they meet along the middle (the herringbone of real
//    brows); denser in the middle of the band. Lying within 15° of the skin.
//  - Lashes: on the lid margins, the upper ones 140 an eye, 5–10 mm long, curving
//    forward and up; the lower ones fewer, shorter and finer, curving forward and
//    down; both shorter, sparser and fanned outward toward the corners.
//  - Scalp: the hairline as a curve of height round the head (at the forehead the table's
//    forehead height above the brows, stepping back at the temples, down in front of the ears as
//    sideburns, over the ears, down to the nape); strands placed by area, flowing away from a
//    crown at the back of the top of the head, rising off the scalp and lying down at the style's
//    lift above it, never nearer the head's centre than the skin in their direction.
//  - Determinism: every random choice comes from a hash of the triangle or strand's index.
#include "render/groom.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <map>
#include <numbers>

namespace kouxing::render {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kMm = 0.001f;

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// A reproducible number in [0, 1) for (a, b): an integer hash, no random state.
float hashUnit(std::uint32_t a, std::uint32_t b) {
  std::uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u;
  h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
  return static_cast<float>(h >> 8) / 16777216.0f;
}

// Rays straight back (−Z) onto the surface, indexed by a grid over x and y: the front-most
// triangle a ray meets, and where in it.
class FrontRays {
 public:
  FrontRays(const muscle::Mesh& mesh, float cell) : mesh_(mesh), grid_(mesh, cell) {}
  struct Hit {
    bool found = false;
    std::uint32_t triangle = 0;
    glm::vec3 weights{0};
    float z = -std::numeric_limits<float>::infinity();
  };
  // The front-most triangle under (x, y) whose normal faces the front (z of the normal > 0).
  Hit at(float x, float y) const {
    Hit best;
    const auto& P = mesh_.positions;
    for (std::uint32_t first : grid_.at(x, y)) {
      const std::uint32_t t = first / 3;
      const glm::vec3 a = P[mesh_.indices[3 * t]], b = P[mesh_.indices[3 * t + 1]], c = P[mesh_.indices[3 * t + 2]];
      const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);  // > 0: facing +Z
      if (area <= 1e-14f) continue;
      const float w1 = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / area;
      const float w2 = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / area;
      const float w0 = 1 - w1 - w2;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const float z = w0 * a.z + w1 * b.z + w2 * c.z;
      if (z > best.z) best = {true, t, glm::vec3(w0, w1, w2), z};
    }
    return best;
  }

 private:
  const muscle::Mesh& mesh_;
  muscle::FrontGrid grid_;
};

// How far the skin reaches from a point inside the head, in every direction (azimuth about +Y
// from +Z, elevation): the largest distance of its vertices in each 2° cell, cells no vertex
// fell in taken from their neighbours. Strands kept beyond it stay outside the skin.
class RadiusMap {
 public:
  static constexpr int kAzimuths = 180, kElevations = 76;  // elevation −60° … 90°
  RadiusMap(const muscle::Mesh& mesh, glm::vec3 centre) : centre_(centre), radius_(kAzimuths * kElevations, 0.0f) {
    for (const auto& p : mesh.positions) {
      const glm::vec3 d = p - centre;
      const float length = glm::length(d);
      if (length <= 0) continue;
      float& r = radius_[index(d / length)];
      r = std::max(r, length);
    }
    // widen by one cell (a triangle between vertices of neighbouring cells), then fill the empty
    // cells from their neighbours until none is left (directions where the skin has no vertex:
    // down the neck, say)
    for (int pass = 0; pass < kAzimuths + kElevations; ++pass) {
      std::vector<float> was = radius_;
      bool empty = false;
      for (int e = 0; e < kElevations; ++e)
        for (int a = 0; a < kAzimuths; ++a) {
          float m = was[cell(a, e)];
          for (int de = -1; de <= 1; ++de)
            for (int da = -1; da <= 1; ++da)
              if (e + de >= 0 && e + de < kElevations)
                m = std::max(m, was[cell((a + da + kAzimuths) % kAzimuths, e + de)]);
          if (pass == 0 || radius_[cell(a, e)] == 0) radius_[cell(a, e)] = m;
          empty = empty || radius_[cell(a, e)] == 0;
        }
      if (!empty && pass > 0) break;
    }
  }
  glm::vec3 centre() const { return centre_; }
  float along(const glm::vec3& unit) const { return radius_[index(unit)]; }

 private:
  static int cell(int a, int e) { return e * kAzimuths + a; }
  static std::size_t index(const glm::vec3& u) {
    const float azimuth = std::atan2(u.x, u.z), elevation = std::asin(std::clamp(u.y, -1.0f, 1.0f));
    const int a = std::clamp(static_cast<int>((azimuth + kPi) / (2 * kPi) * kAzimuths), 0, kAzimuths - 1);
    const int e = std::clamp(static_cast<int>((elevation + kPi / 3) / (5 * kPi / 6) * kElevations), 0, kElevations - 1);
    return static_cast<std::size_t>(cell(a, e));
  }
  glm::vec3 centre_;
  std::vector<float> radius_;
};

// Points of a world-space polyline written into the frame of the root's triangle.
Strand rooted(const muscle::Mesh& surface, std::uint32_t triangle, glm::vec3 weights,
              const std::vector<glm::vec3>& world, StrandKind kind) {
  const auto& P = surface.positions;
  const auto& I = surface.indices;
  const StrandFrame f = strandFrame(P[I[3 * triangle]], P[I[3 * triangle + 1]], P[I[3 * triangle + 2]], weights);
  Strand s;
  s.triangle = triangle;
  s.weights = weights;
  s.kind = kind;
  for (const glm::vec3& w : world) {
    const glm::vec3 d = w - f.origin;
    s.points.emplace_back(glm::dot(d, f.tangent), glm::dot(d, f.bitangent), glm::dot(d, f.normal));
  }
  return s;
}

glm::vec3 triangleNormal(const muscle::Mesh& surface, std::uint32_t t) {
  const auto& P = surface.positions;
  const auto& I = surface.indices;
  return glm::normalize(glm::cross(P[I[3 * t + 1]] - P[I[3 * t]], P[I[3 * t + 2]] - P[I[3 * t]]));
}

// `direction` less its part along `normal`, made unit (or `fallback` where nothing is left).
glm::vec3 alongSurface(glm::vec3 direction, glm::vec3 normal, glm::vec3 fallback) {
  const glm::vec3 d = direction - glm::dot(direction, normal) * normal;
  return glm::length(d) > 1e-6f ? glm::normalize(d) : fallback;
}

// A curve from `root` leaving along `start` and bending, in the plane of `start` and `toward`,
// by `bend` radians in all: `segments` pieces of equal length.
std::vector<glm::vec3> bentCurve(glm::vec3 root, glm::vec3 start, glm::vec3 toward, float length, float bend,
                                 int segments) {
  std::vector<glm::vec3> points{root};
  const glm::vec3 side = glm::normalize(toward - glm::dot(toward, start) * start);
  for (int k = 1; k <= segments; ++k) {
    const float angle = bend * (float(k) - 0.5f) / float(segments);
    points.push_back(points.back() + (length / float(segments)) * (std::cos(angle) * start + std::sin(angle) * side));
  }
  return points;
}

// The points of a strand that would lie behind the face's front surface brought out before it by
// `clearance` (the brows and lashes lie on the skin and before the lids; a ray from the front
// finds the skin they would pass under).
void keepInFront(std::vector<glm::vec3>& points, const FrontRays& rays, float clearance) {
  for (std::size_t k = 1; k < points.size(); ++k) {
    const FrontRays::Hit hit = rays.at(points[k].x, points[k].y);
    if (hit.found) points[k].z = std::max(points[k].z, hit.z + clearance);
  }
}

struct EyeFrame {
  glm::vec3 pupil, centre;
  float inner = 0, outer = 0;  // x of the fissure's corners
  float temporal = 1;          // +1 for the left eye (+x): its outer corner lies toward +x
  const muscle::Eyeball* eye = nullptr;
};

std::vector<EyeFrame> eyeFrames(const muscle::EyeRegion& region) {
  std::vector<EyeFrame> out;
  if (!region.found()) return out;
  const auto openings = muscle::measureOpenings(region);
  for (int side = 0; side < 2; ++side) {
    const muscle::Eyeball& e = region.eyes[side];
    EyeFrame f;
    f.eye = &e;
    f.pupil = openings[side].pupil;
    f.centre = e.centre;
    f.temporal = side == 0 ? 1.0f : -1.0f;
    f.inner = side == 0 ? e.columnX.front() : e.columnX.back();
    f.outer = side == 0 ? e.columnX.back() : e.columnX.front();
    out.push_back(f);
  }
  return out;
}

float columnAt(const std::vector<float>& xs, const std::vector<float>& vs, float x) {
  return muscle::polylineHeightAt(xs, vs, x);
}

void growBrows(const muscle::Mesh& surface, const FrontRays& rays, const std::vector<EyeFrame>& eyes,
               const muscle::BrowTable& b, std::vector<Strand>& out) {
  for (std::size_t side = 0; side < eyes.size(); ++side) {
    const EyeFrame& e = eyes[side];
    const float width = std::fabs(e.outer - e.inner);
    const float head = e.inner - e.temporal * float(b.headBeforeCanthusMm) * kMm;
    const float tail = e.outer + e.temporal * float(b.tailBeyondCanthusMm) * kMm;
    const float length = std::fabs(tail - head);
    const float archU =
        std::clamp((float(b.archAlongEye) * width + float(b.headBeforeCanthusMm) * kMm) / length, 0.1f, 0.95f);
    auto uOf = [&](float x) { return e.temporal * (x - head) / length; };
    auto bump = [&](float u) {
      return u < archU ? std::sin(kPi / 2 * std::clamp(u / archU, 0.0f, 1.0f))
                       : std::cos(kPi / 2 * std::clamp((u - archU) / (1 - archU), 0.0f, 1.0f));
    };
    const float rise = float(b.archRiseMm) * kMm;
    const float base = e.pupil.y + float(b.lowerEdgeAbovePupilMm) * kMm - rise * bump(uOf(e.pupil.x));
    auto thickness = [&](float u) {
      const float body = float(b.thicknessMm) * kMm, thin = float(b.tailThicknessMm) * kMm;
      const float t = u < 0.45f ? body : body + (thin - body) * smoothstep(0.45f, 1.0f, u);
      return t * (0.5f + 0.5f * smoothstep(0.0f, 0.3f, u));  // the head lower than the arch, its end rounded
    };
    const int hairs = static_cast<int>(b.hairsPerSide);
    for (int k = 0, tries = 0; k < hairs && tries < hairs * 20; ++tries) {
      const auto key = static_cast<std::uint32_t>(side * 7919 + tries);
      const float u = hashUnit(key, 1), v = hashUnit(key, 2);
      // denser in the middle of the brow and of the band across it
      if (hashUnit(key, 3) > (0.45f + 0.55f * std::sin(kPi * u)) * (0.55f + 0.45f * std::sin(kPi * v))) continue;
      const float x = head + e.temporal * u * length;
      const float lower = base + rise * bump(u), y = lower + v * thickness(u);
      const FrontRays::Hit hit = rays.at(x, y);
      if (!hit.found) continue;
      ++k;
      const glm::vec3 root(x, y, hit.z), normal = triangleNormal(surface, hit.triangle);
      // the hair's way in the front view: up at the head of the brow, toward the tail beyond it,
      // the upper half slanting down and the lower up; the tail's a little down
      const float toTail = smoothstep(0.06f, 0.3f, u);
      float angle = (1 - toTail) * glm::radians(48.0f) + toTail * glm::radians(22.0f - 36.0f * v);
      angle -= smoothstep(0.75f, 1.0f, u) * glm::radians(12.0f);
      angle += (hashUnit(key, 4) - 0.5f) * glm::radians(18.0f);
      const glm::vec3 way = alongSurface(glm::vec3(e.temporal * std::cos(angle), std::sin(angle), 0), normal,
                                         glm::vec3(e.temporal, 0, 0));
      // short at the head (its hairs stay below the arch), longest in the body
      const float lengthMm = (1 - toTail) * 3.0f + toTail * (8.5f - 2.5f * smoothstep(0.7f, 1.0f, u));
      const float lift = glm::radians(14.0f);
      const glm::vec3 start = std::cos(lift) * way + std::sin(lift) * normal;
      // bending back toward the skin as it goes
      std::vector<glm::vec3> points =
          bentCurve(root - 0.0002f * normal, start, -normal, lengthMm * kMm * (0.85f + 0.3f * hashUnit(key, 5)),
                    glm::radians(22.0f), 2);
      keepInFront(points, rays, 0.00015f);
      Strand s = rooted(surface, hit.triangle, hit.weights, points, StrandKind::Brow);
      s.rootWidth = 0.15f * kMm, s.tipWidth = 0.05f * kMm;
      s.shade = 0.8f + 0.4f * hashUnit(key, 6);
      out.push_back(std::move(s));
    }
  }
}

void growLashes(const muscle::Mesh& surface, const FrontRays& rays, const std::vector<EyeFrame>& eyes,
                std::vector<Strand>& out) {
  for (std::size_t side = 0; side < eyes.size(); ++side) {
    const EyeFrame& e = eyes[side];
    const muscle::Eyeball& eye = *e.eye;
    for (int upper = 1; upper >= 0; --upper) {
      const int count = upper ? 140 : 60;
      for (int k = 0; k < count; ++k) {
        const auto key = static_cast<std::uint32_t>(side * 100003 + upper * 5003 + k);
        // along the margin from the inner corner (0) to the outer (1); none on the inner sixth
        // (the lacrimal part of the lid has none), jittered
        const float along = 0.16f + 0.84f * (float(k) + 0.2f + 0.6f * hashUnit(key, 1)) / float(count);
        const float x = e.inner + (e.outer - e.inner) * along;
        const float margin = upper ? columnAt(eye.columnX, eye.top, x) : columnAt(eye.columnX, eye.bottom, x);
        const float y = margin + (upper ? 0.45f : -0.35f) * kMm;
        const FrontRays::Hit hit = rays.at(x, y);
        if (!hit.found) continue;
        const glm::vec3 root(x, y, hit.z);
        const glm::vec3 forward = glm::normalize(root - eye.centre);
        const glm::vec3 up = glm::normalize(glm::vec3(0, upper ? 1 : -1, 0) -
                                            glm::dot(glm::vec3(0, upper ? 1 : -1, 0), forward) * forward);
        // longest a little temporal of the middle, shorter toward both corners; fanned outward there
        const float middle = 1 - std::pow(std::fabs(along - 0.6f) / 0.45f, 2.0f);
        const float lengthMm = upper ? 4.5f + 5.0f * std::max(0.0f, middle) : 2.5f + 3.0f * std::max(0.0f, middle);
        const float fan = glm::radians(28.0f) * smoothstep(0.6f, 1.0f, along) -
                          glm::radians(18.0f) * (1 - smoothstep(0.16f, 0.4f, along));
        const glm::vec3 outward = glm::vec3(e.temporal, 0, 0);
        // leaving the margin forward and a little down (up for the lower lashes), curling away
        glm::vec3 start = glm::normalize(forward * std::cos(fan) + outward * std::sin(fan) - 0.35f * up);
        const float jitter = (hashUnit(key, 2) - 0.5f) * glm::radians(14.0f);
        start = glm::normalize(start + jitter * up);
        std::vector<glm::vec3> points =
            bentCurve(root - 0.0002f * forward, start, up, lengthMm * kMm * (0.85f + 0.3f * hashUnit(key, 3)),
                      glm::radians(upper ? 70.0f : 40.0f), 3);
        keepInFront(points, rays, 0.0003f);
        Strand s = rooted(surface, hit.triangle, hit.weights, points, StrandKind::Lash);
        s.rootWidth = (upper ? 0.2f : 0.12f) * kMm, s.tipWidth = 0.03f * kMm;
        s.shade = 0.85f + 0.3f * hashUnit(key, 4);
        out.push_back(std::move(s));
      }
    }
  }
}

// The hairline: how high (m, from the eyes' level) the hair begins at each azimuth round the head
// (radians, 0 in front, π behind), for one side (the head is taken as mirror-symmetric).
struct Hairline {
  std::vector<float> azimuth, height;
  float at(float a) const { return muscle::polylineHeightAt(azimuth, height, std::fabs(a)); }
};

void growScalp(const muscle::Mesh& surface, const std::vector<EyeFrame>& eyes, const muscle::FaceTable& face,
               const HairStyle& style, Groom& groom) {
  groom.scalpCover.assign(surface.positions.size(), 0.0f);
  if (style.none() || eyes.size() < 2) return;
  const glm::vec3 pupils = (eyes[0].pupil + eyes[1].pupil) * 0.5f;
  // a point inside the head: midway across, at the eyes' height, halfway back from the face
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (const auto& p : surface.positions)
    if (p.y > pupils.y - 0.02f) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 centre(0.5f * (lo.x + hi.x), pupils.y + 0.01f, 0.5f * (lo.z + hi.z));
  const RadiusMap radius(surface, centre);
  // the ears: the skin's widest points near the eyes' height; their top and azimuth
  float earTop = pupils.y, earAzimuth = kPi / 2, widest = 0;
  for (const auto& p : surface.positions)
    if (std::fabs(p.y - pupils.y) < 0.05f) widest = std::max(widest, std::fabs(p.x - centre.x));
  {
    float sum = 0;
    int n = 0;
    for (const auto& p : surface.positions)
      if (std::fabs(p.y - pupils.y) < 0.06f && std::fabs(p.x - centre.x) > widest - 0.008f) {
        earTop = std::max(earTop, p.y);
        sum += std::atan2(std::fabs(p.x - centre.x), p.z - centre.z), ++n;
      }
    if (n > 0) earAzimuth = sum / float(n);
  }
  const muscle::HairlineTable& h = face.hairline;
  const float brows = float(face.brows.lowerEdgeAbovePupilMm) * kMm;
  const float front = brows + float(h.foreheadHeightMm) * kMm;  // the trichion, above the eyes
  const float ear = earTop - pupils.y + 0.006f;
  const float deg = kPi / 180;
  Hairline line;
  // (azimuth, height above the eyes)
  const std::pair<float, float> corners[] = {
      {0, front},
      {25 * deg, front - 0.002f},
      {40 * deg, front - 0.002f + float(h.templeRecessMm) * kMm},
      {earAzimuth - 33 * deg, 0.028f},
      {earAzimuth - 20 * deg, -float(h.sideburnBelowEyeMm) * kMm},
      {earAzimuth - 13 * deg, -float(h.sideburnBelowEyeMm) * kMm},
      {earAzimuth - 9 * deg, ear},
      {earAzimuth + 14 * deg, ear},
      {earAzimuth + 32 * deg, -0.02f},
      {150 * deg, -float(h.napeBelowEyeMm) * kMm},
      {180 * deg, -float(h.napeBelowEyeMm) * kMm},
  };
  for (const auto& [a, y] : corners) line.azimuth.push_back(a), line.height.push_back(y);
  const float fade = 0.004f;  // the hairline thins over 4 mm
  auto cover = [&](const glm::vec3& p) {
    const glm::vec3 d = p - centre;
    return smoothstep(-fade, fade, (p.y - pupils.y) - line.at(std::atan2(d.x, d.z)));
  };
  for (std::size_t v = 0; v < surface.positions.size(); ++v) groom.scalpCover[v] = cover(surface.positions[v]);

  // roots by area, as many as the style asks for
  const auto& P = surface.positions;
  const auto& I = surface.indices;
  std::vector<float> weight(I.size() / 3);
  float total = 0;
  for (std::size_t t = 0; t < weight.size(); ++t) {
    const glm::vec3 a = P[I[3 * t]], b = P[I[3 * t + 1]], c = P[I[3 * t + 2]];
    // the locks grow where the hair is dense (the layer makes the hairline's wisps)
    weight[t] = 0.5f * glm::length(glm::cross(b - a, c - a)) * glm::smoothstep(0.85f, 1.0f, cover((a + b + c) / 3.0f));
    total += weight[t];
  }
  if (total <= 0) return;
  // Combed back: the hair runs from a point before the forehead over the top and down the back
  // and sides (the whorl of the crown lies under it), a little toward the head's right.
  const glm::vec3 crown = centre + glm::vec3(0.02f, front - 0.02f, 0.16f);
  // the layer: the skin under the hair, its triangles cut where the hair's cover falls to the
  // hairline's (so that its edge follows the hairline, not the triangles), let out by the lift
  // where the hair is dense
  {
    constexpr float kEdge = 0.1f;
    HairLayer& layer = groom.layer;
    const std::vector<float>& covered = groom.scalpCover;
    std::vector<std::uint32_t> frameOf(P.size(), 0);
    for (std::size_t t = 0; t < I.size() / 3; ++t)
      for (int k = 0; k < 3; ++k) frameOf[I[3 * t + k]] = static_cast<std::uint32_t>(t);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> made;  // (from, to) → layer vertex
    auto vertex = [&](std::uint32_t a, std::uint32_t b) {  // a alone, or where the edge ab crosses the edge value
      const auto key = a == b ? std::make_pair(a, a) : std::make_pair(std::min(a, b), std::max(a, b));
      if (auto it = made.find(key); it != made.end()) return it->second;
      const float t =
          key.first == key.second ? 0.0f : (covered[key.first] - kEdge) / (covered[key.first] - covered[key.second]);
      const float dense = key.first == key.second ? covered[key.first] : kEdge;
      const glm::vec3 rest = P[key.first] + t * (P[key.second] - P[key.first]);
      const std::uint32_t frame = frameOf[key.first];
      const StrandFrame f = strandFrame(P[I[3 * frame]], P[I[3 * frame + 1]], P[I[3 * frame + 2]], glm::vec3(1, 0, 0));
      const glm::vec3 way = alongSurface(rest - crown, f.normal, f.tangent);
      layer.from.push_back(key.first), layer.to.push_back(key.second), layer.along.push_back(t);
      layer.cover.push_back(dense);
      layer.lift.push_back(0.75f * float(style.liftMm) * kMm * std::sqrt(dense));
      layer.frameTriangle.push_back(frame);
      layer.flow.emplace_back(glm::dot(way, f.tangent), glm::dot(way, f.bitangent), glm::dot(way, f.normal));
      layer.rest.push_back(rest);
      return made[key] = static_cast<std::uint32_t>(layer.from.size() - 1);
    };
    for (std::size_t t = 0; t < I.size() / 3; ++t) {
      const std::uint32_t v[3] = {I[3 * t], I[3 * t + 1], I[3 * t + 2]};
      const bool in[3] = {covered[v[0]] > kEdge, covered[v[1]] > kEdge, covered[v[2]] > kEdge};
      const int count = in[0] + in[1] + in[2];
      if (count == 0) continue;
      if (count == 3) {
        for (auto x : v) layer.indices.push_back(vertex(x, x));
        continue;
      }
      int k = 0;  // the odd one out first, the winding kept
      while (in[k] != (count == 1)) ++k;
      const std::uint32_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
      const std::uint32_t ab = vertex(a, b), ac = vertex(a, c);
      if (count == 1)
        layer.indices.insert(layer.indices.end(), {vertex(a, a), ab, ac});
      else
        layer.indices.insert(layer.indices.end(), {ab, vertex(b, b), vertex(c, c), ab, vertex(c, c), ac});
    }
  }
  const float perArea = float(style.strands) / total;
  for (std::size_t t = 0; t < weight.size(); ++t) {
    const float expected = weight[t] * perArea;
    const int n = static_cast<int>(expected + hashUnit(static_cast<std::uint32_t>(t), 11));
    for (int k = 0; k < n; ++k) {
      const auto key = static_cast<std::uint32_t>(t * 16 + k);
      float w1 = hashUnit(key, 1), w2 = hashUnit(key, 2);
      if (w1 + w2 > 1) w1 = 1 - w1, w2 = 1 - w2;
      const glm::vec3 weights(1 - w1 - w2, w1, w2);
      const glm::vec3 root = weights.x * P[I[3 * t]] + weights.y * P[I[3 * t + 1]] + weights.z * P[I[3 * t + 2]];
      const glm::vec3 normal = triangleNormal(surface, static_cast<std::uint32_t>(t));
      glm::vec3 flow = alongSurface(root - crown, normal, glm::vec3(0, -1, 0));
      const float jitter = (hashUnit(key, 3) - 0.5f) * 0.5f;
      flow = alongSurface(flow + jitter * glm::cross(normal, flow), normal, flow);
      // the strand's length: the style's on the crown, its front length at the hairline in front,
      // its side length over the ears and the nape
      const glm::vec3 d = root - centre;
      const float az = std::fabs(std::atan2(d.x, d.z));
      const float frontness =
          (1 - smoothstep(30 * deg, 70 * deg, az)) * (1 - smoothstep(0.0f, 0.06f, (root.y - pupils.y) - front));
      const float sideness =
          smoothstep(60 * deg, 90 * deg, az) * (1 - smoothstep(0.0f, 0.05f, (root.y - pupils.y) - ear));
      float lengthMm = float(style.lengthMm);
      lengthMm += frontness * (float(style.frontLengthMm) - lengthMm);
      lengthMm += sideness * (float(style.sideLengthMm) - lengthMm);
      const float strandLength = lengthMm * kMm * (0.8f + 0.4f * hashUnit(key, 4));
      const float lift = float(style.liftMm) * kMm * (0.6f + 0.6f * hashUnit(key, 5)) * (1 - 0.5f * sideness);
      // marched along the head, rising off the scalp and lying down at `lift` above it
      constexpr int kSegments = 3;
      std::vector<glm::vec3> points{root - 0.0003f * normal};
      glm::vec3 at = root;
      for (int s = 1; s <= kSegments; ++s) {
        const float f = float(s) / kSegments;
        const glm::vec3 next = at + flow * (strandLength / kSegments);
        const glm::vec3 unit = glm::normalize(next - centre);
        // above the layer (0.75 of the lift) by up to a quarter of it
        const float height = lift * (1 - std::exp(-5.0f * f)) + 0.0008f + 0.25f * float(style.liftMm) * kMm * f;
        at = centre + unit * (radius.along(unit) + height);
        // the way on turns with the head's surface
        const glm::vec3 outward = glm::normalize(at - centre);
        flow = alongSurface(flow + 0.15f * glm::vec3(0, -1, 0) * sideness, outward, flow);
        // cut at the hairline: no lock hangs over the ears, the forehead or the neck
        if (s > 2 && (at.y - pupils.y) < line.at(std::atan2(outward.x, outward.z)) + 0.003f) break;
        points.push_back(at);
      }
      Strand strand = rooted(surface, static_cast<std::uint32_t>(t), weights, points, StrandKind::Scalp);
      strand.rootWidth = float(style.widthMm) * kMm, strand.tipWidth = 0.25f * strand.rootWidth;
      strand.shade = 0.75f + 0.5f * hashUnit(key, 6);
      groom.strands.push_back(std::move(strand));
    }
  }
}

}  // namespace

std::size_t Groom::count(StrandKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(strands.begin(), strands.end(), [kind](const Strand& s) { return s.kind == kind; }));
}

StrandFrame strandFrame(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& weights) {
  StrandFrame f;
  f.origin = weights.x * a + weights.y * b + weights.z * c;
  f.tangent = glm::normalize(b - a);
  f.normal = glm::normalize(glm::cross(b - a, c - a));
  f.bitangent = glm::cross(f.normal, f.tangent);
  return f;
}

Groom growHair(const muscle::Mesh& surface, const muscle::EyeRegion& eyes, const muscle::FaceTable& face,
               const HairStyle& style) {
  Groom groom;
  const std::vector<EyeFrame> frames = eyeFrames(eyes);
  growScalp(surface, frames, face, style, groom);
  if (!frames.empty()) {
    const FrontRays rays(surface, 0.002f);
    growBrows(surface, rays, frames, face.brows, groom.strands);
    growLashes(surface, rays, frames, groom.strands);
  }
  return groom;
}

void poseLayer(const HairLayer& layer, const muscle::Mesh& posed, std::vector<glm::vec3>& positions,
               std::vector<glm::vec3>& normals, std::vector<glm::vec3>& flow) {
  const auto& P = posed.positions;
  const auto& I = posed.indices;
  const std::size_t n = layer.size();
  positions.resize(n), normals.resize(n), flow.resize(n);
  const bool haveNormals = posed.normals.size() == P.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t a = layer.from[k], b = layer.to[k], t = layer.frameTriangle[k];
    const float w = layer.along[k];
    const glm::vec3 normal =
        haveNormals ? glm::normalize(posed.normals[a] + w * (posed.normals[b] - posed.normals[a])) : glm::vec3(0, 1, 0);
    positions[k] = P[a] + w * (P[b] - P[a]) + layer.lift[k] * normal;
    normals[k] = normal;
    const StrandFrame f = strandFrame(P[I[3 * t]], P[I[3 * t + 1]], P[I[3 * t + 2]], glm::vec3(1, 0, 0));
    const glm::vec3 q = layer.flow[k];
    flow[k] = q.x * f.tangent + q.y * f.bitangent + q.z * f.normal;
  }
}

void poseStrands(const Groom& groom, const muscle::Mesh& posed, std::vector<glm::vec3>& out,
                 std::vector<glm::vec3>* rootNormals) {
  out.clear();
  if (rootNormals) rootNormals->clear();
  const auto& P = posed.positions;
  const auto& I = posed.indices;
  for (const Strand& s : groom.strands) {
    const StrandFrame f =
        strandFrame(P[I[3 * s.triangle]], P[I[3 * s.triangle + 1]], P[I[3 * s.triangle + 2]], s.weights);
    for (const glm::vec3& q : s.points) out.push_back(f.origin + q.x * f.tangent + q.y * f.bitangent + q.z * f.normal);
    if (rootNormals) rootNormals->push_back(f.normal);
  }
}

}  // namespace kouxing::render
