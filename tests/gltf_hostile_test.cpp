// The glTF reader against crafted files (tests/crafted_gltf.h): each refused with its own
// message, none read out of bounds (this suite also runs under ASan), and a .gltf's external
// files asked for only by the paths the input policy allows.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "gltf/gltf_io.h"
#include "tests/crafted_gltf.h"
#include "tests/test_data.h"

using namespace kouxing;

namespace {

std::string refusal(const std::string& bytes, const gltf::ExternalFiles& files = {}) {
  try {
    gltf::readGltfMeshes(bytes, files);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(read without complaint)";
}

}  // namespace

TEST(HostileGltf, EveryCraftedFileIsRefusedWithItsReason) {
  for (const auto& f : test::craftedFiles()) {
    SCOPED_TRACE(f.name);
    EXPECT_NE(refusal(f.bytes).find(f.refusal), std::string::npos) << refusal(f.bytes);
  }
}

TEST(HostileGltf, TinygltfOutOfRangeIsAnErrorNotACrash) {
  // found by fuzz_gltf: tinygltf 2.7 throws std::out_of_range from inside its parser
  const std::string bytes =
      test::readFile(std::string(KOUXING_SOURCE_DIR) + "/tests/hostile/tinygltf-out-of-range.glb");
  EXPECT_NE(refusal(bytes).find("tinygltf could not read it"), std::string::npos) << refusal(bytes);
}

TEST(HostileGltf, AGltfAsksOnlyForAllowedRelativePaths) {
  std::vector<std::string> asked;
  const gltf::ExternalFiles files = [&](const std::string& path, std::string&) -> std::optional<std::string> {
    asked.push_back(path);
    return test::triangleBytes();
  };
  // a relative path beside the file is read through the callback, and the mesh comes back
  const auto meshes =
      gltf::readGltfMeshes(test::triangleJson("{\"byteLength\": 36, \"uri\": \"triangle.bin\"}"), files);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].positions.size(), 3u);
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(asked.front(), "triangle.bin");
  // a parent folder, an absolute path or a texture is refused before the callback is asked
  asked.clear();
  for (const char* uri : {"../triangle.bin", "a/../../b.bin", "/etc/passwd", "C:\\\\x.bin", "skin.png"}) {
    SCOPED_TRACE(uri);
    EXPECT_NE(refusal(test::triangleJson(std::string("{\"byteLength\": 36, \"uri\": \"") + uri + "\"}"), files),
              "(read without complaint)");
  }
  EXPECT_TRUE(asked.empty());
  // the callback's own refusal is the message
  const gltf::ExternalFiles none = [](const std::string&, std::string& why) -> std::optional<std::string> {
    why = "not a regular file";
    return std::nullopt;
  };
  EXPECT_NE(refusal(test::triangleJson("{\"byteLength\": 36, \"uri\": \"fifo\"}"), none).find("not a regular file"),
            std::string::npos);
}

TEST(HostileGltf, AGlbNeverAsksForFiles) {
  bool asked = false;
  const gltf::ExternalFiles files = [&](const std::string&, std::string&) -> std::optional<std::string> {
    asked = true;
    return test::triangleBytes();
  };
  const std::string bytes = test::glb(test::triangleJson("{\"byteLength\": 36, \"uri\": \"triangle.bin\"}"));
  EXPECT_NE(refusal(bytes, files).find("a GLB's buffers must be inside it"), std::string::npos);
  EXPECT_FALSE(asked);
}

TEST(HostileGltf, TheGoodTriangleReads) {
  // the same helper's well-formed file reads: the refusals above are of what was crafted
  const auto meshes = gltf::readGltfMeshes(test::glb(test::triangleJson(), test::triangleBytes()));
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].indices.size(), 3u);
}
