#include "render/materials.h"

#include <cmath>
#include <glm/common.hpp>
#include <sstream>

namespace kouxing::render {

std::string glslMaterialConstants() {
  std::ostringstream out;
  out.precision(9);
  const auto vec3 = [&](const char* name, glm::vec3 v) {
    out << "const vec3 " << name << " = vec3(" << v.x << ", " << v.y << ", " << v.z << ");\n";
  };
  vec3("kSkinAlbedo", kSkinAlbedo);
  vec3("kLipAlbedo", kLipAlbedo);
  vec3("kBrowAlbedo", kBrowAlbedo);
  vec3("kLashAlbedo", kLashAlbedo);
  vec3("kTeethAlbedo", kTeethAlbedo);
  vec3("kGumsAlbedo", kGumsAlbedo);
  vec3("kEnamelEdgeAlbedo", kEnamelEdgeAlbedo);
  vec3("kTongueAlbedo", kTongueAlbedo);
  vec3("kEyeWhiteAlbedo", kEyeWhiteAlbedo);
  vec3("kIrisAlbedo", kIrisAlbedo);
  vec3("kPupilAlbedo", kPupilAlbedo);
  out << "const float kIrisEdge = " << kIrisEdge << ";\n";
  out << "const float kPupilEdge = " << kPupilEdge << ";\n";
  out << "const float kLipLineDarkening = " << kLipLineDarkening << ";\n";
  out << "const float kDeepestMouth = " << kDeepestMouth << ";\n";
  return out.str();
}

glm::vec3 eyeAlbedo(float forward) {
  return forward > kPupilEdge ? kPupilAlbedo : forward > kIrisEdge ? kIrisAlbedo : kEyeWhiteAlbedo;
}

glm::vec3 darkenedInMouth(glm::vec3 albedo, float depth) { return albedo * glm::mix(1.0f, kDeepestMouth, depth); }

std::vector<float> enamelEdge(const std::vector<glm::vec3>& teeth, bool upper) {
  std::vector<float> out(teeth.size(), 0.0f);
  if (teeth.empty()) return out;
  float edge = upper ? 1e30f : -1e30f;
  for (const auto& p : teeth) edge = upper ? std::min(edge, p.y) : std::max(edge, p.y);
  for (std::size_t v = 0; v < teeth.size(); ++v)
    out[v] = glm::clamp(1 - std::abs(teeth[v].y - edge) / kEnamelEdgeM, 0.0f, 1.0f);
  return out;
}

std::vector<glm::vec3> paintedAlbedo(const SkinPaint& paint, float mouthLight) {
  std::vector<glm::vec3> out(paint.marks.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const glm::vec4 m = paint.marks[v];
    glm::vec3 a = kSkinAlbedo * (v < paint.tint.size() ? paint.tint[v] : glm::vec3(1));
    a = glm::mix(a, kLipAlbedo, m.x);
    a *= 1.0f - kLipLineDarkening * m.y;
    a = glm::mix(a, kBrowAlbedo, m.z * 0.92f);
    a = glm::mix(a, kLashAlbedo, m.w * 0.9f);
    const float cavity = v < paint.cavity.size() ? paint.cavity[v] : 0.0f;
    out[v] = darkenedInMouth(a, cavity > 0.01f ? 1 - (1 - cavity) * mouthLight : cavity);
  }
  return out;
}

}  // namespace kouxing::render
