// Exports composed (pipeline/export.h): the fitting corpus, the animated glTF scene, the named
// shapes' weights per frame.
#include "pipeline/export.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numeric>
#include <optional>
#include <sstream>
#include <tuple>

#include "frontend/syllable.h"
#include "render/groom.h"
#include "render/materials.h"
#include "render/png.h"
#include "render/skin_bake.h"
#include "render/skin_paint.h"
#include "render/subdivision.h"
#include "support/numbers.h"

namespace kouxing::pipeline {

namespace {

// The renderer lights the mouth's inside by how far the lips are apart (render/renderer.cpp: 0.15
// shut … 1 wide open); a glTF's colours cannot change, so they are baked halfway, at 0.5: the
// lips' meeting line as dark as kouxing draws it when they are closed, the cavity a little darker
// than kouxing's when wide open (tests/js/threejs_frames.mjs measures both against kouxing's own
// frames).
constexpr float kBakedMouthLight = 0.5f;
// The skin's atlas, texels a side: about 0.5 mm a texel on the default head (render/skin_bake.h).
constexpr int kSkinAtlasSide = 1024;

// Every syllable of the inventory in tone 1, in the order given (indices into the inventory).
std::string inventoryText(const std::vector<std::size_t>& order) {
  const auto inventory = frontend::syllableInventory();
  std::ostringstream text;
  for (std::size_t k : order) {
    frontend::Syllable s;
    s.initial = inventory[k].initial;
    s.final = inventory[k].final;
    s.tone = 1;
    text << frontend::toNumbered(s) << ' ';
  }
  return text.str();
}

// The frames of `text` at `rate`, every `step`-th one.
void addPoses(std::vector<muscle::Controls>& into, const frontend::Frontend& frontend,
              const frontend::DurationModel& durations, const visemes::VisemeTable& table,
              const coart::Options& options, const std::string& text, double rate, std::size_t step) {
  Notes notes;
  const Source source{Source::Kind::Text, text, "<the fitting corpus>"};
  const auto curves = controlCurves(timedPhones(frontend, durations, source, rate, options.fps, notes), table, options);
  for (std::size_t f = 0; f < curves.frames.size(); f += step) into.push_back(curves.frames[f]);
}

// The hair, brows and lashes as the renderer grows them (render/groom.h), for players that draw
// meshes: each strand a ribbon lying on the skin (its width across the strand and the skin's
// normal at its root), no narrower than `narrowest` (a brow hair or a lash is fainter instead:
// its alpha), and the hair's layer over the scalp; positions of one of four kinds (0 the layer,
// then StrandKind + 1) on `surface` as posed.
struct GroomMesh {
  muscle::Mesh mesh;
  std::vector<glm::vec3> colours;
  std::vector<float> alpha;
};
constexpr float kNarrowestRibbon = 0.0003f;

std::vector<glm::vec3> groomPositions(const render::Groom& groom, const muscle::Mesh& surface, int part) {
  std::vector<glm::vec3> out;
  if (part == 0) {
    std::vector<glm::vec3> normals, flow;
    render::poseLayer(groom.layer, surface, out, normals, flow);
    return out;
  }
  std::vector<glm::vec3> points, roots;
  render::poseStrands(groom, surface, points, &roots);
  std::size_t at = 0, k = 0;
  for (const render::Strand& s : groom.strands) {
    const std::size_t n = s.points.size();
    const glm::vec3 normal = roots[k++];
    if (static_cast<int>(s.kind) + 1 == part)
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 t = points[at + std::min(i + 1, n - 1)] - points[at + (i > 0 ? i - 1 : 0)];
        glm::vec3 side = glm::cross(t, normal);
        side = glm::length(side) > 1e-9f ? glm::normalize(side) : glm::vec3(1, 0, 0);
        const float along = n > 1 ? float(i) / float(n - 1) : 0.0f;
        const float width = std::max(kNarrowestRibbon, s.rootWidth + (s.tipWidth - s.rootWidth) * along);
        out.push_back(points[at + i] - 0.5f * width * side);
        out.push_back(points[at + i] + 0.5f * width * side);
      }
    at += n;
  }
  return out;
}

GroomMesh groomMesh(const render::Groom& groom, const muscle::Mesh& surface, const render::Look& look, int part) {
  GroomMesh g;
  g.mesh.positions = groomPositions(groom, surface, part);
  if (part == 0) {
    const render::HairLayer& layer = groom.layer;
    g.mesh.indices = layer.indices;
    for (std::size_t k = 0; k < layer.size(); ++k) {
      g.colours.push_back(look.hairColour);
      g.alpha.push_back(std::clamp((layer.cover[k] - 0.1f) * 1.6f, 0.0f, 1.0f));
    }
  } else {
    const glm::vec3 albedo[] = {look.hairColour, look.hairColour * 0.9f,
                                glm::min(look.hairColour, glm::vec3(0.02f, 0.016f, 0.014f))};
    std::uint32_t first = 0;
    for (const render::Strand& s : groom.strands) {
      if (static_cast<int>(s.kind) + 1 != part) continue;
      const std::size_t n = s.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const float along = n > 1 ? float(i) / float(n - 1) : 0.0f;
        const float width = s.rootWidth + (s.tipWidth - s.rootWidth) * along;
        const bool lock = s.kind == render::StrandKind::Scalp;
        const float root = lock ? 0.45f + 0.55f * glm::smoothstep(0.0f, 0.6f, along) : 0.7f + 0.3f * along;
        for (int side = 0; side < 2; ++side) {
          g.colours.push_back(albedo[static_cast<int>(s.kind)] * s.shade * root);
          g.alpha.push_back(lock ? 1 - glm::smoothstep(0.7f, 1.0f, along)
                                 : std::sqrt(std::min(1.0f, width / kNarrowestRibbon)));
        }
      }
      for (std::uint32_t i = 0; i + 1 < n; ++i) {
        const std::uint32_t a = first + 2 * i;
        g.mesh.indices.insert(g.mesh.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
      }
      first += static_cast<std::uint32_t>(2 * n);
    }
  }
  muscle::computeNormals(g.mesh);
  return g;
}

}  // namespace

PoseCorpus fittingCorpus(const frontend::Frontend& frontend, const frontend::DurationModel& durations,
                         const visemes::VisemeTable& table, const coart::Options& options) {
  const std::size_t n = frontend::syllableInventory().size();
  std::vector<std::size_t> alphabetical(n), shuffled;
  std::iota(alphabetical.begin(), alphabetical.end(), std::size_t{0});
  // Another order: stepping through the inventory by a stride that shares no factor with its size
  // visits every syllable once, each between other neighbours.
  std::size_t stride = 97;
  while (std::gcd(stride, n) != 1) ++stride;
  for (std::size_t k = 0; k < n; ++k) shuffled.push_back((k * stride) % n);
  // About 400 training and 200 held-out poses at 30 fps: a frame in 8 at 3 syllables a second,
  // one in 4 at 6, one in 6 at 4.5 (scaled with the frame rate).
  const auto step = [&](double perThirty) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(perThirty * options.fps / 30.0 + 0.5));
  };
  PoseCorpus corpus;
  const std::string inOrder = inventoryText(alphabetical);
  addPoses(corpus.training, frontend, durations, table, options, inOrder, 3, step(8));
  addPoses(corpus.training, frontend, durations, table, options, inOrder, 6, step(4));
  addPoses(corpus.heldOut, frontend, durations, table, options, inventoryText(shuffled), 4.5, step(6));
  return corpus;
}

// The skin primitive laid out on its atlas: its vertices, colours (made brighter for the base colour
// picture that multiplies them) and targets' offsets copied where charts meet.
void textured(gltf::AnimatedPrimitive& prim, const render::SkinAtlas& atlas) {
  muscle::Mesh mesh;
  mesh.name = prim.mesh.name;
  for (auto v : atlas.source) {
    mesh.positions.push_back(prim.mesh.positions[v]);
    mesh.normals.push_back(prim.mesh.normals[v]);
  }
  mesh.indices = atlas.indices;
  for (auto& offsets : prim.targets) {
    if (offsets.empty()) continue;
    std::vector<glm::vec3> copied;
    copied.reserve(atlas.source.size());
    for (auto v : atlas.source) copied.push_back(offsets[v]);
    offsets = std::move(copied);
  }
  prim.mesh = std::move(mesh);
  std::vector<glm::vec3> colours;
  for (auto v : atlas.source) colours.push_back(glm::min(prim.colours[v] * render::kMottleHeadroom, glm::vec3(1)));
  prim.colours = std::move(colours);
  prim.uvs = atlas.uvs;
  prim.tangents = atlas.tangents;
  prim.baseColourPng = render::encodePng(atlas.baseColour);
  prim.normalPng = render::encodePng(atlas.normals);
}

gltf::AnimatedScene animatedScene(const muscle::FaceModel& model, const exporting::MorphBasis& basis,
                                  const coart::ControlCurves& curves, const exporting::ShapeTable& shapes,
                                  const SceneOptions& options) {
  const muscle::Head& rest = model.rest();
  const auto at = exporting::partOffsets(rest);
  const render::SubdivisionSurface surface =
      render::drawnSkinSurface(rest.skin, &model.rig(), options.subdivisionLevels, rest.eyes);
  const muscle::Mesh skin = surface.refineMesh(rest.skin.positions);
  const render::SkinPaint paint = render::paintSkin(skin, rest.skin, &model.rig(), rest.eyes);

  gltf::AnimatedScene scene;
  scene.fps = curves.fps;
  // The basis's weights at every frame: the jaw's, then the components'.
  std::vector<std::vector<float>> basisWeights;
  for (const muscle::Controls& frame : curves.frames)
    basisWeights.push_back(exporting::morphWeights(basis, model, frame));

  // The targets, each as offsets of the whole head, and how each frame's weights make theirs.
  // Players clamp weights (Blender's shape keys to 0 … 1), so every exported weight is 0 … 1: a
  // component whose weight takes both signs (over the training poses and this sentence) becomes
  // two targets, its positive and its negative side, each scaled so its largest weight is 1.
  std::deque<exporting::HeadOffsets> owned;  // scaled components and named shapes (stay put as it grows)
  std::vector<const exporting::HeadOffsets*> targets{&basis.jaw};
  struct WeightSource {
    int weight;                                      // index into a frame's basis weights, or −1: always 0
    float factor;                                    // the exported weight = max(0, weight × factor)
    const exporting::NamedShape* follows = nullptr;  // a shape that follows an alive control: its value
  };
  std::vector<WeightSource> sources{{0, 1.0f}};
  // the jaw's target is jawOpen, unless a named shape is (ARKit's): then kouxing_jaw, so that a
  // player driving jawOpen by its name finds one target
  bool namedJawOpen = false;
  for (exporting::ShapeSet set : options.shapeSets)
    for (const auto& shape : shapes[set]) namedJawOpen = namedJawOpen || shape.name == "jawOpen";
  scene.targetNames.push_back(namedJawOpen ? "kouxing_jaw" : "jawOpen");
  for (std::size_t k = 0; k < basis.components.size(); ++k) {
    float highest = std::max(0.0f, basis.trainingHighest[k]), lowest = std::min(0.0f, basis.trainingLowest[k]);
    for (const auto& w : basisWeights) highest = std::max(highest, w[k + 1]), lowest = std::min(lowest, w[k + 1]);
    const std::string name = "kouxing_pc" + std::string(k < 9 ? "0" : "") + std::to_string(k + 1);
    for (const auto& [side, extent, suffix] : {std::tuple{1.0f, highest, ""}, std::tuple{-1.0f, -lowest, "_neg"}}) {
      if (extent < 1e-6f) continue;
      exporting::HeadOffsets scaled = basis.components[k];
      for (auto& v : scaled) v *= side * extent;
      owned.push_back(std::move(scaled));
      targets.push_back(&owned.back());
      sources.push_back({static_cast<int>(k + 1), side / extent});
      scene.targetNames.push_back(name + suffix);
    }
  }
  for (exporting::ShapeSet set : options.shapeSets)
    for (const auto& shape : shapes[set]) {
      owned.push_back(exporting::namedShapeOffsets(model, shape));
      targets.push_back(&owned.back());
      sources.push_back({-1, 0.0f, shape.follows ? &shape : nullptr});
      scene.targetNames.push_back(shape.name);
    }

  // One primitive per part, each with its colours and its share of every target.
  std::optional<render::SkinAtlas> atlas;
  constexpr glm::vec3 kAlbedo[] = {glm::vec3(1),        glm::vec3(1),        render::kTeethAlbedo, render::kTeethAlbedo,
                                   render::kGumsAlbedo, render::kGumsAlbedo, render::kTongueAlbedo};
  for (std::size_t p = 0; p < std::size(muscle::kHeadParts); ++p) {
    const muscle::Mesh& part = rest.*muscle::kHeadParts[p].member;
    if (part.positions.empty()) continue;
    gltf::AnimatedPrimitive prim;
    prim.name = muscle::kHeadParts[p].name;
    if (p == 0) {
      prim.mesh = skin;
      prim.colours = render::paintedAlbedo(paint, kBakedMouthLight);
      prim.roughness = 0.55f;
      // the detailed look's skin: its colour and fine detail as textures on an atlas of its own
      if (options.picture.look && options.picture.look->detailed)
        atlas = render::bakeSkinAtlas(skin, render::fineDetailShown(paint), kSkinAtlasSide);
    } else {
      prim.mesh = part;
      if (prim.mesh.normals.size() != prim.mesh.positions.size()) muscle::computeNormals(prim.mesh);
      if (p == 1) {
        for (const auto& n : prim.mesh.normals) prim.colours.push_back(render::eyeAlbedo(n.z));
        prim.roughness = 0.15f;
      } else {
        for (float depth : render::mouthPartOcclusion(part, rest.upperTeeth))
          prim.colours.push_back(render::darkenedInMouth(kAlbedo[p], depth));
        prim.roughness = p >= 4 ? 0.45f : 0.3f;
      }
    }
    for (const exporting::HeadOffsets* target : targets) {
      std::vector<glm::vec3> offsets;
      if (!target->empty()) {
        offsets.assign(target->begin() + static_cast<std::ptrdiff_t>(at[p]),
                       target->begin() + static_cast<std::ptrdiff_t>(at[p + 1]));
        if (p == 0) {
          std::vector<glm::vec3> refined;
          surface.refine(offsets, refined);  // refinement is linear: offsets of the cage refine to the surface's
          offsets = std::move(refined);
        }
        if (std::all_of(offsets.begin(), offsets.end(), [](const glm::vec3& v) { return v == glm::vec3(0); }))
          offsets.clear();
      }
      prim.targets.push_back(std::move(offsets));
    }
    if (p == 0 && atlas) textured(prim, *atlas);
    scene.primitives.push_back(std::move(prim));
  }

  // The hair, brows and lashes of a detailed look ride on the skin: each target's share is where
  // the strands go on the skin that target moves (its offsets refined onto the drawn surface),
  // less where they are at rest.
  if (options.picture.look && options.picture.look->detailed) {
    const render::Look& look = *options.picture.look;
    const render::Groom groom = render::growHair(skin, model.eyeRegion(), look.face, look.hair);
    const char* names[] = {"hair", "hair_locks", "brows", "lashes"};
    std::vector<std::vector<glm::vec3>> restOf;
    for (int part = 0; part < 4; ++part) restOf.push_back(groomPositions(groom, skin, part));
    std::vector<gltf::AnimatedPrimitive> parts(4);
    for (int part = 0; part < 4; ++part) {
      GroomMesh g = groomMesh(groom, skin, look, part);
      parts[part].name = names[part];
      parts[part].mesh = std::move(g.mesh);
      parts[part].colours = std::move(g.colours);
      parts[part].alpha = std::move(g.alpha);
      parts[part].blend = true;
      parts[part].roughness = 0.5f;
    }
    for (const exporting::HeadOffsets* target : targets) {
      std::vector<glm::vec3> moved;
      if (!target->empty()) {
        const std::vector<glm::vec3> cage(target->begin() + static_cast<std::ptrdiff_t>(at[0]),
                                          target->begin() + static_cast<std::ptrdiff_t>(at[1]));
        std::vector<glm::vec3> refined;
        surface.refine(cage, refined);
        moved = refined;
      }
      muscle::Mesh posed = skin;
      if (!moved.empty())
        for (std::size_t v = 0; v < posed.positions.size(); ++v) posed.positions[v] += moved[v];
      if (!moved.empty()) muscle::computeNormals(posed);
      for (int part = 0; part < 4; ++part) {
        std::vector<glm::vec3> offsets;
        if (!moved.empty()) {
          offsets = groomPositions(groom, posed, part);
          for (std::size_t v = 0; v < offsets.size(); ++v) offsets[v] -= restOf[part][v];
          if (std::all_of(offsets.begin(), offsets.end(), [](const glm::vec3& d) { return glm::length(d) < 1e-7f; }))
            offsets.clear();
        }
        parts[part].targets.push_back(std::move(offsets));
      }
    }
    for (auto& part : parts)
      if (!part.mesh.positions.empty()) scene.primitives.push_back(std::move(part));
  }

  // The weights of every frame: the fitted targets' from the posed head, the named shapes' 0 but
  // for those that follow an alive control (blinks, gaze, brows), which take its value.
  for (std::size_t f = 0; f < basisWeights.size(); ++f) {
    const auto& w = basisWeights[f];
    std::vector<float> frame;
    for (const WeightSource& source : sources) {
      float v = 0;
      if (source.follows)
        v = curves.frames[f][static_cast<int>(*source.follows->follows)] *
            (source.follows->followsNegative ? -1.0f : 1.0f);
      else if (source.weight >= 0)
        v = w[static_cast<std::size_t>(source.weight)] * source.factor;
      frame.push_back(std::clamp(v, 0.0f, 1.0f) + 0.0f);  // (+ 0.0f: no negative zeros in the file)
    }
    scene.weights.push_back(std::move(frame));
  }
  // The head's turn on its neck (the alive layer's head_pitch, head_yaw, head_roll, as
  // muscle::turnHead turns it, but rigid: the glTF has no neck to blend), when it turns at all;
  // with the Ready Player Me armature, on its Head bone.
  const auto turns = [](const muscle::Controls& c) {
    return c[static_cast<int>(muscle::Control::HeadPitch)] != 0 || c[static_cast<int>(muscle::Control::HeadYaw)] != 0 ||
           c[static_cast<int>(muscle::Control::HeadRoll)] != 0;
  };
  if ((options.neckNode && !options.readyPlayerMeArmature) ||
      std::any_of(curves.frames.begin(), curves.frames.end(), turns)) {
    scene.neckPivot = model.neck().pivot;
    for (const auto& c : curves.frames) {
      const float at1 = muscle::kHeadRadiansAtOne;
      const glm::quat q = glm::angleAxis(c[static_cast<int>(muscle::Control::HeadYaw)] * at1, glm::vec3(0, 1, 0)) *
                          glm::angleAxis(c[static_cast<int>(muscle::Control::HeadPitch)] * at1, glm::vec3(1, 0, 0)) *
                          glm::angleAxis(-c[static_cast<int>(muscle::Control::HeadRoll)] * at1, glm::vec3(0, 0, 1));
      scene.neckRotations.emplace_back(q.x + 0.0f, q.y + 0.0f, q.z + 0.0f, q.w);
    }
  }

  if (options.readyPlayerMeArmature) {
    const exporting::Armature armature = exporting::readyPlayerMeArmature(model);
    gltf::GltfArmature skeleton;
    for (const auto& bone : armature.bones) skeleton.bones.push_back({bone.name, bone.parent, bone.position});
    skeleton.skinnedTo = armature.head;
    scene.armature = std::move(skeleton);
    // Standing on the floor: its toes at y = 0, its hips about 1 m up, where TalkingHead's poses
    // put an RPM avatar's hips (Hips.position y 1) and its balance keeps its feet. The eye height
    // the player reads at load is then the one it keeps when the poses start.
    float lowest = 0;
    for (const auto& bone : armature.bones) lowest = std::min(lowest, bone.position.y);
    scene.standAt = glm::vec3(0, -lowest, 0);
    // TalkingHead keeps an avatar's feet on the floor by lowering its hips by half the height of
    // the lowest point of its meshes (box.min.y of the armature's bounds, taken once when it starts):
    // a bust's lowest point is its neck, and it would sink by half its standing height. One
    // point-sized triangle at the toes (it draws nothing) is where the feet would be.
    const glm::vec3 toes(armature.bones[static_cast<std::size_t>(armature.head)].position.x, lowest, 0);
    gltf::AnimatedPrimitive floor;
    floor.name = "floor";
    floor.mesh.positions.assign(3, toes);
    floor.mesh.normals.assign(3, glm::vec3(0, 1, 0));
    floor.mesh.indices = {0, 1, 2};
    floor.targets.resize(scene.primitives.front().targets.size());
    scene.primitives.push_back(std::move(floor));
    // TalkingHead lights an avatar with an ambient light of 2, a room's environment map and a
    // direct light of 30 under ACES tone mapping, about twice the light kouxing's renderer gives:
    // the skin drawn there came out nearly white (mean luma 214 of 255, tests/js/talkinghead_view.mjs).
    // The avatar's colours at half (a baseColorFactor, the vertex colours kept) read as kouxing's.
    for (auto& prim : scene.primitives)
      prim.baseColour = glm::vec4(glm::vec3(prim.baseColour) * 0.5f, prim.baseColour.a);
  }

  const Picture picture = framedOn(options.picture, model);
  const render::Camera camera = render::cameraFor(picture.options, render::boundsOf(rest.skin));
  scene.camera = gltf::GltfCamera{camera.eye, camera.target, camera.fovY, camera.aspect, camera.zNear, camera.zFar};

  const auto note = [&](std::string key, std::string value, bool numeric) {
    scene.notes.push_back({std::move(key), std::move(value), numeric});
  };
  note("fps", std::to_string(curves.fps), true);
  note("frames", std::to_string(curves.frames.size()), true);
  note("fittedTargets", std::to_string(basis.targetCount()), true);
  // where the mouth is (metres): for a camera of one's own, and for measuring the lips on a picture
  const glm::vec3 mouth = model.rig().mouth.p3Centre;
  note("mouthCentreX", support::shortest(mouth.x), true);
  note("mouthCentreY", support::shortest(mouth.y), true);
  note("mouthCentreZ", support::shortest(mouth.z), true);
  note("mouthWidthM", support::shortest(model.rig().mouthWidth), true);
  if (options.audioFile) {
    note("audio", *options.audioFile, false);
    note("audioStartMs", std::to_string(options.audioStartMs), true);
  }
  return scene;
}

ShapeWeights solveShapeWeights(const muscle::FaceModel& model, const std::vector<exporting::NamedShape>& shapes,
                               const coart::ControlCurves& curves) {
  const exporting::ShapeSolver solver(model, shapes);
  ShapeWeights out;
  double sum = 0;
  for (const muscle::Controls& frame : curves.frames) {
    auto solution = solver.solve(frame);
    sum += static_cast<double>(solution.rmsMm) * solution.rmsMm;
    out.maxMm = std::max(out.maxMm, solution.maxMm);
    out.frames.push_back(std::move(solution.weights));
  }
  if (!curves.frames.empty())
    out.rmsMm = static_cast<float>(std::sqrt(sum / static_cast<double>(curves.frames.size())));
  return out;
}

}  // namespace kouxing::pipeline
