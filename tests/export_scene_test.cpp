// The exported glTF scene of a real sentence on the default head (pipeline/export.h), read back by
// tinygltf: every primitive with the same targets, named; the animation's counts; weights 0 … 1;
// the sparse targets decode to the offsets the basis holds; the armature's bones by name.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>
#include <glm/geometric.hpp>
#include <set>

#include "pipeline/export.h"
#include "read_file.h"
#include "test_data.h"

namespace kouxing {
namespace {

// The float vec3s of an accessor, sparse or not (tightly packed views, as kouxing writes them).
std::vector<glm::vec3> vec3s(const tinygltf::Model& m, int index) {
  const auto& a = m.accessors[static_cast<std::size_t>(index)];
  std::vector<glm::vec3> out(a.count, glm::vec3(0));
  const auto bytes = [&](int view, std::size_t offset) {
    const auto& v = m.bufferViews[static_cast<std::size_t>(view)];
    return m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + offset;
  };
  if (a.bufferView >= 0) std::memcpy(out.data(), bytes(a.bufferView, a.byteOffset), a.count * sizeof(glm::vec3));
  if (a.sparse.isSparse) {
    std::vector<std::uint32_t> at(static_cast<std::size_t>(a.sparse.count));
    std::vector<glm::vec3> values(at.size());
    std::memcpy(at.data(), bytes(a.sparse.indices.bufferView, a.sparse.indices.byteOffset), at.size() * 4);
    std::memcpy(values.data(), bytes(a.sparse.values.bufferView, a.sparse.values.byteOffset), values.size() * 12);
    for (std::size_t k = 0; k < at.size(); ++k) out[at[k]] = values[k];
  }
  return out;
}

// The scene as tinygltf reads it back.
void readGlb(const std::string& glb, tinygltf::Model& m) {
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                          static_cast<unsigned>(glb.size())))
      << err;
}

TEST(ExportedScene, TinygltfReadsTheSentenceBack) {
  const auto& model = test::faceModel();
  const auto& table = test::visemeTable();
  const coart::Options options;
  // a small corpus keeps the test quick: the basis is sized all the same
  auto corpus = pipeline::fittingCorpus(test::frontend(), test::durations(), table, options);
  corpus.training.resize(corpus.training.size() / 4);
  const auto basis = exporting::fitMorphBasis(model, corpus.training, corpus.heldOut);
  pipeline::Notes notes;
  const pipeline::Source source{pipeline::Source::Kind::Text, "爸爸", "<text>"};
  const auto curves = pipeline::controlCurves(
      pipeline::timedPhones(test::frontend(), test::durations(), source, 4.5, 30, notes), table, options);
  const auto shapes =
      exporting::parseShapeTable(test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/shapes.yaml"), table);
  pipeline::SceneOptions sceneOptions;
  sceneOptions.shapeSets = {exporting::ShapeSet::Arkit};
  sceneOptions.readyPlayerMeArmature = true;
  const auto scene = pipeline::animatedScene(model, basis, curves, shapes, sceneOptions);
  const std::string glb = gltf::writeAnimatedGltf(scene, true);

  tinygltf::Model m;
  ASSERT_NO_FATAL_FAILURE(readGlb(glb, m));
  ASSERT_EQ(m.meshes.size(), 1u);
  const auto& mesh = m.meshes[0];
  const auto& names = mesh.extras.Get("targetNames");
  ASSERT_EQ(names.ArrayLen(), scene.targetNames.size());
  // with ARKit's shapes, which bring their own jawOpen, the basis's jaw is kouxing_jaw: one target a name
  EXPECT_EQ(names.Get(0).Get<std::string>(), "kouxing_jaw");
  std::set<std::string> distinct;
  for (int k = 0; k < static_cast<int>(names.ArrayLen()); ++k) distinct.insert(names.Get(k).Get<std::string>());
  EXPECT_EQ(distinct.size(), names.ArrayLen());
  EXPECT_EQ(distinct.count("jawOpen"), 1u);
  EXPECT_EQ(names.Get(static_cast<int>(names.ArrayLen()) - 1).Get<std::string>(), "tongueOut");
  // skin, eyes, teeth, gums, tongue, and the point where the feet would be (TalkingHead stands an
  // avatar on its lowest point): at the toes, as low as the lowest bone, and drawing nothing
  ASSERT_EQ(mesh.primitives.size(), 8u);
  const auto floor = vec3s(m, mesh.primitives[7].attributes.at("POSITION"));
  ASSERT_EQ(floor.size(), 3u);
  EXPECT_EQ(floor[0], floor[1]);
  EXPECT_EQ(floor[1], floor[2]);
  float lowestBone = 0;
  for (const auto& bone : scene.armature->bones) lowestBone = std::min(lowestBone, bone.position.y);
  EXPECT_FLOAT_EQ(floor[0].y, lowestBone);
  EXPECT_FLOAT_EQ(scene.standAt.y, -lowestBone);  // the toes on the floor
  for (const auto& p : mesh.primitives) {
    EXPECT_EQ(p.targets.size(), names.ArrayLen());
    EXPECT_TRUE(p.attributes.count("JOINTS_0") && p.attributes.count("WEIGHTS_0"));
  }
  // the skin's jaw target is the basis's jaw offsets refined onto the surface: its lower lip
  // moves down and the top of the head stays
  const auto jaw = vec3s(m, mesh.primitives[0].targets[0].at("POSITION"));
  const auto rest = vec3s(m, mesh.primitives[0].attributes.at("POSITION"));
  float lowest = 0, topMove = 0, top = -1e9f;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    lowest = std::min(lowest, jaw[v].y);
    if (rest[v].y > top) top = rest[v].y, topMove = glm::length(jaw[v]);
  }
  EXPECT_LT(lowest, -0.008f);  // the chin drops a centimetre or more
  EXPECT_EQ(topMove, 0.0f);
  // the animation: a key per frame, frames × targets weights, each 0 … 1
  ASSERT_EQ(m.animations.size(), 1u);
  const auto& sampler = m.animations[0].samplers[0];
  const auto& input = m.accessors[static_cast<std::size_t>(sampler.input)];
  const auto& output = m.accessors[static_cast<std::size_t>(sampler.output)];
  EXPECT_EQ(input.count, curves.frames.size());
  EXPECT_EQ(output.count, curves.frames.size() * names.ArrayLen());
  for (const auto& frame : scene.weights)
    for (float w : frame) {
      EXPECT_GE(w, 0.0f);
      EXPECT_LE(w, 1.0f);
    }
  // jawOpen's weight is the jaw control
  for (std::size_t f = 0; f < curves.frames.size(); ++f) EXPECT_FLOAT_EQ(scene.weights[f][0], curves.frames[f][0]);
  // TalkingHead's bones by name, under Armature
  std::set<std::string> nodes;
  for (const auto& n : m.nodes) nodes.insert(n.name);
  for (const char* bone :
       {"Armature", "Hips", "Spine", "Neck", "Head", "LeftEye", "RightEye", "LeftHandThumb3", "RightToeBase", "camera"})
    EXPECT_TRUE(nodes.count(bone)) << bone;
  ASSERT_EQ(m.skins.size(), 1u);
  ASSERT_EQ(m.cameras.size(), 1u);
}

// A scene of one triangle with one morph target (named `target`) lifting it 1 cm.
gltf::AnimatedScene oneTriangleScene(const std::string& target) {
  gltf::AnimatedScene scene;
  gltf::AnimatedPrimitive prim;
  prim.name = "skin";
  prim.mesh.positions = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}};
  prim.mesh.indices = {0, 1, 2};
  muscle::computeNormals(prim.mesh);
  prim.targets = {{{0, 0.01f, 0}, {0, 0.01f, 0}, {0, 0.01f, 0}}};
  scene.primitives.push_back(prim);
  scene.targetNames = {target};
  return scene;
}

// The head's turn: a node `neck` at the pivot holds the mesh's node (moved back by the pivot), and
// the animation turns it, a quaternion a frame on the weights' times.
TEST(ExportedScene, TheNeckNodeTurnsTheHead) {
  gltf::AnimatedScene scene = oneTriangleScene("eyeBlinkLeft");
  scene.weights = {{0}, {1}, {0.5f}};
  scene.neckPivot = {0, -0.08f, 0.01f};
  scene.neckRotations = {{0, 0, 0, 1}, {0, 0.0872f, 0, 0.9962f}, {0.0436f, 0, 0, 0.9990f}};
  const std::string glb = gltf::writeAnimatedGltf(scene, true);
  tinygltf::Model m;
  ASSERT_NO_FATAL_FAILURE(readGlb(glb, m));
  ASSERT_EQ(m.nodes.size(), 2u);
  const auto& neck = m.nodes[1];
  EXPECT_EQ(neck.name, "neck");
  EXPECT_EQ(neck.children, std::vector<int>{0});
  EXPECT_FLOAT_EQ(static_cast<float>(neck.translation[1]), -0.08f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.nodes[0].translation[1]), 0.08f);
  EXPECT_EQ(m.scenes[0].nodes, std::vector<int>{1});
  ASSERT_EQ(m.animations.size(), 1u);
  ASSERT_EQ(m.animations[0].channels.size(), 2u);
  const auto& turn = m.animations[0].channels[1];
  EXPECT_EQ(turn.target_node, 1);
  EXPECT_EQ(turn.target_path, "rotation");
  const auto& out = m.accessors[static_cast<std::size_t>(m.animations[0].samplers[1].output)];
  EXPECT_EQ(out.type, TINYGLTF_TYPE_VEC4);
  EXPECT_EQ(out.count, 3u);
  EXPECT_EQ(m.animations[0].samplers[1].input, m.animations[0].samplers[0].input);
  // as many rotations as frames, or none
  scene.neckRotations.pop_back();
  EXPECT_THROW(gltf::writeAnimatedGltf(scene, true), Error);
}

// With an armature the bone the head is skinned to turns (TalkingHead's Head), about its joint.
TEST(ExportedScene, WithAnArmatureTheHeadBoneTurns) {
  gltf::AnimatedScene scene = oneTriangleScene("jawOpen");
  scene.weights = {{0}, {1}};
  gltf::GltfArmature armature;
  armature.bones = {{"Neck", -1, {0, -0.1f, 0}}, {"Head", 0, {0, -0.05f, 0}}};
  armature.skinnedTo = 1;
  scene.armature = armature;
  scene.neckRotations = {{0, 0, 0, 1}, {0, 0.0872f, 0, 0.9962f}};
  tinygltf::Model m;
  ASSERT_NO_FATAL_FAILURE(readGlb(gltf::writeAnimatedGltf(scene, true), m));
  ASSERT_EQ(m.animations.size(), 1u);
  ASSERT_EQ(m.animations[0].channels.size(), 2u);
  const auto& turn = m.animations[0].channels[1];
  EXPECT_EQ(m.nodes[static_cast<std::size_t>(turn.target_node)].name, "Head");
  EXPECT_EQ(turn.target_path, "rotation");
  for (const auto& n : m.nodes) EXPECT_NE(n.name, "neck");
}

}  // namespace
}  // namespace kouxing
