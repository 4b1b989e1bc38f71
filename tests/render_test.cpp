// The default head and first light: the asset's geometry, and rest-pose renders under Mesa's
// llvmpipe compared with committed images.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <glm/common.hpp>
#include <map>
#include <set>

#include "muscle/mesh.h"
#include "render/gl_context.h"
#include "render/gltf_io.h"
#include "render/png.h"
#include "render/renderer.h"
#include "test_data.h"

using namespace kouxing;

namespace {

const muscle::Head& head() {
  static const muscle::Head h = render::readHeadGlb(test::readFile(std::string(KOUXING_TEST_DATA_DIR) + "/head.glb"));
  return h;
}

render::EglHeadlessContext& context() {
  static render::EglHeadlessContext c;
  return c;
}

}  // namespace

TEST(DefaultHead, CountsAndUnits) {
  const auto& h = head();
  EXPECT_NEAR(static_cast<double>(h.skin.positions.size()), 4200, 200);
  EXPECT_GT(h.eyes.positions.size(), 1000u);
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const auto& p : h.skin.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  // metres: a head and short neck is about 20–30 cm tall, centred on the origin
  EXPECT_GT(hi.y - lo.y, 0.18f);
  EXPECT_LT(hi.y - lo.y, 0.32f);
  EXPECT_NEAR(lo.x + hi.x, 0.0f, 0.002f);
  // the face looks toward +Z: the nose is the front-most point, near the midline
  std::size_t front = 0;
  for (std::size_t i = 0; i < h.skin.positions.size(); ++i)
    if (h.skin.positions[i].z > h.skin.positions[front].z) front = i;
  EXPECT_LT(std::fabs(h.skin.positions[front].x), 0.005f);
}

// The skin is closed except at the neck cut: every boundary edge lies at the bottom.
TEST(DefaultHead, SkinClosedExceptAtTheNeck) {
  const auto& h = head();
  const auto edges = muscle::boundaryEdges(h.skin);
  ASSERT_FALSE(edges.empty());
  float lowest = 1e9f;
  for (const auto& p : h.skin.positions) lowest = std::min(lowest, p.y);
  for (auto [a, b] : edges) {
    EXPECT_LT(h.skin.positions[a].y, lowest + 0.02f) << a;
    EXPECT_LT(h.skin.positions[b].y, lowest + 0.02f) << b;
  }
}

TEST(DefaultHead, GlbRoundTripKeepsGeometry) {
  const auto bytes = render::writeHeadGlb(head());
  const auto back = render::readHeadGlb(bytes);
  EXPECT_EQ(back.skin.positions, head().skin.positions);
  EXPECT_EQ(back.skin.indices, head().skin.indices);
  EXPECT_EQ(back.eyes.positions.size(), head().eyes.positions.size());
}

TEST(DefaultHead, BrokenGlbIsRefused) {
  EXPECT_THROW(render::readGlbMeshes("not a gltf"), std::runtime_error);
  std::string bytes = render::writeHeadGlb(head());
  bytes.resize(bytes.size() / 2);  // truncated
  EXPECT_THROW(render::readGlbMeshes(bytes), std::runtime_error);
}

// Rest-pose renders against committed images. Tolerance: llvmpipe is deterministic for one
// Mesa build, but another Mesa version or CPU feature set (AVX2 vs AVX-512 paths) may round
// shading and MSAA coverage differently at silhouettes; so a pixel may differ by up to 16/255
// in any channel, at most 1 % of pixels may differ by more, and the mean difference stays
// under 1/255. A change of framing, shading or geometry exceeds all three.
void compareWithGolden(render::View view, const char* name) {
  context();
  render::Renderer renderer(head());
  render::RenderOptions options;
  options.size = {320, 320};
  options.view = view;
  const render::Image image = renderer.draw(options);
  const std::string goldenPath = std::string(KOUXING_SOURCE_DIR) + "/tests/golden/" + name;
  if (std::getenv("KOUXING_UPDATE_GOLDENS")) std::ofstream(goldenPath, std::ios::binary) << render::encodePng(image);
  const render::Image golden = render::decodePng(test::readFile(goldenPath));
  ASSERT_EQ(golden.width, image.width);
  ASSERT_EQ(golden.height, image.height);
  std::size_t far = 0;
  double sum = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(image.rgba[i + c] - golden.rgba[i + c]));
    far += worst > 16;
    sum += worst;
  }
  const double pixels = image.rgba.size() / 4.0;
  EXPECT_LE(far, pixels * 0.01) << name;
  EXPECT_LT(sum / pixels, 1.0) << name;
}

TEST(RenderLlvmpipe, FrontRestPoseMatchesGolden) { compareWithGolden(render::View::Front, "rest_front.png"); }
TEST(RenderLlvmpipe, SideRestPoseMatchesGolden) { compareWithGolden(render::View::Side, "rest_side.png"); }

TEST(RenderLlvmpipe, FaceFillsTheFrameAndDiffersFromBackground) {
  context();
  render::Renderer renderer(head());
  render::RenderOptions options;
  options.size = {200, 150};
  const auto image = renderer.draw(options);
  ASSERT_EQ(image.rgba.size(), 200u * 150u * 4u);
  std::size_t face = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) face += image.rgba[i] > 120;  // skin is bright red-ish
  EXPECT_GT(face, 200u * 150u / 6);
  EXPECT_LT(face, 200u * 150u * 3 / 4);
}
