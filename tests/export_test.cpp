// The motion for other players (export/): the shape table, the fitted morph basis, the named
// shapes' solve, the exchange formats and the animated glTF as tinygltf reads it back.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "export/basis.h"
#include "export/formats.h"
#include "export/shapes.h"
#include "export/solve.h"
#include "frontend/errors.h"
#include "gltf/animated.h"
#include "muscle/measure.h"
#include "read_file.h"
#include "test_data.h"

namespace kouxing {
namespace {

using exporting::ShapeSet;
using muscle::Control;
using muscle::Controls;

const exporting::ShapeTable& shapeTable() {
  static const exporting::ShapeTable table = exporting::parseShapeTable(
      test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/shapes.yaml"), test::visemeTable());
  return table;
}

Controls pose(std::initializer_list<std::pair<Control, float>> values) {
  Controls c{};
  for (auto [control, v] : values) c[static_cast<int>(control)] = v;
  return c;
}

TEST(ShapeTable, HoldsEverySetInItsUsersOrder) {
  const auto& t = shapeTable();
  ASSERT_EQ(t[ShapeSet::Arkit].size(), 52u);
  EXPECT_EQ(t[ShapeSet::Arkit].front().name, "eyeBlinkLeft");
  EXPECT_EQ(t[ShapeSet::Arkit][17].name, "jawOpen");
  EXPECT_EQ(t[ShapeSet::Arkit].back().name, "tongueOut");
  ASSERT_EQ(t[ShapeSet::Oculus].size(), 15u);
  EXPECT_EQ(t[ShapeSet::Oculus][1].name, "viseme_PP");
  ASSERT_EQ(t[ShapeSet::Vrm].size(), 6u);
  // what kouxing cannot make is present, zero, and says why (eyeSquintLeft, index 5)
  EXPECT_EQ(t[ShapeSet::Arkit][5].name, "eyeSquintLeft");
  EXPECT_FALSE(t[ShapeSet::Arkit][5].pose);
  EXPECT_FALSE(t[ShapeSet::Arkit][5].reason.empty());
  // the alive layer's shapes follow their controls: eyeBlinkLeft is blink_l at 1, eyeLookDownLeft
  // eye_pitch's negative side
  EXPECT_EQ(t[ShapeSet::Arkit][0].follows, Control::BlinkL);
  ASSERT_TRUE(t[ShapeSet::Arkit][0].pose);
  EXPECT_EQ((*t[ShapeSet::Arkit][0].pose)[static_cast<int>(Control::BlinkL)], 1.0f);
  EXPECT_EQ(t[ShapeSet::Arkit][1].name, "eyeLookDownLeft");
  EXPECT_TRUE(t[ShapeSet::Arkit][1].followsNegative);
  // a class's shape is that class's target in the viseme table
  EXPECT_EQ(*t[ShapeSet::Oculus][10].pose,
            test::visemeTable().classes[static_cast<int>(visemes::VisemeClass::A)].target);
  // mouthClose is corrective: closed lips over the open jaw, from the open jaw
  const auto& close = t[ShapeSet::Arkit][18];
  EXPECT_EQ(close.name, "mouthClose");
  ASSERT_TRUE(close.relativeTo);
  EXPECT_EQ((*close.relativeTo)[static_cast<int>(Control::JawOpen)], 1.0f);
}

void expectRefused(const std::string& yaml, int line, const std::string& words) {
  try {
    exporting::parseShapeTable(yaml, test::visemeTable());
    FAIL() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what() << " (line " << e.line() << ")";
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what() << " (line " << e.line() << ")";
  }
}

TEST(ShapeTable, RefusesMistakesAtTheirPlace) {
  std::string good = test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/shapes.yaml");
  const auto withLine = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const auto lineOf = [&](const std::string& text) {
    return 1 + static_cast<int>(
                   std::count(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.find(text)), '\n'));
  };
  expectRefused(withLine("  tongueOut:", "  tongueIn:"), lineOf("  tongueOut:"), "'tongueIn' is not one of its shapes");
  expectRefused(withLine("{pose: {tongue_out: 1}, reason: \"the tongue pushed out between the teeth\"}",
                         "{pose: {tongue_out: 1}}"),
                lineOf("  tongueOut:"), "needs a reason");
  expectRefused(withLine("{pose: {tongue_out: 1},", "{pose: {tongue_far: 1},"), lineOf("  tongueOut:"),
                "unknown control 'tongue_far'");
  expectRefused(withLine("{pose: {tongue_out: 1},", "{pose: {tongue_out: 2},"), lineOf("  tongueOut:"),
                "tongue_out must be between");
  expectRefused(withLine("viseme_aa: {class: A,", "viseme_aa: {class: Q,"), lineOf("viseme_aa:"),
                "unknown viseme class 'Q'");
  std::string noVrm = good.substr(0, good.find("vrm:"));
  expectRefused(noVrm, lineOf("source:"), "lacks 'vrm'");  // the table's place: where its map starts
  expectRefused("", 1, "empty");
}

// A small corpus: every viseme class's target, and blends of pairs of them.
std::vector<Controls> corpus(int stride, int offset) {
  std::vector<Controls> poses;
  const auto& classes = test::visemeTable().classes;
  for (std::size_t a = 0; a < classes.size(); ++a)
    for (std::size_t b = 0; b < classes.size(); ++b) {
      if ((a * classes.size() + b) % static_cast<std::size_t>(stride) != static_cast<std::size_t>(offset)) continue;
      Controls c{};
      for (int k = 0; k < muscle::kControlCount; ++k) c[k] = 0.6f * classes[a].target[k] + 0.4f * classes[b].target[k];
      poses.push_back(c);
    }
  return poses;
}

const exporting::MorphBasis& basis() {
  static const exporting::MorphBasis b = exporting::fitMorphBasis(test::faceModel(), corpus(3, 0), corpus(7, 1));
  return b;
}

TEST(MorphBasis, RestIsZeroAndTheJawIsItsControl) {
  const auto& model = test::faceModel();
  const auto& b = basis();
  for (float w : exporting::morphWeights(b, model, Controls{})) EXPECT_NEAR(w, 0.0f, 1e-6f);
  const auto open = exporting::morphWeights(b, model, pose({{Control::JawOpen, 0.6f}}));
  EXPECT_FLOAT_EQ(open[0], 0.6f);
  EXPECT_EQ(open.size(), b.targetCount());
}

TEST(MorphBasis, KeepsHeldOutLipsWithinTheTolerance) {
  const auto& b = basis();
  ASSERT_TRUE(b.withinTolerance);
  ASSERT_GT(b.components.size(), 0u);
  // the size kept is the smallest that meets 0.5 mm; one fewer does not
  EXPECT_LE(b.fits[b.components.size()].maxMm, 0.5f);
  EXPECT_GT(b.fits[b.components.size() - 1].maxMm, 0.5f);
  // and a pose of neither set comes back near: the lips closed over a half-open jaw
  const auto& model = test::faceModel();
  const Controls p = pose({{Control::JawOpen, 0.3f}, {Control::LipClose, 1}, {Control::LipProtrude, 0.3f}});
  const auto weights = exporting::morphWeights(b, model, p);
  const auto truth = exporting::headOffsets(model.deform(p), model.rest());
  float worst = 0;
  for (std::uint32_t v : exporting::lipAndJawLandmarks(model)) {
    glm::vec3 fitted = weights[0] * b.jaw[v];
    for (std::size_t k = 0; k < b.components.size(); ++k) fitted += weights[k + 1] * b.components[k][v];
    worst = std::max(worst, 1000 * glm::length(fitted - truth[v]));
  }
  EXPECT_LT(worst, 1.0f);
  // the components' training weights lie in −1 … 1 (their scale)
  for (const Controls& c : corpus(3, 0))
    for (float w : exporting::morphWeights(b, model, c)) EXPECT_LE(std::abs(w), 1.0f + 1e-4f);
}

namespace {
// Where the ARKit shape of that name stands in the set.
std::size_t arkitIndex(const char* name) {
  const auto& arkit = shapeTable()[ShapeSet::Arkit];
  return static_cast<std::size_t>(std::find_if(arkit.begin(), arkit.end(), [&](auto& s) { return s.name == name; }) -
                                  arkit.begin());
}
}  // namespace

TEST(ShapeSolver, FindsAShapeFromItsOwnPoseAndKeepsLeftFromRight) {
  const auto& model = test::faceModel();
  const auto& arkit = shapeTable()[ShapeSet::Arkit];
  const exporting::ShapeSolver solver(model, arkit);
  const auto jaw = solver.solve(pose({{Control::JawOpen, 0.5f}}));
  EXPECT_NEAR(jaw.weights[arkitIndex("jawOpen")], 0.5f, 0.02f);
  EXPECT_LT(jaw.rmsMm, 0.5f);  // a turn is not quite a straight offset: 0.33 mm at half open
  const auto smile = solver.solve(pose({{Control::ZygomaticMajorL, 0.8f}}));
  EXPECT_NEAR(smile.weights[arkitIndex("mouthSmileLeft")], 0.8f, 0.1f);
  EXPECT_LT(smile.weights[arkitIndex("mouthSmileRight")], 0.05f);
  for (const auto& frame : {jaw, smile})
    for (std::size_t k = 0; k < frame.weights.size(); ++k) {
      EXPECT_GE(frame.weights[k], 0.0f);
      EXPECT_LE(frame.weights[k], 1.0f);
      if (!arkit[k].pose) {
        EXPECT_EQ(frame.weights[k], 0.0f) << arkit[k].name;
      }
    }
  for (float w : solver.solve(Controls{}).weights) EXPECT_EQ(w, 0.0f);
}

// The alive layer's shapes are not solved: they take their controls' values, and the speech's
// shapes do not see them.
TEST(ShapeSolver, BlinksGazeAndBrowsFollowTheirControls) {
  const auto& model = test::faceModel();
  const auto& arkit = shapeTable()[ShapeSet::Arkit];
  const exporting::ShapeSolver solver(model, arkit);
  const auto jawAlone = solver.solve(pose({{Control::JawOpen, 0.5f}}));
  const auto lively = solver.solve(pose({{Control::JawOpen, 0.5f},
                                         {Control::BlinkL, 0.7f},
                                         {Control::BlinkR, 0.2f},
                                         {Control::EyePitch, -0.4f},
                                         {Control::EyeYaw, 0.3f},
                                         {Control::BrowRaiseR, 0.6f},
                                         {Control::HeadYaw, 0.5f}}));
  EXPECT_FLOAT_EQ(lively.weights[arkitIndex("eyeBlinkLeft")], 0.7f);
  EXPECT_FLOAT_EQ(lively.weights[arkitIndex("eyeBlinkRight")], 0.2f);
  EXPECT_FLOAT_EQ(lively.weights[arkitIndex("eyeLookDownLeft")], 0.4f);
  EXPECT_EQ(lively.weights[arkitIndex("eyeLookUpLeft")], 0.0f);
  EXPECT_FLOAT_EQ(lively.weights[arkitIndex("eyeLookOutLeft")], 0.3f);
  EXPECT_FLOAT_EQ(lively.weights[arkitIndex("eyeLookInRight")], 0.3f);
  EXPECT_EQ(lively.weights[arkitIndex("eyeLookInLeft")], 0.0f);
  EXPECT_FLOAT_EQ(lively.weights[arkitIndex("browOuterUpRight")], 0.6f);
  EXPECT_EQ(lively.weights[arkitIndex("browOuterUpLeft")], 0.0f);
  EXPECT_EQ(lively.weights[arkitIndex("jawOpen")], jawAlone.weights[arkitIndex("jawOpen")]);
  EXPECT_EQ(lively.rmsMm, jawAlone.rmsMm);
  // their morph targets move what the control moves: eyeBlinkLeft the left lid, not the lips
  const auto& blink = solver.shapeOffsets()[arkitIndex("eyeBlinkLeft")];
  ASSERT_FALSE(blink.empty());
  float most = 0;
  for (const auto& d : blink) most = std::max(most, glm::length(d));
  EXPECT_GT(most, 0.005f);
}

TEST(Formats, LiveLinkRotationsAreTheHeadsAndEyesTurns) {
  Controls c{};
  c[static_cast<int>(Control::HeadYaw)] = 0.5f;     // 10° to the face's left
  c[static_cast<int>(Control::HeadPitch)] = 0.25f;  // 5° down
  c[static_cast<int>(Control::EyePitch)] = 0.2f;    // 6° up
  const auto r = exporting::liveLinkRotations(c);
  EXPECT_NEAR(r[0], 10 * 3.14159265f / 180, 1e-5f);
  EXPECT_NEAR(r[1], -5 * 3.14159265f / 180, 1e-5f);
  EXPECT_NEAR(r[4], 6 * 3.14159265f / 180, 1e-5f);
  EXPECT_EQ(r[4], r[7]);
  exporting::WeightFrames w{exporting::shapeNames(ShapeSet::Arkit),
                            std::vector<std::vector<float>>(2, std::vector<float>(52)), 30};
  const std::string csv = exporting::liveLinkFaceCsv(w, {r, r});
  EXPECT_NE(csv.find(",0.1745,-0.0873,0,0,0.1047,0,0,0.1047,0\n"), std::string::npos) << csv;
}

TEST(Formats, LiveLinkFaceHasEpicsHeaderAndARowPerFrame) {
  EXPECT_EQ(exporting::liveLinkFaceHeader(),
            "Timecode,BlendShapeCount,EyeBlinkLeft,EyeLookDownLeft,EyeLookInLeft,EyeLookOutLeft,EyeLookUpLeft,"
            "EyeSquintLeft,EyeWideLeft,EyeBlinkRight,EyeLookDownRight,EyeLookInRight,EyeLookOutRight,EyeLookUpRight,"
            "EyeSquintRight,EyeWideRight,JawForward,JawRight,JawLeft,JawOpen,MouthClose,MouthFunnel,MouthPucker,"
            "MouthRight,MouthLeft,MouthSmileLeft,MouthSmileRight,MouthFrownLeft,MouthFrownRight,MouthDimpleLeft,"
            "MouthDimpleRight,MouthStretchLeft,MouthStretchRight,MouthRollLower,MouthRollUpper,MouthShrugLower,"
            "MouthShrugUpper,MouthPressLeft,MouthPressRight,MouthLowerDownLeft,MouthLowerDownRight,MouthUpperUpLeft,"
            "MouthUpperUpRight,BrowDownLeft,BrowDownRight,BrowInnerUp,BrowOuterUpLeft,BrowOuterUpRight,CheekPuff,"
            "CheekSquintLeft,CheekSquintRight,NoseSneerLeft,NoseSneerRight,TongueOut,HeadYaw,HeadPitch,HeadRoll,"
            "LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll");
  exporting::WeightFrames w{exporting::shapeNames(ShapeSet::Arkit),
                            std::vector<std::vector<float>>(31, std::vector<float>(52)), 30};
  w.frames[30][15] = 0.25f;  // Apple's jawLeft: Epic's third jaw column
  const std::string csv = exporting::liveLinkFaceCsv(w);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 32);
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(last.rfind("00:00:01:00.000,61,", 0), 0u) << last;
  EXPECT_EQ(last.find("0,0,0.25,0,"), std::string("00:00:01:00.000,61,").size() + 28) << last;
}

// Four decimals as the docs say: no exponent for a small weight, no negative zero, nothing past
// the fourth decimal (Epic's importer and spreadsheets read such cells as text or as -0).
TEST(Formats, LiveLinkCellsHaveFourDecimalsAndNoExponent) {
  exporting::WeightFrames w{exporting::shapeNames(ShapeSet::Arkit),
                            std::vector<std::vector<float>>(1, std::vector<float>(52)), 30};
  w.frames[0][0] = 0.0002f;    // eyeBlinkLeft: Epic's first column
  w.frames[0][1] = -0.00001f;  // rounds to nothing: 0, not -0
  w.frames[0][2] = 0.123456f;  // four decimals
  w.frames[0][3] = 1.0f;
  w.frames[0][4] = -0.25f;
  exporting::Rotations turn{};
  turn[0] = -0.00004f;
  const std::string csv = exporting::liveLinkFaceCsv(w, {turn});
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("00:00:00:00.000,61,0.0002,0,0.1235,1,-0.25,", 0), 0u) << row;
  EXPECT_EQ(row.find('e'), std::string::npos) << row;
  EXPECT_EQ(row.find("-0,"), std::string::npos) << row;
  EXPECT_EQ(row.find("-0\n"), std::string::npos) << row;
}

TEST(Formats, Base64AsRfc4648) {
  EXPECT_EQ(exporting::base64(""), "");
  EXPECT_EQ(exporting::base64("f"), "Zg==");
  EXPECT_EQ(exporting::base64("fo"), "Zm8=");
  EXPECT_EQ(exporting::base64("foobar"), "Zm9vYmFy");
}

TEST(AnimatedGltf, TinygltfReadsBackTargetsNamesAndAnimation) {
  gltf::AnimatedScene scene;
  scene.targetNames = {"jawOpen", "kouxing_pc01"};
  gltf::AnimatedPrimitive skin;
  skin.name = "skin";
  skin.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  skin.mesh.indices = {0, 1, 2, 1, 3, 2};
  skin.colours.assign(4, glm::vec3(0.7f, 0.5f, 0.4f));
  skin.targets = {{{0, -0.01f, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {}};  // sparse, and zeros
  scene.primitives.push_back(skin);
  scene.fps = 25;
  scene.weights = {{0, 0}, {0.5f, -0.25f}, {1, 0.5f}};
  scene.camera = gltf::GltfCamera{};
  const std::string glb = gltf::writeAnimatedGltf(scene, true);
  EXPECT_EQ(glb, gltf::writeAnimatedGltf(scene, true));  // the same bytes each time

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                          static_cast<unsigned>(glb.size())))
      << err;
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& mesh = model.meshes[0];
  ASSERT_EQ(mesh.primitives[0].targets.size(), 2u);
  ASSERT_TRUE(mesh.extras.Has("targetNames"));
  EXPECT_EQ(mesh.extras.Get("targetNames").Get(1).Get<std::string>(), "kouxing_pc01");
  const auto& sparse = model.accessors[static_cast<std::size_t>(mesh.primitives[0].targets[0].at("POSITION"))];
  EXPECT_TRUE(sparse.sparse.isSparse);
  EXPECT_EQ(sparse.sparse.count, 1);
  EXPECT_FLOAT_EQ(static_cast<float>(sparse.minValues[1]), -0.01f);
  ASSERT_EQ(model.animations.size(), 1u);
  const auto& sampler = model.animations[0].samplers[0];
  EXPECT_EQ(model.animations[0].channels[0].target_path, "weights");
  const auto& input = model.accessors[static_cast<std::size_t>(sampler.input)];
  const auto& output = model.accessors[static_cast<std::size_t>(sampler.output)];
  EXPECT_EQ(input.count, 3u);
  EXPECT_EQ(output.count, 6u);  // frames × targets
  EXPECT_DOUBLE_EQ(input.maxValues[0], static_cast<double>(2.0f / 25));
  ASSERT_EQ(model.cameras.size(), 1u);
  EXPECT_TRUE(mesh.primitives[0].attributes.count("COLOR_0"));
}

}  // namespace
}  // namespace kouxing

namespace kouxing {
namespace {

// What an ARKit rig made of kouxing's shapes shows for each vowel's target: the lips' aperture,
// width and protrusion as kouxing measures them, near the muscle core's own.
TEST(ShapeSolver, ArkitShapesKeepTheVowelsLips) {
  const auto& model = test::faceModel();
  const exporting::ShapeSolver solver(model, shapeTable()[ShapeSet::Arkit]);
  const muscle::LipMeter meter(model);
  for (auto v : {visemes::VisemeClass::A, visemes::VisemeClass::O, visemes::VisemeClass::U, visemes::VisemeClass::I,
                 visemes::VisemeClass::BPM}) {
    const Controls& target = test::visemeTable().classes[static_cast<int>(v)].target;
    const auto direct = meter.measure(model.deform(target));
    const auto weights = solver.solve(target).weights;
    const auto shown = meter.measure(exporting::offsetHead(model.rest(), solver.offsetsOf(weights)));
    const std::string name(visemes::visemeClassName(v));
    EXPECT_NEAR(shown.apertureMm, direct.apertureMm, 1.0f) << name;
    EXPECT_NEAR(shown.widthMm, direct.widthMm, 1.0f) << name;
    EXPECT_NEAR(shown.protrusionUpperMm, direct.protrusionUpperMm, 1.0f) << name;
  }
}

}  // namespace
}  // namespace kouxing
