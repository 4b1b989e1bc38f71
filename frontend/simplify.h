// Traditional → simplified Chinese with OpenCC's t2s conversion (phrases first, then
// characters: 與時俱進 → 与时俱进, 諮詢 → 咨询). bench/hant-hans measured it against ICU's
// Hant-Hans transliterator on the same text: OpenCC was right where they differed.
#pragma once

#include <string>
#include <string_view>

namespace kouxing::frontend {

// Holds one OpenCC converter, opened on first use (it reads its dictionaries from
// /usr/share/opencc). Not thread-safe; one per thread.
class Simplifier {
 public:
  // `config`: OpenCC's configuration (t2s.json; another name is for tests).
  explicit Simplifier(std::string config = "t2s.json") : config_(std::move(config)) {}
  ~Simplifier();
  Simplifier(const Simplifier&) = delete;
  Simplifier& operator=(const Simplifier&) = delete;

  // The simplified text. Throws DataError (frontend/errors.h) when OpenCC's dictionary cannot
  // be opened or the conversion fails: the text is never passed on unsimplified in silence.
  std::string operator()(std::string_view utf8);

 private:
  std::string config_;
  void* converter_ = nullptr;  // opencc_t
};

}  // namespace kouxing::frontend
