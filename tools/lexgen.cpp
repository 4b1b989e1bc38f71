// lexgen: builds kouxing's pronunciation lexicon from dictionary data that Debian ships.
//
//   lexgen UNIHAN_READINGS.txt UNIHAN_VARIANTS.txt LUNA_PINYIN.dict.yaml TERRA_PINYIN.dict.yaml ESSAY.txt
//          CURATED.yaml OUT.bin
//
// Sources (read as data, nothing copied into the repository):
//   - Unihan_Readings.txt (package unicode-data): every reading of every character with its tone;
//     kHanyuPinlu gives reading frequencies, kMandarin the most customary reading.
//   - Unihan_Variants.txt: kSimplifiedVariant marks the traditional forms to normalise.
//   - luna_pinyin.dict.yaml (rime-data-luna-pinyin, LGPL-3): ~70,000 traditional-character words
//     with toneless readings and weights.
//   - terra_pinyin.dict.yaml (rime-data-terra-pinyin, LGPL-3; its words refined from CC-CEDICT):
//     toned readings of the words whose tones the characters' defaults would get wrong (更新
//     geng1 xin1, 获得 huo4 de2, 当作 dang4 zuo4).
//   - essay.txt (rime-essay): word frequencies.
//   - assets/lexicon.yaml: our own curated readings (neutral tones, particles, erhua, polyphones).
// Tones for luna's toneless readings come from terra's reading of the same word when it lists
// one with the same syllables; otherwise from Unihan: the candidate tone of each character with
// the same toneless syllable, preferring the most frequent (kHanyuPinlu), then kMandarin.
// Words are converted to simplified characters with OpenCC's t2s, as the frontend converts text.
#include <unicode/unistr.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <unordered_map>

#include "frontend/lexicon.h"
#include "frontend/simplify.h"
#include "frontend/syllable.h"

using namespace kouxing::frontend;

namespace {

[[noreturn]] void die(const std::string& msg) {
  std::cerr << "lexgen: " << msg << "\n";
  std::exit(2);
}

std::u32string toU32(std::string_view s) {
  icu::UnicodeString u = icu::UnicodeString::fromUTF8(icu::StringPiece(s.data(), static_cast<int32_t>(s.size())));
  std::u32string out;
  for (int32_t k = 0; k < u.length(); k = u.moveIndex32(k, 1)) out.push_back(static_cast<char32_t>(u.char32At(k)));
  return out;
}

std::string toUtf8(char32_t cp) {
  std::string s;
  icu::UnicodeString(static_cast<UChar32>(cp)).toUTF8String(s);
  return s;
}

std::string toUtf8(const std::u32string& cps) {
  std::string s;
  for (char32_t cp : cps) s += toUtf8(cp);
  return s;
}

bool isHan(char32_t cp) {
  return (cp >= 0x3400 && cp <= 0x9FFF) || (cp >= 0xF900 && cp <= 0xFAFF) || (cp >= 0x20000 && cp <= 0x3FFFF) ||
         cp == 0x3007;
}

// Toned readings of one character with a score each: higher is more customary.
struct CharReadings {
  std::map<PackedReading, double> score;
  std::set<PackedReading> mainland;  // attested by a mainland source: not only a Taiwan reading
  std::set<PackedReading> modern;    // kTGHZ2013, the mainland's 2013 standard, where it lists the character
  std::set<PackedReading> xhc;       // kXHC1983, which lists traditional characters apart (盡 jìn, 儘 jǐn)
  // The readings a mainland reader uses: the 2013 standard's when it has the character (迹 jì,
  // not the 1983 dictionary's jī), else those of any mainland source.
  const std::set<PackedReading>& current() const { return modern.empty() ? mainland : modern; }
};

std::unordered_map<char32_t, CharReadings> readUnihan(const std::string& path) {
  std::ifstream in(path);
  if (!in) die("cannot read " + path);
  std::unordered_map<char32_t, CharReadings> chars;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string cpField, key, value;
    std::getline(ls, cpField, '\t');
    std::getline(ls, key, '\t');
    std::getline(ls, value);
    if (cpField.size() < 3) continue;
    char32_t cp = static_cast<char32_t>(std::stoul(cpField.substr(2), nullptr, 16));
    double weight;
    if (key == "kHanyuPinlu")
      weight = 1000;  // times the count below
    else if (key == "kMandarin")
      weight = 500;
    else if (key == "kTGHZ2013")
      weight = 20;
    else if (key == "kXHC1983")
      weight = 10;
    else if (key == "kHanyuPinyin")
      weight = 5;
    else
      continue;
    std::istringstream vs(value);
    std::string item;
    bool first = true;
    while (vs >> item) {
      std::size_t colon = item.find(':');
      if (colon != std::string::npos) item = item.substr(colon + 1);
      std::istringstream rs(item);
      std::string reading;
      while (std::getline(rs, reading, ',')) {
        double w = weight;
        std::size_t paren = reading.find('(');
        if (paren != std::string::npos) {
          w *= 1.0 + std::atof(reading.c_str() + paren + 1);
          reading = reading.substr(0, paren);
        }
        if (key == "kMandarin" && !first) w = 50;  // the second kMandarin value is the Taiwan reading
        auto syl = parseSyllable(reading);
        if (!syl) continue;
        chars[cp].score[packReading(*syl)] += w;
        if (key != "kHanyuPinyin" && !(key == "kMandarin" && !first)) chars[cp].mainland.insert(packReading(*syl));
        if (key == "kTGHZ2013") chars[cp].modern.insert(packReading(*syl));
        if (key == "kXHC1983") chars[cp].xhc.insert(packReading(*syl));
      }
      first = false;
    }
  }
  return chars;
}

struct Curated {
  std::map<std::string, std::vector<PackedReading>> words;
  std::map<std::string, std::vector<PackedReading>> letters;  // A → ei1: for --latin spell
  std::set<std::u32string> particles;                         // characters whose default reading is neutral
  std::set<std::u32string> neutralSuffixes;
  std::set<std::string> neutralSuffixExceptions;
};

std::vector<PackedReading> parseReading(const std::string& text, const YAML::Mark& mark, const std::string& file) {
  std::vector<PackedReading> out;
  std::istringstream ss(text);
  std::string token;
  while (ss >> token) {
    // "·fa4": light, with the tone to write (头发 tou2 ·fa4, where 发's own most frequent tone
    // would be fa1), Xiandai Hanyu Cidian's middle dot
    const bool light = token.starts_with("·");
    if (light) token.erase(0, std::string_view("·").size());
    std::string why;
    auto syl = parseSyllable(token, &why);
    if (!syl)
      die(file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": '" + token +
          "': " + why);
    if (light && syl->tone == 5)
      die(file + ":" + std::to_string(mark.line + 1) + ": '·" + token + "': a light syllable has a full tone to write");
    out.push_back(packReading(*syl, light));
  }
  return out;
}

Curated readCurated(const std::string& path) {
  Curated c;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    die(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root["source"]) die(path + ": a 'source' field must say where the readings come from");
  for (const auto& kv : root["words"]) {
    c.words[kv.first.as<std::string>()] = parseReading(kv.second.as<std::string>(), kv.second.Mark(), path);
  }
  for (const auto& kv : root["letters"]) {
    const std::string letter = kv.first.as<std::string>();
    if (letter.size() != 1 || letter[0] < 'A' || letter[0] > 'Z')
      die(path + ": letters are A to Z, not '" + letter + "'");
    c.letters[letter] = parseReading(kv.second.as<std::string>(), kv.second.Mark(), path);
  }
  for (const auto& n : root["particles"]) c.particles.insert(toU32(n.as<std::string>()));
  for (const auto& n : root["neutral_suffixes"]) c.neutralSuffixes.insert(toU32(n.as<std::string>()));
  for (const auto& n : root["neutral_suffix_exceptions"]) c.neutralSuffixExceptions.insert(n.as<std::string>());
  return c;
}

// The best toned reading of `cp` whose toneless base is `base`: among the current mainland
// readings when one has that syllable (迹 ji4, though older counts favour ji1). Particles
// (allowNeutral) prefer their neutral reading; other characters take a neutral one only when
// nothing else fits.
std::optional<PackedReading> toneFor(const std::unordered_map<char32_t, CharReadings>& chars, char32_t cp, int base,
                                     bool allowNeutral, bool currentOnly = true) {
  auto it = chars.find(cp);
  if (it == chars.end()) return std::nullopt;
  std::optional<PackedReading> best;
  double bestScore = -1;
  const auto& current = it->second.current();
  for (auto [r, score] : it->second.score) {
    if (readingBase(r) != base) continue;
    int tone = readingTone(r);
    if (currentOnly && tone != 5 && !current.empty() && !current.count(r)) continue;
    if (tone == 5 && !allowNeutral) continue;
    if (tone == 5 && allowNeutral) score += 1e12;  // a particle takes its neutral reading when it has one
    if (score > bestScore) best = r, bestScore = score;
  }
  if (!best && currentOnly)  // a current reading that the character's own counts lack (跡 has 迹's ji4)
    for (PackedReading r : current)
      if (readingBase(r) == base && readingTone(r) != 5) return r;
  if (!best && currentOnly) return toneFor(chars, cp, base, allowNeutral, false);
  if (!best && !allowNeutral) return toneFor(chars, cp, base, true);
  return best;
}

// A traditional character's own reading of a syllable when the current readings settle it: one
// tone only (儘 jin3, 盡 jin4, both 尽 when simplified), else nothing.
std::optional<PackedReading> ownReading(const std::unordered_map<char32_t, CharReadings>& chars, char32_t cp,
                                        int base) {
  auto it = chars.find(cp);
  if (it == chars.end()) return std::nullopt;
  std::optional<PackedReading> only;
  for (PackedReading r : it->second.current()) {
    if (readingBase(r) != base || readingTone(r) == 5) continue;
    if (only) return std::nullopt;
    only = r;
  }
  return only;
}

// Terra pinyin's toned word readings (traditional keys, as luna's), several per word at times
// (知道 zhi1 dao4 and zhi1 dao5), in the file's order. Single characters are left out: their
// tones come from Unihan.
std::unordered_map<std::string, std::vector<std::vector<PackedReading>>> readTerra(const std::string& path) {
  std::ifstream in(path);
  if (!in) die("cannot read " + path);
  std::unordered_map<std::string, std::vector<std::vector<PackedReading>>> words;
  std::string line;
  bool body = false;
  while (std::getline(in, line)) {
    if (!body) {
      body = line == "...";
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string word, pinyin;
    std::getline(ls, word, '\t');
    std::getline(ls, pinyin, '\t');
    std::vector<PackedReading> reading;
    std::istringstream ps(pinyin);
    for (std::string token; ps >> token;) {
      auto syl = parseSyllable(token);
      if (!syl) break;
      reading.push_back(packReading(*syl));
    }
    if (toU32(word).size() >= 2 && reading.size() == toU32(word).size()) words[word].push_back(std::move(reading));
  }
  return words;
}

// Terra's reading of a word with these toneless syllables: the one with the fewest neutral
// tones (the written form; a light reading is the curated table's to give), then the one closest
// to the characters' own tones (不好 bu4 hao3 before bu2 hao4, "to dislike"), the first on ties.
std::optional<std::vector<PackedReading>> terraReading(
    const std::unordered_map<std::string, std::vector<std::vector<PackedReading>>>& terra,
    const std::unordered_map<char32_t, CharReadings>& chars, const std::string& word, const std::vector<int>& bases) {
  auto it = terra.find(word);
  if (it == terra.end()) return std::nullopt;
  const std::u32string cps = toU32(word);
  std::optional<std::vector<PackedReading>> best;
  long bestScore = std::numeric_limits<long>::min();
  for (const auto& r : it->second) {
    bool match = r.size() == bases.size() && r.size() == cps.size();
    long score = 0;
    for (std::size_t i = 0; match && i < r.size(); ++i) {
      match = readingBase(r[i]) == bases[i];
      if (readingTone(r[i]) == 5) score -= 100;
      auto own = toneFor(chars, cps[i], bases[i], false);
      if (own && readingTone(*own) == readingTone(r[i])) score += 1;
    }
    if (match && score > bestScore) best = r, bestScore = score;
  }
  return best;
}

// A terra reading made mainland and written: terra follows Taiwan's readings in places (信息
// xin4 xi2, 星期 xing1 qi2) and writes light syllables neutral (一個 yi2 ge5). A tone that no
// mainland source gives the character, and a neutral tone, become the character's own tone for
// that syllable (a particle's stays neutral: 爲了 wei4 le5). A syllable that no mainland source
// gives the character at all (括號 gua1 hao4, Taiwan's 括) leaves the word to the other sources:
// no reading. Terra writes the tone changes of 一 and 不 (一定 yi2 ding4); the lexicon keeps
// their citation tones, frontend/sandhi.cpp changes them.
std::optional<std::vector<PackedReading>> mainlandWritten(const std::unordered_map<char32_t, CharReadings>& chars,
                                                          const std::u32string& word,
                                                          std::vector<PackedReading> reading) {
  for (std::size_t i = 0; i < reading.size(); ++i) {
    auto it = chars.find(word[i]);
    if (it == chars.end()) return std::nullopt;
    const auto& current = it->second.current();
    const bool attested = current.count(reading[i]) > 0;
    const bool mainlandSyllable = std::any_of(
        current.begin(), current.end(), [&](PackedReading r) { return readingBase(r) == readingBase(reading[i]); });
    if (!mainlandSyllable && !current.empty()) return std::nullopt;
    const bool changesTone = word[i] == U'一' || word[i] == U'不';
    if (readingTone(reading[i]) != 5 && attested && !changesTone) continue;
    if (auto own = toneFor(chars, word[i], readingBase(reading[i]), false)) reading[i] = *own;
  }
  return reading;
}

// Terra's reading of a traditional word with these syllables, made mainland and written.
std::optional<std::vector<PackedReading>> terraWritten(
    const std::unordered_map<std::string, std::vector<std::vector<PackedReading>>>& terra,
    const std::unordered_map<char32_t, CharReadings>& chars, const std::u32string& word,
    const std::vector<int>& bases) {
  auto r = terraReading(terra, chars, toUtf8(word), bases);
  return r ? mainlandWritten(chars, word, *r) : std::nullopt;
}

// The curated table writes a word's neutral syllables as 5. One whose character has a full tone
// for that syllable (道 dao4 in 知道, 方 fang1 in 地方) becomes light: written with that tone,
// spoken neutral. Particles (了 le5) and a word's final neutral suffix (桌子 zi5) stay neutral.
void lightenNeutralSyllables(const std::unordered_map<char32_t, CharReadings>& chars, Curated& curated) {
  for (auto& [word, reading] : curated.words) {
    const std::u32string cps = toU32(word);
    if (cps.size() < 2 || cps.size() != reading.size()) continue;
    for (std::size_t i = 0; i < cps.size(); ++i) {
      const std::u32string c(1, cps[i]);
      if (readingTone(reading[i]) != 5 || curated.particles.count(c)) continue;
      if (i + 1 == cps.size() && curated.neutralSuffixes.count(c)) continue;
      auto full = toneFor(chars, cps[i], readingBase(reading[i]), false);
      if (!full || readingTone(*full) == 5) continue;
      auto syllable = *unpackReading(*full);
      syllable.erhua = (reading[i] & 1) != 0;
      reading[i] = packReading(syllable, true);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) die("usage: lexgen UNIHAN_READINGS UNIHAN_VARIANTS LUNA_DICT TERRA_DICT ESSAY CURATED.yaml OUT.bin");
  auto chars = readUnihan(argv[1]);
  const auto terra = readTerra(argv[4]);
  Curated curated = readCurated(argv[6]);
  lightenNeutralSyllables(chars, curated);
  std::size_t fromTerra = 0;

  // Traditional-only characters: those whose kSimplifiedVariant names only other characters.
  std::vector<char32_t> traditional;
  {
    std::ifstream in(argv[2]);
    if (!in) die(std::string("cannot read ") + argv[2]);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("U+", 0) != 0 || line.find("\tkSimplifiedVariant\t") == std::string::npos) continue;
      char32_t cp = static_cast<char32_t>(std::stoul(line.substr(2), nullptr, 16));
      std::string targets = line.substr(line.rfind('\t') + 1);
      std::string self = "U+" + line.substr(2, line.find('\t') - 2);
      if (targets.find(self) == std::string::npos) traditional.push_back(cp);
    }
  }

  std::unordered_map<std::string, double> essay;
  {
    std::ifstream in(argv[5]);
    if (!in) die(std::string("cannot read ") + argv[5]);
    std::string word;
    double freq;
    while (in >> word >> freq) essay[word] += freq;
  }

  Simplifier toSimplified;
  if (toSimplified("與") != "与") die("OpenCC cannot convert to simplified (is /usr/share/opencc/t2s.json there?)");
  // and those that OpenCC simplifies, though Unihan names no simplified variant (爲 → 为). A
  // traditional character, which the 2013 standard does not list, has its simplified form's
  // current readings (跡 as 迹: ji4, not the older ji1), those of them that the 1983 dictionary
  // gives that character where it gives any (盡 jìn and 儘 jǐn, both 尽).
  for (auto& [cp, r] : chars) {
    const std::u32string simplified = toU32(toSimplified(toUtf8(cp)));
    if (simplified.size() != 1 || simplified[0] == cp) continue;
    traditional.push_back(cp);
    auto it = chars.find(simplified[0]);
    if (!r.modern.empty() || it == chars.end()) continue;
    for (PackedReading p : it->second.modern)
      if (r.xhc.count(p)) r.modern.insert(p);
    if (r.modern.empty()) r.modern = it->second.modern;
  }
  std::sort(traditional.begin(), traditional.end());
  traditional.erase(std::unique(traditional.begin(), traditional.end()), traditional.end());

  // simplified word → reading → weight; and word frequencies.
  std::map<std::string, std::map<std::vector<PackedReading>, double>> readings;
  std::map<std::string, double> frequency;
  std::size_t lunaEntries = 0, skipped = 0;
  {
    std::ifstream in(argv[3]);
    if (!in) die(std::string("cannot read ") + argv[3]);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    // A character's share of each of its syllables (括 kuo 99.49 %, gua 0.51 %): a word that luna
    // lists with several readings and no weights (括號 gua hao, kuo hao) weighs each reading by
    // the product of its characters' shares.
    std::map<std::pair<std::string, std::string>, double> charShare;
    for (const auto& line : lines) {
      std::istringstream ls(line);
      std::string c, syllable, weightText;
      std::getline(ls, c, '\t');
      std::getline(ls, syllable, '\t');
      std::getline(ls, weightText);
      if (toU32(c).size() == 1 && weightText.find('%') != std::string::npos)
        charShare[{c, syllable}] = std::atof(weightText.c_str()) / 100.0;
    }
    auto wordShare = [&](const std::u32string& cps, const std::vector<std::string>& syllables) {
      double share = 1;
      for (std::size_t i = 0; i < cps.size(); ++i) {
        auto it = charShare.find({toUtf8(cps[i]), syllables[i]});
        if (it != charShare.end()) share *= it->second;
      }
      return share;
    };
    bool body = false;
    std::set<std::string> counted;
    for (const auto& line : lines) {
      if (!body) {
        body = line == "...";
        continue;
      }
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::string trad, pinyin, weightText;
      std::getline(ls, trad, '\t');
      std::getline(ls, pinyin, '\t');
      std::getline(ls, weightText);
      ++lunaEntries;
      std::u32string cps = toU32(trad);
      std::istringstream ps(pinyin);
      std::vector<std::string> syllables;
      for (std::string s; ps >> s;) syllables.push_back(s);
      if (cps.empty() || cps.size() != syllables.size() || !std::all_of(cps.begin(), cps.end(), isHan)) {
        ++skipped;
        continue;
      }
      std::vector<int> bases;
      for (std::size_t i = 0; i < cps.size(); ++i) {
        std::string spelling = syllables[i];
        if (auto u = spelling.find("ü"); u != std::string::npos) spelling.replace(u, std::string("ü").size(), "v");
        auto base = lookupSpelling(spelling);
        if (!base) break;
        bases.push_back(baseIndex(base->initial, base->final));
      }
      // terra's reading of the word, or of the longest words inside it (違法行爲 from 行爲), else
      // each character's own tone
      auto fromTerraWord = [&](std::size_t at, std::size_t len) {
        return terraWritten(terra, chars, cps.substr(at, len),
                            std::vector<int>(bases.begin() + static_cast<std::ptrdiff_t>(at),
                                             bases.begin() + static_cast<std::ptrdiff_t>(at + len)));
      };
      std::vector<PackedReading> reading;
      bool toned = false;
      for (std::size_t i = 0; bases.size() == cps.size() && i < bases.size();) {
        std::size_t len = bases.size() - i;
        std::optional<std::vector<PackedReading>> part;
        for (; len >= 2 && !part; --len) part = fromTerraWord(i, len);
        if (part) {
          reading.insert(reading.end(), part->begin(), part->end());
          i += part->size();
          toned = true;
          continue;
        }
        bool particle = curated.particles.count(std::u32string(1, cps[i])) > 0 && cps.size() == 1;
        auto r = toneFor(chars, cps[i], bases[i], particle);
        if (!r) break;
        reading.push_back(*r);
        ++i;
      }
      fromTerra += toned;
      if (reading.size() != cps.size()) {
        ++skipped;
        continue;
      }
      const std::string simp = toSimplified(trad);
      if (toU32(simp).size() != cps.size()) {
        ++skipped;
        continue;
      }
      double share = weightText.empty() ? wordShare(cps, syllables) : std::atof(weightText.c_str());
      if (weightText.find('%') != std::string::npos) share /= 100.0;
      double freq = essay.count(trad) ? essay[trad] : 1.0;
      readings[simp][reading] += std::max(share, 1e-4) * freq;
      if (counted.insert(trad).second) frequency[simp] += freq;
    }
  }

  // Particles (listed in simplified form; luna's keys are traditional) read neutral.
  for (const auto& particle : curated.particles) {
    auto it = chars.find(particle[0]);
    if (it == chars.end()) continue;
    for (auto [r, score] : it->second.score)
      if (readingTone(r) == 5) {
        readings[toUtf8(particle[0])] = {{{r}, 1.0}};
        break;
      }
  }

  // Every character with a Unihan reading gets an entry, so the per-character fallback is complete.
  for (const auto& [cp, r] : chars) {
    std::string key = toUtf8(cp);
    if (readings.count(key) || r.score.empty()) continue;
    bool particle = curated.particles.count(std::u32string(1, cp)) > 0;
    PackedReading best = 0;
    double bestScore = -1;
    for (auto [p, s] : r.score)
      if (readingTone(p) != 5 || particle)
        if (s > bestScore) best = p, bestScore = s;
    if (bestScore < 0) best = r.score.begin()->first;
    readings[key][{best}] = 1;
    frequency[key] = std::max(frequency[key], 1.0);
  }

  // Essay words that luna lacks (桌子, 女儿, 慢慢): read by segmenting them over the words we
  // have, so that a compound inherits its parts' readings (在银行 from 银行) rather than the
  // per-character defaults. Curated words take part with their own readings.
  std::size_t essayWords = 0;
  {
    std::unordered_map<std::u32string, std::pair<std::vector<PackedReading>, double>> known;
    for (auto& [word, options] : readings) {
      auto best = std::max_element(options.begin(), options.end(),
                                   [](const auto& a, const auto& b) { return a.second < b.second; });
      known[toU32(word)] = {best->first, std::max(frequency[word], 1.0)};
    }
    for (const auto& [word, r] : curated.words) known[toU32(word)] = {r, 2000.0};
    double total = 0;
    for (const auto& [w, rf] : known) total += rf.second;
    std::map<std::string, double> essaySimplified;
    std::map<std::string, std::pair<std::u32string, double>> spelledMost;  // its most frequent traditional form
    std::map<std::string, std::vector<PackedReading>> toned;               // terra's reading of an essay word
    for (const auto& [trad, freq] : essay) {
      std::u32string cps = toU32(trad);
      if (cps.size() < 2 || cps.size() > 8 || !std::all_of(cps.begin(), cps.end(), isHan)) continue;
      const std::string simp = toSimplified(trad);
      essaySimplified[simp] += freq;
      if (auto& most = spelledMost[simp]; freq > most.second) most = {cps, freq};
      auto it = terra.find(trad);
      if (it != terra.end() && toU32(simp).size() == cps.size()) {
        std::vector<int> bases;
        for (PackedReading r : it->second.front()) bases.push_back(readingBase(r));
        if (auto r = terraWritten(terra, chars, cps, bases)) toned.emplace(simp, *r);
      }
    }
    // terra's words are parts too (絕大部分 from 部分, not 大部 + 分)
    for (const auto& [simp, r] : toned) {
      auto& entry = known[toU32(simp)];
      if (entry.first.empty()) entry = {r, std::max(essaySimplified[simp], 1.0)};
    }
    for (const auto& [simp, freq] : essaySimplified) {
      if (readings.count(simp) || curated.words.count(simp)) continue;
      // An essay word that luna lacks is often a phrase (都會 "all will", 的是): terra's reading of
      // it as a word (dū huì "metropolis", dí shì) may give it its tones (獲得 huo4 de2), never
      // other syllables than its parts have.
      const auto terraIt = toned.find(simp);
      auto useTerra = [&, &word = simp, weight = freq] {  // (clang 14 cannot capture bindings)
        readings[word][terraIt->second] = weight;
        frequency[word] = weight;
        ++essayWords, ++fromTerra;
      };
      std::u32string cps = toU32(simp);
      const std::size_t n = cps.size();
      std::vector<double> best(n + 1, -1e300);
      std::vector<std::size_t> from(n + 1, 0);
      best[0] = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t len = 1; len <= n - i && len < n; ++len) {
          auto it = known.find(cps.substr(i, len));
          if (it == known.end() || it->second.first.size() != len) continue;
          double score = best[i] + std::log(it->second.second / total);
          if (score > best[i + len]) best[i + len] = score, from[i + len] = i;
        }
      if (best[n] <= -1e299) {
        if (terraIt != toned.end()) useTerra();
        continue;
      }
      std::vector<PackedReading> r;
      const std::u32string& spelled = spelledMost[simp].first;
      for (std::size_t j = n; j > 0; j = from[j]) {
        std::vector<PackedReading> part = known[cps.substr(from[j], j - from[j])].first;
        // a character alone reads as its traditional form does (儘管: 儘 jin3, though 尽 alone,
        // mostly 盡, is jin4)
        if (j - from[j] == 1 && spelled.size() == n && spelled[from[j]] != cps[from[j]])
          if (auto own = ownReading(chars, spelled[from[j]], readingBase(part[0]))) part = {*own};
        r.insert(r.begin(), part.begin(), part.end());
      }
      if (terraIt != toned.end() &&
          std::equal(r.begin(), r.end(), terraIt->second.begin(), terraIt->second.end(),
                     [](PackedReading a, PackedReading b) { return readingBase(a) == readingBase(b); })) {
        useTerra();
        continue;
      }
      // These are phrases: a final 得 / 着 / 地 is the particle (跑得, 看着, 慢慢地).
      if (cps.back() == U'得' || cps.back() == U'地')
        r.back() = packReading(Syllable{Initial::D, Final::E, 5, false});
      else if (cps.back() == U'着')
        r.back() = packReading(Syllable{Initial::ZH, Final::E, 5, false});
      readings[simp][r] = freq;
      frequency[simp] = freq;
      ++essayWords;
    }
  }

  std::vector<std::pair<std::string, std::vector<PackedReading>>> words;
  std::vector<std::uint32_t> freqs;
  auto push = [&](const std::string& w, std::vector<PackedReading> r, double f) {
    words.emplace_back(w, std::move(r));
    freqs.push_back(static_cast<std::uint32_t>(std::min(f, 4.0e9)));
  };
  std::size_t neutralised = 0;
  std::vector<std::pair<std::u32string, std::vector<PackedReading>>> curatedInner;
  for (const auto& [word, r] : curated.words) {
    std::u32string cps = toU32(word);
    if (cps.size() >= 2 && cps.size() == r.size()) curatedInner.emplace_back(cps, r);
  }
  for (auto& [word, options] : readings) {
    if (curated.words.count(word)) continue;
    auto best = std::max_element(options.begin(), options.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    std::vector<PackedReading> r = best->first;
    std::u32string cps = toU32(word);
    // A curated word inside a longer derived one lends it its reading (这个地方 → 地方 di4 fang5).
    for (const auto& [inner, innerReading] : curatedInner) {
      for (std::size_t at = cps.find(inner); at != std::u32string::npos; at = cps.find(inner, at + 1))
        std::copy(innerReading.begin(), innerReading.end(), r.begin() + static_cast<std::ptrdiff_t>(at));
    }
    // Reduplicated adverbs: 慢慢地, 高高兴兴地 end in the particle de5.
    if (cps.size() >= 3 && cps.back() == U'地' && cps[0] == cps[1]) {
      r.back() = packReading(Syllable{Initial::D, Final::E, 5, false});
    }
    if (cps.size() > 1 && curated.neutralSuffixes.count(std::u32string(1, cps.back())) &&
        !curated.neutralSuffixExceptions.count(word)) {
      Syllable last = *unpackReading(r.back());  // neutral, not light
      last.tone = 5;
      r.back() = packReading(last);
      ++neutralised;
    }
    push(word, std::move(r), frequency[word]);
  }
  for (const auto& [word, r] : curated.words) {
    double f = frequency.count(word) ? frequency[word] : 0;
    push(word, r, std::max(f, 2000.0));  // curated words must win segmentation against chance splits
  }
  for (const auto& [letter, r] : curated.letters) push(letter, r, 1.0);
  std::string bytes = Lexicon::toBytes(std::move(words), freqs, traditional);
  Lexicon::fromBytes(bytes);  // validate what we are about to write
  std::string tmp = std::string(argv[7]) + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << bytes;
    if (!out) die(std::string("cannot write ") + tmp);
  }
  if (std::rename(tmp.c_str(), argv[7]) != 0) die(std::string("cannot rename to ") + argv[7]);
  std::cerr << "lexgen: " << freqs.size() << " entries (" << lunaEntries << " luna lines, " << skipped << " skipped, "
            << fromTerra << " toned by terra, " << essayWords << " from essay, " << curated.words.size() << " curated, "
            << neutralised << " neutral suffixes, " << traditional.size() << " traditional-only characters)\n";
}
