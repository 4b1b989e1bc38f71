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
  bool light = false;            // spoken in the neutral tone, written with its own (知道 dao4)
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

// Citation: each syllable's own tone. Written: with the 一 and 不 changes, light syllables in their
// full tone (what pinyin-pro and python-pinyin print). Neutral: as written, light syllables in the
// neutral tone (Xiandai Hanyu Cidian's ·dao). Surface: as spoken, also third-tone sandhi.
enum class ToneKind { Citation, Written, Neutral, Surface };
std::uint8_t toneOf(const Spoken& s, ToneKind kind);

// What becomes of a Latin word in Han text that is not pinyin (a name, an abbreviation, a word of
// another language that may spell pinyin by chance: china): skipped with a warning, or spelled
// letter by letter with the lexicon's Mandarin letter names (DNA → di4 en1 ei1).
enum class LatinWords { Skip, Spell };

// Text → Utterance. Holds the lexicon, ICU services and OpenCC (built lazily: the converter,
// number formatter and word breaker each cost milliseconds to create). Not thread-safe;
// use one Frontend per thread.
class Frontend {
 public:
  explicit Frontend(Lexicon lexicon, LatinWords latin = LatinWords::Skip);
  ~Frontend();
  Frontend(Frontend&&) noexcept;
  Frontend& operator=(Frontend&&) noexcept;

  // Throws InputError (with line and column) for invalid UTF-8 and for Latin words that
  // claim to be pinyin but are not. Skipped characters are reported as warnings. Text without
  // Han characters is pinyin, unless it is part of a document that holds Han text
  // (`inHanDocument`: a line of a document read line by line), where its Latin words are read as
  // in Han text: toned pinyin, or words skipped or spelled with a warning.
  Utterance analyse(std::string_view utf8, bool inHanDocument = false) const;

  const Lexicon& lexicon() const { return lexicon_; }

  struct Services;  // lazily built ICU objects (implementation detail)

 private:
  Lexicon lexicon_;
  LatinWords latin_ = LatinWords::Skip;
  std::unique_ptr<Services> services_;
};

// Applies the 一 and 不 rules (writtenTone), light syllables' neutral tone and third-tone sandhi
// (surfaceTone) in place.
void applyToneSandhi(std::vector<Spoken>& syllables);

// Joins syllables as tone-numbered pinyin, ü as v, a space between syllables and the
// punctuation of pauses attached ("ni3 hao3, shi4 jie4.").
std::string formatPinyin(const std::vector<Spoken>& syllables, ToneKind kind);
// A document line by line: each line's pinyin (formatPinyin) on a line of its own. A document
// that holds Han text reads its Latin lines as Latin in Han text (a URL among the sentences is
// skipped with a warning, not a failed syllable); one without is pinyin. The warnings, with their
// lines, go into `warnings`; an InputError carries its line too.
std::string pinyinDocument(const Frontend& frontend, std::string_view text, ToneKind kind,
                           std::vector<Warning>& warnings);
// A syllable as it is spoken, tone-numbered (ü as v): its surface tone, the one the voice is
// given (你好 ni2 hao3, 一起 yi4 qi3). Every timed output shows this one (phones, the viewer's
// timeline, the library, the service), so that they agree.
std::string spokenPinyin(const Spoken& syllable);
// The punctuation formatPinyin writes after a syllable with this pause ("" for none).
std::string_view pausePunctuation(Pause pause);

}  // namespace kouxing::frontend
