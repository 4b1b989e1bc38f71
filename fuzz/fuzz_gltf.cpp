// Fuzz target: the glTF binary reader (tinygltf underneath, then our own bounds checks).
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "gltf/gltf_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto head = kouxing::gltf::readHeadGltf(std::string_view(reinterpret_cast<const char*>(data), size));
    kouxing::gltf::writeHeadGlb(head);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
