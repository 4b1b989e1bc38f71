// Headless head renderer (OpenGL 3.3 core through libepoxy).
#include "render/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <limits>
#include <map>
#include <stdexcept>

#include "kouxing/error.h"
#include "render/clothes.h"
#include "render/groom.h"
#include "render/level_of_detail.h"
#include "render/materials.h"
#include "render/openings.h"
#include "render/shaders.h"
#include "render/skin_paint.h"
#include "render/subdivision.h"

namespace kouxing::render {
namespace {

GLuint compile(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(ErrorKind::Data, std::string("the OpenGL driver does not compile kouxing's shader: ") + log);
  }
  return s;
}

// x^(1/2.2) (the pictures' gamma) of a linear colour, from a table over √x (fine where hair is
// dark): the strands' colours are encoded on the CPU, a few thousand a frame.
glm::vec3 encodedColour(glm::vec3 linear) {
  static const std::array<float, 1025> table = [] {
    std::array<float, 1025> t{};
    for (std::size_t k = 0; k < t.size(); ++k) {
      const float root = float(k) / 1024.0f;
      t[k] = std::pow(root * root, 1 / 2.2f);
    }
    return t;
  }();
  glm::vec3 out;
  for (int c = 0; c < 3; ++c) {
    const float at = std::sqrt(std::clamp(linear[c], 0.0f, 1.0f)) * 1024.0f;
    const auto k = std::min(static_cast<std::size_t>(at), std::size_t{1023});
    out[c] = table[k] + (at - float(k)) * (table[k + 1] - table[k]);
  }
  return out;
}

// Every shader starts with the version, whether it is the detailed look's, what it is specialised
// for (`defines`), the material colours and lights (render/materials.h) and the lights' functions.
GLuint link(const char* vertexBody, const char* fragmentBody, bool detailed, const std::string& defines = {}) {
  const std::string preamble = std::string("#version 330 core\n#define DETAILED ") + (detailed ? "1\n" : "0\n") +
                               defines + glslMaterialConstants() + shaders::kLighting;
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
  if (!ok) throw Error(ErrorKind::Data, "the OpenGL driver does not link kouxing's shader program");
  return program;
}

// What a triangle shows through: anywhere the head is, or only an opening of the skin (the
// mouth's slit, an eye's lids; render/openings.h), whose rectangle scissors it.
enum Opening : std::size_t { kAnywhere, kMouth, kLeftEye, kRightEye, kOpenings };

struct GpuMesh {
  GLuint vao = 0, positions = 0, normals = 0, occlusion = 0, marks = 0, tint = 0, marks2 = 0, rest = 0, indices = 0;
  // The index buffer holds, for each level of detail (all the triangles, then the coarser list
  // for pictures of large pixels), one list of triangles per view (front, side, three-quarter),
  // then every triangle, for a camera anywhere (RenderOptions::direction); each list in turn
  // holds the triangles shown through each opening (`first`, `count`: [level][view][opening]).
  std::array<std::array<std::array<GLsizei, kOpenings>, 4>, 2> first{}, count{};
  int material = 0;
  bool isStatic = false;  // never moves (the body, its shirt): drawn once under every frame
};

// The largest pixel (metres on the skin) the skin's finer detail and every triangle are drawn for
// (drawOffscreen); a picture of larger pixels draws the coarser triangles (level_of_detail.h),
// within kCoarseErrorM of the surface (a third of such a pixel) for the skin, and within
// kCoarseInsideErrorM (0.4 mm) for what shows only through the mouth and between the lids (the
// teeth, gums, tongue and eyeballs) and for the key light's shadow caster in such pictures
// (under one of the shadow map's 0.7 mm texels).
constexpr float kFineDetailPixelM = 0.6f * 0.0013f / 1.25f;
constexpr float kCoarseErrorM = kFineDetailPixelM / 3, kCoarseInsideErrorM = 0.0004f;
// ... and one brow hair or lash in kLineThinning, each as dark as that many in one pixel, and one
// lock of the scalp's in kLockThinning (the hair's layer under them carries its colour and flow).
constexpr std::size_t kLineThinning = 2, kLockThinning = 2;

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
  // Programs: the surfaces lit per vertex, the eyes per pixel, the strands, the key light's
  // depth and the backdrop (render/shaders.h); the eyes' and the hair layer's a level of detail
  // each (the coarse level's without what is finer than its pixels).
  std::array<GLuint, 2> eyePrograms{}, layerPrograms{};
  GLuint depthProgram = 0, backdropProgram = 0, emptyVao = 0;
  GLuint lockProgram = 0, lineProgram = 0;  // the strands: locks as ribbons, the fine hairs as lines
  // The surfaces' program, one a material (llvmpipe runs every side of a branch, so one shader for
  // all of them would cost every vertex all of them; 1, the eyes, has its own), and the skin's
  // with its finer scales of detail too, for pictures whose pixels show them (kFineDetailPixelM).
  std::array<GLuint, 6> surfaceProgram{};
  GLuint fineSkinProgram = 0;
  std::vector<GLuint> litPrograms;  // every program above that the lights' uniforms go to
  HeadBounds bounds;                // of the rest skin
  Look look;
  // The key light's shadow map, drawn each frame from the posed head.
  GLuint shadowFbo = 0, shadowDepth = 0;
  GLuint detailPlane = 0;  // the fine detail's noise lattices (render/skin_paint.h), texture unit 1
  static constexpr int kShadowSize = 512;
  // what casts the shadows: the posed cage (the skin as the muscle core moves it, unrefined: the
  // map's texels are coarser than its faces anyway)
  GLuint shadowVao = 0, shadowPositions = 0, shadowIndices = 0;
  // the caster's triangles: all of the cage's, then the coarser list (level_of_detail.h)
  std::array<GLsizei, 2> shadowIndexCount{};
  glm::mat4 lightViewProjection{1};
  // The eyes: where each eyeball's iris and pupil end (sin of their angle from its axis).
  float irisSine = 0.38f, pupilSine = 0.12f;
  // The hair, brows and lashes: grown once, posed each update; two drawn vertices a point.
  Groom groom;
  std::vector<glm::vec3> strandPoints, strandNormals;  // posed points, and each strand's root normal
  std::vector<glm::vec3> strandDrawn, strandTangent;   // two a point: positions and tangents drawn
  std::vector<glm::vec4> strandLit;                    // two a point: the colour as lit, and 1 for a lock
  glm::vec3 strandsLitFrom{0};                         // the camera they were last chosen and lit for
  std::size_t strandsLevel = 0;                        // and the level of detail
  GLuint strandVao = 0, strandPositions = 0, strandTangents = 0, strandStatic = 0, strandKind = 0, strandIndices = 0;
  // each strand's triangles (a lock) or lines (a brow hair, a lash); what a frame draws of them,
  // the locks' first (those rooted on the far side of the head left out), and for which camera
  std::vector<std::vector<std::uint32_t>> strandIndexLists;
  std::vector<std::size_t> strandRootAt;  // where each strand's points begin in strandPoints
  std::vector<std::uint32_t> strandsDrawn;
  std::vector<bool> strandShown;
  GLsizei lockIndexCount = 0, lineIndexCount = 0;
  // the hair's layer over the scalp (render/groom.h HairLayer): posed each update
  GLuint layerVao = 0, layerPositions = 0, layerNormals = 0, layerFlow = 0, layerRest = 0, layerRestFlow = 0,
         layerIndices = 0;
  std::vector<glm::vec3> layerPosed, layerPosedNormals, layerPosedFlow;
  // framebuffers: multisampled colour + depth, resolved into a plain colour target
  GLuint msFbo = 0, msColour = 0, msDepth = 0, fbo = 0, colour = 0;
  // the backdrop at the picture's size, drawn when the size or its colour changes, copied under
  // every frame
  GLuint backdropFbo = 0, backdropColour = 0;
  glm::vec3 backdropDrawn{-1};
  glm::ivec2 backdropSize{0};
  glm::mat4 backdropCamera{0};
  std::array<int, 4> lastCovered{0, 0, 0, 0};  // the pixels the last frame drew its head in
  bool backdropShadows = false;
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
  std::vector<glm::vec3> staticPositions;  // of the parts that never move (the body, its shirt)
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

SubdivisionSurface drawnSkinSurface(const muscle::Mesh& skin, const muscle::FaceRig* rig, int levels,
                                    const muscle::Mesh& eyes) {
  try {
    return SubdivisionSurface(skin, levels, levelsAroundTheFeatures(rig, eyes, levels));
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

namespace {

// A mesh that never moves, drawn whole from every view.
GpuMesh staticMesh(const muscle::Mesh& mesh, int material, const std::vector<glm::vec3>& tint) {
  GpuMesh g;
  g.material = material;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  const std::size_t n = mesh.positions.size();
  g.positions = arrayBuffer(0, 3, mesh.positions.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
  g.normals = arrayBuffer(1, 3, mesh.normals.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
  const std::vector<float> occlusion(n, 0.0f);
  g.occlusion = arrayBuffer(2, 1, occlusion.data(), n * sizeof(float), GL_STATIC_DRAW);
  g.tint = arrayBuffer(4, 3, tint.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
  glVertexAttrib4f(3, 0, 0, 0, 0);
  glVertexAttrib4f(5, 0, 0, 0.4f, 1);          // (all of the skin's fine detail on the body's)
  glBindBuffer(GL_ARRAY_BUFFER, g.positions);  // never moving: its rest is where it is
  glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(6);
  glGenBuffers(1, &g.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * 4), mesh.indices.data(),
               GL_STATIC_DRAW);
  for (auto& level : g.count)
    for (auto& view : level) view[kAnywhere] = static_cast<GLsizei>(mesh.indices.size());
  g.isStatic = true;
  return g;
}

}  // namespace

void Renderer::addBody(const muscle::Mesh& bodyMesh, const muscle::Mesh& restSkin, const SkinPaint& paint) {
  auto& s = *state_;
  muscle::Mesh body = bodyMesh;
  if (body.normals.size() != body.positions.size()) muscle::computeNormals(body);
  // Its top rim is the skin's cut: each of its vertices there moved onto the drawn skin's nearest
  // rim vertex, with its normal (the drawn skin's rim lies a little inside the cage's), so that
  // the two surfaces meet without a seam of light or a crack.
  float cut = 1e30f, top = -1e30f;
  for (const auto& p : restSkin.positions) cut = std::min(cut, p.y);
  for (const auto& p : body.positions) top = std::max(top, p.y);
  std::vector<std::uint32_t> rim;
  for (std::uint32_t v = 0; v < restSkin.positions.size(); ++v)
    if (restSkin.positions[v].y < cut + 0.0005f) rim.push_back(v);
  std::vector<glm::vec3> tint(body.positions.size(), glm::vec3(1));
  for (std::size_t v = 0; v < body.positions.size(); ++v) {
    if (rim.empty() || body.positions[v].y < top - 0.0005f) continue;
    const auto nearest = *std::min_element(rim.begin(), rim.end(), [&](std::uint32_t a, std::uint32_t b) {
      return glm::distance(restSkin.positions[a], body.positions[v]) <
             glm::distance(restSkin.positions[b], body.positions[v]);
    });
    body.positions[v] = restSkin.positions[nearest];
    body.normals[v] = restSkin.normals[nearest];
    tint[v] = paint.tint[nearest];
  }
  // The drawn rim has a vertex between each two of the cage's (on the cage's edge, a little
  // outside the line between the moved ones): a strip of triangles from the drawn rim to the
  // body's closes the sliver between them, walked round the neck by angle.
  std::vector<std::uint32_t> bodyRim;
  for (std::uint32_t v = 0; v < body.positions.size(); ++v)
    if (body.positions[v].y >= top - 0.0005f) bodyRim.push_back(v);
  if (rim.size() >= 3 && bodyRim.size() >= 3) {
    glm::vec3 axis(0);
    for (auto v : rim) axis += restSkin.positions[v];
    axis /= float(rim.size());
    auto angle = [&](const glm::vec3& p) { return std::atan2(p.x - axis.x, p.z - axis.z); };
    auto byAngle = [&](std::vector<std::uint32_t>& loop, const std::vector<glm::vec3>& at) {
      std::sort(loop.begin(), loop.end(), [&](auto a, auto b) { return angle(at[a]) < angle(at[b]); });
    };
    byAngle(rim, restSkin.positions);
    byAngle(bodyRim, body.positions);
    std::vector<std::uint32_t> strip;  // indices into the body mesh; the drawn rim's appended
    const auto first = static_cast<std::uint32_t>(body.positions.size());
    for (auto v : rim) {
      body.positions.push_back(restSkin.positions[v]);
      body.normals.push_back(restSkin.normals[v]);
      tint.push_back(paint.tint[v]);
    }
    const std::size_t n = rim.size(), m = bodyRim.size();
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {  // a zipper: advance whichever loop's next point comes first round the neck
      const std::uint32_t a = first + static_cast<std::uint32_t>(i % n), b = bodyRim[j % m];
      const float nextRim = i < n ? angle(restSkin.positions[rim[(i + 1) % n]]) + (i + 1 >= n ? 6.2832f : 0.0f) : 1e9f;
      const float nextBody = j < m ? angle(body.positions[bodyRim[(j + 1) % m]]) + (j + 1 >= m ? 6.2832f : 0.0f) : 1e9f;
      if (nextRim <= nextBody) {
        strip.insert(strip.end(), {a, first + static_cast<std::uint32_t>((i + 1) % n), b});
        ++i;
      } else {
        strip.insert(strip.end(), {a, bodyRim[(j + 1) % m], b});
        ++j;
      }
    }
    // facing out from the neck: each triangle turned so
    for (std::size_t t = 0; t + 2 < strip.size(); t += 3) {
      const glm::vec3 p0 = body.positions[strip[t]], p1 = body.positions[strip[t + 1]],
                      p2 = body.positions[strip[t + 2]];
      const glm::vec3 out = (p0 + p1 + p2) / 3.0f - glm::vec3(axis.x, (p0.y + p1.y + p2.y) / 3.0f, axis.z);
      if (glm::dot(glm::cross(p1 - p0, p2 - p0), out) < 0) std::swap(strip[t + 1], strip[t + 2]);
    }
    body.indices.insert(body.indices.end(), strip.begin(), strip.end());
  }
  // the skin's tint at the rim carried down the neck, fading to plain below
  glm::vec3 rimTint(0);
  for (auto v : rim) rimTint += paint.tint[v];
  if (!rim.empty()) rimTint /= float(rim.size());
  for (std::size_t v = 0; v < tint.size(); ++v)
    if (body.positions[v].y < top - 0.0005f) tint[v] = rimTint;
  // dressed: only the skin the shirt leaves bare is drawn
  const Dressed dressed = dress(body);
  tint.resize(dressed.bare.positions.size(), rimTint);
  s.meshes.push_back(staticMesh(dressed.bare, 0, tint));
  for (const auto* part : {&dressed.bare, &dressed.shirt}) {
    if (part == &dressed.shirt && !part->positions.empty())
      s.meshes.push_back(staticMesh(*part, 5, std::vector<glm::vec3>(part->positions.size(), glm::vec3(1))));
    for (auto v : part->indices) s.staticPositions.push_back(part->positions[v]);
  }
}

Renderer::Renderer(const muscle::Head& head, const muscle::FaceRig* rig, int subdivisionLevels, const Look* look)
    // the lids are refined as finely as the lips only for the detailed look (their lashes root there)
    : state_(std::make_unique<State>(
          drawnSkinSurface(head.skin, rig, subdivisionLevels, look && look->detailed ? head.eyes : muscle::Mesh{}))) {
  auto& s = *state_;
  if (look) {
    s.look = *look;
  } else {  // no look asked for: the bare head, brows and lashes painted
    s.look.detailed = false;
    s.look.eyes = {kIrisAlbedo, kIrisAlbedo * 0.5f, {}};
  }
  const bool detailed = s.look.detailed;
  for (int material : {0, 2, 3, 4, 5})
    s.surfaceProgram[static_cast<std::size_t>(material)] =
        link(shaders::kSurfaceVertex, shaders::kSurfaceFragment, detailed,
             "#define MATERIAL " + std::to_string(material) + "\n#define FINE_DETAIL 0\n#define SKIN_DETAIL " +
                 (material == 0 ? "1\n" : "0\n"));
  if (detailed)
    s.fineSkinProgram = link(shaders::kSurfaceVertex, shaders::kSurfaceFragment, detailed,
                             "#define MATERIAL 0\n#define FINE_DETAIL 1\n#define SKIN_DETAIL 1\n");
  for (std::size_t level = 0; level < 2; ++level) {  // (the coarse level's: level_of_detail.h)
    const std::string coarse = level == 0 ? "#define COARSE 0\n" : "#define COARSE 1\n";
    s.eyePrograms[level] = link(shaders::kEyeVertex, shaders::kEyeFragment, detailed, coarse);
    s.layerPrograms[level] = link(shaders::kHairLayerVertex, shaders::kHairLayerFragment, detailed, coarse);
  }
  s.lockProgram = link(shaders::kStrandVertex, shaders::kStrandFragment, detailed, "#define LINES 0\n");
  s.lineProgram = link(shaders::kStrandVertex, shaders::kStrandFragment, detailed, "#define LINES 1\n");
  s.depthProgram = link(shaders::kDepthVertex, shaders::kDepthFragment, detailed);
  s.backdropProgram = link(shaders::kBackdropVertex, shaders::kBackdropFragment, detailed);
  for (GLuint program : s.surfaceProgram)
    if (program) s.litPrograms.push_back(program);
  if (s.fineSkinProgram) s.litPrograms.push_back(s.fineSkinProgram);
  s.litPrograms.insert(s.litPrograms.end(), {s.eyePrograms[0], s.eyePrograms[1], s.lockProgram, s.lineProgram,
                                             s.layerPrograms[0], s.layerPrograms[1]});
  glGenVertexArrays(1, &s.emptyVao);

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
  SkinPaint paint = paintSkin(restSkin, head.skin, rig, head.eyes);
  // The eyeballs and lids as found on the head; the iris and pupil at the face table's sizes.
  const muscle::EyeRegion eyeRegion = muscle::findEyeRegion(head.skin, head.eyes);
  if (eyeRegion.found() && s.look.face.eyes.irisDiameterMm > 0) {
    const float radius = eyeRegion.eyes[0].radius;
    s.irisSine = std::clamp(float(s.look.face.eyes.irisDiameterMm) * 0.0005f / radius, 0.1f, 0.7f);
    s.pupilSine = std::clamp(float(s.look.face.eyes.pupilDiameterMm) * 0.0005f / radius, 0.02f, 0.9f * s.irisSine);
  }
  // Hair, brows and lashes grown on the skin, which then paints no brows of its own (a faint
  // shade under the hairs) and takes the hair's colour where it grows.
  if (s.look.detailed) {
    s.groom = growHair(restSkin, eyeRegion, s.look.face, s.look.hair);
    for (std::size_t v = 0; v < paint.marks.size(); ++v) {
      paint.marks[v].z *= 0.55f;
      paint.marks[v].w *= 0.5f;
      if (v < s.groom.scalpCover.size()) paint.marks2[v].y = s.groom.scalpCover[v];
    }
    const std::vector<float> shown = fineDetailShown(paint);  // (none under the hair)
    for (std::size_t v = 0; v < shown.size(); ++v) paint.marks2[v].w = shown[v];
  }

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
      g.marks2 = arrayBuffer(5, 4, paint.marks2.data(), n * sizeof(glm::vec4), GL_STATIC_DRAW);
      g.rest = arrayBuffer(6, 3, restSkin.positions.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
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
    if (k != 0) glVertexAttrib4f(5, 0, 0, 0.4f, 0), glVertexAttrib3f(6, 0, 0, 0);
    if (k == 1) {  // the eyes: each vertex's direction from its eyeball's centre at rest (the iris)
      std::vector<glm::vec3> direction(n, glm::vec3(0, 0, 1));
      for (std::size_t v = 0; v < n; ++v) {
        glm::vec3 centre = mesh.positions[v].x > 0 ? glm::vec3(0.03f, 0, 0) : glm::vec3(-0.03f, 0, 0);
        if (eyeRegion.found()) centre = eyeRegion.eyes[mesh.positions[v].x > 0 ? 0 : 1].centre;
        const glm::vec3 d = mesh.positions[v] - centre;
        if (glm::length(d) > 0) direction[v] = glm::normalize(d);
      }
      if (!eyeRegion.found()) {  // no eyeballs found: the rest normals, as forward as the iris
        muscle::Mesh copy = mesh;
        if (copy.normals.size() != n) muscle::computeNormals(copy);
        direction = copy.normals;
      }
      g.tint = arrayBuffer(4, 3, direction.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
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
    // The coarser lists: the skin round the lips' meeting line, the lids' margins and the mouth's
    // inside (and a ring round them) as they are, the rest of it and the other parts simplified.
    std::vector<bool> keep;
    if (k == 0) {
      keep.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        keep[i] = paint.cavity[i] > 0 || paint.marks[i].y > 0 || paint.marks2[i].x > 0;
      keep = grownBy(indices, std::move(keep), 1);
    }
    std::array<std::vector<std::uint32_t>, kOpenings> coarser;
    for (std::size_t opening = 0; opening < kOpenings; ++opening)
      coarser[opening] =
          coarserTriangles(mesh.positions, through[opening], keep, k == 0 ? kCoarseErrorM : kCoarseInsideErrorM);
    std::vector<std::uint32_t> perView;
    for (std::size_t level = 0; level < 2; ++level)
      for (std::size_t view = 0; view <= kEveryTriangle; ++view)
        for (std::size_t opening = 0; opening < kOpenings; ++opening) {
          const auto& triangles = level == 0 ? through[opening] : coarser[opening];
          const auto drawn = view == kEveryTriangle
                                 ? triangles
                                 : visibleTriangles(triangles, normals, viewDirection(static_cast<View>(view)), always);
          g.first[level][view][opening] = static_cast<GLsizei>(perView.size());
          g.count[level][view][opening] = static_cast<GLsizei>(drawn.size());
          perView.insert(perView.end(), drawn.begin(), drawn.end());
        }
    glGenBuffers(1, &g.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(perView.size() * 4), perView.data(), GL_STATIC_DRAW);
    s.meshes.push_back(g);
  }
  // The body below the neck's cut, and its shirt (never posed: the head turns above them); a
  // head without a body gets the neck continued instead.
  if (!head.body.positions.empty()) addBody(head.body, restSkin, paint);
  std::vector<std::uint32_t> rimVertex;
  const muscle::Mesh neck = head.body.positions.empty() ? neckExtension(restSkin, 0.3f, &rimVertex) : muscle::Mesh{};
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
    glVertexAttrib4f(5, 0, 0, 0.4f, 1);  // (constant attributes are the context's: all alike)
    glVertexAttrib3f(6, 0, 0, 0);
    std::vector<glm::vec3> tint(n);
    for (std::size_t i = 0; i < n; ++i) tint[i] = paint.tint[rimVertex[i]] * shadow[i];
    g.tint = arrayBuffer(4, 3, tint.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
    for (auto& level : g.count)
      for (auto& view : level) view[kAnywhere] = static_cast<GLsizei>(neck.indices.size());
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
  // The strands: each point drawn twice (either side of the ribbon), its quads' triangles fixed.
  if (!s.groom.strands.empty()) {
    std::vector<glm::vec4> ribbon;  // side, width, along, shade
    for (const Strand& strand : s.groom.strands) {
      const auto first = static_cast<std::uint32_t>(ribbon.size());
      const std::size_t n = strand.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const float along = n > 1 ? float(i) / float(n - 1) : 0.0f;
        const float width = strand.rootWidth + (strand.tipWidth - strand.rootWidth) * along;
        for (float side : {-1.0f, 1.0f}) ribbon.emplace_back(side, width, along, strand.shade);
      }
      s.strandRootAt.push_back(first / 2);
      std::vector<std::uint32_t>& indices = s.strandIndexLists.emplace_back();
      for (std::uint32_t i = 0; i + 1 < n; ++i) {
        const std::uint32_t a = first + 2 * i;
        if (strand.kind == StrandKind::Scalp)  // a lock: a ribbon, two triangles a piece
          indices.insert(indices.end(), {a, a + 1, a + 2, a + 1, a + 3, a + 2});
        else  // a brow hair or a lash, narrower than a pixel: a line a piece (one of each pair)
          indices.insert(indices.end(), {a, a + 2});
      }
    }
    std::size_t most = 0;
    for (const auto& indices : s.strandIndexLists) most += indices.size();
    glGenVertexArrays(1, &s.strandVao);
    glBindVertexArray(s.strandVao);
    const std::size_t drawn = ribbon.size();
    s.strandPositions = arrayBuffer(0, 3, nullptr, drawn * sizeof(glm::vec3), GL_STREAM_DRAW);
    s.strandTangents = arrayBuffer(1, 3, nullptr, drawn * sizeof(glm::vec3), GL_STREAM_DRAW);
    s.strandStatic = arrayBuffer(2, 4, ribbon.data(), drawn * sizeof(glm::vec4), GL_STATIC_DRAW);
    s.strandKind = arrayBuffer(3, 4, nullptr, drawn * sizeof(glm::vec4), GL_STREAM_DRAW);
    glGenBuffers(1, &s.strandIndices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.strandIndices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(most * 4), nullptr, GL_DYNAMIC_DRAW);
  }
  if (!s.groom.layer.empty()) {
    const HairLayer& layer = s.groom.layer;
    const std::size_t n = layer.size();
    std::vector<glm::vec4> restFlow(n);
    for (std::size_t k = 0; k < n; ++k) {  // the rest flow in the head's frame, and the cover
      const std::uint32_t t = layer.frameTriangle[k];
      const auto& P = restSkin.positions;
      const auto& I = s.skinSurface.indices();
      const StrandFrame f = strandFrame(P[I[3 * t]], P[I[3 * t + 1]], P[I[3 * t + 2]], glm::vec3(1, 0, 0));
      const glm::vec3 q = layer.flow[k];
      restFlow[k] = glm::vec4(glm::normalize(q.x * f.tangent + q.y * f.bitangent + q.z * f.normal), layer.cover[k]);
    }
    glGenVertexArrays(1, &s.layerVao);
    glBindVertexArray(s.layerVao);
    s.layerPositions = arrayBuffer(0, 3, nullptr, n * sizeof(glm::vec3), GL_STREAM_DRAW);
    s.layerNormals = arrayBuffer(1, 3, nullptr, n * sizeof(glm::vec3), GL_STREAM_DRAW);
    s.layerFlow = arrayBuffer(2, 3, nullptr, n * sizeof(glm::vec3), GL_STREAM_DRAW);
    s.layerRest = arrayBuffer(3, 3, layer.rest.data(), n * sizeof(glm::vec3), GL_STATIC_DRAW);
    s.layerRestFlow = arrayBuffer(4, 4, restFlow.data(), n * sizeof(glm::vec4), GL_STATIC_DRAW);
    glGenBuffers(1, &s.layerIndices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.layerIndices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(layer.indices.size() * 4), layer.indices.data(),
                 GL_STATIC_DRAW);
  }
  glBindVertexArray(0);
  // The key light's depth map (also bound in the fast look, which does not draw it: its sampler
  // must name a depth texture).
  glGenTextures(1, &s.shadowDepth);
  glBindTexture(GL_TEXTURE_2D, s.shadowDepth);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, State::kShadowSize, State::kShadowSize, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  {  // (the fast look's hair layer samples it too)
    const std::vector<std::uint8_t> texels = detailPlaneTexels();
    glGenTextures(1, &s.detailPlane);
    glBindTexture(GL_TEXTURE_2D, s.detailPlane);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kDetailPlane, kDetailPlane, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glGenFramebuffers(1, &s.shadowFbo);
  glBindFramebuffer(GL_FRAMEBUFFER, s.shadowFbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, s.shadowDepth, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (s.look.detailed) {
    glGenVertexArrays(1, &s.shadowVao);
    glBindVertexArray(s.shadowVao);
    s.shadowPositions = arrayBuffer(0, 3, nullptr, head.skin.positions.size() * sizeof(glm::vec3), GL_STREAM_DRAW);
    const std::vector<std::uint32_t> caster =
        coarserTriangles(head.skin.positions, head.skin.indices, {}, kCoarseInsideErrorM);
    glGenBuffers(1, &s.shadowIndices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.shadowIndices);
    std::vector<std::uint32_t> both = head.skin.indices;
    both.insert(both.end(), caster.begin(), caster.end());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(both.size() * 4), both.data(), GL_STATIC_DRAW);
    s.shadowIndexCount = {static_cast<GLsizei>(head.skin.indices.size()), static_cast<GLsizei>(caster.size())};
    glBindVertexArray(0);
  }
  {  // the light looks at the head along the key's direction, its box round the head and its hair
    const glm::vec3 key = glm::normalize(glm::vec3(0.45f, 0.55f, 0.70f));  // shaders::kLighting's
    const float r = s.bounds.radius * 1.15f;
    s.lightViewProjection = glm::ortho(-r, r, -r, r, 0.0f, 4 * r) *
                            glm::lookAt(s.bounds.centre + key * (2 * r), s.bounds.centre, glm::vec3(0, 1, 0));
  }
  update(head);
  s.timings = {};
}

Renderer::~Renderer() {
  auto& s = *state_;
  for (auto& g : s.meshes) {
    for (GLuint b : {g.positions, g.normals, g.occlusion, g.marks, g.tint, g.marks2, g.rest, g.indices})
      if (b) glDeleteBuffers(1, &b);
    glDeleteVertexArrays(1, &g.vao);
  }
  for (GLuint b : {s.strandPositions, s.strandTangents, s.strandStatic, s.strandKind, s.strandIndices,
                   s.shadowPositions, s.shadowIndices})
    if (b) glDeleteBuffers(1, &b);
  for (GLuint vao : {s.strandVao, s.emptyVao, s.shadowVao})
    if (vao) glDeleteVertexArrays(1, &vao);
  glDeleteFramebuffers(1, &s.shadowFbo);
  glDeleteTextures(1, &s.shadowDepth);
  glDeleteTextures(1, &s.detailPlane);
  glDeleteFramebuffers(1, &s.backdropFbo);
  glDeleteRenderbuffers(1, &s.backdropColour);
  glDeleteFramebuffers(1, &s.msFbo);
  glDeleteFramebuffers(1, &s.fbo);
  glDeleteRenderbuffers(1, &s.msColour);
  glDeleteRenderbuffers(1, &s.msDepth);
  glDeleteRenderbuffers(1, &s.colour);
  for (GLuint program : s.litPrograms) glDeleteProgram(program);
  glDeleteProgram(s.depthProgram);
  glDeleteProgram(s.backdropProgram);
  for (GLuint b : {s.layerPositions, s.layerNormals, s.layerFlow, s.layerRest, s.layerRestFlow, s.layerIndices})
    if (b) glDeleteBuffers(1, &b);
  if (s.layerVao) glDeleteVertexArrays(1, &s.layerVao);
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
  if (s.shadowVao) {
    glBindBuffer(GL_ARRAY_BUFFER, s.shadowPositions);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(head.skin.positions.size() * sizeof(glm::vec3)),
                    head.skin.positions.data());
  }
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
  if (s.layerVao) {  // the hair's layer rides on the refined skin and its normals
    poseLayer(s.groom.layer, s.refinedSkin, s.layerPosed, s.layerPosedNormals, s.layerPosedFlow);
    const auto bytes = static_cast<GLsizeiptr>(s.layerPosed.size() * sizeof(glm::vec3));
    glBindBuffer(GL_ARRAY_BUFFER, s.layerPositions);
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, s.layerPosed.data());
    glBindBuffer(GL_ARRAY_BUFFER, s.layerNormals);
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, s.layerPosedNormals.data());
    glBindBuffer(GL_ARRAY_BUFFER, s.layerFlow);
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, s.layerPosedFlow.data());
    s.drawnPositions.insert(s.drawnPositions.end(), s.layerPosed.begin(), s.layerPosed.end());
  }
  if (s.strandVao) {  // the strands ride on the refined skin
    poseStrands(s.groom, s.refinedSkin, s.strandPoints, &s.strandNormals);
    const std::size_t drawn = 2 * s.strandPoints.size();
    s.strandDrawn.resize(drawn), s.strandTangent.resize(drawn);
    std::size_t at = 0;
    for (const Strand& strand : s.groom.strands) {
      const std::size_t n = strand.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = s.strandPoints[at + i];
        const glm::vec3 tangent =
            s.strandPoints[at + std::min(i + 1, n - 1)] - s.strandPoints[at + (i > 0 ? i - 1 : 0)];
        for (int side = 0; side < 2; ++side)
          s.strandDrawn[2 * (at + i) + side] = p, s.strandTangent[2 * (at + i) + side] = tangent;
      }
      at += n;
    }
    glBindBuffer(GL_ARRAY_BUFFER, s.strandPositions);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(drawn * sizeof(glm::vec3)), s.strandDrawn.data());
    glBindBuffer(GL_ARRAY_BUFFER, s.strandTangents);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(drawn * sizeof(glm::vec3)), s.strandTangent.data());
    s.drawnPositions.insert(s.drawnPositions.end(), s.strandPoints.begin(), s.strandPoints.end());
    s.strandsLitFrom = glm::vec3(std::numeric_limits<float>::quiet_NaN());  // posed anew: to be chosen and lit anew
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
  // camera than the centre, so it looks larger. A portrait looks a little below the head's
  // centre, far enough back for the hair above and the shoulders below.
  if (o.portrait && !o.framed) c.target.y -= 0.6f * head.halfHeight;
  const float radius = o.framed     ? o.frameRadius
                       : o.portrait ? head.halfHeight * 2.0f
                       : o.fill     ? head.halfHeight * 1.25f
                                    : head.radius;
  const float distance =
      radius / std::sin(c.fovY * 0.5f) * (c.aspect < 1 ? 1.0f / c.aspect : 1.0f) * 0.92f / std::max(o.zoom, 0.05f);
  c.eye = c.target + direction * distance;
  // near and far planes around the whole head, wherever the camera looks
  const float farthest = glm::distance(c.eye, head.centre) + head.radius;
  c.zNear = std::max(0.005f, distance * 0.2f);
  c.zFar = farthest * 1.5f;
  return c;
}

glm::vec2 pixelOf(const RenderOptions& o, const HeadBounds& head, const glm::vec3& point) {
  const Camera c = cameraFor(o, head);
  const glm::vec4 q = glm::perspective(c.fovY, c.aspect, c.zNear, c.zFar) *
                      glm::lookAt(c.eye, c.target, glm::vec3(0, 1, 0)) * glm::vec4(point, 1);
  return glm::vec2((q.x / q.w * 0.5f + 0.5f) * float(o.size.width), (0.5f - q.y / q.w * 0.5f) * float(o.size.height));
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
    s.backdropDrawn = glm::vec3(-1);  // new framebuffers: the still parts drawn and copied anew
  }
  const Camera camera = cameraFor(o, s.bounds);
  const glm::mat4 viewProjection = glm::perspective(camera.fovY, camera.aspect, camera.zNear, camera.zFar) *
                                   glm::lookAt(camera.eye, camera.target, glm::vec3(0, 1, 0));

  const bool detailed = s.look.detailed;
  // The skin's finer scales of detail (1.3 mm mottling, 0.5 mm relief) and every triangle (level
  // 0) only in a picture whose pixels at the head's nearest are small enough to show them
  // (kFineDetailPixelM: the shader fades them out from 0.6 of their size, and stretched skin
  // shows its rest a fifth finer); larger pixels draw the coarser lists (level 1).
  const float nearest = std::max(glm::length(camera.eye - s.bounds.centre) - s.bounds.radius, camera.zNear);
  const bool smallPixels = nearest * 2 * std::tan(camera.fovY / 2) / float(h) < kFineDetailPixelM;
  const bool fineDetail = detailed && smallPixels;
  const std::size_t level = smallPixels ? 0 : 1;

  // The key light's shadows: the posed skin's depth as the light sees it.
  if (detailed) {
    glBindFramebuffer(GL_FRAMEBUFFER, s.shadowFbo);
    glViewport(0, 0, State::kShadowSize, State::kShadowSize);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // what faces away from the light casts nothing its front does not
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glUseProgram(s.depthProgram);
    glUniformMatrix4fv(glGetUniformLocation(s.depthProgram, "viewProjection"), 1, GL_FALSE,
                       glm::value_ptr(s.lightViewProjection));
    glBindVertexArray(s.shadowVao);
    glDrawElements(
        GL_TRIANGLES, s.shadowIndexCount[level], GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(level == 0 ? 0 : s.shadowIndexCount[0]) * 4));
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, s.detailPlane);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.shadowDepth);

  // Every program's lights, shadows and colours.
  const float irisSine = s.irisSine, pupilSine = s.pupilSine;
  for (GLuint program : s.litPrograms) {
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "viewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glUniform3fv(glGetUniformLocation(program, "cameraPosition"), 1, glm::value_ptr(camera.eye));
    glUniform1f(glGetUniformLocation(program, "mouthLight"), s.mouthLight);
    glUniformMatrix4fv(glGetUniformLocation(program, "lightViewProjection"), 1, GL_FALSE,
                       glm::value_ptr(s.lightViewProjection));
    glUniform1i(glGetUniformLocation(program, "shadowMap"), 0);
    glUniform1i(glGetUniformLocation(program, "detailPlane"), 1);
    glUniform1f(glGetUniformLocation(program, "shadowTexel"), 1.0f / State::kShadowSize);
    glUniform1f(glGetUniformLocation(program, "shadows"), detailed ? 1.0f : 0.0f);
    glUniform3fv(glGetUniformLocation(program, "skinAlbedo"), 1, glm::value_ptr(s.look.skin));
    glUniform3fv(glGetUniformLocation(program, "hairAlbedo"), 1, glm::value_ptr(s.look.hairColour));
    glUniform3fv(glGetUniformLocation(program, "clothAlbedo"), 1, glm::value_ptr(s.look.shirt));
  }
  {  // the key light's direction in the picture (y down the screen is the picture's up, GL's y)
    const glm::mat4 view = glm::lookAt(camera.eye, camera.target, glm::vec3(0, 1, 0));
    const glm::vec3 key = glm::mat3(view) * glm::normalize(glm::vec3(0.45f, 0.55f, 0.70f));
    const glm::vec2 onScreen = glm::length(glm::vec2(key)) > 1e-4f ? glm::normalize(glm::vec2(key)) : glm::vec2(0, 1);
    for (GLuint skin : {s.surfaceProgram[0], s.fineSkinProgram})
      if (skin)
        glUseProgram(skin), glUniform2fv(glGetUniformLocation(skin, "keyOnScreen"), 1, glm::value_ptr(onScreen));
  }
  for (GLuint eye : s.eyePrograms) {
    glUseProgram(eye);
    glUniform3fv(glGetUniformLocation(eye, "irisAlbedo"), 1, glm::value_ptr(s.look.eyes.iris));
    glUniform3fv(glGetUniformLocation(eye, "irisRingAlbedo"), 1, glm::value_ptr(s.look.eyes.ring));
    glUniform1f(glGetUniformLocation(eye, "irisSine"), irisSine);
    glUniform1f(glGetUniformLocation(eye, "pupilSine"), pupilSine);
  }

  const glm::vec3 edge = o.background, centre = o.backdrop ? glm::min(o.background * 1.9f + 0.03f, glm::vec3(1)) : edge;
  auto drawBackdrop = [&]() {
    glDisable(GL_DEPTH_TEST);
    glUseProgram(s.backdropProgram);
    glUniform3fv(glGetUniformLocation(s.backdropProgram, "backdropCentre"), 1, glm::value_ptr(centre));
    glUniform3fv(glGetUniformLocation(s.backdropProgram, "backdropEdge"), 1, glm::value_ptr(edge));
    glUniform1f(glGetUniformLocation(s.backdropProgram, "aspect"), float(w) / float(h));
    glBindVertexArray(s.emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
  };
  // What shows only through an opening is drawn within the rectangle round its picture
  // (render/openings.h); the parts that never move (the body, its shirt) anywhere.
  const auto view = o.direction ? kEveryTriangle : static_cast<std::size_t>(o.view);
  auto drawMeshes = [&](const std::array<std::array<int, 4>, kOpenings>& scissor, bool onlyStatic) {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_CULL_FACE);  // every part is closed or seen from outside: back faces are hidden
    for (const auto& g : s.meshes) {
      if (onlyStatic && !g.isStatic) continue;
      const GLuint program = g.material == 1 ? s.eyePrograms[level]
                             : g.material == 0 && fineDetail && !g.isStatic
                                 ? s.fineSkinProgram
                                 : s.surfaceProgram[static_cast<std::size_t>(g.material)];
      glUseProgram(program);
      glBindVertexArray(g.vao);
      for (std::size_t opening = 0; opening < kOpenings; ++opening) {
        const auto [x, y, width, height] = scissor[opening];
        if (g.count[level][view][opening] == 0 || width == 0 || height == 0) continue;
        glScissor(x, y, width, height);
        glDrawElements(GL_TRIANGLES, g.count[level][view][opening], GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(static_cast<std::uintptr_t>(g.first[level][view][opening]) * 4));
      }
    }
  };

  // The backdrop and the parts that never move, drawn once for this picture and camera and
  // copied under every frame; each frame draws only the pixels the moving head can cover.
  const bool stale = !s.backdropFbo || s.backdropDrawn != centre + 2.0f * edge || s.backdropSize != glm::ivec2(w, h) ||
                     s.backdropCamera != viewProjection || s.backdropShadows != detailed;
  if (stale) {
    if (!s.backdropFbo) glGenFramebuffers(1, &s.backdropFbo), glGenRenderbuffers(1, &s.backdropColour);
    glBindRenderbuffer(GL_RENDERBUFFER, s.backdropColour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, s.backdropFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.backdropColour);
    glBindFramebuffer(GL_FRAMEBUFFER, s.msFbo);
    glViewport(0, 0, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w, h);
    glClear(GL_DEPTH_BUFFER_BIT);
    drawBackdrop();
    std::array<std::array<int, 4>, kOpenings> whole;
    whole.fill({0, 0, w, h});
    drawMeshes(whole, true);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.msFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.backdropFbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    s.backdropDrawn = centre + 2.0f * edge;
    s.backdropSize = glm::ivec2(w, h);
    s.backdropCamera = viewProjection;
    s.backdropShadows = detailed;
  }
  // Only the pixels the moving head can cover are cleared, drawn and resolved: under llvmpipe
  // the multisampled clear and resolve of the whole picture cost a quarter of a 640×480 frame.
  // Outside them the picture is the copy of the still parts: where the last frame drew its head
  // (the rest is still the copy), or all of it when the copy was drawn anew.
  const auto [left, bottom, coveredWidth, coveredHeight] = coveredPixels(s.drawnPositions, viewProjection, w, h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.backdropFbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.fbo);
  glDisable(GL_SCISSOR_TEST);
  {
    const auto [x, y, bw, bh] = stale ? std::array<int, 4>{0, 0, w, h} : s.lastCovered;
    if (bw > 0 && bh > 0)
      glBlitFramebuffer(x, y, x + bw, y + bh, x, y, x + bw, y + bh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  s.lastCovered = {left, bottom, coveredWidth, coveredHeight};
  glBindFramebuffer(GL_FRAMEBUFFER, s.msFbo);
  glViewport(0, 0, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(left, bottom, coveredWidth, coveredHeight);
  glClear(GL_DEPTH_BUFFER_BIT);
  drawBackdrop();
  std::array<std::array<int, 4>, kOpenings> scissor;
  scissor[kAnywhere] = {left, bottom, coveredWidth, coveredHeight};
  for (std::size_t opening = kMouth; opening < kOpenings; ++opening)
    scissor[opening] =
        o.onlyThroughOpenings ? coveredPixels(s.openingBounds[opening], viewProjection, w, h) : scissor[kAnywhere];
  drawMeshes(scissor, false);
  if (s.layerVao && coveredWidth > 0 && coveredHeight > 0) {
    // the hair's layer, blended at its thinning edges
    glScissor(left, bottom, coveredWidth, coveredHeight);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glUseProgram(s.layerPrograms[level]);
    glBindVertexArray(s.layerVao);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(s.groom.layer.indices.size()), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_BLEND);
  }
  if (s.strandVao && coveredWidth > 0 && coveredHeight > 0) {
    // hair, brows and lashes: ribbons seen from either side, as thin as they are through their
    // alpha, blended over what lies behind (not alpha to coverage: its mask is the same for the
    // same coverage, so strands crossing in one pixel would not add up); strands of one colour
    // give the same result in any order
    glScissor(left, bottom, coveredWidth, coveredHeight);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    if (!(s.strandsLitFrom == camera.eye) || s.strandsLevel != level) {
      // The strands rooted more than about 117° from the camera are left out: they lie behind the
      // head (a lock stands off the scalp by its lift, a centimetre on a head of 9: hidden past 25°).
      // In a picture of large pixels every second brow hair, lash and lock is left out too, and
      // the brow hairs and lashes left stand for two (kLineThinning, kLockThinning).
      s.strandsDrawn.clear();
      s.strandShown.resize(s.groom.strands.size());
      for (bool lines : {false, true}) {
        std::size_t ordinal = 0;
        for (std::size_t k = 0; k < s.groom.strands.size(); ++k) {
          if ((s.groom.strands[k].kind != StrandKind::Scalp) != lines) continue;
          const glm::vec3 root = s.strandPoints[s.strandRootAt[k]];
          s.strandShown[k] = glm::dot(s.strandNormals[k], glm::normalize(camera.eye - root)) >= -0.45f &&
                             (level == 0 || ordinal++ % (lines ? kLineThinning : kLockThinning) == 0);
          if (!s.strandShown[k]) continue;
          s.strandsDrawn.insert(s.strandsDrawn.end(), s.strandIndexLists[k].begin(), s.strandIndexLists[k].end());
        }
        (lines ? s.lineIndexCount : s.lockIndexCount) =
            static_cast<GLsizei>(s.strandsDrawn.size()) - (lines ? s.lockIndexCount : 0);
      }
      glBindVertexArray(s.strandVao);  // (the index buffer is the vertex array's)
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.strandIndices);
      glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(s.strandsDrawn.size() * 4),
                      s.strandsDrawn.data());
      // Lit here, on the CPU, once a point (llvmpipe shades vertices on one thread, and a ribbon
      // has two vertices a point): Kajiya–Kay (render/materials.h lightHair), darker toward the root
      const glm::vec3 albedo[] = {s.look.hairColour, s.look.hairColour * 0.9f,
                                  glm::min(s.look.hairColour, glm::vec3(0.02f, 0.016f, 0.014f))};
      s.strandLit.resize(s.strandDrawn.size());
      std::size_t at = 0, k = 0;
      for (const Strand& strand : s.groom.strands) {
        const std::size_t n = strand.points.size();
        const bool lock = strand.kind == StrandKind::Scalp;
        if (!s.strandShown[k]) {  // (not drawn: not lit)
          at += n, ++k;
          continue;
        }
        const glm::vec3 normal = s.strandNormals[k++];
        // a lock lit at each point (its highlight runs along it); a brow hair or a lash, a few
        // millimetres long, once at its middle, darker toward its root
        glm::vec3 once(0);
        if (!lock) {
          const std::size_t mid = at + n / 2;
          once = lightHair(albedo[static_cast<int>(strand.kind)] * strand.shade,
                           glm::normalize(s.strandTangent[2 * mid] + glm::vec3(1e-9f)), normal,
                           glm::normalize(camera.eye - s.strandPoints[mid]), 1.0f, 0.035f);
        }
        for (std::size_t i = 0; i < n; ++i) {
          const glm::vec3 p = s.strandPoints[at + i];
          const float along = n > 1 ? float(i) / float(n - 1) : 0.0f;
          const float root = lock ? 0.45f + 0.55f * glm::smoothstep(0.0f, 0.6f, along) : 0.7f + 0.3f * along;
          const glm::vec3 lit =
              root * (lock ? lightHair(albedo[0] * strand.shade,
                                       glm::normalize(s.strandTangent[2 * (at + i)] + glm::vec3(1e-9f)), normal,
                                       glm::normalize(camera.eye - p), 1.0f, 0.035f)
                           : once);
          const glm::vec4 encoded(encodedColour(lit), lock ? 1.0f : 0.0f);
          s.strandLit[2 * (at + i)] = s.strandLit[2 * (at + i) + 1] = encoded;
        }
        at += n;
      }
      glBindBuffer(GL_ARRAY_BUFFER, s.strandKind);
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(s.strandLit.size() * sizeof(glm::vec4)),
                      s.strandLit.data());
      s.strandsLitFrom = camera.eye;
      s.strandsLevel = level;
    }
    const float pixelAngle = 2 * std::tan(camera.fovY / 2) / float(h);
    glBindVertexArray(s.strandVao);
    if (s.lockIndexCount > 0) {
      glUseProgram(s.lockProgram);
      glUniform1f(glGetUniformLocation(s.lockProgram, "pixelAngle"), pixelAngle);
      glDrawElements(GL_TRIANGLES, s.lockIndexCount, GL_UNSIGNED_INT, nullptr);
    }
    if (s.lineIndexCount > 0) {
      glUseProgram(s.lineProgram);
      glUniform1f(glGetUniformLocation(s.lineProgram, "pixelAngle"), pixelAngle);
      glUniform1f(glGetUniformLocation(s.lineProgram, "standsFor"), level == 0 ? 1.0f : float(kLineThinning));
      glDrawElements(GL_LINES, s.lineIndexCount, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(s.lockIndexCount) * 4));
    }
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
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
