// The smooth skin (render/subdivision.h): quads paired back from an exporter's triangles, the
// stencils' basic properties, the default head's locally refined surface closed and crack-free,
// symmetric, and closing where the muscle core's mesh closes; the skin inside the mouth and round
// the eyes found on its faces, and what an eye shows through its lids (render/openings.h).
#include "render/subdivision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <map>
#include <tuple>

#include "muscle/controls.h"
#include "muscle/mesh.h"
#include "render/openings.h"
#include "test_data.h"

using namespace kouxing;

namespace {

// A 3×3 grid of unit squares, each split along its diagonal as exporters do (two triangles in a row).
muscle::Mesh splitGrid() {
  muscle::Mesh m;
  for (int y = 0; y <= 3; ++y)
    for (int x = 0; x <= 3; ++x) m.positions.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
  for (std::uint32_t y = 0; y < 3; ++y)
    for (std::uint32_t x = 0; x < 3; ++x) {
      const std::uint32_t a = y * 4 + x, b = a + 1, c = a + 5, d = a + 4;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

// A closed cube of six quads, split into triangles.
muscle::Mesh cube() {
  muscle::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back(static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1), static_cast<float>(i >> 2));
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  return m;
}

// The height of a lip rim (cage vertices, corner to corner) at x, in the front view.
float rimHeight(const muscle::Mesh& skin, const std::vector<std::uint32_t>& rim, float x) {
  std::vector<float> us, vs;
  for (auto v : rim) us.push_back(skin.positions[v].x), vs.push_back(skin.positions[v].y);
  return muscle::polylineHeightAt(us, vs, x);
}

}  // namespace

TEST(Subdivision, PairsAnExportersTrianglesBackIntoQuads) {
  const auto polygons = render::pairTrianglesIntoQuads(splitGrid());
  ASSERT_EQ(polygons.sizes.size(), 9u);
  for (int n : polygons.sizes) EXPECT_EQ(n, 4);
  // each quad is a unit square: its corners' coordinates span exactly 1 × 1
  const auto grid = splitGrid();
  for (std::size_t q = 0; q < 9; ++q) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (int k = 0; k < 4; ++k) {
      const glm::vec3 p =
          grid.positions[static_cast<std::size_t>(polygons.corners[q * 4 + static_cast<std::size_t>(k)])];
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    EXPECT_FLOAT_EQ(hi.x - lo.x, 1.0f);
    EXPECT_FLOAT_EQ(hi.y - lo.y, 1.0f);
  }
}

TEST(Subdivision, StencilsAreAffineAndTheCubeStaysClosed) {
  const muscle::Mesh c = cube();
  const render::SubdivisionSurface surface(c, 2);
  EXPECT_EQ(surface.quadCount(), 6u);
  EXPECT_EQ(surface.indices().size(), 6u * 16 * 6);  // 16 quads per face, two triangles each
  // a constant stays constant, and moving the cage moves the surface by as much
  std::vector<float> ones(c.positions.size(), 1.0f), refinedOnes;
  surface.refine(ones, refinedOnes);
  for (float v : refinedOnes) EXPECT_NEAR(v, 1.0f, 1e-5f);
  std::vector<glm::vec3> a, b, shifted = c.positions;
  for (auto& p : shifted) p += glm::vec3(0.5f, -2, 3);
  surface.refine(c.positions, a);
  surface.refine(shifted, b);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT(glm::distance(b[i] - a[i], glm::vec3(0.5f, -2, 3)), 1e-5f);
  // inside the cage, and closed
  for (const auto& p : a) EXPECT_TRUE(p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1);
  EXPECT_TRUE(muscle::boundaryEdges(surface.refineMesh(c.positions)).empty());
  EXPECT_THROW(surface.refine(std::vector<glm::vec3>(3), a), kouxing::Error);
}

// The default head at the renderer's levels (1 and 2 around the mouth): faces of different
// levels meet without cracks or T-junctions, so the only open edges are the neck cut's.
TEST(Subdivision, LocallyRefinedHeadIsCrackFree) {
  const auto& model = test::faceModel();
  const muscle::Mesh& cage = model.rest().skin;
  float lowest = 1e9f;
  for (const auto& p : cage.positions) lowest = std::min(lowest, p.y);
  for (int levels : {1, 2}) {
    const render::SubdivisionSurface surface(cage, levels, render::levelsAroundTheMouth(&model.rig(), levels));
    const muscle::Mesh refined = surface.refineMesh(cage.positions);
    EXPECT_GT(refined.triangleCount(), cage.triangleCount()) << levels;
    const auto open = muscle::boundaryEdges(refined);
    EXPECT_FALSE(open.empty());
    for (auto [a, b] : open) {
      EXPECT_LT(refined.positions[a].y, lowest + 0.02f) << "an open edge away from the neck, levels " << levels;
      EXPECT_LT(refined.positions[b].y, lowest + 0.02f);
    }
  }
}

// Left and right mirror on the smooth surface too: every refined vertex has a mirror image
// (except along the neck cut, which the clip leaves ragged).
TEST(Subdivision, RefinedHeadMirrors) {
  const auto& model = test::faceModel();
  const muscle::Mesh& cage = model.rest().skin;
  const render::SubdivisionSurface surface(cage, 1, render::levelsAroundTheMouth(&model.rig(), 1));
  std::vector<glm::vec3> refined;
  surface.refine(cage.positions, refined);
  std::map<std::tuple<int, int, int>, std::vector<glm::vec3>> cells;  // 1 mm cells
  auto cell = [](const glm::vec3& p) {
    return std::make_tuple(static_cast<int>(std::floor(p.x * 1000)), static_cast<int>(std::floor(p.y * 1000)),
                           static_cast<int>(std::floor(p.z * 1000)));
  };
  for (const auto& p : refined) cells[cell(p)].push_back(p);
  float lowest = 1e9f;
  for (const auto& p : cage.positions) lowest = std::min(lowest, p.y);
  float worst = 0;
  for (const auto& p : refined) {
    if (p.y < lowest + 0.02f) continue;
    const glm::vec3 m(-p.x, p.y, p.z);
    float nearest = 1e9f;
    const auto [i, j, k] = cell(m);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk)
          if (auto it = cells.find({i + di, j + dj, k + dk}); it != cells.end())
            for (const auto& q : it->second) nearest = std::min(nearest, glm::distance(m, q));
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 0.0001f);  // 0.1 mm
}

// Closure closes on the surface that is drawn, not only on the muscle core's mesh: rays straight
// back through the slit, across the middle 90 % of the mouth, stop on the lips (within 4 mm of
// the lips' front there) instead of passing into the mouth, at every jaw opening.
TEST(Subdivision, ClosedLipsStayClosedWhenSmoothed) {
  const auto& model = test::faceModel();
  const auto& rig = model.rig();
  const render::SubdivisionSurface surface(model.rest().skin, 1, render::levelsAroundTheMouth(&rig, 1));
  const float halfWidth = rig.mouthWidth / 2;
  for (float jaw : {0.0f, 0.5f, 1.0f}) {
    muscle::Controls c{};
    c[static_cast<int>(muscle::Control::LipClose)] = 1;
    c[static_cast<int>(muscle::Control::JawOpen)] = jaw;
    const muscle::Head posed = model.deform(c);
    const muscle::Mesh refined = surface.refineMesh(posed.skin.positions);
    for (int k = -9; k <= 9; ++k) {
      const float x = rig.mouth.p3Centre.x + halfWidth * 0.9f * static_cast<float>(k) / 9;
      // the slit's height here on the posed mesh: between the rims
      const float y =
          0.5f * (rimHeight(posed.skin, rig.mouth.upperInner, x) + rimHeight(posed.skin, rig.mouth.lowerInner, x));
      const glm::vec3 start(x, y, rig.mouth.p3Centre.z + 0.03f);
      const float front = muscle::nearestRayHit(refined, start, glm::vec3(0, 0, -1));
      ASSERT_TRUE(std::isfinite(front)) << "x " << x;
      // the lips' front at this x: the nearest hit a little above and below the slit
      float lipFront = std::numeric_limits<float>::infinity();
      for (float dy : {-0.002f, 0.002f})
        lipFront = std::min(lipFront, muscle::nearestRayHit(refined, start + glm::vec3(0, dy, 0), glm::vec3(0, 0, -1)));
      EXPECT_LT(front - lipFront, 0.007f) << "jaw " << jaw << ", x " << (x - rig.mouth.p3Centre.x) * 1000 << " mm";
    }
  }
}

// A head from elsewhere: faces sharing an edge three ways, a face with a repeated corner, an
// unused vertex. OpenSubdiv takes them (non-manifold topology is allowed) and prints nothing;
// a mesh it refuses (no vertices) is an exception, not a message on standard output.
TEST(Subdivision, OddTopologyIsTakenQuietly) {
  muscle::Mesh odd;
  odd.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}, {9, 9, 9}};
  odd.indices = {0, 1, 2, 0, 0, 1, 1, 3, 2, 1, 4, 2, 2, 4, 1};
  testing::internal::CaptureStdout();
  const render::SubdivisionSurface surface(odd, 2);
  std::vector<glm::vec3> refined;
  surface.refine(odd.positions, refined);
  for (const auto& p : refined) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  EXPECT_GT(surface.indices().size(), odd.indices.size());
  EXPECT_THROW(render::SubdivisionSurface(muscle::Mesh{}, 1), kouxing::Error);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

// Each drawn triangle knows the cage face it was refined from, at every level.
TEST(Subdivision, TrianglesKnowTheirCageFace) {
  const auto& model = test::faceModel();
  const muscle::Mesh& cage = model.rest().skin;
  for (int levels : {0, 1, 2}) {
    const render::SubdivisionSurface surface(cage, levels, render::levelsAroundTheMouth(&model.rig(), levels));
    ASSERT_EQ(surface.faceOfTriangle().size(), surface.indices().size() / 3) << levels;
    const std::size_t faces = surface.faces().sizes.size();
    EXPECT_EQ(faces, levels == 0 ? cage.triangleCount() : render::pairTrianglesIntoQuads(cage).sizes.size());
    std::vector<int> triangles(faces, 0);
    for (std::uint32_t f : surface.faceOfTriangle()) {
      ASSERT_LT(f, faces);
      ++triangles[f];
    }
    // every face is drawn
    for (int n : triangles) EXPECT_GE(n, 1) << levels;
  }
}

// The default head's mouth: the faces behind the slit are a pouch of a few hundred (measured: 448,
// 7.6 cm wide, 8 cm tall, 10 cm deep), none in front of the slit, around the mouth, and mirrored left to right; a rim
// that does not close (contours that are not the mouth's) finds nothing, so that nothing is culled.
TEST(Openings, TheCavityBehindTheLips) {
  const auto& model = test::faceModel();
  const muscle::Mesh& cage = model.rest().skin;
  const auto& rig = model.rig();
  const render::PolygonMesh faces = render::pairTrianglesIntoQuads(cage);
  const std::vector<bool> inside = render::facesInsideTheMouth(faces, cage.positions, rig.mouth);
  ASSERT_EQ(inside.size(), faces.sizes.size());
  float lipsFront = -1e9f;
  for (const auto* rim : {&rig.mouth.upperInner, &rig.mouth.lowerInner})
    for (auto v : *rim) lipsFront = std::max(lipsFront, cage.positions[v].z);
  int count = 0;
  float left = 0, right = 0;
  for (std::size_t f = 0, at = 0; f < faces.sizes.size(); at += static_cast<std::size_t>(faces.sizes[f]), ++f) {
    if (!inside[f]) continue;
    ++count;
    for (int k = 0; k < faces.sizes[f]; ++k) {
      const glm::vec3 p = cage.positions[static_cast<std::size_t>(faces.corners[at + static_cast<std::size_t>(k)])];
      EXPECT_LE(p.z, lipsFront + 1e-4f);
      EXPECT_LT(std::fabs(p.x - rig.mouth.p3Centre.x), rig.mouthWidth);
      EXPECT_LT(std::fabs(p.y - rig.mouth.p3Centre.y), 1.5f * rig.mouthWidth);
      (p.x < rig.mouth.p3Centre.x ? left : right) += 1;
    }
  }
  EXPECT_GT(count, 100);
  EXPECT_LT(count, static_cast<int>(faces.sizes.size()) / 5);
  EXPECT_NEAR(left / (left + right), 0.5f, 0.05f);

  muscle::MouthLandmarks broken = rig.mouth;
  broken.lowerInner = {broken.lowerInner.front(), broken.lowerInner.back()};  // the lower rim skipped
  const std::vector<bool> none = render::facesInsideTheMouth(faces, cage.positions, broken);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
}

// Each eye's socket on the default head: the skin that wraps the eyeball, a few hundred faces a
// side, mirrored, all within a few radii of the eye; its rim a single loop round the opening,
// in front of the eye's centre. A sphere far from the head finds none.
TEST(Openings, EyeSocketsWrapTheEyeballs) {
  const auto& model = test::faceModel();
  const muscle::Mesh& cage = model.rest().skin;
  const render::PolygonMesh faces = render::pairTrianglesIntoQuads(cage);
  std::array<int, 2> counts{};
  for (int side = 0; side < 2; ++side) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const auto& p : model.rest().eyes.positions)
      if ((p.x > 0) == (side == 0)) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::vec3 centre = (lo + hi) / 2.0f;
    const float radius = (hi.y - lo.y) / 2;
    const std::vector<bool> socket = render::facesOfTheEyeSocket(faces, cage.positions, centre, radius);
    for (std::size_t f = 0, at = 0; f < faces.sizes.size(); at += static_cast<std::size_t>(faces.sizes[f]), ++f) {
      if (!socket[f]) continue;
      ++counts[static_cast<std::size_t>(side)];
      for (int k = 0; k < faces.sizes[f]; ++k)
        EXPECT_LT(
            glm::distance(cage.positions[static_cast<std::size_t>(faces.corners[at + static_cast<std::size_t>(k)])],
                          centre),
            3 * radius);
    }
    // the rim on the cage's own triangles (a quad's two triangles share its flag)
    std::vector<bool> inside(cage.triangleCount(), false);
    const render::SubdivisionSurface cageSurface(cage, 0);
    const std::vector<bool> triangleSocket =
        render::facesOfTheEyeSocket(cageSurface.faces(), cage.positions, centre, radius);
    for (std::size_t t = 0; t < inside.size(); ++t) inside[t] = triangleSocket[t];
    const std::vector<std::uint32_t> loop = render::rimLoop(cage.indices, inside);
    EXPECT_GT(loop.size(), 8u) << side;
    for (std::uint32_t v : loop) EXPECT_GT(cage.positions[v].z, centre.z - 0.2f * radius) << side;
  }
  EXPECT_GT(counts[0], 50);
  EXPECT_EQ(counts[0], counts[1]);
  const std::vector<bool> none = render::facesOfTheEyeSocket(faces, cage.positions, glm::vec3(1, 1, 1), 0.01f);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
}

// The cornea test: a unit sphere's triangles seen through a square opening in front of its
// centre. A triangle facing the opening counts, one behind the centre or off to the side does
// not; a triangle larger than the opening with no corner in its cone counts too.
TEST(Openings, EyeOpeningTakesWhatReachesIntoTheCone) {
  const std::vector<glm::vec3> rim = {
      {-0.3f, -0.3f, 1.2f}, {0.3f, -0.3f, 1.2f}, {0.3f, 0.3f, 1.2f}, {-0.3f, 0.3f, 1.2f}};
  std::vector<glm::vec3> eyes = {{-1, -1, -1},
                                 {1, 1, 1},  // the box round the eyeball: centre 0
                                 {0, 0, 1},
                                 {0.1f, 0, 0.99f},
                                 {0, 0.1f, 0.99f},  // in front
                                 {0, 0, -1},
                                 {0.1f, 0, -0.99f},
                                 {0, 0.1f, -0.99f},  // behind
                                 {1, 0, 0.1f},
                                 {0.99f, 0.1f, 0.1f},
                                 {0.99f, 0, 0.2f},  // off to the side
                                 {-0.9f, -0.1f, 0.5f},
                                 {0.9f, -0.1f, 0.5f},
                                 {0, 0.9f, 0.5f}};  // spans the cone
  const std::vector<std::uint32_t> corners = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  auto taken = [&](std::vector<std::uint32_t> triangle) {
    std::vector<glm::vec3> bounds;
    render::addEyeOpening(rim, eyes, corners, triangle, bounds);
    EXPECT_EQ(bounds.size() % 3, 2u);  // the rim's 4 and the centre, then whole triangles
    return bounds.size() > rim.size() + 1;
  };
  EXPECT_TRUE(taken({2, 3, 4}));
  EXPECT_FALSE(taken({5, 6, 7}));
  EXPECT_FALSE(taken({8, 9, 10}));
  EXPECT_TRUE(taken({11, 12, 13}));
}
