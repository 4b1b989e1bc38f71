// The frontend's analysis of a text: the syllables to speak, with their tones, where they came
// from, how words group them, and the pauses that punctuation asks for.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/lexicon.h"
#include "frontend/syllable.h"

namespace kouxing::frontend {

// Pauses by strength; the duration table gives each its length.
enum class Pause : std::uint8_t {
  None,
  Short,     // 、 enumeration comma
  Comma,     // ， ,
  Clause,    // ； ： ; :
  Sentence,  // 。 ！ ？ . ! ? and line breaks
  Long,      // …… —— (ellipsis, dash)
  Count
};
std::string_view pauseName(Pause p);

struct Spoken {
  Syllable syllable;             // syllable.tone is the citation (dictionary) tone
  std::uint8_t writtenTone = 5;  // with the 一 and 不 changes, as dictionaries write them
  std::uint8_t surfaceTone = 5;  // also with third-tone sandhi: what is pronounced
  std::string text;              // the source characters (Han, digits or pinyin letters)
  int line = 1, column = 1;      // of the first source character
  int word = 0;                  // index of the lexical word (sandhi domain)
  Pause pauseAfter = Pause::None;
  bool numeral = false;  // read out from digits
  friend bool operator==(const Spoken&, const Spoken&) = default;
};

struct Warning {
  int line, column;
  std::string message;
};

struct Utterance {
  std::vector<Spoken> syllables;
  std::vector<Warning> warnings;
};

enum class ToneKind { Citation, Written, Surface };
std::uint8_t toneOf(const Spoken& s, ToneKind kind);

// Text → Utterance. Holds the lexicon and ICU services (built lazily: the transliterator,
// number formatter and word breaker each cost milliseconds to create). Not thread-safe;
// use one Frontend per thread.
class Frontend {
 public:
  explicit Frontend(Lexicon lexicon);
  ~Frontend();
  Frontend(Frontend&&) noexcept;
  Frontend& operator=(Frontend&&) noexcept;

  // Throws InputError (with line and column) for invalid UTF-8 and for Latin words that
  // claim to be pinyin but are not. Skipped characters are reported as warnings.
  Utterance analyse(std::string_view utf8) const;

  const Lexicon& lexicon() const { return lexicon_; }

  struct Services;  // lazily built ICU objects (implementation detail)

 private:
  Lexicon lexicon_;
  std::unique_ptr<Services> services_;
};

// Applies the 一 and 不 rules (writtenTone) and third-tone sandhi (surfaceTone) in place.
void applyToneSandhi(std::vector<Spoken>& syllables);

// Joins syllables as tone-numbered pinyin, ü as v, a space between syllables and the
// punctuation of pauses attached ("ni3 hao3, shi4 jie4.").
std::string formatPinyin(const std::vector<Spoken>& syllables, ToneKind kind);

}  // namespace kouxing::frontend
