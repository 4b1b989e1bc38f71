// Fuzz target: the rig file and marked-points loaders, against the default head's skin.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gltf/gltf_io.h"
#include "muscle/rig.h"

namespace {
const kouxing::muscle::Mesh& skin() {
  static const kouxing::muscle::Mesh s = [] {
    const char* dir = std::getenv("KOUXING_DATA");
    std::ifstream in(std::string(dir ? dir : "assets") + "/head.glb", std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return kouxing::gltf::readHeadGltf(bytes.str()).skin;
  }();
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto rig = kouxing::muscle::parseRigYaml(text, skin());
    // whatever is accepted must write and read back to the same rig
    if (!(kouxing::muscle::parseRigYaml(kouxing::muscle::writeRigYaml(rig), skin()) == rig)) std::abort();
  } catch (const kouxing::muscle::RigError&) {
  }
  try {
    kouxing::muscle::parseMarkedPoints(text, skin());
  } catch (const kouxing::muscle::RigError&) {
  }
  return 0;
}
