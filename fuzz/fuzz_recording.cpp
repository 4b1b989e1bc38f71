// Fuzz target: a speaker's recording decoded by libsndfile from arbitrary bytes, through a
// memory file (speech/recording.h), with the checks that follow.
#include <cstdint>
#include <string_view>

#include "speech/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto s = kouxing::speech::decodeRecording(std::string_view(reinterpret_cast<const char*>(data), size));
    volatile std::size_t n = s.samples.size();
    (void)n;
  } catch (const kouxing::speech::RecordingError&) {
  }
  return 0;
}
