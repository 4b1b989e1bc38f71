// Invariants of the muscle core on the default head.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "gltf/gltf_io.h"
#include "muscle/face_model.h"
#include "muscle/measure.h"
#include "test_data.h"

using namespace kouxing;
using muscle::Control;

namespace {
const muscle::FaceModel& model() { return test::faceModel(); }
muscle::Controls one(Control c, float v = 1.0f) {
  muscle::Controls controls{};
  controls[static_cast<int>(c)] = v;
  return controls;
}
std::vector<glm::vec3> skin(const muscle::Controls& c) {
  std::vector<glm::vec3> out;
  model().deformSkin(c, out);
  return out;
}
muscle::LipMeasures measure(const muscle::Controls& c) {
  static const muscle::LipMeter meter(model());
  return meter.measure(model().deform(c));
}
}  // namespace

// A rig that names vertices outside the skin is refused (muscle::validateRig), where FaceModel
// had read outside the mesh (SIGSEGV).
TEST(Muscle, ARigThatDoesNotFitTheSkinIsRefused) {
  auto rig = model().rig();
  rig.mouth.p0LeftCorner = static_cast<std::uint32_t>(model().rest().skin.positions.size());
  EXPECT_THROW(muscle::FaceModel(model().rest(), rig), muscle::RigError);
  rig = model().rig();
  rig.upperLip.push_back(1u << 30);
  EXPECT_THROW(muscle::FaceModel(model().rest(), rig), muscle::RigError);
  rig = model().rig();
  rig.mouthWidth = 0;
  EXPECT_THROW(muscle::FaceModel(model().rest(), rig), muscle::RigError);
  rig = model().rig();
  rig.vertexCount += 1;
  EXPECT_THROW(muscle::FaceModel(model().rest(), rig), muscle::RigError);
  EXPECT_NO_THROW(muscle::FaceModel(model().rest(), model().rig()));
}

TEST(Muscle, AllControlsZeroGiveTheRestPoseExactly) {
  const auto posed = model().deform(muscle::Controls{});
  EXPECT_EQ(posed.skin.positions, model().rest().skin.positions);
  EXPECT_EQ(posed.skin.normals, model().rest().skin.normals);
  EXPECT_EQ(posed.lowerTeeth.positions, model().rest().lowerTeeth.positions);
  EXPECT_EQ(posed.tongue.positions, model().rest().tongue.positions);
}

// Vertices outside a control's region stay fixed to the last bit.
TEST(Muscle, EachControlMovesOnlyItsRegion) {
  const auto& rest = model().rest().skin.positions;
  for (int k = 0; k < muscle::kControlCount; ++k) {
    const auto c = static_cast<Control>(k);
    if (c == Control::JawOpen || c == Control::LipClose) continue;  // tested below: rotation, contact
    // lids, eyes and the head turn rather than add a field (tests/alive_test.cpp); brows are a field
    if (!muscle::isSpeechControl(c) && c != Control::BrowRaiseL && c != Control::BrowRaiseR) continue;
    const auto posed = skin(one(c));
    std::vector<char> inField(rest.size(), 0);
    for (auto v : model().fieldVertices(c)) inField[v] = 1;
    std::size_t moved = 0;
    for (std::size_t v = 0; v < rest.size(); ++v) {
      if (!inField[v]) {
        EXPECT_EQ(posed[v], rest[v]) << muscle::controlName(c) << " moved vertex " << v;
      }
      moved += posed[v] != rest[v];
    }
    const bool tongue = c == Control::TongueTipUp || c == Control::TongueBackUp || c == Control::TongueOut;
    if (!tongue) {
      EXPECT_GT(moved, 5u) << muscle::controlName(c);
    }
  }
  // the jaw leaves the upper face alone
  const auto jaw = skin(one(Control::JawOpen));
  const float eyes = model().rig().mouth.p3Centre.y + 0.04f;
  for (std::size_t v = 0; v < rest.size(); ++v)
    if (rest[v].y > eyes) {
      EXPECT_EQ(jaw[v], rest[v]) << v;
    }
}

TEST(Muscle, LeftAndRightMirror) {
  const auto& rest = model().rest().skin.positions;
  // the mirror image of each vertex on the symmetric head
  auto mirror = [&](std::size_t v) {
    const glm::vec3 target(-rest[v].x, rest[v].y, rest[v].z);
    std::size_t best = 0;
    for (std::size_t i = 0; i < rest.size(); ++i)
      if (glm::distance(rest[i], target) < glm::distance(rest[best], target)) best = i;
    return best;
  };
  const std::pair<Control, Control> pairs[] = {
      {Control::ZygomaticMajorL, Control::ZygomaticMajorR},   {Control::RisoriusL, Control::RisoriusR},
      {Control::DepressorAnguliL, Control::DepressorAnguliR}, {Control::LevatorLabiiL, Control::LevatorLabiiR},
      {Control::DepressorLabiiL, Control::DepressorLabiiR},   {Control::BuccinatorL, Control::BuccinatorR}};
  for (auto [l, r] : pairs) {
    const auto left = skin(one(l)), right = skin(one(r));
    for (auto v : model().fieldVertices(l)) {
      const std::size_t m = mirror(v);
      if (glm::distance(rest[m], glm::vec3(-rest[v].x, rest[v].y, rest[v].z)) > 1e-4f) continue;  // no exact mirror
      const glm::vec3 dl = left[v] - rest[v], dr = right[m] - rest[m];
      EXPECT_LT(glm::distance(dl, glm::vec3(-dr.x, dr.y, dr.z)), 1e-4f) << muscle::controlName(l) << " vertex " << v;
    }
  }
}

TEST(Muscle, DisplacementIsContinuousInEveryControl) {
  for (int k = 0; k < muscle::kControlCount; ++k) {
    const auto c = static_cast<Control>(k);
    for (float at : {0.0f, 0.3f, 0.7f}) {
      const auto a = skin(one(c, at)), b = skin(one(c, at + 1e-3f));
      float worst = 0;
      for (std::size_t v = 0; v < a.size(); ++v) worst = std::max(worst, glm::distance(a[v], b[v]));
      EXPECT_LT(worst, 1e-4f) << muscle::controlName(c) << " at " << at;  // 0.1 mm for a 0.001 step
    }
  }
}

// Closure: aperture ≤ 0 at every jaw opening up to the /a/ target, and the lips press only
// a little past contact (they do not pass through each other).
TEST(Muscle, ClosureClosesAtEveryJawOpening) {
  for (float jaw = 0; jaw <= 1.0001f; jaw += 0.1f) {
    auto c = one(Control::LipClose);
    c[static_cast<int>(Control::JawOpen)] = jaw;
    const auto m = measure(c);
    EXPECT_LE(m.apertureMm, 0.0f) << "jaw " << jaw;
    EXPECT_GT(m.apertureMm, -1.5f) << "jaw " << jaw;
    auto open = one(Control::JawOpen, jaw);
    if (jaw > 0.2f) {
      EXPECT_GT(measure(open).apertureMm, 3.0f) << "without closure the mouth opens";
    }
  }
}

TEST(Muscle, ProtrusionMovesTheLipsForwardAndNarrowsTheMouth) {
  const auto rest = measure({});
  const auto m = measure(one(Control::LipProtrude));
  EXPECT_GT(m.protrusionUpperMm, 0.5f);
  EXPECT_GT(m.protrusionLowerMm, 0.5f);
  EXPECT_LT(m.widthMm, rest.widthMm - 0.5f);
  // spreading widens it
  auto spread = one(Control::RisoriusL);
  spread[static_cast<int>(Control::RisoriusR)] = 1;
  EXPECT_GT(measure(spread).widthMm, rest.widthMm + 1.0f);
  // the jaw opens at the incisors by about 15–20 mm at its maximum (open /a/)
  EXPECT_GT(measure(one(Control::JawOpen)).jawMm, 12.0f);
  EXPECT_LT(measure(one(Control::JawOpen)).jawMm, 25.0f);
}

TEST(Muscle, NoNanForAnyControlVectorAndClampedOutOfRange) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    muscle::Controls c{};
    for (int k = 0; k < muscle::kControlCount; ++k)
      c[k] = muscle::controlMinimum(static_cast<Control>(k)) +
             unit(random) * (1 - muscle::controlMinimum(static_cast<Control>(k)));
    const auto posed = model().deform(c);
    for (const auto& p : posed.skin.positions)
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    for (const auto& n : posed.skin.normals) ASSERT_TRUE(std::isfinite(n.x));
  }
  // out of range: clamped, same as the limit
  EXPECT_EQ(skin(one(Control::JawOpen, 7.0f)), skin(one(Control::JawOpen, 1.0f)));
  EXPECT_EQ(skin(one(Control::LipClose, -3.0f)), skin(one(Control::LipClose, 0.0f)));
}

TEST(Muscle, TeethAndTongueFollowTheJaw) {
  const auto posed = model().deform(one(Control::JawOpen));
  EXPECT_EQ(posed.upperTeeth.positions, model().rest().upperTeeth.positions);
  float drop = 0;
  for (std::size_t i = 0; i < posed.lowerTeeth.positions.size(); ++i)
    drop = std::max(drop, model().rest().lowerTeeth.positions[i].y - posed.lowerTeeth.positions[i].y);
  EXPECT_GT(drop, 0.008f);
  const auto tip = model().deform(one(Control::TongueTipUp));
  float rise = 0;
  for (std::size_t i = 0; i < tip.tongue.positions.size(); ++i)
    rise = std::max(rise, tip.tongue.positions[i].y - model().rest().tongue.positions[i].y);
  EXPECT_GT(rise, 0.005f);
}

// With the lips closed (closure at any jaw opening, adduction against the teeth), the teeth
// stay behind the lips: looking forward from every tooth vertex, the skin is in front.
TEST(Muscle, TeethNeverComeThroughTheLips) {
  const std::vector<std::pair<const char*, muscle::Controls>> poses = [] {
    std::vector<std::pair<const char*, muscle::Controls>> p;
    for (float jaw : {0.0f, 0.5f, 1.0f}) {
      auto c = one(Control::LipClose);
      c[static_cast<int>(Control::JawOpen)] = jaw;
      p.emplace_back("closure", c);
    }
    p.emplace_back("adduction", one(Control::LipAdduct));
    auto both = one(Control::LipAdduct);
    both[static_cast<int>(Control::LipClose)] = 1;
    p.emplace_back("closure and adduction", both);
    return p;
  }();
  for (const auto& [name, controls] : poses) {
    const auto posed = model().deform(controls);
    for (const auto* teeth : {&posed.upperTeeth, &posed.lowerTeeth})
      for (const auto& p : teeth->positions) {
        int covered = 0;
        for (float up : {-0.18f, 0.0f, 0.18f})
          covered += muscle::rayHitsMesh(posed.skin, p, glm::normalize(glm::vec3(0.01f, up, 1)));
        EXPECT_GE(covered, 2) << name << ": a tooth vertex shows through at " << p.x << "," << p.y << "," << p.z;
      }
  }
}
