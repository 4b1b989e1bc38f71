#include "frontend/simplify.h"

#include <opencc/opencc.h>

#include "frontend/errors.h"

namespace kouxing::frontend {

namespace {
const opencc_t kFailed = reinterpret_cast<opencc_t>(-1);  // what opencc_open returns on failure
}

Simplifier::~Simplifier() {
  if (converter_) opencc_close(static_cast<opencc_t>(converter_));
}

std::string Simplifier::operator()(std::string_view utf8) {
  if (utf8.empty()) return std::string();
  if (!converter_) {
    opencc_t opened = opencc_open(config_.c_str());
    // without it traditional text would come back unsimplified, read character by character
    // against a lexicon of simplified words: refused, saying what is missing
    if (opened == kFailed)
      throw DataError("OpenCC's " + config_ + " cannot be opened (" + opencc_error() +
                      "): traditional characters cannot be simplified (Debian's libopencc1.1 and "
                      "libopencc-data hold it)");
    converter_ = opened;
  }
  char* converted = opencc_convert_utf8(static_cast<opencc_t>(converter_), utf8.data(), utf8.size());
  if (!converted) throw DataError(std::string("OpenCC could not convert the text (") + opencc_error() + ")");
  std::string out(converted);
  opencc_convert_utf8_free(converted);
  return out;
}

}  // namespace kouxing::frontend
