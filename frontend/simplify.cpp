#include "frontend/simplify.h"

#include <opencc/opencc.h>

namespace kouxing::frontend {

namespace {
const opencc_t kFailed = reinterpret_cast<opencc_t>(-1);  // what opencc_open returns on failure
}

Simplifier::~Simplifier() {
  if (converter_) opencc_close(static_cast<opencc_t>(converter_));
}

std::string Simplifier::operator()(std::string_view utf8) {
  if (!tried_) {
    tried_ = true;
    opencc_t opened = opencc_open("t2s.json");
    converter_ = opened == kFailed ? nullptr : opened;
  }
  if (!converter_ || utf8.empty()) return std::string(utf8);
  char* converted = opencc_convert_utf8(static_cast<opencc_t>(converter_), utf8.data(), utf8.size());
  if (!converted) return std::string(utf8);
  std::string out(converted);
  opencc_convert_utf8_free(converted);
  return out;
}

}  // namespace kouxing::frontend
