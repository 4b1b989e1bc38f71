// The rig file: derived from the default head, written and read back, and refused when a part
// is missing or inconsistent.
#include "muscle/rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <set>

#include "gltf/gltf_io.h"
#include "test_data.h"

using namespace kouxing;

namespace {
const muscle::Head& head() {
  static const muscle::Head h = gltf::readHeadGltf(test::readFile(std::string(KOUXING_TEST_DATA_DIR) + "/head.glb"));
  return h;
}
const std::string& rigText() {
  static const std::string t = test::readFile(std::string(KOUXING_TEST_DATA_DIR) + "/head.rig.yaml");
  return t;
}
const muscle::FaceRig& rig() {
  static const muscle::FaceRig r = muscle::parseRigYaml(rigText(), head().skin);
  return r;
}
std::string refusal(std::string text) {
  try {
    muscle::parseRigYaml(text, head().skin);
  } catch (const muscle::RigError& e) {
    return e.what();
  }
  return "";
}
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}
}  // namespace

// headprep writes the rig derived from the mouth's landmarks; set-up calibrates it. The two
// differ only in the maxima (amplitudes, muscle contractions) and the calibration report.
TEST(Rig, DefaultRigIsTheDerivedOneCalibratedAndRoundTrips) {
  const std::string uncalibratedText =
      test::readFile(std::string(KOUXING_TEST_DATA_DIR) + "/head.uncalibrated.rig.yaml");
  const auto uncalibrated = muscle::parseRigYaml(uncalibratedText, head().skin);
  const auto derived = muscle::deriveRig(head().skin, uncalibrated.mouth);
  EXPECT_EQ(muscle::writeRigYaml(derived), uncalibratedText);
  EXPECT_EQ(uncalibrated, derived);  // shortest round-trip numbers read back exactly
  EXPECT_EQ(muscle::writeRigYaml(rig()), rigText());
  EXPECT_FALSE(rig().calibration.empty());
  auto withoutMaxima = rig();
  withoutMaxima.amplitudes = derived.amplitudes;
  for (std::size_t i = 0; i < withoutMaxima.muscles.size(); ++i)
    withoutMaxima.muscles[i].contraction = derived.muscles[i].contraction;
  withoutMaxima.calibration.clear();
  withoutMaxima.calibrationSource.clear();
  EXPECT_EQ(withoutMaxima, derived);
  EXPECT_NE(rig().amplitudes, derived.amplitudes);
}

// Marking the paper's three points on the default head finds the rig's mouth: the same corners
// and contours within one row of vertices (3 mm) of the rig's (the default head's lips were closed after
// its landmarks were found, which moves the rim by a vertex here and there).
TEST(Rig, MarkedPointsFindTheSameMouth) {
  const auto& p = head().skin.positions;
  const muscle::MarkedMouthPoints marked{p[rig().mouth.p0LeftCorner], p[rig().mouth.p1UpperLipTop],
                                         p[rig().mouth.p2LowerLipBottom]};
  const auto found = muscle::findMouthLandmarks(head().skin, marked);
  EXPECT_LT(glm::distance(p[found.p0LeftCorner], p[rig().mouth.p0LeftCorner]), 0.0015f);
  EXPECT_LT(glm::distance(p[found.p4RightCorner], p[rig().mouth.p4RightCorner]), 0.0015f);
  auto near = [&](const std::vector<std::uint32_t>& contour, const std::vector<std::uint32_t>& reference) {
    for (auto v : contour) {
      float best = 1e30f;
      for (auto r : reference) best = std::min(best, glm::distance(p[v], p[r]));
      EXPECT_LT(best, 0.003f) << "vertex " << v;
    }
  };
  near(found.upperInner, rig().mouth.upperInner);
  near(found.lowerInner, rig().mouth.lowerInner);
}

TEST(Rig, MusclesMirrorLeftAndRight) {
  int pairs = 0;
  for (const auto& left : rig().muscles) {
    if (left.name.size() < 2 || left.name.substr(left.name.size() - 2) != "_l") continue;
    const std::string rightName = left.name.substr(0, left.name.size() - 2) + "_r";
    const auto right =
        std::find_if(rig().muscles.begin(), rig().muscles.end(), [&](const auto& m) { return m.name == rightName; });
    ASSERT_NE(right, rig().muscles.end()) << rightName;
    EXPECT_LT(glm::distance(left.head, right->head * glm::vec3(-1, 1, 1)), 0.001f) << left.name;
    EXPECT_LT(glm::distance(left.tail, right->tail * glm::vec3(-1, 1, 1)), 0.001f) << left.name;
    EXPECT_EQ(left.zoneDegrees, right->zoneDegrees);
    ++pairs;
  }
  EXPECT_GE(pairs, 6);  // zygomatic, depressor anguli, risorius, buccinator, levator, depressor labii
}

TEST(Rig, LipTagsAndContours) {
  const auto& r = rig();
  const auto& p = head().skin.positions;
  std::set<std::uint32_t> upper(r.upperLip.begin(), r.upperLip.end());
  for (auto v : r.lowerLip) EXPECT_EQ(upper.count(v), 0u);
  EXPECT_GT(r.upperLip.size(), 30u);
  EXPECT_GT(r.lowerLip.size(), 30u);
  double upperY = 0, lowerY = 0;
  for (auto v : r.upperLip) upperY += p[v].y;
  for (auto v : r.lowerLip) lowerY += p[v].y;
  EXPECT_GT(upperY / r.upperLip.size(), lowerY / r.lowerLip.size());
  // outer contours lie outside the inner ones on the midline
  EXPECT_GT(p[r.upperOuter[r.upperOuter.size() / 2]].y, r.mouth.p3Centre.y);
  EXPECT_LT(p[r.lowerOuter[r.lowerOuter.size() / 2]].y, r.mouth.p3Centre.y);
  // jaw pivots: symmetric, wider than the mouth, behind it
  EXPECT_NEAR(r.jawPivotLeft.x, -r.jawPivotRight.x, 0.001f);
  EXPECT_GT(r.jawPivotLeft.x - r.jawPivotRight.x, 1.5f * r.mouthWidth);
  EXPECT_LT(r.jawPivotLeft.z, r.mouth.p3Centre.z - 0.05f);
}

TEST(Rig, RefusesMissingOrInconsistentParts) {
  const std::string& t = rigText();
  EXPECT_NE(refusal(replaced(t, "jaw:\n", "jawbone:\n")).find("lacks 'jaw'"), std::string::npos);
  EXPECT_NE(refusal(replaced(t, "name: mentalis, head_vertex: ", "name: mentalis, head_vertex: 99999"))
                .find("muscle mentalis"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(t, "name: mentalis,", "name: mentalys,")).find("no control of that name"),
            std::string::npos);
  const std::string p1 = "p1_upper_lip_top: " + std::to_string(rig().mouth.p1UpperLipTop);
  const std::string p2 = "p2_lower_lip_bottom: " + std::to_string(rig().mouth.p2LowerLipBottom);
  std::string swapped = replaced(replaced(t, p1, "P1X"), p2, "P2X");
  swapped = replaced(replaced(swapped, "P1X", "p1_upper_lip_top: " + std::to_string(rig().mouth.p2LowerLipBottom)),
                     "P2X", "p2_lower_lip_bottom: " + std::to_string(rig().mouth.p1UpperLipTop));
  EXPECT_NE(refusal(swapped).find("P1 must lie above P3"), std::string::npos);
  EXPECT_NE(
      refusal(replaced(t, "skin_vertices: " + std::to_string(head().skin.positions.size()), "skin_vertices: 4000"))
          .find("4000 vertices"),
      std::string::npos);
  EXPECT_NE(refusal("kouxing_rig: 1\n").find("lacks 'source'"), std::string::npos);
  try {  // broken YAML, with its place as the error's fields (kouxing::Error)
    muscle::parseRigYaml("[1, 2", head().skin);
    ADD_FAILURE() << "broken YAML read";
  } catch (const muscle::RigError& e) {
    EXPECT_EQ(e.kind(), kouxing::ErrorKind::Input);
    EXPECT_EQ(e.line(), 1);
    EXPECT_GT(e.column(), 0);
    EXPECT_EQ(e.in("r.yaml").what(), "r.yaml:1:" + std::to_string(e.column()) + ": " + e.message());
  }
  // a muscle head moved off the mesh
  const auto& m = rig().muscles.front();
  const std::string headText = "head_vertex: " + std::to_string(m.headVertex) + ", head: [";
  EXPECT_NE(refusal(replaced(t, headText, headText + "1")).find("off the mesh"), std::string::npos);
}

TEST(Rig, MarkedPointsOffTheMeshOrOutOfOrderAreRefused) {
  auto refuse = [](const std::string& text) {
    try {
      muscle::parseMarkedPoints(text, head().skin);
    } catch (const muscle::RigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refuse("p0_left_corner: [0.02, -0.066, 0.3]\np1_upper_lip_top: 402\np2_lower_lip_bottom: 1041\n")
                .find("mm off the mesh"),
            std::string::npos);
  EXPECT_NE(refuse("p0_left_corner: 2557\np1_upper_lip_top: 1041\np2_lower_lip_bottom: 402\n").find("out of order"),
            std::string::npos);
  EXPECT_NE(refuse("p0_left_corner: 2557\np1_upper_lip_top: 402\n").find("p2_lower_lip_bottom"), std::string::npos);
  EXPECT_NE(refuse("p0_left_corner: 99999\np1_upper_lip_top: 402\np2_lower_lip_bottom: 1041\n").find("not on the mesh"),
            std::string::npos);
  EXPECT_NE(refuse("p9: 1\n").find("unknown landmark"), std::string::npos);
}

// The muscle core's maxima live in the rig file: editing one changes the pose.
TEST(Rig, AmplitudesAreReadFromTheRigFile) {
  EXPECT_FLOAT_EQ(rig().amplitudes.closeUpperRadians, 0.15f);  // the paper's section-4 value
  EXPECT_FLOAT_EQ(rig().amplitudes.tiltRadians, 0.35f);
  const std::string jaw = "  jaw_rad: " + std::to_string(rig().amplitudes.jawRadians).substr(0, 4);
  const auto at = rigText().find(jaw);
  ASSERT_NE(at, std::string::npos);
  std::string halvedText = rigText();
  halvedText.replace(at, rigText().find('\n', at) - at, "  jaw_rad: 0.105");
  const auto halved = muscle::parseRigYaml(halvedText, head().skin);
  EXPECT_FLOAT_EQ(halved.amplitudes.jawRadians, 0.105f);
  EXPECT_NE(refusal(replaced(rigText(), "  tilt_rad: 0.35\n", "")).find("lacks 'tilt_rad'"), std::string::npos);
  EXPECT_NE(refusal(replaced(rigText(), "  tilt_rad: 0.35\n", "  tilt_rad: 7\n")).find("between 0 and 2"),
            std::string::npos);
}

// The rig's regions are what the face model reads (issue 21): the jaw's reach edited in the rig
// file moves the jaw's vertices differently, the rest pose stays the rest pose, and a region that
// cannot be a ramp is refused at its place.
TEST(Rig, RegionsDriveTheJawsWeights) {
  const std::string t = rigText();
  ASSERT_NE(t.find("kouxing_rig: " + std::to_string(muscle::kRigFormat)), std::string::npos);
  const std::string from = "above_throat_w: [-1.6, -1]";
  ASSERT_NE(t.find(from), std::string::npos);
  // the jaw carries the chin only from 0.3 W below P2: less of the chin moves with it
  const muscle::FaceRig edited = muscle::parseRigYaml(replaced(t, from, "above_throat_w: [-0.5, -0.3]"), head().skin);
  EXPECT_NE(edited.regions, rig().regions);
  const muscle::FaceModel before(head(), rig()), after(head(), edited);
  muscle::Controls open{};
  open[static_cast<int>(muscle::Control::JawOpen)] = 1;
  const auto& rest = head().skin.positions;
  const auto a = before.deform(open).skin.positions, b = after.deform(open).skin.positions;
  double movedBefore = 0, movedAfter = 0;
  std::size_t differ = 0;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    movedBefore += glm::length(a[v] - rest[v]), movedAfter += glm::length(b[v] - rest[v]);
    differ += glm::length(a[v] - b[v]) > 1e-5f;
  }
  EXPECT_GT(differ, 50u);
  EXPECT_LT(movedAfter, 0.9 * movedBefore);                          // the jaw carries less of the face
  EXPECT_EQ(after.deform(muscle::Controls{}).skin.positions, rest);  // zero activation moves nothing
  // written and read back the same
  EXPECT_EQ(muscle::parseRigYaml(muscle::writeRigYaml(edited), head().skin).regions, edited.regions);
  // ends that coincide, and a reach inside the lips, are refused where they are written
  EXPECT_NE(refusal(replaced(t, from, "above_throat_w: [-1, -1]")).find("must differ"), std::string::npos);
  try {
    muscle::parseRigYaml(replaced(t, "reach: 1.3", "reach: 0.5"), head().skin);
    ADD_FAILURE() << "a reach of 0.5 read";
  } catch (const muscle::RigError& e) {
    EXPECT_GT(e.line(), 1);
    EXPECT_NE(e.message().find("reach must be above 1"), std::string::npos) << e.what();
  }
}
