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
  Simplifier() = default;
  ~Simplifier();
  Simplifier(const Simplifier&) = delete;
  Simplifier& operator=(const Simplifier&) = delete;

  // The simplified text, or the text unchanged when OpenCC cannot be opened or fails.
  std::string operator()(std::string_view utf8);

 private:
  void* converter_ = nullptr;  // opencc_t
  bool tried_ = false;
};

}  // namespace kouxing::frontend
