// The skin's atlas and its baked pictures (render/skin_bake.h). sRGB encoding: IEC 61966-2-1's
// transfer function (the one glTF 2.0 names for base colour textures).
#include "render/skin_bake.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <initializer_list>

#include "kouxing/error.h"
#include "render/skin_paint.h"

namespace kouxing::render {
namespace {

// The six charts: the axis a chart's triangles face along, and the directions in space its
// picture's u (rightward) and v (downward) run, as seen from outside the head.
struct Chart {
  glm::vec3 facing, u, v;
};
constexpr std::array<Chart, 6> kCharts = {{
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},    // front
    {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // back
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},   // the head's left
    {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},   // the head's right
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},     // top (the front at the bottom of the chart)
    {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},   // under the chin
}};
constexpr int kColumns = 3, kRows = 2;
constexpr int kMarginTexels = 4;  // round each chart, filled by dilation against filtering's bleed

// The renderer's mottling and relief (render/shaders.cpp kDetailFragment), on the rest position.
float mottle(glm::vec3 p) {
  return (detailNoise(p / 0.0013f, 1) - 0.5f) * 0.08f + (detailNoise(p / 0.0025f + 7.1f, 0) - 0.5f) * 0.05f +
         (detailNoise(p / 0.006f + 2.7f, 1) - 0.5f) * 0.03f;
}
// The base colour picture multiplies the vertex colour: 1 / kUnmottled where there is no mottling,
// so that the brightest mottling (+16 %) stays within 0 … 1.
constexpr float kUnmottled = 1 / kMottleHeadroom;
constexpr float kReliefScaleM = 0.0015f, kReliefHeightM = 0.0001f;
float relief(glm::vec3 p) { return kReliefHeightM * detailNoise(p / kReliefScaleM + 3.3f, 0); }

std::uint8_t srgbByte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float e = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(e * 255));
}
std::uint8_t unitByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v * 0.5f + 0.5f, 0.0f, 1.0f) * 255));
}

int chartOf(glm::vec3 faceNormal) {
  int best = 0;
  float most = -2;
  for (int c = 0; c < 6; ++c)
    if (const float d = glm::dot(faceNormal, kCharts[c].facing); d > most) most = d, best = c;
  return best;
}

// Fills the empty texels round filled ones with their filled neighbours' mean, `rounds` times, in
// each of `images` (of one size, filled at the same texels).
void dilate(std::initializer_list<Image*> images, std::vector<std::uint8_t>& filled, int rounds) {
  const int w = (*images.begin())->width, h = (*images.begin())->height;
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::uint8_t> next = filled;
    for (Image* image : images) {
      std::vector<std::uint8_t> out = image->rgba;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          if (filled[y * w + x]) continue;
          int sum[4] = {0, 0, 0, 0}, n = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = x + dx, ny = y + dy;
              if (nx < 0 || ny < 0 || nx >= w || ny >= h || !filled[ny * w + nx]) continue;
              for (int k = 0; k < 4; ++k) sum[k] += image->rgba[4 * (ny * w + nx) + k];
              ++n;
            }
          if (!n) continue;
          for (int k = 0; k < 4; ++k) out[4 * (y * w + x) + k] = static_cast<std::uint8_t>(sum[k] / n);
          next[y * w + x] = 1;
        }
      image->rgba = std::move(out);
    }
    filled = std::move(next);
  }
}

}  // namespace

SkinAtlas bakeSkinAtlas(const muscle::Mesh& rest, const std::vector<float>& detail, int side) {
  const std::size_t n = rest.positions.size();
  if (side < 64 || side > 4096 || detail.size() != n || rest.normals.size() != n || rest.indices.size() % 3)
    throw Error(ErrorKind::Argument, "the skin's atlas: a mesh with normals and its detail, and 64 … 4096 texels");
  SkinAtlas atlas;

  // Each triangle's chart, and each (vertex, chart) pair's copy.
  const std::size_t triangles = rest.indices.size() / 3;
  std::vector<int> chart(triangles);
  std::vector<std::array<std::uint32_t, 6>> copyOf(n);
  for (auto& c : copyOf) c.fill(UINT32_MAX);
  std::vector<int> chartOfCopy;
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3 a = rest.positions[rest.indices[3 * t]], b = rest.positions[rest.indices[3 * t + 1]],
                    c = rest.positions[rest.indices[3 * t + 2]];
    const glm::vec3 normal = glm::cross(b - a, c - a);
    chart[t] = chartOf(glm::length(normal) > 0 ? glm::normalize(normal) : glm::vec3(0, 0, 1));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = rest.indices[3 * t + k];
      auto& copy = copyOf[v][static_cast<std::size_t>(chart[t])];
      if (copy == UINT32_MAX) {
        copy = static_cast<std::uint32_t>(atlas.source.size());
        atlas.source.push_back(v);
        chartOfCopy.push_back(chart[t]);
      }
      atlas.indices.push_back(copy);
    }
  }

  // One density for every chart: the largest that fits each chart's extent in its tile.
  std::array<glm::vec2, 6> low, high;
  low.fill(glm::vec2(1e30f));
  high.fill(glm::vec2(-1e30f));
  for (std::size_t k = 0; k < atlas.source.size(); ++k) {
    const Chart& c = kCharts[static_cast<std::size_t>(chartOfCopy[k])];
    const glm::vec3 p = rest.positions[atlas.source[k]];
    const glm::vec2 q(glm::dot(p, c.u), glm::dot(p, c.v));
    low[static_cast<std::size_t>(chartOfCopy[k])] = glm::min(low[static_cast<std::size_t>(chartOfCopy[k])], q);
    high[static_cast<std::size_t>(chartOfCopy[k])] = glm::max(high[static_cast<std::size_t>(chartOfCopy[k])], q);
  }
  const float tileW = static_cast<float>(side / kColumns - 2 * kMarginTexels),
              tileH = static_cast<float>(side / kRows - 2 * kMarginTexels);
  float metresPerTexel = 0;
  for (int c = 0; c < 6; ++c)
    if (high[c].x >= low[c].x)
      metresPerTexel = std::max({metresPerTexel, (high[c].x - low[c].x) / tileW, (high[c].y - low[c].y) / tileH});
  if (metresPerTexel <= 0) metresPerTexel = 1;
  auto texelOf = [&](int c, glm::vec3 p) {  // in texels, from the atlas's top left
    const glm::vec2 q(glm::dot(p, kCharts[static_cast<std::size_t>(c)].u),
                      glm::dot(p, kCharts[static_cast<std::size_t>(c)].v));
    const glm::vec2 origin(static_cast<float>((c % kColumns) * (side / kColumns) + kMarginTexels),
                           static_cast<float>((c / kColumns) * (side / kRows) + kMarginTexels));
    return origin + (q - low[static_cast<std::size_t>(c)]) / metresPerTexel;
  };
  for (std::size_t k = 0; k < atlas.source.size(); ++k) {
    const int c = chartOfCopy[k];
    atlas.uvs.push_back(texelOf(c, rest.positions[atlas.source[k]]) / static_cast<float>(side));
    // the tangent along u, in the surface; the bitangent (normal × tangent × w) against v, as
    // glTF's normal textures have +Y up the picture
    const glm::vec3 nrm = rest.normals[atlas.source[k]], u = kCharts[static_cast<std::size_t>(c)].u;
    glm::vec3 tangent = u - nrm * glm::dot(nrm, u);
    tangent = glm::length(tangent) > 1e-6f ? glm::normalize(tangent)
                                           : glm::normalize(glm::cross(nrm, glm::vec3(0, 1, 0)) + 1e-3f);
    const float w = glm::dot(glm::cross(nrm, tangent), -kCharts[static_cast<std::size_t>(c)].v) < 0 ? -1.0f : 1.0f;
    atlas.tangents.emplace_back(tangent, w);
  }

  // The pictures: every texel under a triangle, from its barycentric place in it.
  for (Image* image : {&atlas.baseColour, &atlas.normals}) {
    image->width = image->height = side;
    image->rgba.assign(static_cast<std::size_t>(side) * static_cast<std::size_t>(side) * 4, 0);
  }
  std::vector<std::uint8_t> filled(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), 0);
  // Where a chart's triangles overlap (a concave part: the nostrils, the ears, the mouth's cavity
  // behind the lips) the outermost keeps the texel; the others use its pattern (noise, so no one
  // sees it is another place's).
  std::vector<float> outermost(filled.size(), -1e30f);
  for (std::size_t t = 0; t < triangles; ++t) {
    std::array<glm::vec2, 3> q;
    std::array<std::uint32_t, 3> v;
    for (int k = 0; k < 3; ++k) {
      v[static_cast<std::size_t>(k)] = rest.indices[3 * t + static_cast<std::size_t>(k)];
      q[static_cast<std::size_t>(k)] =
          atlas.uvs[atlas.indices[3 * t + static_cast<std::size_t>(k)]] * static_cast<float>(side);
    }
    const float area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
    if (std::fabs(area) < 1e-9f) continue;
    const glm::vec2 lo = glm::min(q[0], glm::min(q[1], q[2])), hi = glm::max(q[0], glm::max(q[1], q[2]));
    const Chart& c = kCharts[static_cast<std::size_t>(chart[t])];
    for (int y = std::max(0, static_cast<int>(std::floor(lo.y))); y <= std::min(side - 1, static_cast<int>(hi.y)); ++y)
      for (int x = std::max(0, static_cast<int>(std::floor(lo.x))); x <= std::min(side - 1, static_cast<int>(hi.x));
           ++x) {
        const glm::vec2 s(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const float b1 = ((s.x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (s.y - q[0].y)) / area;
        const float b2 = ((q[1].x - q[0].x) * (s.y - q[0].y) - (s.x - q[0].x) * (q[1].y - q[0].y)) / area;
        const float b0 = 1 - b1 - b2;
        constexpr float kEdge = -1e-4f;  // texels on a shared edge belong to one side or the other
        if (b0 < kEdge || b1 < kEdge || b2 < kEdge) continue;
        const glm::vec3 p = b0 * rest.positions[v[0]] + b1 * rest.positions[v[1]] + b2 * rest.positions[v[2]];
        const glm::vec3 nrm =
            glm::normalize(b0 * rest.normals[v[0]] + b1 * rest.normals[v[1]] + b2 * rest.normals[v[2]]);
        const std::size_t at =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(side) + static_cast<std::size_t>(x);
        const float depth = glm::dot(p, c.facing);
        if (depth < outermost[at]) continue;
        outermost[at] = depth;
        const float shows = b0 * detail[v[0]] + b1 * detail[v[1]] + b2 * detail[v[2]];
        const float colour = kUnmottled * (1 + shows * mottle(p));
        // the relief's slope in the surface (central differences), tilting the normal
        constexpr float kStep = kReliefScaleM * 0.1f;
        glm::vec3 slope(relief(p + glm::vec3(kStep, 0, 0)) - relief(p - glm::vec3(kStep, 0, 0)),
                        relief(p + glm::vec3(0, kStep, 0)) - relief(p - glm::vec3(0, kStep, 0)),
                        relief(p + glm::vec3(0, 0, kStep)) - relief(p - glm::vec3(0, 0, kStep)));
        slope /= 2 * kStep;
        slope -= nrm * glm::dot(nrm, slope);
        const glm::vec3 bumped = glm::normalize(nrm - shows * slope);
        glm::vec3 tangent = c.u - nrm * glm::dot(nrm, c.u);
        tangent = glm::length(tangent) > 1e-6f ? glm::normalize(tangent) : glm::vec3(1, 0, 0);
        glm::vec3 bitangent = glm::cross(nrm, tangent);
        if (glm::dot(bitangent, -c.v) < 0) bitangent = -bitangent;
        std::uint8_t* rgb = &atlas.baseColour.rgba[4 * at];
        rgb[0] = rgb[1] = rgb[2] = srgbByte(colour), rgb[3] = 255;
        std::uint8_t* xyz = &atlas.normals.rgba[4 * at];
        xyz[0] = unitByte(glm::dot(bumped, tangent)), xyz[1] = unitByte(glm::dot(bumped, bitangent));
        xyz[2] = unitByte(glm::dot(bumped, nrm)), xyz[3] = 255;
        filled[at] = 1;
      }
  }
  dilate({&atlas.baseColour, &atlas.normals}, filled, kMarginTexels);
  // what no chart reaches: a flat normal, the colour of nothing (never sampled)
  for (std::size_t at = 0; at < filled.size(); ++at)
    if (!filled[at]) {
      std::uint8_t* xyz = &atlas.normals.rgba[4 * at];
      xyz[0] = 128, xyz[1] = 128, xyz[2] = 255, xyz[3] = 255;
      std::uint8_t* rgb = &atlas.baseColour.rgba[4 * at];
      rgb[0] = rgb[1] = rgb[2] = srgbByte(kUnmottled), rgb[3] = 255;
    }
  return atlas;
}

}  // namespace kouxing::render
