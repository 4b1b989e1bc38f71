// Binary pronunciation lexicon: validation on load, binary search on lookup.
#include "frontend/lexicon.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "kouxing/error.h"

namespace kouxing::frontend {

struct Lexicon::RawEntry {
  std::uint32_t keyOffset;
  std::uint32_t readingOffset;
  std::uint16_t keyBytes;
  std::uint8_t readingCount;
  std::uint8_t reserved;
  std::uint32_t frequency;
};

namespace {
constexpr char kMagic[8] = {'K', 'X', 'L', 'E', 'X', '0', '0', '1'};
struct Header {
  char magic[8];
  std::uint32_t entryCount, readingCount, stringBytes, tradCount, maxWordChars, reserved;
};
static_assert(sizeof(Header) == 32);

int utf8Length(std::string_view s) {
  int n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}
}  // namespace

PackedReading packReading(const Syllable& s, bool light) {
  int base = baseIndex(s.initial, s.final);
  return static_cast<PackedReading>((light ? 0x8000 : 0) | (base << 4) | (s.tone << 1) | (s.erhua ? 1 : 0));
}

std::optional<Syllable> unpackReading(PackedReading p) {
  int base = readingBase(p);
  int tone = readingTone(p);
  if (isLightReading(p) && tone == 5) return std::nullopt;  // light is a full tone spoken neutral
  auto inv = syllableInventory();
  if (base >= static_cast<int>(inv.size()) || tone < 1 || tone > 5) return std::nullopt;
  return Syllable{inv[base].initial, inv[base].final, static_cast<std::uint8_t>(tone), (p & 1) != 0};
}

std::string Lexicon::toBytes(std::vector<std::pair<std::string, std::vector<PackedReading>>> words,
                             const std::vector<std::uint32_t>& frequencies, std::vector<char32_t> trad) {
  std::vector<std::size_t> order(words.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return words[a].first < words[b].first; });
  std::sort(trad.begin(), trad.end());
  std::vector<RawEntry> entries;
  std::vector<PackedReading> readings;
  std::string strings;
  std::uint32_t maxChars = 1;
  for (std::size_t i : order) {
    const auto& [word, r] = words[i];
    RawEntry e{static_cast<std::uint32_t>(strings.size()),
               static_cast<std::uint32_t>(readings.size()),
               static_cast<std::uint16_t>(word.size()),
               static_cast<std::uint8_t>(r.size()),
               0,
               frequencies[i]};
    entries.push_back(e);
    strings += word;
    readings.insert(readings.end(), r.begin(), r.end());
    maxChars = std::max<std::uint32_t>(maxChars, static_cast<std::uint32_t>(utf8Length(word)));
  }
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.entryCount = static_cast<std::uint32_t>(entries.size());
  h.readingCount = static_cast<std::uint32_t>(readings.size());
  h.stringBytes = static_cast<std::uint32_t>(strings.size());
  h.tradCount = static_cast<std::uint32_t>(trad.size());
  h.maxWordChars = maxChars;
  std::string out(reinterpret_cast<const char*>(&h), sizeof h);
  out.append(reinterpret_cast<const char*>(entries.data()), entries.size() * sizeof(RawEntry));
  out.append(reinterpret_cast<const char*>(readings.data()), readings.size() * sizeof(PackedReading));
  if (readings.size() % 2) out.append(2, '\0');  // keep the code point table 4-aligned
  std::vector<std::uint32_t> tradU32(trad.begin(), trad.end());
  out.append(reinterpret_cast<const char*>(tradU32.data()), tradU32.size() * 4);
  out += strings;
  return out;
}

Lexicon Lexicon::fromBytes(std::string bytes) {
  auto owned = std::make_shared<const std::string>(std::move(bytes));
  return fromView(*owned, owned);
}

Lexicon Lexicon::fromView(std::string_view bytes, std::shared_ptr<const void> owner) {
  // a broken lexicon is kouxing's data at fault (set-up builds it), not the input
  auto bad = [](const std::string& why) { return Error(ErrorKind::Data, "the lexicon: " + why); };
  if (bytes.size() < sizeof(Header)) throw bad("file too short for a kouxing lexicon");
  Header h;
  std::memcpy(&h, bytes.data(), sizeof h);
  if (std::memcmp(h.magic, kMagic, 8) != 0) throw bad("not a kouxing lexicon (bad magic)");
  Lexicon lex;
  const std::uint64_t entriesEnd = sizeof(Header) + std::uint64_t(h.entryCount) * sizeof(RawEntry);
  const std::uint64_t readingsEnd = entriesEnd + std::uint64_t(h.readingCount) * 2 + (h.readingCount % 2) * 2;
  const std::uint64_t tradEnd = readingsEnd + std::uint64_t(h.tradCount) * 4;
  const std::uint64_t stringsEnd = tradEnd + h.stringBytes;
  if (stringsEnd != bytes.size()) throw bad("section sizes do not match the file size");
  lex.bytes_ = bytes;
  lex.owner_ = std::move(owner);
  lex.entryCount_ = h.entryCount;
  lex.readingsOffset_ = entriesEnd;
  lex.tradOffset_ = readingsEnd;
  lex.tradCount_ = h.tradCount;
  lex.stringsOffset_ = tradEnd;
  lex.maxWordChars_ = static_cast<int>(std::clamp<std::uint32_t>(h.maxWordChars, 1, 64));
  double total = 0;
  const RawEntry* e = lex.entries();
  std::string_view prev;
  for (std::size_t i = 0; i < lex.entryCount_; ++i) {
    if (std::uint64_t(e[i].keyOffset) + e[i].keyBytes > h.stringBytes || e[i].keyBytes == 0)
      throw bad("entry " + std::to_string(i) + " has a key outside the string table");
    if (std::uint64_t(e[i].readingOffset) + e[i].readingCount > h.readingCount || e[i].readingCount == 0)
      throw bad("entry " + std::to_string(i) + " has readings outside the reading table");
    std::string_view key(lex.bytes_.data() + lex.stringsOffset_ + e[i].keyOffset, e[i].keyBytes);
    if (i > 0 && !(prev < key)) throw bad("entries are not sorted at entry " + std::to_string(i));
    prev = key;
    const auto* r =
        reinterpret_cast<const PackedReading*>(lex.bytes_.data() + lex.readingsOffset_) + e[i].readingOffset;
    for (int k = 0; k < e[i].readingCount; ++k)
      if (!unpackReading(r[k])) throw bad("entry " + std::to_string(i) + " has an invalid reading");
    total += e[i].frequency;
  }
  lex.totalFrequency_ = std::max(total, 1.0);
  return lex;
}

const Lexicon::RawEntry* Lexicon::entries() const {
  return reinterpret_cast<const RawEntry*>(bytes_.data() + sizeof(Header));
}

std::optional<LexiconEntry> Lexicon::find(std::string_view word) const {
  const RawEntry* first = entries();
  const RawEntry* last = first + entryCount_;
  const char* strings = bytes_.data() + stringsOffset_;
  auto key = [&](const RawEntry& e) { return std::string_view(strings + e.keyOffset, e.keyBytes); };
  const RawEntry* it =
      std::lower_bound(first, last, word, [&](const RawEntry& e, std::string_view w) { return key(e) < w; });
  if (it == last || key(*it) != word) return std::nullopt;
  const auto* r = reinterpret_cast<const PackedReading*>(bytes_.data() + readingsOffset_) + it->readingOffset;
  return LexiconEntry{key(*it), {r, it->readingCount}, it->frequency};
}

bool Lexicon::isTraditionalOnly(char32_t cp) const {
  if (tradCount_ == 0) return false;
  const auto* t = reinterpret_cast<const std::uint32_t*>(bytes_.data() + tradOffset_);
  return std::binary_search(t, t + tradCount_, static_cast<std::uint32_t>(cp));
}

}  // namespace kouxing::frontend
