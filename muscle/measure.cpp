#include "muscle/measure.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace kouxing::muscle {
namespace {

std::uint32_t nearestToMidline(const Mesh& skin, const std::vector<std::uint32_t>& contour, float midX) {
  std::uint32_t best = contour[1];
  for (std::size_t i = 1; i + 1 < contour.size(); ++i)
    if (std::fabs(skin.positions[contour[i]].x - midX) < std::fabs(skin.positions[best].x - midX)) best = contour[i];
  return best;
}

// The tag vertex within 2 mm of the midline that lies farthest forward.
std::uint32_t frontMost(const Mesh& skin, const std::vector<std::uint32_t>& tags, float midX) {
  std::uint32_t best = tags.front();
  float bestZ = -1e30f;
  for (auto v : tags)
    if (std::fabs(skin.positions[v].x - midX) < 0.002f && skin.positions[v].z > bestZ)
      bestZ = skin.positions[v].z, best = v;
  return best;
}

// The incisal edge on the midline: of the front-most vertices (within 1 mm of the front),
// the one nearest the slit.
std::uint32_t incisalEdge(const Mesh& teeth, float slitY, float midX) {
  float front = -1e30f;
  for (const auto& p : teeth.positions)
    if (std::fabs(p.x - midX) < 0.006f) front = std::max(front, p.z);
  std::uint32_t best = 0;
  float bestDy = 1e30f;
  for (std::uint32_t v = 0; v < teeth.positions.size(); ++v) {
    const auto& p = teeth.positions[v];
    if (std::fabs(p.x - midX) > 0.006f || p.z < front - 0.001f) continue;
    if (float dy = std::fabs(p.y - slitY); dy < bestDy) bestDy = dy, best = v;
  }
  return best;
}

}  // namespace

LipMeter::LipMeter(const FaceModel& model) : model_(model) {
  const Mesh& skin = model.rest().skin;
  const FaceRig& rig = model.rig();
  const float midX = rig.mouth.p3Centre.x;
  upperMargin_ = nearestToMidline(skin, rig.mouth.upperInner, midX);
  lowerMargin_ = nearestToMidline(skin, rig.mouth.lowerInner, midX);
  upperFront_ = frontMost(skin, rig.upperLip, midX);
  lowerFront_ = frontMost(skin, rig.lowerLip, midX);
  const Head& rest = model.rest();
  if (!rest.upperTeeth.positions.empty() && !rest.lowerTeeth.positions.empty()) {
    upperIncisor_ = incisalEdge(rest.upperTeeth, rig.mouth.p3Centre.y, midX);
    lowerIncisor_ = incisalEdge(rest.lowerTeeth, rig.mouth.p3Centre.y, midX);
    restJaw_ = glm::distance(rest.upperTeeth.positions[upperIncisor_], rest.lowerTeeth.positions[lowerIncisor_]);
  }
}

LipMeasures LipMeter::measure(const Head& posed) const {
  const Mesh& rest = model_.rest().skin;
  const auto& p = posed.skin.positions;
  const FaceRig& rig = model_.rig();
  const glm::vec3 ey =
      glm::normalize(rest.positions[rig.mouth.p1UpperLipTop] - rest.positions[rig.mouth.p2LowerLipBottom]);
  LipMeasures m;
  m.apertureMm = glm::dot(p[upperMargin_] - p[lowerMargin_], ey) * 1000;
  m.widthMm = glm::distance(p[rig.mouth.p0LeftCorner], p[rig.mouth.p4RightCorner]) * 1000;
  m.protrusionUpperMm = (p[upperFront_].z - rest.positions[upperFront_].z) * 1000;
  m.protrusionLowerMm = (p[lowerFront_].z - rest.positions[lowerFront_].z) * 1000;
  if (!posed.upperTeeth.positions.empty() && !posed.lowerTeeth.positions.empty())
    m.jawMm = (glm::distance(posed.upperTeeth.positions[upperIncisor_], posed.lowerTeeth.positions[lowerIncisor_]) -
               restJaw_) *
              1000;
  return m;
}

}  // namespace kouxing::muscle
