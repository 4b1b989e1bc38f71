// Fuzz target: the Praat TextGrid reader.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "frontend/errors.h"
#include "frontend/track_io.h"

namespace {
const kouxing::frontend::DurationModel& durations() {
  const char* dir = std::getenv("KOUXING_DATA");
  std::ifstream in(std::string(dir ? dir : "assets") + "/durations.yaml");
  std::ostringstream s;
  s << in.rdbuf();
  static const auto m = kouxing::frontend::parseDurationModel(s.str());
  return m;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& m = durations();
  try {
    auto t = kouxing::frontend::readTextGrid(std::string_view(reinterpret_cast<const char*>(data), size), m);
    std::ostringstream out;
    kouxing::frontend::writeTsv(out, t);
  } catch (const kouxing::InputError&) {
  }
  return 0;
}
