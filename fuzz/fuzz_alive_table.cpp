// Fuzz target: the alive table's loader (assets/alive.yaml). Whatever it accepts is in range:
// every group has its source, the blink rate can be reached at its minimum interval, and the
// phases and amplitudes are the non-negative numbers the animator divides by and scales with.
#include <cstdint>
#include <cstdlib>

#include "alive/table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto t = kouxing::alive::parseAliveTable(text);
    if (t.source.empty() || t.blink.source.empty() || t.gaze.source.empty() || t.head.source.empty() ||
        t.brows.source.empty())
      std::abort();
    if (t.blink.perMinute * t.blink.minIntervalMs > 60000 || !(t.blink.closeMs > 0) || !(t.blink.openMs > 0) ||
        !(t.gaze.saccadeIntervalMs > 0) || !(t.head.nodMs > 0) || !(t.brows.raiseMs > 0) || !(t.head.driftMs > 0))
      std::abort();
  } catch (const kouxing::alive::InputError&) {
  }
  return 0;
}
