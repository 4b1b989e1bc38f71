// Fuzz target: the glTF reader's JSON — nesting, offsets, strides, counts, node graphs, URIs —
// over the default head's real binary data, so that a mutated head reaches every part of the
// reader (a whole GLB is 370 kB; its JSON 4.8 kB). Each input is read twice: as the JSON chunk
// of a GLB around the head's BIN chunk, and as a .gltf whose every external file is that BIN.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "gltf/gltf_io.h"
#include "tests/crafted_gltf.h"  // test::glb, the GLB container

namespace {

// The BIN chunk of $KOUXING_DATA/head.glb.
const std::string& headBin() {
  static const std::string bin = [] {
    const char* dir = std::getenv("KOUXING_DATA");
    std::ifstream in(std::string(dir ? dir : "assets") + "/head.glb", std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string glb = bytes.str();
    std::uint32_t jsonLength = 0;
    if (glb.size() < 28) std::abort();  // no head: the target would test nothing
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    return glb.substr(20 + jsonLength + 8);
  }();
  return bin;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string json(reinterpret_cast<const char*>(data), size);
  const kouxing::gltf::ExternalFiles files = [](const std::string&, std::string&) -> std::optional<std::string> {
    return headBin();
  };
  for (const bool binary : {true, false}) {
    try {
      const auto head = kouxing::gltf::readHeadGltf(binary ? kouxing::test::glb(json, headBin()) : json, files);
      kouxing::gltf::writeHeadGlb(head);
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
