// The muscle core (see face_model.h). Sources and choices:
//  - Waters (1987) linear muscle in the normalised form of MODELS.md §1.2 (angular factor
//    cos(μ/Ω·π/2), radial factor rising inside Rs and falling to Rf), contraction toward the
//    bony attachment; the sphincter of §1.5 on an ellipse larger than the lips.
//  - Zhou & Wang (2008) eq. (1): the lip sub-movements D_Clo, D_Add, D_Ptr, D_Til as
//    displacement fields at α = 1, summed linearly. Resolutions of the paper's ambiguities,
//    after MODELS.md §2.2–2.6:
//      * mouth frame ex = unit(P0 − P4) (toward the face's own left), ey = unit(P1 − P2)
//        orthogonalised, ez = ex × ey (out of the face); a = W/2, b_u = (P1 − P3)·ey, b_l likewise;
//      * rotations about the lip's boundary arc (the lip ellipse through the corners and P1 or
//        P2) as small-angle displacements θ·(t × (P − B)), with the sign semantic: inward turns
//        the free margin toward the teeth, outward away;
//      * eq. (2)'s horizontal weight as the tent 1 − |u|/a (0 at the corners, 1 on the midline;
//        the printed d0/d4 has the same end points but stays near 0 until close to the middle);
//      * eq. (3)'s exponential made symmetric: w_P = (e^{d_c/m} − 1)/(e^{a/m} − 1), d_c the
//        distance from the nearer corner, m = a/2;
//      * tilt rotates about the half-size arc κ = 0.5 (largest distance from X on the midline).
//  - The jaw turns about the line through the temporomandibular joints with linear-blend
//    weights (1 on the lower lip and chin, 0 on the upper face, ½ at the corners), after the
//    lip fields have been added at the rest pose (MODELS.md §2.8: jaw, then the lips).
//  - Lip contact: closure measures the remaining gap between the inner contours after all of
//    this and closes it, pressing the lips a little past contact, so that b, p, m close at
//    any jaw opening.
#include "muscle/face_model.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace kouxing::muscle {
namespace {

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

}  // namespace

FaceModel::FaceModel(Head rest, FaceRig rig) : rest_(std::move(rest)), rig_(std::move(rig)) {
  const Mesh& skin = rest_.skin;
  const auto& P = skin.positions;
  const std::size_t n = P.size();
  const glm::vec3 p0 = P[rig_.mouth.p0LeftCorner], p4 = P[rig_.mouth.p4RightCorner];
  const glm::vec3 p1 = P[rig_.mouth.p1UpperLipTop], p2 = P[rig_.mouth.p2LowerLipBottom];
  const glm::vec3 p3 = rig_.mouth.p3Centre;
  const float W = rig_.mouthWidth;
  mouthX_ = glm::normalize(p0 - p4);
  mouthY_ = glm::normalize((p1 - p2) - glm::dot(p1 - p2, mouthX_) * mouthX_);
  mouthZ_ = glm::cross(mouthX_, mouthY_);
  const float a = W / 2;
  const float bU = glm::dot(p1 - p3, mouthY_), bL = glm::dot(p3 - p2, mouthY_);
  const Amplitudes& A = rig_.amplitudes;

  std::vector<char> upperTag(n, 0), lowerTag(n, 0);
  for (auto v : rig_.upperLip) upperTag[v] = 1;
  for (auto v : rig_.lowerLip) lowerTag[v] = 1;

  auto add = [&](Control c, std::uint32_t v, const glm::vec3& d) {
    if (glm::dot(d, d) == 0.0f) return;
    Field& f = fields_[static_cast<int>(c)];
    if (f.vertex.empty() || f.vertex.back() != v) {
      f.vertex.push_back(v);
      f.displacement.push_back(d);
    } else {
      f.displacement.back() += d;
    }
  };

  // --- lip sub-movements (Zhou & Wang 2008, eq. 1–3) -----------------------------------------
  constexpr float kRegionScale = 1.3f;  // the orbicularis region reaches past the red lips
  const float m = a / 2;
  for (std::uint32_t v = 0; v < n; ++v) {
    const glm::vec3 d = P[v] - p3;
    const float u = glm::dot(d, mouthX_), y = glm::dot(d, mouthY_), z = glm::dot(d, mouthZ_);
    if (std::fabs(u) >= kRegionScale * a || z < -0.015f) continue;
    const bool upper = upperTag[v] || (!lowerTag[v] && y >= 0);
    const float b = upper ? bU : bL;
    const float rx = u / (kRegionScale * a), ry = y / (kRegionScale * b);
    if (rx * rx + ry * ry > 1) continue;
    const float sign = upper ? 1.0f : -1.0f;  // +1: the lip lies above the slit
    // hinge: the lip ellipse through the corners and P1 (or P2)
    const float q = std::max(0.0f, 1 - (u * u) / (a * a));
    const float arc = b * std::sqrt(q);                                      // |y_B(u)|
    const float h = std::max(0.0f, arc - sign * y);                          // how far inside the lip, toward the slit
    const float slope = q > 1e-4f ? -b * u / (a * a * std::sqrt(q)) : 0.0f;  // d|y_B|/du
    const glm::vec3 tangent = glm::normalize(mouthX_ + sign * std::clamp(slope, -4.0f, 4.0f) * mouthY_);
    // fades translations out between the lip ellipse and the region's edge
    const float inLip = 1 - smoothstep(1.0f / kRegionScale, 1.0f, std::sqrt(rx * rx + ry * ry));
    const float tent = std::max(0.0f, 1 - std::fabs(u) / a);
    const float dc = std::max(0.0f, a - std::fabs(u));
    const float wP = (std::exp(dc / m) - 1) / (std::exp(a / m) - 1);
    // The margin is at distance h below (upper) or above (lower) the hinge: P − B = −sign·h·ey.
    const glm::vec3 arm = -sign * h * mouthY_;
    // inward rotation for the upper lip is +θ about the tangent, for the lower −θ
    auto rotation = [&](float inwardRadians) { return glm::cross(tangent, arm) * (sign * inwardRadians); };
    if (upper) {
      add(Control::LipClose, v,
          rotation(A.closeUpperRadians * tent) - mouthY_ * (A.closeUpperShift * W * tent * inLip));
      add(Control::LipAdduct, v,
          rotation(A.adductUpperRadians * tent) - mouthY_ * (A.adductUpperShift * W * tent * inLip));
    } else {
      add(Control::LipClose, v,
          rotation(A.closeLowerRadians * tent) + mouthY_ * (A.closeLowerShift * W * tent * inLip));
      add(Control::LipAdduct, v,
          rotation(A.adductLowerRadians * tent) + mouthY_ * (A.adductLowerShift * W * tent * inLip));
    }
    // protrusion: outward rotation, outward translation, radial contraction toward P3
    const float g =
        std::max(0.0f, 1 - std::sqrt((u / (1.5f * a)) * (u / (1.5f * a)) + (y / (1.5f * b)) * (y / (1.5f * b))));
    glm::vec3 toCentre = -(u * mouthX_ + y * mouthY_);
    const float len = glm::length(toCentre);
    toCentre = len > 1e-6f ? toCentre / len : glm::vec3(0);
    add(Control::LipProtrude, v,
        rotation(-A.protrudeRadians * wP) + mouthZ_ * (A.protrudeShift * W * wP * inLip) +
            toCentre * (A.protrudeContraction * W * g * inLip));
    // tilt: outward rotation about the half-size arc (κ = 0.5), for the part of the lip between
    // that axis and the margin
    const float hA = std::max(0.0f, 0.5f * arc - sign * y);
    add(Control::LipTilt, v, glm::cross(tangent, -sign * hA * mouthY_) * (sign * -A.tiltRadians * wP));
  }

  // --- the sphincter alone (lip_radial) -----------------------------------------------------------
  {
    const Sphincter& s = rig_.orbicularis;
    for (std::uint32_t v = 0; v < n; ++v) {
      const glm::vec3 d = P[v] - s.centre;
      const float u = glm::dot(d, mouthX_), y = glm::dot(d, mouthY_), z = glm::dot(d, mouthZ_);
      if (std::fabs(z) > s.depth) continue;
      const float f = 1 - std::sqrt((u / s.semiAxisX) * (u / s.semiAxisX) + (y / s.semiAxisY) * (y / s.semiAxisY));
      if (f <= 0) continue;
      const glm::vec3 inPlane = u * mouthX_ + y * mouthY_;
      const float len = glm::length(inPlane);
      if (len < 1e-6f) continue;
      add(Control::LipRadial, v, -inPlane / len * (A.radialContraction * W * f));
    }
  }

  // --- Waters linear muscles ------------------------------------------------------------------------
  const float pi = std::numbers::pi_v<float>;
  for (const auto& muscle : rig_.muscles) {
    const auto control = controlFromName(muscle.name);
    if (!control) continue;
    const bool ofUpper = upperTag[muscle.headVertex] && !lowerTag[muscle.headVertex];
    const bool ofLower = lowerTag[muscle.headVertex] && !upperTag[muscle.headVertex];
    const glm::vec3 axis = glm::normalize(muscle.head - muscle.tail);
    const float omega = muscle.zoneDegrees * pi / 180;
    const float K = A.muscleContraction * W;
    for (std::uint32_t v = 0; v < n; ++v) {
      // lip tags: a muscle of one lip does not drag the other (Face-Project, MODELS.md §1.1)
      if ((ofUpper && lowerTag[v]) || (ofLower && upperTag[v])) continue;
      const glm::vec3 toVertex = P[v] - muscle.tail;
      const float D = glm::length(toVertex);
      if (D > muscle.falloffEnd || D < 1e-6f) continue;
      const float mu = std::acos(std::clamp(glm::dot(toVertex / D, axis), -1.0f, 1.0f));
      if (mu > omega) continue;
      const float angular = std::cos(mu / omega * pi / 2);
      const float radial =
          D <= muscle.falloffStart
              ? std::cos((1 - D / muscle.falloffStart) * pi / 2)
              : std::cos((D - muscle.falloffStart) / (muscle.falloffEnd - muscle.falloffStart) * pi / 2);
      add(*control, v, -toVertex / D * (angular * radial * K));
    }
  }

  // --- jaw weights -------------------------------------------------------------------------------
  jawWeight_.assign(n, 0.0f);
  const float pivotZ = (rig_.jawPivotLeft.z + rig_.jawPivotRight.z) / 2;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (upperTag[v]) continue;
    if (lowerTag[v]) {
      jawWeight_[v] = 1;
      continue;
    }
    const float y = glm::dot(P[v] - p3, mouthY_);
    const float below = smoothstep(0.15f * W, -0.15f * W, y);                 // ½ at the slit's height
    const float front = smoothstep(pivotZ - 0.01f, pivotZ + 0.03f, P[v].z);   // in front of the joints
    const float chin = smoothstep(p2.y - 1.6f * W, p2.y - 1.0f * W, P[v].y);  // the throat stays
    jawWeight_[v] = below * front * chin;
  }

  // --- tongue fields --------------------------------------------------------------------------------
  if (!rest_.tongue.positions.empty()) {
    float zmin = 1e30f, zmax = -1e30f;
    for (const auto& p : rest_.tongue.positions) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
    for (std::uint32_t v = 0; v < rest_.tongue.positions.size(); ++v) {
      const float f = (rest_.tongue.positions[v].z - zmin) / std::max(zmax - zmin, 1e-6f);  // 0 back … 1 tip
      auto put = [&](Control c, glm::vec3 d) {
        if (glm::dot(d, d) == 0) return;
        tongueFields_[static_cast<int>(c)].vertex.push_back(v);
        tongueFields_[static_cast<int>(c)].displacement.push_back(d);
      };
      put(Control::TongueTipUp, glm::vec3(0, A.tongueTipRise * W * smoothstep(0.55f, 1.0f, f), 0));
      put(Control::TongueBackUp, glm::vec3(0, A.tongueBackRise * W * smoothstep(0.65f, 0.1f, f), 0));
      put(Control::TongueOut, glm::vec3(0, 0, A.tongueForward * W * (0.4f + 0.6f * f)));
    }
  }

  // --- closure contact: margin pairs and followers ---------------------------------------------------
  const auto& ui = rig_.mouth.upperInner;
  const auto& li = rig_.mouth.lowerInner;
  for (std::size_t i = 1; i + 1 < ui.size(); ++i) {
    const float u = glm::dot(P[ui[i]] - p3, mouthX_);
    std::uint32_t best = li[1];
    float bestDu = 1e30f;
    for (std::size_t j = 1; j + 1 < li.size(); ++j)
      if (float du = std::fabs(glm::dot(P[li[j]] - p3, mouthX_) - u); du < bestDu) bestDu = du, best = li[j];
    marginPairs_.emplace_back(ui[i], best);
  }
  auto follow = [&](const std::vector<std::uint32_t>& tags, bool upper,
                    std::vector<std::pair<std::uint32_t, float>>& out, std::vector<int>& pairOf) {
    for (auto v : tags) {
      const float u = glm::dot(P[v] - p3, mouthX_), y = glm::dot(P[v] - p3, mouthY_);
      int best = -1;
      float bestDu = 1e30f;
      for (std::size_t k = 0; k < marginPairs_.size(); ++k) {
        const auto margin = upper ? marginPairs_[k].first : marginPairs_[k].second;
        if (float du = std::fabs(glm::dot(P[margin] - p3, mouthX_) - u); du < bestDu)
          bestDu = du, best = static_cast<int>(k);
      }
      if (best < 0) continue;
      const auto margin = upper ? marginPairs_[best].first : marginPairs_[best].second;
      const float fromMargin = std::fabs(y - glm::dot(P[margin] - p3, mouthY_));
      const float reach = (upper ? bU : bL) * 1.2f;
      const float w = (1 - smoothstep(0.0f, reach, fromMargin)) * smoothstep(a * 1.05f, a * 0.6f, std::fabs(u));
      if (w <= 0) continue;
      out.emplace_back(v, w);
      pairOf.push_back(best);
    }
  };
  follow(rig_.upperLip, true, upperFollow_, upperFollowPair_);
  follow(rig_.lowerLip, false, lowerFollow_, lowerFollowPair_);
}

void FaceModel::jawTransform(float angle, std::vector<glm::vec3>& positions, const std::vector<float>& weights) const {
  if (angle == 0) return;
  const glm::vec3 centre = (rig_.jawPivotLeft + rig_.jawPivotRight) * 0.5f;
  const glm::vec3 axis = glm::normalize(rig_.jawPivotLeft - rig_.jawPivotRight);  // +x: turning by +θ opens
  const glm::mat4 rotation = glm::rotate(glm::mat4(1), angle, axis);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const float w = weights.empty() ? 1.0f : weights[i];
    if (w == 0) continue;
    const glm::vec3 turned = centre + glm::vec3(rotation * glm::vec4(positions[i] - centre, 0));
    positions[i] += w * (turned - positions[i]);  // linear blend skinning
  }
}

void FaceModel::solveLipContact(float close, std::vector<glm::vec3>& positions) const {
  if (close <= 0 || marginPairs_.empty()) return;
  const float press = rig_.amplitudes.pressDepth * rig_.mouthWidth;
  std::vector<float> shift(marginPairs_.size());
  for (std::size_t k = 0; k < marginPairs_.size(); ++k) {
    const float gap = glm::dot(positions[marginPairs_[k].first] - positions[marginPairs_[k].second], mouthY_);
    shift[k] = close * (gap + press) / 2;  // each lip covers half of the gap, plus the press
  }
  for (std::size_t i = 0; i < upperFollow_.size(); ++i)
    positions[upperFollow_[i].first] -= mouthY_ * (shift[upperFollowPair_[i]] * upperFollow_[i].second);
  for (std::size_t i = 0; i < lowerFollow_.size(); ++i)
    positions[lowerFollow_[i].first] += mouthY_ * (shift[lowerFollowPair_[i]] * lowerFollow_[i].second);
}

void FaceModel::deformSkin(const Controls& input, std::vector<glm::vec3>& out) const {
  Controls c = input;
  clampControls(c);
  out = rest_.skin.positions;
  for (int k = 0; k < kControlCount; ++k) {
    const float value = c[k];
    if (value == 0) continue;
    const Field& f = fields_[k];
    for (std::size_t i = 0; i < f.vertex.size(); ++i) out[f.vertex[i]] += value * f.displacement[i];
  }
  jawTransform(c[static_cast<int>(Control::JawOpen)] * rig_.amplitudes.jawRadians, out, jawWeight_);
  solveLipContact(c[static_cast<int>(Control::LipClose)], out);
}

Head FaceModel::deform(const Controls& input) const {
  Controls c = input;
  clampControls(c);
  Head posed = rest_;
  deformSkin(c, posed.skin.positions);
  const float jaw = c[static_cast<int>(Control::JawOpen)] * rig_.amplitudes.jawRadians;
  for (int k = 0; k < kControlCount; ++k) {
    const Field& f = tongueFields_[k];
    for (std::size_t i = 0; i < f.vertex.size(); ++i) posed.tongue.positions[f.vertex[i]] += c[k] * f.displacement[i];
  }
  for (Mesh* m : {&posed.lowerTeeth, &posed.lowerGums, &posed.tongue}) jawTransform(jaw, m->positions, {});
  const bool anything = std::any_of(c.begin(), c.end(), [](float v) { return v != 0; });
  if (anything)
    for (Mesh* m : {&posed.skin, &posed.lowerTeeth, &posed.lowerGums, &posed.tongue}) computeNormals(*m);
  return posed;
}

}  // namespace kouxing::muscle
