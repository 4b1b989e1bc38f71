// Fuzz target: one pinyin syllable, printed back when it parses.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "frontend/syllable.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string why;
  if (auto s = kouxing::frontend::parseSyllable(text, &why)) {
    // Whatever parses must print and parse back to the same syllable.
    if (kouxing::frontend::parseSyllable(kouxing::frontend::toNumbered(*s)) != s) std::abort();
    if (kouxing::frontend::parseSyllable(kouxing::frontend::toMarked(*s)) != s) std::abort();
  }
  return 0;
}
