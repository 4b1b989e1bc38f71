// Mandarin syllables: the complete inventory of legal initial + final combinations,
// and parsing / printing of single pinyin syllables (tone numbers or tone marks).
// Rules: docs/models.md §4.1–4.3 (Hanyu Pinyin orthography, GB/T 16159).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace kouxing::frontend {

// Initials (声母). IPA after each.
enum class Initial : std::uint8_t {
  None,  // zero initial (a-, o-, e-, y-, w-)
  B,     // [p]
  P,     // [pʰ]
  M,     // [m]
  F,     // [f]
  D,     // [t]
  T,     // [tʰ]
  N,     // [n]
  L,     // [l]
  G,     // [k]
  K,     // [kʰ]
  H,     // [x]
  J,     // [tɕ]
  Q,     // [tɕʰ]
  X,     // [ɕ]
  ZH,    // [ʈʂ]
  CH,    // [ʈʂʰ]
  SH,    // [ʂ]
  R,     // [ɻ]
  Z,     // [ts]
  C,     // [tsʰ]
  S,     // [s]
  Count
};

// Finals (韵母), in their full (uncontracted) form: iou, uei, uen.
enum class Final : std::uint8_t {
  A,
  O,
  E,
  EH,
  ER,
  AI,
  EI,
  AO,
  OU,
  AN,
  EN,
  ANG,
  ENG,
  ONG,  // a o e[ɤ] ê er ai ei ao ou an en ang eng ong
  I,
  IA,
  IE,
  IAO,
  IOU,
  IAN,
  IN,
  IANG,
  ING,
  IONG,
  IO,  // i-row (io only in yo)
  U,
  UA,
  UO,
  UAI,
  UEI,
  UAN,
  UEN,
  UANG,
  UENG,  // u-row
  V,
  VE,
  VAN,
  VN,  // ü-row: ü üe üan ün
  M,
  N,
  NG,  // syllabic nasals of interjections (m, n, ng, hm, hng)
  Count
};

inline constexpr int kInitialCount = static_cast<int>(Initial::Count);
inline constexpr int kFinalCount = static_cast<int>(Final::Count);

// Conventional names: "zh", "" for the zero initial; finals as "iou", "ü", "üe".
std::string_view initialName(Initial initial);
std::string_view finalName(Final final);

struct Syllable {
  Initial initial = Initial::None;
  Final final = Final::A;
  std::uint8_t tone = 5;  // 1–4, 5 = neutral
  bool erhua = false;     // r-coloured final (儿化): huār
  friend bool operator==(const Syllable&, const Syllable&) = default;
};
std::ostream& operator<<(std::ostream& out, const Syllable& syllable);  // "zhong1"

// True when initial + final is a syllable of Standard Mandarin.
bool isLegal(Initial initial, Final final);
// Why the combination is illegal, in words ("j, q, x combine only with i and ü finals"); empty when legal.
std::string illegalReason(Initial initial, Final final);

// All legal (initial, final) pairs, in table order; about 410.
struct SyllableBase {
  Initial initial;
  Final final;
};
std::span<const SyllableBase> syllableInventory();
// Dense index of a legal base in the inventory (for compact tables), or -1.
int baseIndex(Initial initial, Final final);

// Spelling without tone, ü written as given ("ü" or "v"): zhong, lü / lv, yue, liu, gui.
std::string spell(Initial initial, Final final, bool uAsV = false);

// Printing. Tone numbers: "zhong1", "lv4", "hua1r", "ma5". Tone marks: "zhōng", "lǜ", "huār", "ma".
std::string toNumbered(const Syllable& syllable, bool uAsV = true);
std::string toMarked(const Syllable& syllable);

// Parses one syllable spelled in lower-case ASCII letters, with ü as 'v' (no tone): "zhong", "lve", "yu".
// Returns the base if the spelling is legal.
std::optional<SyllableBase> lookupSpelling(std::string_view asciiSpelling);

// Like lookupSpelling, but for an illegal spelling that still splits into an initial and a
// final, gives those (so a caller can explain why it is illegal).
std::optional<SyllableBase> decomposeSpelling(std::string_view asciiSpelling);

// Parses one complete syllable token: letters (any case), ü as ü/v/u:, a tone number
// (1–5, 0) or a tone mark (NFC or NFD), an optional erhua r ("huar1", "hua1r", "huār").
// On failure returns nullopt and, if given, a reason.
std::optional<Syllable> parseSyllable(std::string_view utf8, std::string* reason = nullptr);

}  // namespace kouxing::frontend

namespace kouxing::frontend::detail {

// A Latin letter of pinyin after lower-casing and removing diacritics: 'v' stands for ü and
// 'E' for ê; tone is the tone mark it carried (0 when none); column is that of its source.
struct PinyinLetter {
  char letter;
  std::uint8_t toneMark;
  int column;
};

// Unicode scalar values of a word → pinyin letters. Digits and apostrophes pass through as
// themselves (so callers can split on them). Returns false for any other character, with its
// position in `bad`.
bool toPinyinLetters(std::span<const char32_t> codepoints, std::span<const int> columns,
                     std::basic_string<PinyinLetter>& out, std::size_t* bad);

}  // namespace kouxing::frontend::detail
