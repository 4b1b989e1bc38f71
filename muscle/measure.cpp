#include "muscle/measure.h"

#include <algorithm>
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
  const glm::vec3 p0 = skin.positions[rig.mouth.p0LeftCorner], p4 = skin.positions[rig.mouth.p4RightCorner];
  across_ = glm::normalize(glm::vec3(p0.x - p4.x, p0.y - p4.y, 0));
  up_ = glm::vec3(-across_.y, across_.x, 0);
  restWidthMm_ = glm::distance(p0, p4) * 1000;
  const float halfWidth = glm::distance(p0, p4) / 2;
  for (auto v : rig.mouth.lowerInner)
    if (std::fabs(glm::dot(skin.positions[v] - rig.mouth.p3Centre, across_)) < halfWidth / 3)
      lowerLipEdge_.push_back(v);
  const Head& rest = model.rest();
  if (!rest.upperTeeth.positions.empty() && !rest.lowerTeeth.positions.empty()) {
    upperIncisor_ = incisalEdge(rest.upperTeeth, rig.mouth.p3Centre.y, midX);
    lowerIncisor_ = incisalEdge(rest.lowerTeeth, rig.mouth.p3Centre.y, midX);
    restJaw_ = glm::distance(rest.upperTeeth.positions[upperIncisor_], rest.lowerTeeth.positions[lowerIncisor_]);
    // the incisal edges of the upper incisors: within a third of the half width of the
    // midline, the vertices within 1 mm of the lowest and 1.5 mm of the front-most there
    const auto& t = rest.upperTeeth.positions;
    float lowest = 1e30f, front = -1e30f;
    for (const auto& p : t)
      if (std::fabs(p.x - midX) < halfWidth / 3) lowest = std::min(lowest, p.y), front = std::max(front, p.z);
    for (std::uint32_t v = 0; v < t.size(); ++v)
      if (std::fabs(t[v].x - midX) < halfWidth / 3 && t[v].y < lowest + 0.001f && t[v].z > front - 0.0015f)
        upperIncisalEdge_.push_back(v);
  }
}

LipMeasures LipMeter::measure(const Head& posed) const {
  const Mesh& rest = model_.rest().skin;
  const auto& p = posed.skin.positions;
  const FaceRig& rig = model_.rig();
  LipMeasures m;
  m.apertureMm = glm::dot(p[upperMargin_] - p[lowerMargin_], up_) * 1000;
  m.widthMm = glm::distance(p[rig.mouth.p0LeftCorner], p[rig.mouth.p4RightCorner]) * 1000;
  m.protrusionUpperMm = (p[upperFront_].z - rest.positions[upperFront_].z) * 1000;
  m.protrusionLowerMm = (p[lowerFront_].z - rest.positions[lowerFront_].z) * 1000;
  if (!posed.upperTeeth.positions.empty() && !posed.lowerTeeth.positions.empty())
    m.jawMm = (glm::distance(posed.upperTeeth.positions[upperIncisor_], posed.lowerTeeth.positions[lowerIncisor_]) -
               restJaw_) *
              1000;
  // The gap between the inner contours, in the front view, at every contour vertex of either lip.
  auto project = [&](const std::vector<std::uint32_t>& contour, std::vector<float>& us, std::vector<float>& vs) {
    for (auto v : contour) us.push_back(glm::dot(p[v], across_) * 1000), vs.push_back(glm::dot(p[v], up_) * 1000);
  };
  std::vector<float> upperU, upperV, lowerU, lowerV;
  project(rig.mouth.upperInner, upperU, upperV);
  project(rig.mouth.lowerInner, lowerU, lowerV);
  std::vector<std::pair<float, float>> gaps;  // (across, gap) at every contour vertex of either lip
  auto scan = [&](const std::vector<float>& us, const std::vector<float>& vs, const std::vector<float>& otherU,
                  const std::vector<float>& otherV, float side) {
    for (std::size_t k = 1; k + 1 < us.size(); ++k) {
      const float gap = side * (vs[k] - polylineHeightAt(otherU, otherV, us[k]));
      m.largestGapMm = std::max(m.largestGapMm, gap);
      gaps.emplace_back(us[k], gap);
    }
  };
  scan(upperU, upperV, lowerU, lowerV, 1.0f);
  scan(lowerU, lowerV, upperU, upperV, -1.0f);
  // The opening around the midline: from the sample nearest the middle outward while the lips
  // are more than kSealGapMm apart, the ends interpolated where the gap crosses it.
  std::sort(gaps.begin(), gaps.end());
  const float middle = glm::dot(rig.mouth.p3Centre, across_) * 1000;
  std::size_t centre = 0;
  for (std::size_t k = 1; k < gaps.size(); ++k)
    if (std::fabs(gaps[k].first - middle) < std::fabs(gaps[centre].first - middle)) centre = k;
  if (!gaps.empty() && gaps[centre].second > kSealGapMm) {
    auto edge = [&](int step) {
      std::size_t k = centre;
      while (true) {
        const std::size_t next = k + step;
        if (next >= gaps.size()) return gaps[k].first;
        if (gaps[next].second <= kSealGapMm) {
          const float t = (gaps[k].second - kSealGapMm) / (gaps[k].second - gaps[next].second);
          return gaps[k].first + t * (gaps[next].first - gaps[k].first);
        }
        k = next;
      }
    };
    m.innerWidthMm = edge(1) - edge(-1);
  }
  if (!upperIncisalEdge_.empty()) {
    float nearest = 1e30f;
    for (auto v : lowerLipEdge_)
      for (auto t : upperIncisalEdge_) nearest = std::min(nearest, glm::distance(p[v], posed.upperTeeth.positions[t]));
    m.lipTeethMm = nearest * 1000;
  }
  return m;
}

}  // namespace kouxing::muscle
