// Fuzz target: the viseme-table loader (YAML), and coarticulation through any table it accepts:
// every class in a fixed track (short and long segments in syllables of two, a resting pause),
// sampled at 30 fps.
// Whatever the table says, the curves must be finite and inside each control's range.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "coart/blend.h"
#include "frontend/errors.h"
#include "visemes/table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kouxing;
  visemes::VisemeTable table;
  try {
    table = visemes::parseVisemeTable(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const InputError&) {
    return 0;
  }
  visemes::VisemeTrack track;
  int t = 0;
  for (int v = 0; v < visemes::kVisemeClassCount; ++v) {
    const int duration = v == 0 ? 400 : 15 + (v * 37) % 180;
    // syllables of two segments each (the pace of running speech), the first a pause
    track.push_back(
        {t, t + duration, static_cast<visemes::VisemeClass>(v), frontend::Phone::Silence, v == 0 ? -1 : v / 2});
    t += duration;
  }
  for (const auto method : {coart::Method::CohenMassaro, coart::Method::Linear}) {
    coart::Options options;
    options.method = method;
    for (const auto& frame : coart::sampleCurves(track, table, options).frames)
      for (int k = 0; k < muscle::kControlCount; ++k)
        if (!std::isfinite(frame[k]) || frame[k] < muscle::controlMinimum(static_cast<muscle::Control>(k)) ||
            frame[k] > 1)
          std::abort();
  }
  return 0;
}
