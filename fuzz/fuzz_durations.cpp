// Fuzz target: the duration-table loader (YAML).
#include <cstdint>

#include "frontend/errors.h"
#include "frontend/track.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    kouxing::frontend::parseDurationModel(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const kouxing::InputError&) {
  }
  return 0;
}
