// lexgen: builds kouxing's pronunciation lexicon from dictionary data that Debian ships.
//
//   lexgen UNIHAN_READINGS.txt UNIHAN_VARIANTS.txt LUNA_PINYIN.dict.yaml ESSAY.txt CURATED.yaml OUT.bin
//
// Sources (read as data, nothing copied into the repository):
//   - Unihan_Readings.txt (package unicode-data): every reading of every character with its tone;
//     kHanyuPinlu gives reading frequencies, kMandarin the most customary reading.
//   - Unihan_Variants.txt: kSimplifiedVariant marks the traditional forms to normalise.
//   - luna_pinyin.dict.yaml (rime-data-luna-pinyin, LGPL-3): ~70,000 traditional-character words
//     with toneless readings and weights.
//   - essay.txt (rime-essay): word frequencies.
//   - assets/lexicon.yaml: our own curated readings (neutral tones, particles, erhua, polyphones).
// Tones for luna's toneless readings come from Unihan: the candidate tone of that character
// with the same toneless syllable, preferring the most frequent (kHanyuPinlu), then kMandarin.
// Words are converted to simplified characters with ICU's Hant-Hans transliterator.
#include <unicode/translit.h>
#include <unicode/unistr.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <unordered_map>

#include "frontend/lexicon.h"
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

bool isHan(char32_t cp) {
  return (cp >= 0x3400 && cp <= 0x9FFF) || (cp >= 0xF900 && cp <= 0xFAFF) || (cp >= 0x20000 && cp <= 0x3FFFF) ||
         cp == 0x3007;
}

// Toned readings of one character with a score each: higher is more customary.
struct CharReadings {
  std::map<PackedReading, double> score;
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
      }
      first = false;
    }
  }
  return chars;
}

struct Curated {
  std::map<std::string, std::vector<PackedReading>> words;
  std::set<std::u32string> particles;  // characters whose default reading is neutral
  std::set<std::u32string> neutralSuffixes;
  std::set<std::string> neutralSuffixExceptions;
};

std::vector<PackedReading> parseReading(const std::string& text, const YAML::Mark& mark, const std::string& file) {
  std::vector<PackedReading> out;
  std::istringstream ss(text);
  std::string token;
  while (ss >> token) {
    std::string why;
    auto syl = parseSyllable(token, &why);
    if (!syl)
      die(file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": '" + token +
          "': " + why);
    out.push_back(packReading(*syl));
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
  for (const auto& n : root["particles"]) c.particles.insert(toU32(n.as<std::string>()));
  for (const auto& n : root["neutral_suffixes"]) c.neutralSuffixes.insert(toU32(n.as<std::string>()));
  for (const auto& n : root["neutral_suffix_exceptions"]) c.neutralSuffixExceptions.insert(n.as<std::string>());
  return c;
}

// The best toned reading of `cp` whose toneless base is `base`. Particles (allowNeutral) prefer
// their neutral reading; other characters take a neutral one only when nothing else fits.
std::optional<PackedReading> toneFor(const std::unordered_map<char32_t, CharReadings>& chars, char32_t cp, int base,
                                     bool allowNeutral) {
  auto it = chars.find(cp);
  if (it == chars.end()) return std::nullopt;
  std::optional<PackedReading> best;
  double bestScore = -1;
  for (auto [r, score] : it->second.score) {
    if ((r >> 4) != base) continue;
    int tone = (r >> 1) & 7;
    if (tone == 5 && !allowNeutral) continue;
    if (tone == 5 && allowNeutral) score += 1e12;  // a particle takes its neutral reading when it has one
    if (score > bestScore) best = r, bestScore = score;
  }
  if (!best && !allowNeutral) return toneFor(chars, cp, base, true);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 7) die("usage: lexgen UNIHAN_READINGS UNIHAN_VARIANTS LUNA_DICT ESSAY CURATED.yaml OUT.bin");
  const auto chars = readUnihan(argv[1]);
  const Curated curated = readCurated(argv[5]);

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
    std::ifstream in(argv[4]);
    if (!in) die(std::string("cannot read ") + argv[4]);
    std::string word;
    double freq;
    while (in >> word >> freq) essay[word] += freq;
  }

  UErrorCode status = U_ZERO_ERROR;
  std::unique_ptr<icu::Transliterator> toSimplified(
      icu::Transliterator::createInstance("Hant-Hans", UTRANS_FORWARD, status));
  if (U_FAILURE(status)) die("ICU has no Hant-Hans transliterator");

  // simplified word → reading → weight; and word frequencies.
  std::map<std::string, std::map<std::vector<PackedReading>, double>> readings;
  std::map<std::string, double> frequency;
  std::size_t lunaEntries = 0, skipped = 0;
  {
    std::ifstream in(argv[3]);
    if (!in) die(std::string("cannot read ") + argv[3]);
    std::string line;
    bool body = false;
    std::set<std::string> counted;
    while (std::getline(in, line)) {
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
      std::vector<PackedReading> reading;
      for (std::size_t i = 0; i < cps.size(); ++i) {
        std::string spelling = syllables[i];
        if (auto u = spelling.find("ü"); u != std::string::npos) spelling.replace(u, std::string("ü").size(), "v");
        auto base = lookupSpelling(spelling);
        if (!base) break;
        bool particle = curated.particles.count(std::u32string(1, cps[i])) > 0 && cps.size() == 1;
        auto r = toneFor(chars, cps[i], baseIndex(base->initial, base->final), particle);
        if (!r) break;
        reading.push_back(*r);
      }
      if (reading.size() != cps.size()) {
        ++skipped;
        continue;
      }
      icu::UnicodeString u = icu::UnicodeString::fromUTF8(trad);
      toSimplified->transliterate(u);
      std::string simp;
      u.toUTF8String(simp);
      if (toU32(simp).size() != cps.size()) {
        ++skipped;
        continue;
      }
      double share = weightText.empty() ? 1.0 : std::atof(weightText.c_str());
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
      if (((r >> 1) & 7) == 5) {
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
      if (((p >> 1) & 7) != 5 || particle)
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
    for (const auto& [trad, freq] : essay) {
      std::u32string cps = toU32(trad);
      if (cps.size() < 2 || cps.size() > 8 || !std::all_of(cps.begin(), cps.end(), isHan)) continue;
      icu::UnicodeString u = icu::UnicodeString::fromUTF8(trad);
      toSimplified->transliterate(u);
      std::string simp;
      u.toUTF8String(simp);
      essaySimplified[simp] += freq;
    }
    for (const auto& [simp, freq] : essaySimplified) {
      if (readings.count(simp) || curated.words.count(simp)) continue;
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
      if (best[n] <= -1e299) continue;
      std::vector<PackedReading> r;
      for (std::size_t j = n; j > 0; j = from[j]) {
        const auto& part = known[cps.substr(from[j], j - from[j])].first;
        r.insert(r.begin(), part.begin(), part.end());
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
      r.back() = static_cast<PackedReading>((r.back() & ~0xE) | (5 << 1));
      ++neutralised;
    }
    push(word, std::move(r), frequency[word]);
  }
  for (const auto& [word, r] : curated.words) {
    double f = frequency.count(word) ? frequency[word] : 0;
    push(word, r, std::max(f, 2000.0));  // curated words must win segmentation against chance splits
  }
  std::string bytes = Lexicon::toBytes(std::move(words), freqs, traditional);
  Lexicon::fromBytes(bytes);  // validate what we are about to write
  std::string tmp = std::string(argv[6]) + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << bytes;
    if (!out) die(std::string("cannot write ") + tmp);
  }
  if (std::rename(tmp.c_str(), argv[6]) != 0) die(std::string("cannot rename to ") + argv[6]);
  std::cerr << "lexgen: " << freqs.size() << " entries (" << lunaEntries << " luna lines, " << skipped << " skipped, "
            << essayWords << " from essay, " << curated.words.size() << " curated, " << neutralised
            << " neutral suffixes, " << traditional.size() << " traditional-only characters)\n";
}
