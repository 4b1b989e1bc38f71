// The face as a person's (issue 37): the lids at rest where measured eyes have them, the iris's
// top under the upper lid and nothing of the white above it, blinks that still close; brows,
// lashes and hair grown from any head's geometry, riding on the skin as it moves and never
// through it; the face and looks tables refusing what they cannot take, at its place.
#include "render/look.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "muscle/eyes.h"
#include "muscle/face_table.h"
#include "muscle/landmarks.h"
#include "muscle/rig.h"
#include "read_file.h"
#include "render/gl_context.h"
#include "render/groom.h"
#include "render/renderer.h"
#include "render/skin_bake.h"
#include "render/skin_paint.h"
#include "test_data.h"

namespace kouxing {
namespace {

using muscle::Control;

constexpr float kMm = 0.001f;

const render::LookTable& looks() {
  static const render::LookTable t =
      render::parseLookTable(test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/looks.yaml"));
  return t;
}

muscle::Controls pose(std::initializer_list<std::pair<Control, float>> values) {
  muscle::Controls c{};
  for (auto [k, v] : values) c[static_cast<int>(k)] = v;
  return c;
}

// Whether a ray straight back at (x, y) meets the eyeball before the skin.
bool eyeSeen(const muscle::Head& head, float x, float y) {
  const glm::vec3 from(x, y, 1.0f), back(0, 0, -1);
  const float eye = muscle::nearestRayHit(head.eyes, from, back);
  return std::isfinite(eye) && !(muscle::nearestRayHit(head.skin, from, back) < eye);
}

TEST(Lids, RestWhereMeasuredEyesHaveThem) {
  const auto& table = test::faceTable().eyes;
  const auto openings = muscle::measureOpenings(test::faceModel().eyeRegion());
  for (const auto& o : openings) {
    EXPECT_NEAR(o.upperAbovePupil / kMm, table.mrd1Mm, 0.25) << "MRD1";
    EXPECT_NEAR(o.lowerBelowPupil / kMm, table.mrd2Mm, 0.25) << "MRD2";
    EXPECT_NEAR(o.width / kMm, table.fissureWidthMm, 1.0) << "the fissure, corner to corner";
    EXPECT_GT(o.height / kMm, 8.0) << "the fissure's height (8-12 mm in adults)";
    EXPECT_LT(o.height / kMm, 12.0);
  }
}

TEST(Lids, CoverTheTopOfTheIrisAndStillClose) {
  const auto& m = test::faceModel();
  const float irisRadius = float(test::faceTable().eyes.irisDiameterMm) * 0.5f * kMm;
  const muscle::Head rest = m.deform({});
  for (const auto& o : muscle::measureOpenings(m.eyeRegion())) {
    // up the pupil's column: the eye shows below the margin, the skin covers the iris's top
    EXPECT_TRUE(eyeSeen(rest, o.pupil.x, o.pupil.y + o.upperAbovePupil - 0.3f * kMm));
    for (float y = o.upperAbovePupil + 0.3f * kMm; y < irisRadius; y += 0.1f * kMm)
      EXPECT_FALSE(eyeSeen(rest, o.pupil.x, o.pupil.y + y)) << y / kMm << " mm above the pupil";
    EXPECT_GT(irisRadius - o.upperAbovePupil, 1.0f * kMm) << "the lid covers 1-2 mm of the iris";
  }
  // a blink closes both eyes: no ray from the front reaches an eyeball
  const muscle::Head closed = m.deform(pose({{Control::BlinkL, 1}, {Control::BlinkR, 1}}));
  for (const auto& e : m.eyeRegion().eyes)
    for (float x = e.centre.x - e.radius; x <= e.centre.x + e.radius; x += 0.5f * kMm)
      for (float y = e.centre.y - e.radius; y <= e.centre.y + e.radius; y += 0.5f * kMm)
        ASSERT_FALSE(eyeSeen(closed, x, y)) << "seen through the closed lids at " << x << ", " << y;
}

TEST(Lids, TheTableIsData) {
  // another rest in the table gives another opening: nothing of it is fixed in code
  muscle::EyeRest rest = muscle::eyeRestOf(test::faceTable().eyes);
  rest.mrd1 = 3.0f * kMm;
  const muscle::FaceModel other(test::faceModel().rest(), test::faceModel().rig(), rest);
  for (const auto& o : muscle::measureOpenings(other.eyeRegion())) EXPECT_NEAR(o.upperAbovePupil / kMm, 3.0, 0.25);
}

// The white of the eye shown between the iris's top and the upper lid, in a front close-up of
// both eyes at rest: pixels bright and nearly grey (skin in the lid's shade is redder).
int whiteAboveTheIris(const muscle::FaceModel& m) {
  render::EglHeadlessContext context;
  context.makeCurrent();
  const render::Look look = render::lookFrom(looks(), test::faceTable(), {});
  render::Renderer renderer(m.rest(), &m.rig(), render::Renderer::kDefaultSubdivisionLevels, &look);
  renderer.update(m.pose({}));
  render::RenderOptions o;
  o.size = {800, 400};
  o.framed = true;
  const auto openings = muscle::measureOpenings(m.eyeRegion());
  o.frameCentre = (openings[0].pupil + openings[1].pupil) * 0.5f;
  o.frameRadius = 0.04f;
  const render::Image image = renderer.draw(o);
  auto pixel = [&](glm::vec3 p) { return render::pixelOf(o, render::boundsOf(m.rest().skin), p); };
  const float irisRadius = float(test::faceTable().eyes.irisDiameterMm) * 0.5f * kMm;
  int white = 0, looked = 0;
  for (const auto& e : openings) {
    const glm::vec2 centre = pixel(e.pupil), top = pixel(e.pupil + glm::vec3(0, irisRadius, 0));
    const float r = centre.y - top.y;  // the iris's radius in pixels
    // over the middle of the iris, from half its radius above its top to just inside it
    for (int x = int(centre.x - 0.5f * r); x <= int(centre.x + 0.5f * r); ++x)
      for (int y = int(top.y - 0.5f * r); y < int(top.y + 0.1f * r); ++y) {
        const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
        const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
        ++looked;
        if (hi > 150 && (hi - lo) * 100 < 15 * hi) ++white;
      }
  }
  EXPECT_GT(looked, 100);
  return white;
}

TEST(Lids, NoWhiteAboveTheIrisInTheFrontView) {
  EXPECT_EQ(whiteAboveTheIris(test::faceModel()), 0) << "white pixels above the iris at rest";
  // the count can tell: lids raised as in surprise (MRD1 7 mm) show the white above the iris
  muscle::EyeRest surprised = muscle::eyeRestOf(test::faceTable().eyes);
  surprised.mrd1 = 7.0f * kMm;
  EXPECT_GT(whiteAboveTheIris(muscle::FaceModel(test::faceModel().rest(), test::faceModel().rig(), surprised)), 50);
}

// The surface the renderer grows hair on, at rest and posed, for a model.
struct Surface {
  render::SubdivisionSurface surface;
  muscle::Mesh rest;
  explicit Surface(const muscle::FaceModel& m)
      : surface(render::drawnSkinSurface(m.rest().skin, &m.rig(), render::Renderer::kDefaultSubdivisionLevels,
                                         m.rest().eyes)),
        rest(surface.refineMesh(m.rest().skin.positions)) {}
  muscle::Mesh posed(const muscle::FaceModel& m, const muscle::Controls& c) const {
    return surface.refineMesh(m.pose(c).skin.positions);
  }
};

render::Groom groomOf(const muscle::FaceModel& m, const Surface& s) {
  return render::growHair(s.rest, m.eyeRegion(), test::faceTable(), looks().hairStyles.at("short"));
}

// The mean height of the roots of one kind of strand, posed.
float rootHeight(const render::Groom& g, const muscle::Mesh& posed, render::StrandKind kind) {
  std::vector<glm::vec3> points;
  render::poseStrands(g, posed, points);
  double sum = 0;
  std::size_t at = 0, n = 0;
  for (const auto& s : g.strands) {
    if (s.kind == kind) sum += points[at].y, ++n;
    at += s.points.size();
  }
  return n ? float(sum / double(n)) : 0.0f;
}

// Every scalp strand point lies outside the posed skin: from a point inside the head, the skin's
// farthest crossing along the way to it is nearer than the point.
void expectHairOutsideSkin(const render::Groom& g, const muscle::Mesh& posed, const std::string& what) {
  std::vector<glm::vec3> points;
  render::poseStrands(g, posed, points);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : posed.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 inside((lo.x + hi.x) / 2, lo.y + 0.65f * (hi.y - lo.y), (lo.z + hi.z) / 2);
  std::size_t at = 0, k = 0, through = 0, tried = 0;
  for (const auto& s : g.strands) {
    const bool sample = s.kind == render::StrandKind::Scalp && (k++ % (test::kSanitized ? 6 : 3) == 0);
    for (std::size_t i = 1; sample && i < s.points.size(); ++i) {
      const glm::vec3 p = points[at + i], d = glm::normalize(p - inside);
      const float skin = muscle::farthestRayHit(posed, inside, d);
      ++tried;
      if (skin > glm::distance(p, inside) + 1e-5f) {
        ++through;
        if (std::getenv("KOUXING_SHOW_THROUGH"))
          std::printf("%s: point %zu of %zu at %.4f %.4f %.4f, %.2f mm inside\n", what.c_str(), i, s.points.size(), p.x,
                      p.y, p.z, (skin - glm::distance(p, inside)) * 1000);
      }
    }
    at += s.points.size();
  }
  EXPECT_GT(tried, 300u) << what;
  EXPECT_EQ(through, 0u) << what << ": strand points inside the skin, of " << tried;
}

TEST(Hair, GrownOnTheDefaultHead) {
  const auto& m = test::faceModel();
  const Surface s(m);
  const render::Groom g = groomOf(m, s);
  EXPECT_GT(g.count(render::StrandKind::Scalp), 300u);
  EXPECT_GT(g.count(render::StrandKind::Brow), 600u);
  EXPECT_GT(g.count(render::StrandKind::Lash), 300u);
  EXPECT_FALSE(g.layer.empty());
  // the hair covers the top of the head and not the face
  glm::vec3 top(0, -1e30f, 0);
  std::size_t topVertex = 0;
  for (std::size_t v = 0; v < s.rest.positions.size(); ++v)
    if (s.rest.positions[v].y > top.y) top = s.rest.positions[v], topVertex = v;
  EXPECT_GT(g.scalpCover[topVertex], 0.99f);
  const auto openings = muscle::measureOpenings(m.eyeRegion());
  for (std::size_t v = 0; v < s.rest.positions.size(); ++v) {
    const glm::vec3 p = s.rest.positions[v];
    if (p.z > openings[0].pupil.z - 0.03f && p.y < openings[0].pupil.y + 0.03f) {
      ASSERT_EQ(g.scalpCover[v], 0.0f) << "hair on the face at " << p.x << ", " << p.y << ", " << p.z;
    }
  }
}

TEST(Hair, NeverThroughTheSkinOverExtremePosesAndTurns) {
  const auto& m = test::faceModel();
  const Surface s(m);
  const render::Groom g = groomOf(m, s);
  const std::pair<const char*, muscle::Controls> poses[] = {
      {"rest", {}},
      {"brows raised", pose({{Control::BrowRaiseL, 1}, {Control::BrowRaiseR, 1}})},
      {"jaw open, blinking", pose({{Control::JawOpen, 1}, {Control::BlinkL, 1}, {Control::BlinkR, 1}})},
      {"head turned and nodded", pose({{Control::HeadYaw, 1}, {Control::HeadPitch, 1}})},
      {"head back and tilted", pose({{Control::HeadPitch, -1}, {Control::HeadRoll, -1}, {Control::HeadYaw, -1}})},
  };
  for (const auto& [name, c] : poses) expectHairOutsideSkin(g, s.posed(m, c), name);
}

TEST(Hair, BrowsAndHairlineRideOnTheSkin) {
  const auto& m = test::faceModel();
  const Surface s(m);
  const render::Groom g = groomOf(m, s);
  const muscle::Mesh raised = s.posed(m, pose({{Control::BrowRaiseL, 1}, {Control::BrowRaiseR, 1}}));
  const float up = rootHeight(g, raised, render::StrandKind::Brow) - rootHeight(g, s.rest, render::StrandKind::Brow);
  EXPECT_GT(up, 2.0f * kMm) << "brow_raise lifts the brows' roots";
  // a blink carries the upper lashes down
  const muscle::Mesh blink = s.posed(m, pose({{Control::BlinkL, 1}, {Control::BlinkR, 1}}));
  EXPECT_LT(rootHeight(g, blink, render::StrandKind::Lash),
            rootHeight(g, s.rest, render::StrandKind::Lash) - 1.0f * kMm);
  // and a turn of the head carries the hair with it
  const muscle::Mesh turned = s.posed(m, pose({{Control::HeadYaw, 1}}));
  std::vector<glm::vec3> before, after;
  render::poseStrands(g, s.rest, before);
  render::poseStrands(g, turned, after);
  double moved = 0;
  for (std::size_t i = 0; i < before.size(); ++i) moved += glm::distance(before[i], after[i]);
  EXPECT_GT(moved / double(before.size()), 0.01);
}

TEST(Hair, BrowsShapedAsMeasured) {
  const auto& m = test::faceModel();
  const Surface s(m);
  const render::Groom g = groomOf(m, s);
  const auto openings = muscle::measureOpenings(m.eyeRegion());
  const auto& b = test::faceTable().brows;
  for (int side = 0; side < 2; ++side) {
    const auto& e = m.eyeRegion().eyes[side];
    const float temporal = side == 0 ? 1.0f : -1.0f;
    const float inner = side == 0 ? e.columnX.front() : e.columnX.back();
    float lowestAtPupil = 1e30f;
    std::vector<float> head, arch;  // the heights of the hairs' points there
    std::vector<glm::vec3> points;
    render::poseStrands(g, s.rest, points);
    std::size_t at = 0;
    for (const auto& strand : g.strands) {
      if (strand.kind == render::StrandKind::Brow && (points[at].x > 0) == (side == 0)) {
        const glm::vec3 root = points[at];
        const float along = temporal * (root.x - inner);  // from the inner corner
        if (std::fabs(root.x - openings[side].pupil.x) < 1.5f * kMm) lowestAtPupil = std::min(lowestAtPupil, root.y);
        for (std::size_t i = 0; i < strand.points.size(); ++i) {
          const float y = points[at + i].y;
          if (along < 0.1f * openings[side].width) head.push_back(y);
          if (std::fabs(along - float(b.archAlongEye) * openings[side].width) < 3 * kMm) arch.push_back(y);
        }
      }
      at += strand.points.size();
    }
    EXPECT_NEAR((lowestAtPupil - openings[side].pupil.y) / kMm, b.lowerEdgeAbovePupilMm, 1.0)
        << "the brow's lower edge over the pupil";
    // the top of each part of the brow: the height nine tenths of its hairs' points stay under
    auto top = [](std::vector<float> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0f : v[v.size() * 9 / 10];
    };
    ASSERT_GT(head.size(), 20u);
    ASSERT_GT(arch.size(), 20u);
    EXPECT_LE(top(head), top(arch)) << "the head of the brow is not higher than its arch";
  }
}

// Another topology: the default skin refined once (four times the faces, other vertex numbers),
// rigged from its geometry as `kouxing rig` rigs any head.
TEST(Hair, GrownOnAHeadOfAnotherTopology) {
  const auto& base = test::faceModel();
  muscle::Head head = base.rest();
  const render::SubdivisionSurface once(head.skin, 1);
  head.skin = once.refineMesh(head.skin.positions);
  muscle::computeNormals(head.skin);
  const muscle::FaceModel m(head, muscle::deriveRig(head.skin, muscle::findMouthLandmarks(head.skin)),
                            muscle::eyeRestOf(test::faceTable().eyes));
  ASSERT_NE(m.rest().skin.positions.size(), base.rest().skin.positions.size());
  const Surface s(m);
  const render::Groom g = groomOf(m, s);
  EXPECT_GT(g.count(render::StrandKind::Scalp), 300u);
  EXPECT_GT(g.count(render::StrandKind::Brow), 600u);
  EXPECT_GT(g.count(render::StrandKind::Lash), 300u);
  const muscle::Mesh raised = s.posed(m, pose({{Control::BrowRaiseL, 1}, {Control::BrowRaiseR, 1}}));
  EXPECT_GT(rootHeight(g, raised, render::StrandKind::Brow) - rootHeight(g, s.rest, render::StrandKind::Brow),
            2.0f * kMm);
  expectHairOutsideSkin(g, s.posed(m, pose({{Control::HeadYaw, 1}, {Control::JawOpen, 1}})), "another topology");
}

TEST(Hair, NoneGrowsNoScalpHair) {
  const auto& m = test::faceModel();
  const Surface s(m);
  const render::Groom g = render::growHair(s.rest, m.eyeRegion(), test::faceTable(), looks().hairStyles.at("none"));
  EXPECT_EQ(g.count(render::StrandKind::Scalp), 0u);
  EXPECT_TRUE(g.layer.empty());
  EXPECT_GT(g.count(render::StrandKind::Brow), 0u);
}

TEST(Hair, TheSameHeadGrowsTheSameHair) {
  const auto& m = test::faceModel();
  const Surface s(m);
  const render::Groom a = groomOf(m, s), b = groomOf(m, s);
  ASSERT_EQ(a.strands.size(), b.strands.size());
  for (std::size_t i = 0; i < a.strands.size(); ++i) ASSERT_EQ(a.strands[i].points, b.strands[i].points);
}

// The tables: a broken file is refused at its line and column, with the field it means.
struct TableText {
  std::string good;
  std::function<void(std::string_view)> parse;
  std::string replaced(const std::string& from, const std::string& to) const {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  }
  int lineOf(const std::string& what) const {  // 1-based, of the first line holding `what`
    return 1 + static_cast<int>(
                   std::count(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.find(what)), '\n'));
  }
  void refused(const std::string& text, int line, const std::string& says) const {
    try {
      parse(text);
      FAIL() << "accepted:\n" << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find(says), std::string::npos) << e.what();
    }
  }
};

TEST(Tables, FaceTableRefusesWhatItCannotTake) {
  const TableText t{test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/face.yaml"),
                    [](std::string_view text) { muscle::parseFaceTable(text); }};
  EXPECT_NO_THROW(t.parse(t.good));
  t.refused(t.replaced("mrd1_mm: 4.0", "mrd1_mm: 40"), t.lineOf("mrd1_mm"), "eyes.mrd1_mm must be from");
  t.refused(t.replaced("mrd1_mm: 4.0", "mrd1_mm: high"), t.lineOf("mrd1_mm"), "must be a number");
  t.refused(t.replaced("  arch_rise_mm: 2.0\n", ""), t.lineOf("brows:") + 1, "missing field 'arch_rise_mm'");
  t.refused(t.replaced("mrd1_mm: 4.0", "mrd1_mm: 4.0\n  mrd3_mm: 1"), t.lineOf("mrd1_mm") + 1,
            "unknown field 'mrd3_mm'");
  t.refused(t.good + "eyes: {}\n", 1 + static_cast<int>(std::count(t.good.begin(), t.good.end(), '\n')), "given twice");
}

TEST(Tables, LooksTableRefusesWhatItCannotTake) {
  const TableText t{test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/looks.yaml"),
                    [](std::string_view text) { render::parseLookTable(text); }};
  EXPECT_NO_THROW(t.parse(t.good));
  t.refused(t.replaced("hair: short", "hair: mohawk"), t.lineOf("hair: short"), "names 'mohawk'");
  t.refused(t.replaced("albedo: [0.022, 0.017, 0.014]", "albedo: [0.022, 0.017]"), t.lineOf("black: {albedo"),
            "three numbers");
  t.refused(t.replaced("albedo: [0.022, 0.017, 0.014]", "albedo: [2, 0.017, 0.014]"), t.lineOf("black: {albedo"),
            "must be from 0 to 1");
}

TEST(Tables, ALookNamesWhatTheTableHas) {
  render::LookChoice choice;
  choice.hairStyle = "mohawk";
  try {
    render::lookFrom(looks(), test::faceTable(), choice);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Argument);
    EXPECT_NE(e.message().find("buzz, crop, none, short"), std::string::npos) << e.what();
  }
  choice = {};
  choice.eyeColour = "blue";
  EXPECT_EQ(render::lookFrom(looks(), test::faceTable(), choice).eyes.iris, looks().eyeColours.at("blue").iris);
}

// The skin's atlas (render/skin_bake.h): every triangle of the skin laid out once, within its
// chart's tile; the pictures hold, at each vertex's place, the mottling (none where the detail does
// not show) and a normal near the surface's; tangents in the surface.
TEST(SkinAtlas, LaysOutEveryTriangleAndBakesItsColourAndRelief) {
  const auto& m = test::faceModel();
  const Surface s(m);
  std::vector<float> detail(s.rest.positions.size());
  for (std::size_t v = 0; v < detail.size(); ++v)
    detail[v] = s.rest.positions[v].y > 0 ? 1.0f : 0.0f;  // detail above the middle, none below
  constexpr int kSide = 512;
  const render::SkinAtlas atlas = render::bakeSkinAtlas(s.rest, detail, kSide);
  ASSERT_EQ(atlas.indices.size(), s.rest.indices.size());
  ASSERT_EQ(atlas.uvs.size(), atlas.source.size());
  ASSERT_EQ(atlas.tangents.size(), atlas.source.size());
  EXPECT_GT(atlas.source.size(), s.rest.positions.size());  // copies where charts meet
  EXPECT_LT(atlas.source.size(), s.rest.positions.size() * 13 / 10);
  for (std::size_t k = 0; k < atlas.indices.size(); ++k)
    ASSERT_EQ(atlas.source[atlas.indices[k]], s.rest.indices[k]) << "corner " << k;
  // each triangle's corners in one tile of the 3 × 2 atlas
  for (std::size_t t = 0; t < atlas.indices.size(); t += 3) {
    const glm::vec2 a = atlas.uvs[atlas.indices[t]];
    for (int k = 1; k < 3; ++k) {
      const glm::vec2 b = atlas.uvs[atlas.indices[t + k]];
      EXPECT_EQ(int(a.x * 3), int(b.x * 3));
      EXPECT_EQ(int(a.y * 2), int(b.y * 2));
    }
  }
  auto srgbToLinear = [](float e) { return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f); };
  double mottledAbove = 0, mottledBelow = 0;
  int above = 0, below = 0;
  for (std::size_t k = 0; k < atlas.source.size(); ++k) {
    const glm::vec2 uv = atlas.uvs[k];
    ASSERT_GE(uv.x, 0.0f);
    ASSERT_LE(uv.x, 1.0f);
    ASSERT_GE(uv.y, 0.0f);
    ASSERT_LE(uv.y, 1.0f);
    const std::uint32_t v = atlas.source[k];
    const glm::vec4 t = atlas.tangents[k];
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-4f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), s.rest.normals[v]), 0.0f, 1e-4f);
    EXPECT_TRUE(t.w == 1.0f || t.w == -1.0f);
    const int x = std::min(kSide - 1, int(uv.x * kSide)), y = std::min(kSide - 1, int(uv.y * kSide));
    const std::uint8_t* c = &atlas.baseColour.rgba[4 * (std::size_t(y) * kSide + std::size_t(x))];
    const float red = srgbToLinear(c[0] / 255.0f);
    // the texel under a vertex: mottled by at most 16 % (where it is the outermost of its chart)
    const float ratio = red * render::kMottleHeadroom;
    EXPECT_NEAR(ratio, 1.0f, 0.17f) << "vertex " << v;
    (detail[v] > 0 ? mottledAbove : mottledBelow) += std::fabs(ratio - 1);
    ++(detail[v] > 0 ? above : below);
    const std::uint8_t* n = &atlas.normals.rgba[4 * (std::size_t(y) * kSide + std::size_t(x))];
    EXPECT_GT(n[2], 230) << "the relief tilts a normal by a few degrees only";
  }
  ASSERT_GT(above, 100);
  ASSERT_GT(below, 100);
  // mottling where the detail shows, none where it does not (but near the edge between them, and
  // the 8-bit sRGB's rounding)
  EXPECT_GT(mottledAbove / above, 0.012);
  EXPECT_LT(mottledBelow / below, 0.006);
  // the same head gives the same pictures
  EXPECT_EQ(render::bakeSkinAtlas(s.rest, detail, kSide).baseColour.rgba, atlas.baseColour.rgba);
}

// The skin's fine detail is one pattern wherever it is drawn: the renderer's texture holds, at
// texel (x + 37 z, y + 17 z), each field's lattice value of layer z and of layer z + 1, which is
// what the CPU's detailNoise (the glb's baked pictures) mixes; between lattice points it is smooth.
TEST(Skin, TheDetailTextureHoldsTheLatticeTheBakeMixes) {
  const std::vector<std::uint8_t> texels = render::detailPlaneTexels();
  constexpr int n = render::kDetailPlane;
  ASSERT_EQ(texels.size(), std::size_t{4} * n * n);
  auto texel = [&](int x, int y, int z, int channel) {
    const int u = (x + 37 * z) & (n - 1), v = (y + 17 * z) & (n - 1);
    return texels[4 * (static_cast<std::size_t>(v) * n + static_cast<std::size_t>(u)) +
                  static_cast<std::size_t>(channel)];
  };
  int distinct = 0;
  for (int z : {-3, 0, 5, 300})
    for (int y : {-1, 0, 7, 255})
      for (int x : {0, 2, 100, 256}) {
        const glm::vec3 p(x, y, z);
        for (int field = 0; field < 2; ++field) {
          EXPECT_FLOAT_EQ(render::detailNoise(p, field), texel(x, y, z, 2 * field) / 255.0f);
          EXPECT_FLOAT_EQ(render::detailNoise(p + glm::vec3(0, 0, 1), field), texel(x, y, z, 2 * field + 1) / 255.0f);
        }
        distinct += texel(x, y, z, 0) != texel(x, y, z, 2);
        // halfway to the next point in x: the mean of the two (the smoothstep is ½ there)
        EXPECT_NEAR(render::detailNoise(p + glm::vec3(0.5f, 0, 0), 0),
                    (texel(x, y, z, 0) + texel(x + 1, y, z, 0)) / 510.0f, 1e-6f);
      }
  EXPECT_GT(distinct, 24);  // the two fields are independent
  // repeating every 256 cells in x and y
  EXPECT_NEAR(render::detailNoise({3.25f, 4.5f, 2.25f}, 1), render::detailNoise({259.25f, 260.5f, 2.25f}, 1), 1e-6f);
}

// A portrait of large pixels (640×480: 0.7 mm at the head's nearest) drawn from the coarser
// triangle lists, every second lock, brow hair and lash, and the coarse programs
// (render/level_of_detail.h) looks as the same portrait drawn from everything at twice the size
// and halved (2×2 means): the same face, to within what the finer detail and the hairs left out
// change.
TEST(LevelOfDetail, APortraitOfLargePixelsLooksAsTheFullDrawing) {
  const auto& m = test::faceModel();
  render::EglHeadlessContext context;
  context.makeCurrent();
  const render::Look look = render::lookFrom(looks(), test::faceTable(), {});
  render::Renderer renderer(m.rest(), &m.rig(), render::Renderer::kDefaultSubdivisionLevels, &look);
  muscle::Controls open{};
  open[static_cast<int>(muscle::Control::JawOpen)] = 0.4f;
  renderer.update(m.pose(open));
  render::RenderOptions o;
  o.portrait = true;
  o.fill = false;
  o.size = {640, 480};
  const render::Image coarse = renderer.draw(o);
  o.size = {1280, 960};
  const render::Image full = renderer.draw(o);
  double sum = 0;
  int far = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x)
      for (int c = 0; c < 3; ++c) {
        int mean = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx)
            mean += full.rgba[((static_cast<std::size_t>(2 * y + dy) * 1280) + 2 * x + dx) * 4 + c];
        const int d = std::abs(coarse.rgba[(static_cast<std::size_t>(y) * 640 + x) * 4 + c] - (mean + 2) / 4);
        sum += d;
        far += d > 32;
      }
  const double meanDifference = sum / (640.0 * 480 * 3);
  std::printf("portrait, coarse against full: mean %.2f/255, %d channels past 32/255\n", meanDifference, far);
  // measured: 0.39/255 and 1,245 channels of 921,600 (in the brows, lashes and hair's outline)
  EXPECT_LT(meanDifference, 1.0);
  EXPECT_LT(far, 3000);
}

}  // namespace
}  // namespace kouxing
