// Headless head renderer (OpenGL 3.3 core through libepoxy).
#include "render/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <stdexcept>
#include <unordered_map>

namespace kouxing::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float occlusion;
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
out float cavity;
void main() {
  worldPosition = position;
  worldNormal = normal;
  cavity = occlusion;
  gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// Materials: 0 skin, 1 eyes, 2 teeth, 3 gums, 4 tongue.
const char* kFragmentShader = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
in float cavity;
uniform vec3 cameraPosition;
uniform int material;
out vec4 colour;

const vec3 keyDirection = normalize(vec3(0.45, 0.55, 0.70));
const vec3 fillDirection = normalize(vec3(-0.65, 0.10, 0.55));
const vec3 rimDirection = normalize(vec3(0.0, 0.4, -1.0));

void main() {
  vec3 n = normalize(worldNormal);
  vec3 v = normalize(cameraPosition - worldPosition);
  if (dot(n, v) < 0.0) n = -n;  // the inside of the mouth is seen from behind its faces
  vec3 albedo = vec3(0.80, 0.58, 0.47);
  float wrap = 0.45, shininess = 20.0, specularStrength = 0.06;
  vec3 scatter = vec3(0.22, 0.05, 0.03);
  if (material == 1) {
    // no texture: iris and pupil where the eyeball faces forward (the eyes look straight ahead)
    float forward = normalize(worldNormal).z;
    albedo = forward > 0.985 ? vec3(0.03) : forward > 0.93 ? vec3(0.28, 0.17, 0.10) : vec3(0.86, 0.84, 0.82);
    wrap = 0.1; shininess = 80.0; specularStrength = 0.5; scatter = vec3(0);
  }
  if (material == 2) { albedo = vec3(0.93, 0.91, 0.84); wrap = 0.2; shininess = 60.0; specularStrength = 0.25; scatter = vec3(0.02); }
  if (material == 3) { albedo = vec3(0.78, 0.38, 0.40); wrap = 0.4; shininess = 30.0; specularStrength = 0.15; scatter = vec3(0.15, 0.02, 0.02); }
  if (material == 4) { albedo = vec3(0.80, 0.40, 0.42); wrap = 0.5; shininess = 40.0; specularStrength = 0.2; scatter = vec3(0.18, 0.03, 0.03); }
  vec3 lit = vec3(0.0);
  vec3 directions[3] = vec3[3](keyDirection, fillDirection, rimDirection);
  vec3 intensities[3] = vec3[3](vec3(1.00, 0.97, 0.92), vec3(0.35, 0.38, 0.45), vec3(0.35));
  for (int i = 0; i < 3; ++i) {
    float nl = dot(n, directions[i]);
    float diffuse = max(0.0, (nl + wrap) / (1.0 + wrap));  // wrapped diffuse
    // light that "bleeds" past the terminator, reddened, stands in for subsurface scattering
    float bleed = max(0.0, (nl + wrap) / (1.0 + wrap)) - max(0.0, nl);
    vec3 h = normalize(directions[i] + v);
    float specular = specularStrength * pow(max(0.0, dot(n, h)), shininess) * step(0.0, nl);
    lit += intensities[i] * (albedo * diffuse + scatter * bleed * 2.0 + vec3(specular));
  }
  vec3 ambient = albedo * mix(vec3(0.10, 0.08, 0.08), vec3(0.20, 0.21, 0.24), n.y * 0.5 + 0.5);
  vec3 c = lit + ambient;
  c *= mix(1.0, 0.12, cavity);  // the mouth interior and deep creases are dark
  colour = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("Renderer: shader compilation failed: ") + log);
  }
  return s;
}

// How deep each vertex lies behind the front of the face at its (x, y), mapped to 0…1, for
// the middle of the face (|x| < 3 cm) and surfaces that do not face the viewer: this is the
// mouth cavity seen through the lips. A 1.5 mm height field of the front-most surface is
// enough for it (no ray casting); steep surfaces such as the cheeks' sides are left alone.
std::vector<float> cavityOcclusion(const muscle::Mesh& skin) {
  constexpr float kCell = 0.0015f, kHalfWidth = 0.03f;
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
    if (p.z < 0.0f || std::fabs(p.x) > kHalfWidth) continue;
    if (v < skin.normals.size() && skin.normals[v].z > 0.5f) continue;  // faces the viewer: outer surface
    const int i = static_cast<int>(std::floor(p.x / kCell)), j = static_cast<int>(std::floor(p.y / kCell));
    float top = p.z;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        if (auto it = front.find(key(i + di, j + dj)); it != front.end()) top = std::max(top, it->second);
    const float t = std::clamp((top - p.z - 0.004f) / 0.010f, 0.0f, 1.0f);
    out[v] = t * t * (3 - 2 * t);
  }
  return out;
}

struct GpuMesh {
  GLuint vao = 0, positions = 0, normals = 0, occlusion = 0, indices = 0;
  GLsizei count = 0;
  int material = 0;
};

}  // namespace

View viewFromName(const std::string& name) {
  if (name == "front") return View::Front;
  if (name == "side") return View::Side;
  if (name == "three-quarter") return View::ThreeQuarter;
  throw std::invalid_argument("view must be front, side or three-quarter");
}

struct Renderer::State {
  std::vector<GpuMesh> meshes;
  GLuint program = 0;
  glm::vec3 centre{0};
  float radius = 0.15f;     // of the bounding sphere
  float halfHeight = 0.1f;  // of the bounding box
  // framebuffers: multisampled colour + depth, resolved into a plain colour target
  GLuint msFbo = 0, msColour = 0, msDepth = 0, fbo = 0, colour = 0;
  int width = 0, height = 0, samples = 0;
};

Renderer::Renderer(const muscle::Head& head) : state_(std::make_unique<State>()) {
  auto& s = *state_;
  GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  s.program = glCreateProgram();
  glAttachShader(s.program, vs);
  glAttachShader(s.program, fs);
  glLinkProgram(s.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(s.program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("Renderer: shader program did not link");

  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : head.skin.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  s.centre = (lo + hi) * 0.5f;
  s.radius = glm::length(hi - lo) * 0.5f;
  s.halfHeight = (hi.y - lo.y) * 0.5f;

  // Material of each part, in kHeadParts order: skin, eyes, teeth, teeth, gums, gums, tongue.
  constexpr int kMaterial[] = {0, 1, 2, 2, 3, 3, 4};
  for (std::size_t k = 0; k < std::size(muscle::kHeadParts); ++k) {
    const muscle::Mesh* mesh = &(head.*muscle::kHeadParts[k].member);
    const int material = kMaterial[k];
    GpuMesh g;
    g.material = material;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.positions);
    glGenBuffers(1, &g.normals);
    glGenBuffers(1, &g.occlusion);
    glGenBuffers(1, &g.indices);
    glBindBuffer(GL_ARRAY_BUFFER, g.positions);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, g.normals);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glBindBuffer(GL_ARRAY_BUFFER, g.occlusion);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(2);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh->indices.size() * 4), mesh->indices.data(),
                 GL_STATIC_DRAW);
    g.count = static_cast<GLsizei>(mesh->indices.size());
    s.meshes.push_back(g);
  }
  glBindVertexArray(0);
  // Occlusion belongs to the rest pose and moves with the vertices: the cavity stays dark when
  // the mouth opens. Teeth, gums and tongue darken with depth behind the front incisors.
  for (std::size_t k = 0; k < s.meshes.size(); ++k) {
    const muscle::Mesh& m = head.*muscle::kHeadParts[k].member;
    std::vector<float> occlusion(m.positions.size(), 0.0f);
    if (k == 0) {
      muscle::Mesh withNormals = m;
      if (withNormals.normals.size() != withNormals.positions.size()) muscle::computeNormals(withNormals);
      occlusion = cavityOcclusion(withNormals);
    } else if (k >= 2) {
      float front = -1e30f;
      for (const auto& p : m.positions) front = std::max(front, p.z);
      for (std::size_t i = 0; i < m.positions.size(); ++i)
        occlusion[i] = 0.85f * std::clamp((front - m.positions[i].z - 0.004f) / 0.03f, 0.0f, 1.0f);
    }
    glBindBuffer(GL_ARRAY_BUFFER, s.meshes[k].occlusion);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(occlusion.size() * sizeof(float)), occlusion.data(),
                 GL_STATIC_DRAW);
  }
  update(head);
}

Renderer::~Renderer() {
  auto& s = *state_;
  for (auto& g : s.meshes) {
    glDeleteBuffers(1, &g.positions);
    glDeleteBuffers(1, &g.normals);
    glDeleteBuffers(1, &g.occlusion);
    glDeleteBuffers(1, &g.indices);
    glDeleteVertexArrays(1, &g.vao);
  }
  glDeleteFramebuffers(1, &s.msFbo);
  glDeleteFramebuffers(1, &s.fbo);
  glDeleteRenderbuffers(1, &s.msColour);
  glDeleteRenderbuffers(1, &s.msDepth);
  glDeleteRenderbuffers(1, &s.colour);
  glDeleteProgram(s.program);
}

void Renderer::update(const muscle::Head& head) {
  for (std::size_t k = 0; k < state_->meshes.size(); ++k) {
    const muscle::Mesh& m = head.*muscle::kHeadParts[k].member;
    const GpuMesh& g = state_->meshes[k];
    std::vector<glm::vec3> normals = m.normals;
    if (normals.size() != m.positions.size()) {
      muscle::Mesh copy = m;
      muscle::computeNormals(copy);
      normals = copy.normals;
    }
    glBindBuffer(GL_ARRAY_BUFFER, g.positions);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.positions.size() * sizeof(glm::vec3)), m.positions.data(),
                 GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, g.normals);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(normals.size() * sizeof(glm::vec3)), normals.data(),
                 GL_DYNAMIC_DRAW);
  }
}

Image Renderer::draw(const RenderOptions& o) {
  auto& s = *state_;
  const int w = o.size.width, h = o.size.height;
  if (w != s.width || h != s.height || o.samples != s.samples) {
    glDeleteFramebuffers(1, &s.msFbo);
    glDeleteFramebuffers(1, &s.fbo);
    glDeleteRenderbuffers(1, &s.msColour);
    glDeleteRenderbuffers(1, &s.msDepth);
    glDeleteRenderbuffers(1, &s.colour);
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    const int samples = std::clamp(o.samples, 1, std::max(1, maxSamples));
    glGenRenderbuffers(1, &s.msColour);
    glBindRenderbuffer(GL_RENDERBUFFER, s.msColour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glGenRenderbuffers(1, &s.msDepth);
    glBindRenderbuffer(GL_RENDERBUFFER, s.msDepth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glGenFramebuffers(1, &s.msFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.msFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.msColour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.msDepth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("Renderer: multisampled framebuffer incomplete");
    glGenRenderbuffers(1, &s.colour);
    glBindRenderbuffer(GL_RENDERBUFFER, s.colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &s.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.colour);
    s.width = w;
    s.height = h;
    s.samples = o.samples;
  }
  // Camera: perspective, framing the head; the side view looks at the face's left profile.
  glm::vec3 direction = o.view == View::Front  ? glm::vec3(0, 0, 1)
                        : o.view == View::Side ? glm::vec3(1, 0, 0)
                                               : glm::normalize(glm::vec3(0.6f, 0.05f, 0.8f));
  const float fov = glm::radians(22.0f);
  const float aspect = static_cast<float>(w) / static_cast<float>(h);
  const glm::vec3 target = o.framed ? o.frameCentre : s.centre;
  // Filling the frame leaves a quarter more than the head's height: the face is nearer the
  // camera than the centre, so it looks larger.
  const float radius = o.framed ? o.frameRadius : o.fill ? s.halfHeight * 1.25f : s.radius;
  const float distance = radius / std::sin(fov * 0.5f) * (aspect < 1 ? 1.0f / aspect : 1.0f) * 0.92f;
  const glm::vec3 eye = target + direction * distance;
  // near and far planes around the whole head, wherever the camera looks
  const float farthest = glm::distance(eye, s.centre) + s.radius;
  const glm::mat4 viewProjection = glm::perspective(fov, aspect, std::max(0.005f, distance * 0.2f), farthest * 1.5f) *
                                   glm::lookAt(eye, target, glm::vec3(0, 1, 0));

  glBindFramebuffer(GL_FRAMEBUFFER, s.msFbo);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);  // the mouth interior shows back faces
  glClearColor(o.background.r, o.background.g, o.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(s.program);
  glUniformMatrix4fv(glGetUniformLocation(s.program, "viewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
  glUniform3fv(glGetUniformLocation(s.program, "cameraPosition"), 1, glm::value_ptr(eye));
  const GLint material = glGetUniformLocation(s.program, "material");
  for (const auto& g : s.meshes) {
    if (g.count == 0) continue;
    glUniform1i(material, g.material);
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.msFbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.fbo);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fbo);
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // GL's rows run bottom-up; images run top-down.
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(img.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                     img.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     img.rgba.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row));
  return img;
}

Image blankImage(int width, int height, std::array<std::uint8_t, 3> rgb) {
  Image out;
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < out.rgba.size(); i += 4)
    out.rgba[i] = rgb[0], out.rgba[i + 1] = rgb[1], out.rgba[i + 2] = rgb[2], out.rgba[i + 3] = 255;
  return out;
}

void paste(Image& into, const Image& from, int x, int y) {
  for (int row = 0; row < from.height; ++row) {
    const int ty = y + row;
    if (ty < 0 || ty >= into.height) continue;
    const int x0 = std::max(0, -x), x1 = std::min(from.width, into.width - x);
    if (x1 <= x0) continue;
    std::copy_n(from.rgba.begin() + (static_cast<std::ptrdiff_t>(row) * from.width + x0) * 4, (x1 - x0) * 4,
                into.rgba.begin() + (static_cast<std::ptrdiff_t>(ty) * into.width + x + x0) * 4);
  }
}

Image sideBySide(const Image& a, const Image& b) {
  Image out = blankImage(a.width + b.width, std::max(a.height, b.height), {0, 0, 0});
  std::fill(out.rgba.begin(), out.rgba.end(), 0);
  paste(out, a, 0, 0);
  paste(out, b, a.width, 0);
  return out;
}

}  // namespace kouxing::render
