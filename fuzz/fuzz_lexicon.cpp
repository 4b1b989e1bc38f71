// Fuzz target: the binary lexicon loader, then lookups in whatever it accepted.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "frontend/lexicon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto lex = kouxing::frontend::Lexicon::fromBytes(std::string(reinterpret_cast<const char*>(data), size));
    lex.find("中国");
    lex.find("");
    lex.isTraditionalOnly(U'國');
  } catch (const std::runtime_error&) {
  }
  return 0;
}
