// Headless head renderer (OpenGL 3.3 core through libepoxy).
#include "render/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <map>
#include <stdexcept>

#include "kouxing/error.h"
#include "render/materials.h"
#include "render/openings.h"
#include "render/skin_paint.h"
#include "render/subdivision.h"

namespace kouxing::render {
namespace {

// Materials: 0 skin, 1 eyes, 2 teeth, 3 gums, 4 tongue. Colours are linear reflectances; the
// output is gamma-encoded. Skin: wrapped diffuse with a reddened band past the terminator (light
// scattered under the skin), a faint broad specular; lips: a lip red with a tighter, brighter
// (moist) highlight; brows and lashes are painted hair colour. Lit per vertex: the skin is
// refined where it curves most (render/subdivision.h), and per-pixel lighting cost llvmpipe a
// fifth of each frame (render_bench at 640×480: 21.5 ms, 17.3 per vertex).
const char* kVertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float occlusion;
layout(location = 3) in vec4 paint;
layout(location = 4) in vec3 tint;
uniform mat4 viewProjection;
uniform vec3 cameraPosition;
uniform int material;
uniform float mouthLight;  // how much light gets into the mouth: 1 wide open … less when nearly shut
out vec3 shade;
out vec3 encodedShade;  // shade, gamma-encoded
out vec3 highlight;   // the specular part of shade
out float eyeForward; // for the eyes: how far the eyeball faces forward; −2 elsewhere

const vec3 keyDirection = normalize(vec3(0.45, 0.55, 0.70));
const vec3 fillDirection = normalize(vec3(-0.65, 0.10, 0.55));
const vec3 rimDirection = normalize(vec3(0.0, 0.4, -1.0));

void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  vec3 n = normalize(normal);
  vec3 v = normalize(cameraPosition - position);
  if (dot(n, v) < 0.0) n = -n;  // thin parts (the eyelids' rims) are seen from behind
  vec3 albedo = kSkinAlbedo * tint;
  float wrap = 0.5, shininess = 14.0, specularStrength = 0.045;
  vec3 scatter = vec3(0.26, 0.06, 0.03);
  float inside = occlusion;
  if (material == 0) {
    float lip = paint.x;
    albedo = mix(albedo, kLipAlbedo, lip);
    albedo *= 1.0 - kLipLineDarkening * paint.y;  // where the lips meet
    shininess = mix(shininess, 55.0, lip);
    specularStrength = mix(specularStrength, 0.22, lip);
    albedo = mix(albedo, kBrowAlbedo, paint.z * 0.92);  // brows
    albedo = mix(albedo, kLashAlbedo, paint.w * 0.9);     // lash line
    specularStrength *= 1.0 - 0.8 * max(paint.z, paint.w);
  }
  eyeForward = -2.0;
  if (material == 1) {
    // white here; the iris and pupil are drawn per pixel where the eyeball faced forward at
    // rest (its rest normal comes as the tint), so that they turn with the eye
    eyeForward = normalize(tint).z;
    albedo = vec3(1.0);
    wrap = 0.1; shininess = 90.0; specularStrength = 0.6; scatter = vec3(0);
  }
  if (material == 2) {
    // enamel: white and glossy over the dentine, translucent toward the biting edge (paint.x),
    // where less light comes back and what does is cooler; a wet highlight, stronger at grazing angles
    float edge = paint.x;
    albedo = mix(kTeethAlbedo, kEnamelEdgeAlbedo, edge);
    wrap = 0.35; shininess = 80.0; specularStrength = 0.45 + 0.6 * pow(1.0 - max(0.0, dot(n, v)), 4.0);
    scatter = mix(vec3(0.06, 0.045, 0.03), vec3(0.01, 0.015, 0.03), edge);
  }
  if (material == 3) {
    // gums: pink mucosa under a film of saliva, so a sharper, brighter highlight than the skin's
    albedo = kGumsAlbedo; wrap = 0.4; shininess = 70.0; specularStrength = 0.35 + 0.4 * pow(1.0 - max(0.0, dot(n, v)), 3.0);
    scatter = vec3(0.15, 0.02, 0.02);
  }
  if (material == 4) { albedo = kTongueAlbedo; wrap = 0.5; shininess = 40.0; specularStrength = 0.2; scatter = vec3(0.18, 0.03, 0.03); }
  if (material >= 2) inside = 1.0 - (1.0 - inside) * mouthLight;  // teeth, gums, tongue: all inside
  else if (material == 0) inside = 1.0 - (1.0 - inside) * mix(1.0, mouthLight, step(0.01, inside));
  // key light: wrapped diffuse, the band past the terminator, a specular highlight
  float nl = dot(n, keyDirection);
  float diffuse = max(0.0, (nl + wrap) / (1.0 + wrap));
  vec3 h = normalize(keyDirection + v);
  float specular = specularStrength * pow(max(0.0, dot(n, h)), shininess) * step(0.0, nl);
  vec3 lit = vec3(1.00, 0.97, 0.92) * (albedo * diffuse + scatter * (2.0 * (diffuse - max(0.0, nl))) + vec3(specular));
  // fill and rim lights: wrapped diffuse only
  lit += vec3(0.35, 0.38, 0.45) * albedo * max(0.0, (dot(n, fillDirection) + wrap) / (1.0 + wrap));
  lit += vec3(0.35) * albedo * max(0.0, (dot(n, rimDirection) + wrap) / (1.0 + wrap));
  vec3 ambient = albedo * mix(vec3(0.10, 0.08, 0.08), vec3(0.20, 0.21, 0.24), n.y * 0.5 + 0.5);
  float darken = mix(1.0, kDeepestMouth, inside);  // the mouth darkens with depth
  shade = (lit + ambient) * darken;
  encodedShade = pow(shade, vec3(1.0 / 2.2));
  highlight = vec3(specular) * darken;
}
)";

// Gamma-encoded in the vertex shader, so the fragments only copy it (per pixel or per vertex made
// no difference that say's timings could tell apart); the eyes' program encodes per pixel after
// mixing in the iris.
const char* kFragmentShader = R"(
in vec3 encodedShade;
out vec4 colour;
void main() { colour = vec4(encodedShade, 1.0); }
)";

// The eyes: their iris and pupil per pixel (a disc of the eyeball's forward-facing cap: the eyes
// look straight ahead), so that they are round at any mesh resolution. A program of their own:
// the extra inputs cost every other pixel a tenth of its time under llvmpipe.
const char* kEyeFragmentShader = R"(
in vec3 shade;
in vec3 highlight;
in float eyeForward;
out vec4 colour;
void main() {
  vec3 c = shade;
  {
    vec3 albedo = eyeForward > kPupilEdge ? kPupilAlbedo : eyeForward > kIrisEdge ? kIrisAlbedo : kEyeWhiteAlbedo;
    albedo *= 1.0 - 0.35 * smoothstep(0.90, 0.925, eyeForward) * (1.0 - smoothstep(0.925, 0.95, eyeForward));  // limbal ring
    c = (shade - highlight) * albedo + highlight;
  }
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

// Every shader starts with the version and the material colours (render/materials.h).
GLuint link(const char* vertexBody, const char* fragmentBody) {
  const std::string preamble = "#version 330 core\n" + glslMaterialConstants();
  GLuint vs = compile(GL_VERTEX_SHADER, (preamble + vertexBody).c_str()),
         fs = compile(GL_FRAGMENT_SHADER, (preamble + fragmentBody).c_str());
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("Renderer: shader program did not link");
  return program;
}

// What a triangle shows through: anywhere the head is, or only an opening of the skin (the
// mouth's slit, an eye's lids; render/openings.h), whose rectangle scissors it.
enum Opening : std::size_t { kAnywhere, kMouth, kLeftEye, kRightEye, kOpenings };

struct GpuMesh {
  GLuint vao = 0, positions = 0, normals = 0, occlusion = 0, marks = 0, tint = 0, indices = 0;
  // The index buffer holds one list of triangles per view (front, side, three-quarter), then
  // every triangle, for a camera anywhere (RenderOptions::direction); each list in turn holds
  // the triangles shown through each opening (`first`, `count`: [view][opening]).
  std::array<std::array<GLsizei, kOpenings>, 4> first{}, count{};
  int material = 0;
};

// The index list a camera from anywhere draws (GpuMesh::first, count).
constexpr std::size_t kEveryTriangle = 3;

// The triangles a view can show: those with a vertex whose rest normal is less than about 115°
// from the camera. The rest are the far side of the head, which no pose brings round (the jaw
// turns at most 12°); the mouth region's triangles (`always`) are kept whatever their normals,
// since its shapes change the most. The front view keeps 94 % of the default head's skin, the side 79 % (its
// mesh is densest in the face), so this saves little there; back faces cost llvmpipe little.
std::vector<std::uint32_t> visibleTriangles(const std::vector<std::uint32_t>& indices,
                                            const std::vector<glm::vec3>& normals, glm::vec3 direction,
                                            const std::vector<bool>& always) {
  std::vector<std::uint32_t> out;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    bool keep = false;
    for (std::size_t k = 0; k < 3 && !keep; ++k) {
      const std::uint32_t v = indices[t + k];
      keep = (v < always.size() && always[v]) || v >= normals.size() || glm::dot(normals[v], direction) > -0.42f;
    }
    if (keep)
      out.insert(out.end(), indices.begin() + static_cast<std::ptrdiff_t>(t),
                 indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  return out;
}

GLuint arrayBuffer(GLuint location, int components, const void* data, std::size_t bytes, GLenum usage) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, usage);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(location);
  return buffer;
}

// The pixels that points seen through `viewProjection` can cover in a width × height picture
// (x, y, width, height; GL's rows, bottom up): the box round their projections, a pixel wider
// on each side (the samples of a pixel the box's edge crosses); the whole picture when a point
// is behind the camera.
std::array<int, 4> coveredPixels(const std::vector<glm::vec3>& points, const glm::mat4& viewProjection, int width,
                                 int height) {
  float x0 = 1, y0 = 1, x1 = -1, y1 = -1;
  for (const glm::vec3& p : points) {
    const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
    if (c.w <= 1e-6f) return {0, 0, width, height};
    x0 = std::min(x0, c.x / c.w), x1 = std::max(x1, c.x / c.w);
    y0 = std::min(y0, c.y / c.w), y1 = std::max(y1, c.y / c.w);
  }
  if (x1 < x0 || y1 < y0) return {0, 0, 0, 0};
  auto pixel = [](float ndc, int size) { return (ndc * 0.5f + 0.5f) * static_cast<float>(size); };
  const int left = std::clamp(static_cast<int>(std::floor(pixel(x0, width))) - 1, 0, width);
  const int right = std::clamp(static_cast<int>(std::ceil(pixel(x1, width))) + 1, 0, width);
  const int bottom = std::clamp(static_cast<int>(std::floor(pixel(y0, height))) - 1, 0, height);
  const int top = std::clamp(static_cast<int>(std::ceil(pixel(y1, height))) + 1, 0, height);
  return {left, bottom, std::max(0, right - left), std::max(0, top - bottom)};
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

View viewFromName(const std::string& name) {
  if (name == "front") return View::Front;
  if (name == "side") return View::Side;
  if (name == "three-quarter") return View::ThreeQuarter;
  throw Error(ErrorKind::Argument, "the view must be front, side or three-quarter");
}

struct Renderer::State {
  std::vector<GpuMesh> meshes;
  GLuint program = 0, eyeProgram = 0;  // the eyes' draws their iris per pixel
  HeadBounds bounds;                   // of the rest skin
  // framebuffers: multisampled colour + depth, resolved into a plain colour target
  GLuint msFbo = 0, msColour = 0, msDepth = 0, fbo = 0, colour = 0;
  int width = 0, height = 0, samples = 0;
  SubdivisionSurface skinSurface;
  muscle::Mesh refinedSkin;  // the posed skin's refined surface, reused frame to frame
  RenderTimings timings;
  // The neck's extension (the last mesh): its rest positions and, for each, the refined skin's rim
  // vertex above it, which it follows near the top (the jaw's weights reach the throat).
  std::vector<glm::vec3> neckRest, rimRest, neckPosed;
  std::vector<std::uint32_t> neckRim;
  std::vector<float> neckFollow;
  // Every vertex drawn, as posed by the last update: the part of the picture they can cover is
  // all that is cleared, drawn and resolved (the rest is background).
  std::vector<glm::vec3> drawnPositions;
  // The middle of the slit's rims (cage vertices), to tell how open the mouth is.
  std::vector<std::uint32_t> upperRim, lowerRim;
  float mouthWidth = 0, mouthLight = 1;
  // For each opening, the refined skin's vertices round it (between the skin that shows only
  // through it and the rest; an eye's in order round it); for the eyes their eyeball's vertices
  // and triangles in the eyes' mesh; and the points whose pictures bound what shows through it as
  // the last update posed them (render/openings.h).
  std::array<std::vector<std::uint32_t>, kOpenings> rim, eyeballVertices, eyeballTriangles;
  std::array<std::vector<glm::vec3>, kOpenings> openingBounds;
  explicit State(SubdivisionSurface surface) : skinSurface(std::move(surface)) {}
};

SubdivisionSurface drawnSkinSurface(const muscle::Mesh& skin, const muscle::FaceRig* rig, int levels) {
  try {
    return SubdivisionSurface(skin, levels, levelsAroundTheMouth(rig, levels));
  } catch (const std::invalid_argument&) {
    return SubdivisionSurface(skin, 0);
  }
}

std::vector<float> mouthPartOcclusion(const muscle::Mesh& part, const muscle::Mesh& upperTeeth) {
  float front = -1e30f;
  for (const auto& p : upperTeeth.positions) front = std::max(front, p.z);
  if (upperTeeth.positions.empty())
    for (const auto& p : part.positions) front = std::max(front, p.z);
  std::vector<float> occlusion(part.positions.size());
  for (std::size_t i = 0; i < occlusion.size(); ++i)
    occlusion[i] = 0.85f * std::clamp((front - part.positions[i].z - 0.004f) / 0.03f, 0.0f, 1.0f);
  return occlusion;
}

muscle::Mesh neckExtension(const muscle::Mesh& skin, float length, std::vector<std::uint32_t>* rimVertex) {
  muscle::Mesh out;
  out.name = "neck";
  if (skin.positions.empty()) return out;
  float cut = 1e30f;
  for (const auto& p : skin.positions) cut = std::min(cut, p.y);
  // the rim: boundary edges at the cut's height, walked into one loop
  std::map<std::uint32_t, std::vector<std::uint32_t>> next;
  for (auto [a, b] : muscle::boundaryEdges(skin))
    if (skin.positions[a].y < cut + 1e-4f && skin.positions[b].y < cut + 1e-4f)
      next[a].push_back(b), next[b].push_back(a);
  if (next.size() < 3) return out;
  std::vector<std::uint32_t> loop{next.begin()->first};
  std::uint32_t previous = loop.front();
  for (std::uint32_t at = next.begin()->second.front(); at != loop.front() && loop.size() <= next.size();) {
    loop.push_back(at);
    const auto& n = next[at];
    const std::uint32_t onward = n.front() != previous ? n.front() : n.back();
    previous = at;
    at = onward;
  }
  if (loop.size() != next.size()) return out;  // more than one loop: not a clean cut
  glm::vec3 centre(0);
  for (auto v : loop) centre += skin.positions[v];
  centre /= float(loop.size());
  constexpr int kRings = 10;
  const std::size_t n = loop.size();
  // the rim smoothed round its loop: the tube loses the rim's small kinks as it goes down
  std::vector<glm::vec3> rim(n), smooth(n);
  for (std::size_t k = 0; k < n; ++k) rim[k] = smooth[k] = skin.positions[loop[k]];
  for (int pass = 0; pass < 12; ++pass) {
    std::vector<glm::vec3> was = smooth;
    for (std::size_t k = 0; k < n; ++k) smooth[k] = (was[(k + n - 1) % n] + 2.0f * was[k] + was[(k + 1) % n]) * 0.25f;
  }
  for (int ring = 0; ring <= kRings; ++ring) {
    const float t = float(ring) / kRings;
    const float widen = 1 + 0.25f * t * t;  // toward the shoulders
    for (std::size_t k = 0; k < n; ++k) {
      const glm::vec3 p = glm::mix(rim[k], smooth[k], std::min(1.0f, 4 * t));
      out.positions.push_back(
          glm::vec3(centre.x + (p.x - centre.x) * widen, cut - length * t * t, centre.z + (p.z - centre.z) * widen));
      if (rimVertex) rimVertex->push_back(loop[k]);
    }
  }
  for (int ring = 0; ring < kRings; ++ring)
    for (std::size_t k = 0; k < n; ++k) {
      const auto a = static_cast<std::uint32_t>(ring * n + k), b = static_cast<std::uint32_t>(ring * n + (k + 1) % n);
      const auto c = static_cast<std::uint32_t>(a + n), d = static_cast<std::uint32_t>(b + n);
      out.indices.insert(out.indices.end(), {a, c, b, b, c, d});
    }
  // facing out: flip the winding when the first quad's normal points toward the axis
  const glm::vec3 first = glm::cross(out.positions[n] - out.positions[0], out.positions[1] - out.positions[0]);
  const glm::vec3 outward = out.positions[0] - glm::vec3(centre.x, out.positions[0].y, centre.z);
  if (glm::dot(first, outward) < 0)
    for (std::size_t t = 0; t < out.indices.size(); t += 3) std::swap(out.indices[t + 1], out.indices[t + 2]);
  muscle::computeNormals(out);
  return out;
}

Renderer::Renderer(const muscle::Head& head, const muscle::FaceRig* rig, int subdivisionLevels)
    : state_(std::make_unique<State>(drawnSkinSurface(head.skin, rig, subdivisionLevels))) {
  auto& s = *state_;
  s.program = link(kVertexShader, kFragmentShader);
  s.eyeProgram = link(kVertexShader, kEyeFragmentShader);

  s.bounds = boundsOf(head.skin);

  if (rig) {
    s.mouthWidth = rig->mouthWidth;
    for (auto [contour, rim] :
         {std::pair{&rig->mouth.upperInner, &s.upperRim}, std::pair{&rig->mouth.lowerInner, &s.lowerRim}})
      for (std::uint32_t v : *contour)
        if (std::fabs(head.skin.positions[v].x - rig->mouth.p3Centre.x) < rig->mouthWidth / 6) rim->push_back(v);
  }
  // The paint belongs to the rest pose and moves with the vertices: the lips stay red and the
  // cavity dark when the mouth opens.
  const muscle::Mesh restSkin = s.skinSurface.refineMesh(head.skin.positions);
  const SkinPaint paint = paintSkin(restSkin, head.skin, rig, head.eyes);

  // The openings: the skin inside the mouth and each eye's socket (their triangles), and the
  // refined vertices round them. The teeth, gums and tongue show through the mouth's when the
  // skin has a mouth to enclose them, each eyeball through its socket's when it has one.
  std::vector<Opening> skinOpening(s.skinSurface.indices().size() / 3, kAnywhere);
  auto skinTriangles = [&](const std::vector<bool>& faceInside) {
    std::vector<bool> inside(skinOpening.size());
    for (std::size_t t = 0; t < inside.size(); ++t) inside[t] = faceInside[s.skinSurface.faceOfTriangle()[t]];
    return inside;
  };
  auto mark = [&](const std::vector<bool>& inside, Opening opening) {
    for (std::size_t t = 0; t < inside.size(); ++t)
      if (inside[t]) skinOpening[t] = opening;
  };
  if (rig) {
    const std::vector<bool> inside =
        skinTriangles(facesInsideTheMouth(s.skinSurface.faces(), head.skin.positions, rig->mouth));
    s.rim[kMouth] = rimOf(s.skinSurface.indices(), inside, s.skinSurface.vertexCount());
    mark(inside, kMouth);
  }
  std::vector<Opening> eyeVertexOpening(head.eyes.positions.size(), kAnywhere);
  for (Opening eye : {kLeftEye, kRightEye}) {  // the left eye on +x
    glm::vec3 lo(1e30f), hi(-1e30f);
    std::vector<std::uint32_t> vertices, triangles;
    for (std::uint32_t v = 0; v < head.eyes.positions.size(); ++v)
      if ((head.eyes.positions[v].x > 0) == (eye == kLeftEye))
        vertices.push_back(v), lo = glm::min(lo, head.eyes.positions[v]), hi = glm::max(hi, head.eyes.positions[v]);
    if (vertices.empty()) continue;
    const std::vector<bool> inside = skinTriangles(
        facesOfTheEyeSocket(s.skinSurface.faces(), head.skin.positions, (lo + hi) / 2.0f, (hi.y - lo.y) / 2));
    s.rim[eye] = rimLoop(s.skinSurface.indices(), inside);
    if (s.rim[eye].empty()) continue;
    mark(inside, eye);
    for (std::uint32_t v : vertices) eyeVertexOpening[v] = eye;
    const auto& e = head.eyes;
    for (std::size_t t = 0; t + 2 < e.indices.size(); t += 3)
      if (eyeVertexOpening[e.indices[t]] == eye)
        triangles.insert(triangles.end(), e.indices.begin() + static_cast<std::ptrdiff_t>(t),
                         e.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
    s.eyeballVertices[eye] = std::move(vertices);
    s.eyeballTriangles[eye] = std::move(triangles);
  }

  // Material of each part, in kHeadParts order: skin, eyes, teeth, teeth, gums, gums, tongue.
  constexpr int kMaterial[] = {0, 1, 2, 2, 3, 3, 4};
  for (std::size_t k = 0; k < std::size(muscle::kHeadParts); ++k) {
    const muscle::Mesh& mesh = k == 0 ? restSkin : head.*muscle::kHeadParts[k].member;
    GpuMesh g;
    g.material = kMaterial[k];
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    const std::size_t n = mesh.positions.size();
    g.positions = arrayBuffer(0, 3, nullptr, n * sizeof(glm::vec3), GL_DYNAMIC_DRAW);
    g.normals = arrayBuffer(1, 3, nullptr, n * sizeof(glm::vec3), GL_DYNAMIC_DRAW);
    // Teeth, gums, the cavity and the tongue darken with depth behind the upper incisors.
    std::vector<float> occlusion(n, 0.0f);
    if (k == 0) {
      occlusion = paint.cavity;
    } else if (k >= 2) {
      occlusion = mouthPartOcclusion(mesh, head.upperTeeth);
    }
    g.occlusion = arrayBuffer(2, 1, occlusion.data(), n * sizeof(float), GL_STATIC_DRAW);
    if (k == 0) {
      g.marks = arrayBuffer(3, 4, paint.marks.data(), n * sizeof(glm::vec4), GL_STATIC_DRAW);
      g.tint = arrayBuffer(4, 3, paint.tint.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
    } else if (k == 2 || k == 3) {  // the teeth: their translucent edges (paint.x)
      const std::vector<float> edge = enamelEdge(mesh.positions, k == 2);
      std::vector<glm::vec4> marks(n, glm::vec4(0));
      for (std::size_t i = 0; i < n; ++i) marks[i].x = edge[i];
      g.marks = arrayBuffer(3, 4, marks.data(), n * sizeof(glm::vec4), GL_STATIC_DRAW);
      glVertexAttrib3f(4, 1, 1, 1);
    } else {
      glVertexAttrib4f(3, 0, 0, 0, 0);  // unpainted: constant attributes
      glVertexAttrib3f(4, 1, 1, 1);
    }
    if (k == 1) {  // the eyes: their rest normals, where the iris is (the vertex shader)
      muscle::Mesh copy = mesh;
      if (copy.normals.size() != n) muscle::computeNormals(copy);
      g.tint = arrayBuffer(4, 3, copy.normals.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
    }
    const std::vector<std::uint32_t>& indices = k == 0 ? s.skinSurface.indices() : mesh.indices;
    std::vector<glm::vec3> normals = mesh.normals;
    if (normals.size() != n) {
      muscle::Mesh copy = mesh;
      muscle::computeNormals(copy);
      normals = std::move(copy.normals);
    }
    std::vector<bool> always(k == 0 ? n : 0);
    for (std::size_t i = 0; i < always.size(); ++i) always[i] = paint.marks[i].x > 0 || paint.cavity[i] > 0;
    // the triangles by the opening they show through (an eyeball's: its first vertex's eye)
    std::array<std::vector<std::uint32_t>, kOpenings> through;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
      const Opening opening = k == 0                                      ? skinOpening[t / 3]
                              : g.material == 1                           ? eyeVertexOpening[indices[t]]
                              : g.material >= 2 && !s.rim[kMouth].empty() ? kMouth
                                                                          : kAnywhere;
      through[opening].insert(through[opening].end(), indices.begin() + static_cast<std::ptrdiff_t>(t),
                              indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
    }
    std::vector<std::uint32_t> perView;
    for (std::size_t view = 0; view <= kEveryTriangle; ++view)
      for (std::size_t opening = 0; opening < kOpenings; ++opening) {
        const auto drawn = view == kEveryTriangle ? through[opening]
                                                  : visibleTriangles(through[opening], normals,
                                                                     viewDirection(static_cast<View>(view)), always);
        g.first[view][opening] = static_cast<GLsizei>(perView.size());
        g.count[view][opening] = static_cast<GLsizei>(drawn.size());
        perView.insert(perView.end(), drawn.begin(), drawn.end());
      }
    glGenBuffers(1, &g.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(perView.size() * 4), perView.data(), GL_STATIC_DRAW);
    s.meshes.push_back(g);
  }
  // The neck below the cut (never posed: the head turns above it).
  std::vector<std::uint32_t> rimVertex;
  const muscle::Mesh neck = neckExtension(restSkin, 0.3f, &rimVertex);
  if (!neck.positions.empty()) {
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    const std::size_t n = neck.positions.size();
    g.positions = arrayBuffer(0, 3, neck.positions.data(), n * sizeof(glm::vec3), GL_DYNAMIC_DRAW);
    // in the shadow under the head, deeper further down (a darker tint: occlusion would be the
    // mouth's, which follows its opening)
    std::vector<float> occlusion(n, 0.0f), shadow(n);
    std::vector<glm::vec3> normals = neck.normals;
    const float cut = neck.positions.front().y;
    for (std::size_t i = 0; i < n; ++i) {
      const float below = cut - neck.positions[i].y;
      shadow[i] = 1 - 0.3f * std::clamp(below / 0.05f, 0.0f, 1.0f);
      if (below < 1e-6f && rimVertex[i] < restSkin.normals.size())
        normals[i] = restSkin.normals[rimVertex[i]];  // a smooth join
    }
    g.normals = arrayBuffer(1, 3, normals.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
    g.occlusion = arrayBuffer(2, 1, occlusion.data(), n * sizeof(float), GL_STATIC_DRAW);
    glVertexAttrib4f(3, 0, 0, 0, 0);
    std::vector<glm::vec3> tint(n);
    for (std::size_t i = 0; i < n; ++i) tint[i] = paint.tint[rimVertex[i]] * shadow[i];
    g.tint = arrayBuffer(4, 3, tint.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
    for (std::size_t k = 0; k < 4; ++k) g.count[k][kAnywhere] = static_cast<GLsizei>(neck.indices.size());
    s.neckRest = neck.positions;
    s.neckRim = rimVertex;
    s.neckFollow.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      s.rimRest.push_back(restSkin.positions[rimVertex[i]]);
      s.neckFollow[i] = std::max(0.0f, 1 - (cut - neck.positions[i].y) / 0.02f);  // the top 2 cm follow the rim
    }
    glGenBuffers(1, &g.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(neck.indices.size() * 4), neck.indices.data(),
                 GL_STATIC_DRAW);
    s.meshes.push_back(g);
  }
  glBindVertexArray(0);
  update(head);
  s.timings = {};
}

Renderer::~Renderer() {
  auto& s = *state_;
  for (auto& g : s.meshes) {
    for (GLuint b : {g.positions, g.normals, g.occlusion, g.marks, g.tint, g.indices})
      if (b) glDeleteBuffers(1, &b);
    glDeleteVertexArrays(1, &g.vao);
  }
  glDeleteFramebuffers(1, &s.msFbo);
  glDeleteFramebuffers(1, &s.fbo);
  glDeleteRenderbuffers(1, &s.msColour);
  glDeleteRenderbuffers(1, &s.msDepth);
  glDeleteRenderbuffers(1, &s.colour);
  glDeleteProgram(s.program);
  glDeleteProgram(s.eyeProgram);
}

void Renderer::update(const muscle::Head& head) {
  auto& s = *state_;
  const auto start = std::chrono::steady_clock::now();
  s.skinSurface.refine(head.skin.positions, s.refinedSkin.positions);
  if (s.refinedSkin.indices.empty()) s.refinedSkin.indices = s.skinSurface.indices();
  muscle::computeNormals(s.refinedSkin);
  s.timings.subdivideMs += millisecondsSince(start);
  // Light inside the mouth grows with the opening, from a little when shut (the teeth glimpsed
  // through a slit are in shadow) to all of it at an eighth of the mouth's width (/f/ shows its
  // incisors half lit).
  if (!s.upperRim.empty() && !s.lowerRim.empty()) {
    auto meanHeight = [&](const std::vector<std::uint32_t>& rim) {
      float sum = 0;
      for (auto v : rim) sum += head.skin.positions[v].y;
      return sum / static_cast<float>(rim.size());
    };
    const float t = std::clamp((meanHeight(s.upperRim) - meanHeight(s.lowerRim)) / (0.12f * s.mouthWidth), 0.0f, 1.0f);
    s.mouthLight = 0.15f + 0.85f * t * t * (3 - 2 * t);
  }
  const auto upload = std::chrono::steady_clock::now();
  for (std::size_t opening = kMouth; opening < kOpenings; ++opening) {
    std::vector<glm::vec3> rim;
    for (std::uint32_t v : s.rim[opening]) rim.push_back(s.refinedSkin.positions[v]);
    auto& bounds = s.openingBounds[opening];
    bounds.clear();
    if (opening == kMouth || rim.empty())
      bounds = std::move(rim);
    else
      addEyeOpening(rim, head.eyes.positions, s.eyeballVertices[opening], s.eyeballTriangles[opening], bounds);
  }
  s.drawnPositions.clear();
  for (std::size_t k = 0; k < std::size(muscle::kHeadParts); ++k) {  // the neck's extension stays
    const muscle::Mesh& m = k == 0 ? s.refinedSkin : head.*muscle::kHeadParts[k].member;
    const GpuMesh& g = s.meshes[k];
    s.drawnPositions.insert(s.drawnPositions.end(), m.positions.begin(), m.positions.end());
    std::vector<glm::vec3> computed;
    const std::vector<glm::vec3>* normals = &m.normals;
    if (m.normals.size() != m.positions.size()) {
      muscle::Mesh copy = m;
      muscle::computeNormals(copy);
      computed = std::move(copy.normals);
      normals = &computed;
    }
    glBindBuffer(GL_ARRAY_BUFFER, g.positions);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(m.positions.size() * sizeof(glm::vec3)),
                    m.positions.data());
    glBindBuffer(GL_ARRAY_BUFFER, g.normals);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(normals->size() * sizeof(glm::vec3)), normals->data());
  }
  if (!s.neckRest.empty()) {  // the extension's top follows the rim
    s.neckPosed.resize(s.neckRest.size());
    for (std::size_t i = 0; i < s.neckRest.size(); ++i)
      s.neckPosed[i] = s.neckRest[i] + s.neckFollow[i] * (s.refinedSkin.positions[s.neckRim[i]] - s.rimRest[i]);
    glBindBuffer(GL_ARRAY_BUFFER, s.meshes.back().positions);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(s.neckPosed.size() * sizeof(glm::vec3)),
                    s.neckPosed.data());
    s.drawnPositions.insert(s.drawnPositions.end(), s.neckPosed.begin(), s.neckPosed.end());
  }
  s.timings.drawMs += millisecondsSince(upload);
}

const RenderTimings& Renderer::timings() const { return state_->timings; }
std::size_t Renderer::skinTriangleCount() const { return state_->skinSurface.indices().size() / 3; }

glm::vec3 viewDirection(View view) {
  return view == View::Front  ? glm::vec3(0, 0, 1)
         : view == View::Side ? glm::vec3(1, 0, 0)
                              : glm::normalize(glm::vec3(0.6f, 0.05f, 0.8f));
}

HeadBounds boundsOf(const muscle::Mesh& skin) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : skin.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return {(lo + hi) * 0.5f, glm::length(hi - lo) * 0.5f, (hi.y - lo.y) * 0.5f};
}

Camera cameraFor(const RenderOptions& o, const HeadBounds& head) {
  // Perspective, framing the head; the side view looks at the face's left profile.
  Camera c;
  const glm::vec3 direction = o.direction ? glm::normalize(*o.direction) : viewDirection(o.view);
  c.fovY = glm::radians(22.0f);
  c.aspect = static_cast<float>(o.size.width) / static_cast<float>(o.size.height);
  c.target = o.framed ? o.frameCentre : head.centre;
  // Filling the frame leaves a quarter more than the head's height: the face is nearer the
  // camera than the centre, so it looks larger.
  const float radius = o.framed ? o.frameRadius : o.fill ? head.halfHeight * 1.25f : head.radius;
  const float distance =
      radius / std::sin(c.fovY * 0.5f) * (c.aspect < 1 ? 1.0f / c.aspect : 1.0f) * 0.92f / std::max(o.zoom, 0.05f);
  c.eye = c.target + direction * distance;
  // near and far planes around the whole head, wherever the camera looks
  const float farthest = glm::distance(c.eye, head.centre) + head.radius;
  c.zNear = std::max(0.005f, distance * 0.2f);
  c.zFar = farthest * 1.5f;
  return c;
}

void Renderer::drawOffscreen(const RenderOptions& o) {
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
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE || glGetError() == GL_OUT_OF_MEMORY)
      throw RenderLimit("the OpenGL driver cannot make a " + std::to_string(w) + "×" + std::to_string(h) +
                        " picture (out of memory?); try a smaller picture");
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
  const Camera camera = cameraFor(o, s.bounds);
  const glm::mat4 viewProjection = glm::perspective(camera.fovY, camera.aspect, camera.zNear, camera.zFar) *
                                   glm::lookAt(camera.eye, camera.target, glm::vec3(0, 1, 0));

  // Only the pixels the head can cover are cleared, drawn and resolved: under llvmpipe the
  // multisampled clear and resolve of the whole picture cost a quarter of a 640×480 frame, and
  // the background around the head is the resolved picture's plain clear.
  const auto [left, bottom, coveredWidth, coveredHeight] = coveredPixels(s.drawnPositions, viewProjection, w, h);
  glClearColor(o.background.r, o.background.g, o.background.b, 1);
  glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
  glDisable(GL_SCISSOR_TEST);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER, s.msFbo);
  glViewport(0, 0, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(left, bottom, coveredWidth, coveredHeight);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_MULTISAMPLE);
  glEnable(GL_CULL_FACE);  // every part is closed or seen from outside: back faces are hidden
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (GLuint program : {s.program, s.eyeProgram}) {
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "viewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glUniform3fv(glGetUniformLocation(program, "cameraPosition"), 1, glm::value_ptr(camera.eye));
    glUniform1f(glGetUniformLocation(program, "mouthLight"), s.mouthLight);
  }
  // What shows only through an opening is drawn within the rectangle round its picture
  // (render/openings.h).
  std::array<std::array<int, 4>, kOpenings> scissor;
  scissor[kAnywhere] = {left, bottom, coveredWidth, coveredHeight};
  for (std::size_t opening = kMouth; opening < kOpenings; ++opening)
    scissor[opening] =
        o.onlyThroughOpenings ? coveredPixels(s.openingBounds[opening], viewProjection, w, h) : scissor[kAnywhere];
  const auto view = o.direction ? kEveryTriangle : static_cast<std::size_t>(o.view);
  for (const auto& g : s.meshes) {
    const GLuint program = g.material == 1 ? s.eyeProgram : s.program;
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "material"), g.material);
    glBindVertexArray(g.vao);
    for (std::size_t opening = 0; opening < kOpenings; ++opening) {
      const auto [x, y, width, height] = scissor[opening];
      if (g.count[view][opening] == 0 || width == 0 || height == 0) continue;
      glScissor(x, y, width, height);
      glDrawElements(GL_TRIANGLES, g.count[view][opening], GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(g.first[view][opening]) * 4));
    }
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.msFbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.fbo);
  const int right = left + coveredWidth, top = bottom + coveredHeight;
  if (coveredWidth > 0 && coveredHeight > 0)
    glBlitFramebuffer(left, bottom, right, top, left, bottom, right, top, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void Renderer::blitTo(unsigned framebuffer, int x, int y, int width, int height) const {
  const auto& s = *state_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  const bool sameSize = width == s.width && height == s.height;
  glBlitFramebuffer(0, 0, s.width, s.height, x, y, x + width, y + height, GL_COLOR_BUFFER_BIT,
                    sameSize ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

Image Renderer::draw(const RenderOptions& o) {
  auto& s = *state_;
  const auto start = std::chrono::steady_clock::now();
  drawOffscreen(o);
  glFinish();  // the drawing done, so that the read-back time is the read-back's
  s.timings.drawMs += millisecondsSince(start);
  const auto readStart = std::chrono::steady_clock::now();
  const int w = o.size.width, h = o.size.height;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fbo);
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  flipRows(img);  // GL's rows run bottom-up; images run top-down
  s.timings.readbackMs += millisecondsSince(readStart);
  ++s.timings.draws;
  return img;
}

void flipRows(Image& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height / 2; ++y)
    std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>((image.height - 1 - y) * row));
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
