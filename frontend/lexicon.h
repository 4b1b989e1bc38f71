// A read-only pronunciation lexicon: words (simplified Han) → readings (syllables with citation
// tones), with a frequency for segmentation. Built at set-up by tools/lexgen from Debian's
// dictionary data (Unihan readings, Rime's luna_pinyin, terra_pinyin and essay) and
// assets/lexicon.yaml.
// The binary layout is in docs/formats.md; it is validated on load and never trusted.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/syllable.h"
#include "kouxing/error.h"

namespace kouxing::frontend {

// One syllable of a reading, packed: light << 15 | base index (inventory) << 4 | tone << 1 | erhua.
// A light syllable is written with its full tone and spoken in the neutral tone (知道 zhi1 dao4,
// said zhi1 dao5; Xiandai Hanyu Cidian's "zhī·dào").
using PackedReading = std::uint16_t;
PackedReading packReading(const Syllable& syllable, bool light = false);
std::optional<Syllable> unpackReading(PackedReading packed);
inline bool isLightReading(PackedReading packed) { return (packed & 0x8000) != 0; }
inline int readingBase(PackedReading packed) { return (packed & 0x7FFF) >> 4; }
inline int readingTone(PackedReading packed) { return (packed >> 1) & 7; }

struct LexiconEntry {
  std::string_view word;
  std::span<const PackedReading> readings;  // one per syllable
  std::uint32_t frequency = 0;
};

class Lexicon {
 public:
  Lexicon() = default;
  // Takes the bytes of a lexicon file. Throws kouxing::Error (ErrorKind::Data) naming what is wrong.
  static Lexicon fromBytes(std::string bytes);
  // The same over bytes that `owner` keeps alive (a mapped file: the CLI maps the 9.6 MB
  // lexicon rather than copy it, a fifth of its start-up).
  static Lexicon fromView(std::string_view bytes, std::shared_ptr<const void> owner);
  // Serialises entries (any order; words must be unique) and the traditional-only code points.
  static std::string toBytes(std::vector<std::pair<std::string, std::vector<PackedReading>>> words,
                             const std::vector<std::uint32_t>& frequencies, std::vector<char32_t> traditionalOnly);

  std::optional<LexiconEntry> find(std::string_view utf8Word) const;
  // True when the code point is a traditional form that simplification changes.
  bool isTraditionalOnly(char32_t cp) const;
  std::size_t size() const { return entryCount_; }
  int maxWordChars() const { return maxWordChars_; }
  double totalFrequency() const { return totalFrequency_; }
  bool empty() const { return entryCount_ == 0; }

 private:
  struct RawEntry;
  const RawEntry* entries() const;
  std::shared_ptr<const void> owner_;  // keeps bytes_ alive; shared by copies
  std::string_view bytes_;
  std::size_t entryCount_ = 0;
  std::size_t readingsOffset_ = 0, stringsOffset_ = 0, tradOffset_ = 0, tradCount_ = 0;
  int maxWordChars_ = 1;
  double totalFrequency_ = 1;
};

}  // namespace kouxing::frontend
