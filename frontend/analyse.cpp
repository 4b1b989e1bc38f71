// Text → Utterance: the frontend's reading of a mixed Han / pinyin / digit text.
//
// Han → pinyin (the frontend): ICU word segmentation first; then a word lexicon;
// then the per-character reading as the fallback. The lexicon decides: a maximum-probability
// segmentation of each run of Han characters over the lexicon's words (Σ log frequency), in
// which ICU's word boundaries are preferred but may be overridden by a lexicon word (ICU
// splits 一会儿 as 一|会|儿).
#include <unicode/brkiter.h>
#include <unicode/locid.h>
#include <unicode/rbnf.h>
#include <unicode/translit.h>
#include <unicode/uchar.h>
#include <unicode/uscript.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "frontend/errors.h"
#include "frontend/simplify.h"
#include "frontend/text.h"
#include "frontend/utterance.h"

namespace kouxing::frontend {

struct Frontend::Services {
  Simplifier toSimplified;
  std::unique_ptr<icu::BreakIterator> wordBreaker;
  std::unique_ptr<icu::RuleBasedNumberFormat> spellout;
  std::unique_ptr<icu::Transliterator> toAscii;  // ICU's Latin-ASCII: é → e, ß → ss, ø → o
};

Frontend::Frontend(Lexicon lexicon, LatinWords latin)
    : lexicon_(std::move(lexicon)), latin_(latin), services_(std::make_unique<Services>()) {}
Frontend::~Frontend() = default;
Frontend::Frontend(Frontend&&) noexcept = default;
Frontend& Frontend::operator=(Frontend&&) noexcept = default;

std::string_view pauseName(Pause p) {
  static constexpr std::string_view kNames[] = {"none", "short", "comma", "clause", "sentence", "long"};
  return kNames[static_cast<int>(p)];
}

namespace {

std::string quoted(std::u32string_view cps) { return "'" + encodeUtf8(cps) + "'"; }

Pause pauseFor(char32_t cp) {
  switch (cp) {
    case U'、': return Pause::Short;
    case U',': return Pause::Comma;
    case U';':
    case U':': return Pause::Clause;
    case U'.':
    case U'!':
    case U'?':
    case U'。':
    case U'\n':
    case U'｡': return Pause::Sentence;
    case U'…':
    case U'—':
    case U'～':
    case U'~': return Pause::Long;
    default: return Pause::None;
  }
}

// Punctuation that only groups (quotes, brackets): no pause, no warning.
bool isQuietPunctuation(char32_t cp) {
  if (cp == ' ' || cp == '\t' || cp == '\r' || cp == 0x3000) return true;
  const auto type = u_charType(static_cast<UChar32>(cp));
  return type == U_INITIAL_PUNCTUATION || type == U_FINAL_PUNCTUATION || type == U_START_PUNCTUATION ||
         type == U_END_PUNCTUATION || type == U_DASH_PUNCTUATION || type == U_CONNECTOR_PUNCTUATION || cp == '"' ||
         cp == '\'' || cp == 0x00B7 || cp == 0x30FB || cp == 0x2027 || cp == 0x2014 || cp == 0xFEFF;
}

bool isLatinLetter(char32_t cp) {
  if ((cp >= 'a' && cp <= 'z') || (cp >= 'A' && cp <= 'Z')) return true;
  if (cp < 0x80) return false;
  if (cp >= 0x0300 && cp <= 0x036F) return true;  // combining marks (NFD tone marks)
  UErrorCode status = U_ZERO_ERROR;
  return u_isalpha(static_cast<UChar32>(cp)) && uscript_getScript(static_cast<UChar32>(cp), &status) == USCRIPT_LATIN;
}

bool isDigit(char32_t cp) { return cp >= '0' && cp <= '9'; }

struct Builder {
  Utterance out;
  int nextWord = 0;
  void pause(Pause p) {
    if (!out.syllables.empty()) out.syllables.back().pauseAfter = std::max(out.syllables.back().pauseAfter, p);
  }
  void warn(const Char& c, std::string message) { out.warnings.push_back({c.line, c.column, std::move(message)}); }
};

// ---- pinyin words ----------------------------------------------------------------------

struct PinyinPiece {
  std::basic_string<detail::PinyinLetter> letters;  // letters only
  int digitTone = 0;                                // a tone number after the piece
  bool erhuaAfterDigit = false;                     // hua1r
};

std::string asciiOf(const std::basic_string<detail::PinyinLetter>& l, std::size_t from, std::size_t to) {
  std::string s;
  for (std::size_t i = from; i < to; ++i) s += l[i].letter == 'E' ? std::string("eh") : std::string(1, l[i].letter);
  return s;
}

// Splits letters into syllables: fewest syllables; a non-first syllable starts with a, o or e
// only if nothing else fits (the orthography asks for an apostrophe there: xi'an vs xian);
// an erhua r only at the end.
// Returns the end index of each syllable and whether it is r-coloured; empty if impossible.
std::vector<std::pair<std::size_t, bool>> segmentLetters(const std::basic_string<detail::PinyinLetter>& l) {
  const std::size_t n = l.size();
  constexpr int kInf = std::numeric_limits<int>::max() / 2;
  std::vector<int> best(n + 1, kInf);
  std::vector<std::pair<std::size_t, bool>> from(n + 1, {0, false});
  best[0] = 0;
  // Cost of a syllable: 1, or kVowelStart for a non-first one that starts with a, o or e
  // (legal only with an apostrophe; kept as a last resort for "tiananmen"); 0 when illegal.
  constexpr int kVowelStart = 16;
  auto cost = [&](std::size_t i, std::size_t j, bool whole) {
    std::string s = asciiOf(l, i, j);
    auto b = lookupSpelling(s);
    if (!b) return 0;
    const bool nasal = b->final == Final::M || b->final == Final::N || b->final == Final::NG;
    if (nasal && !whole) return 0;
    if (i > 0 && (s[0] == 'a' || s[0] == 'o' || s[0] == 'e')) return kVowelStart;
    return 1;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (best[i] >= kInf) continue;
    for (std::size_t len = std::min<std::size_t>(7, n - i); len >= 1; --len) {
      const std::size_t j = i + len;
      const bool whole = i == 0 && j == n;
      int c = cost(i, j, whole);
      bool erhua = false;
      if (!c && j == n && len >= 2 && l[j - 1].letter == 'r' && asciiOf(l, i, j - 1) != "er") {
        c = cost(i, j - 1, false);
        erhua = c != 0;
      }
      if (c && best[i] + c < best[j]) {
        best[j] = best[i] + c;
        from[j] = {i, erhua};
      }
    }
  }
  if (best[n] >= kInf) return {};
  std::vector<std::pair<std::size_t, bool>> ends;
  for (std::size_t j = n; j > 0; j = from[j].first) ends.push_back({j, from[j].second});
  std::reverse(ends.begin(), ends.end());
  return ends;
}

}  // namespace

namespace {

class Analyser {
 public:
  Analyser(const Lexicon& lex, LatinWords latin, Frontend::Services& services)
      : lex_(lex), sv_(services), latin_(latin) {}

  Utterance run(std::string_view utf8, bool inHanDocument) {
    const std::vector<Char> chars = normaliseWidth(decodeUtf8(utf8));
    pinyinOnly_ = !inHanDocument && std::none_of(chars.begin(), chars.end(), [](const Char& c) { return isHan(c.cp); });
    std::size_t i = 0;
    while (i < chars.size()) {
      const char32_t cp = chars[i].cp;
      if (isHan(cp)) {
        std::size_t j = i;
        while (j < chars.size() && isHan(chars[j].cp)) ++j;
        hanRun({chars.begin() + i, chars.begin() + j}, false);
        i = j;
      } else if (isLatinLetter(cp) && !(cp >= 0x0300 && cp <= 0x036F)) {
        i = latinWord(chars, i);
      } else if (isDigit(cp)) {
        i = number(chars, i);
      } else if (Pause p = pauseFor(cp); p != Pause::None) {
        // "..." and "……" are one long pause.
        if (cp == '.' && i + 2 < chars.size() && chars[i + 1].cp == '.' && chars[i + 2].cp == '.') {
          b_.pause(Pause::Long);
          while (i < chars.size() && chars[i].cp == '.') ++i;
          continue;
        }
        b_.pause(p);
        ++i;
      } else if (isQuietPunctuation(cp)) {
        ++i;
      } else {
        b_.warn(chars[i], "skipped " + quoted(std::u32string(1, cp)) + " (not Mandarin text)");
        ++i;
      }
    }
    applyToneSandhi(b_.out.syllables);
    return std::move(b_.out);
  }

 private:
  // -- Han ------------------------------------------------------------------------------
  void hanRun(std::vector<Char> run, bool numeral) {
    std::u32string cps;
    for (const Char& c : run) cps += c.cp;
    // The iteration marks 々 and 〻 repeat the character before them (人々 = 人人), and read as it.
    for (std::size_t k = 1; k < cps.size(); ++k)
      if (cps[k] == 0x3005 || cps[k] == 0x303B) cps[k] = cps[k - 1];
    if (std::any_of(cps.begin(), cps.end(), [&](char32_t c) { return lex_.isTraditionalOnly(c); })) {
      cps = simplify(cps);
    }
    // UTF-8 of the run, with the byte offset of each character.
    std::string utf8;
    std::vector<std::size_t> offset;
    for (char32_t c : cps) {
      offset.push_back(utf8.size());
      appendUtf8(utf8, c);
    }
    offset.push_back(utf8.size());
    const std::size_t n = cps.size();
    const std::vector<bool> icuBoundary = wordBoundaries(cps);

    // Maximum-probability segmentation over lexicon words.
    const double logTotal = std::log(lex_.totalFrequency());
    constexpr double kUnknown = -40, kCrossPenalty = 4, kIcuWordBonus = 1;
    std::vector<double> best(n + 1, -std::numeric_limits<double>::infinity());
    std::vector<std::size_t> from(n + 1, 0);
    best[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(best[i])) continue;
      const std::size_t maxLen = std::min<std::size_t>(static_cast<std::size_t>(lex_.maxWordChars()), n - i);
      for (std::size_t len = 1; len <= maxLen; ++len) {
        auto e = lex_.find(std::string_view(utf8).substr(offset[i], offset[i + len] - offset[i]));
        double score;
        if (e) {
          score = std::log(e->frequency + 1.0) - logTotal;
          int crossings = 0;
          for (std::size_t k = i + 1; k < i + len; ++k) crossings += icuBoundary[k];
          score -= kCrossPenalty * crossings;
          if (icuBoundary[i] && icuBoundary[i + len] && crossings == 0 && len > 1) score += kIcuWordBonus;
        } else if (len == 1) {
          score = kUnknown;
        } else {
          continue;
        }
        if (best[i] + score > best[i + len]) {
          best[i + len] = best[i] + score;
          from[i + len] = i;
        }
      }
    }
    std::vector<std::pair<std::size_t, std::size_t>> words;
    for (std::size_t j = n; j > 0; j = from[j]) words.push_back({from[j], j});
    std::reverse(words.begin(), words.end());

    for (auto [a, z] : words) {
      auto e = lex_.find(std::string_view(utf8).substr(offset[a], offset[z] - offset[a]));
      if (!e) {
        b_.warn(run[a], "skipped " + quoted(cps.substr(a, 1)) + " (no reading known)");
        continue;
      }
      const int word = b_.nextWord++;
      const std::size_t syllables = e->readings.size();
      std::size_t c = a;
      for (std::size_t k = 0; k < syllables && c < z; ++k) {
        Syllable s = *unpackReading(e->readings[k]);
        // An r-coloured syllable covers two characters (X儿) when the word has fewer syllables.
        const std::size_t width = (s.erhua && z - c > syllables - k) ? 2 : 1;
        Spoken sp;
        sp.syllable = s;
        sp.light = isLightReading(e->readings[k]);
        sp.text = encodeUtf8(cps.substr(c, width));
        sp.line = run[c].line;
        sp.column = run[c].column;
        sp.word = word;
        sp.numeral = numeral;
        c += width;
        push(std::move(sp), z - a == 1, a > 0);
      }
      lastWordChars_ = z - a;
    }
    lastWordChars_ = 0;
  }

  // Context rules for single-character words that the lexicon cannot settle.
  void push(Spoken sp, bool singleCharWord, bool afterHanInRun) {
    auto& list = b_.out.syllables;
    if (singleCharWord && afterHanInRun && !list.empty()) {
      if (sp.text == "儿") {  // a lone 儿 after another word colours it: 玩儿, 花儿
        Spoken& prev = list.back();
        if (!prev.syllable.erhua && prev.syllable.final != Final::ER) {
          prev.syllable.erhua = true;
          prev.text += sp.text;
          return;
        }
      }
      // Structural particles: 慢慢地 (adverbial), 跑得快 (complement), 看着 (durative).
      if ((sp.text == "地" && lastWordChars_ >= 2) || sp.text == "得" || sp.text == "着") {
        sp.syllable = Syllable{sp.text == "着" ? Initial::ZH : Initial::D, Final::E, 5, false};
      }
      // 以 X 为 Y, "take X as Y": 为 is wéi (以服务为本), not the preposition wèi
      if (sp.text == "为" && followsLoneYi(list)) sp.syllable.tone = 2;
    }
    list.push_back(std::move(sp));
  }

  // A word 以 (not 可以, 所以) among the last few syllables of the phrase.
  static bool followsLoneYi(const std::vector<Spoken>& list) {
    for (std::size_t back = 1; back <= 8 && back <= list.size(); ++back) {
      const std::size_t k = list.size() - back;
      if (list[k].pauseAfter != Pause::None) return false;
      const bool alone =
          (k == 0 || list[k - 1].word != list[k].word) && (k + 1 == list.size() || list[k + 1].word != list[k].word);
      if (list[k].text == "以" && alone) return true;
      if (list[k].text == "为") return false;
    }
    return false;
  }

  std::u32string simplify(const std::u32string& cps) {
    std::u32string out;
    forEachCodePoint(sv_.toSimplified(encodeUtf8(cps)), [&](char32_t c, std::string_view) { out += c; });
    return out.size() == cps.size() ? out : cps;  // keep positions aligned
  }

  // icuBoundary[k] is true when ICU puts a word boundary before character k.
  std::vector<bool> wordBoundaries(const std::u32string& cps) {
    std::vector<bool> boundary(cps.size() + 1, false);
    boundary[0] = boundary[cps.size()] = true;
    if (cps.size() < 2) return boundary;
    if (!sv_.wordBreaker) {
      UErrorCode status = U_ZERO_ERROR;
      sv_.wordBreaker.reset(icu::BreakIterator::createWordInstance(icu::Locale("zh"), status));
      if (U_FAILURE(status)) sv_.wordBreaker.reset();
    }
    if (!sv_.wordBreaker) return boundary;
    icu::UnicodeString u;
    std::vector<std::size_t> charAt;  // UTF-16 index → character index
    for (std::size_t k = 0; k < cps.size(); ++k) {
      charAt.resize(static_cast<std::size_t>(u.length()) + 1, k);
      u.append(static_cast<UChar32>(cps[k]));
    }
    charAt.resize(static_cast<std::size_t>(u.length()) + 1, cps.size());
    sv_.wordBreaker->setText(u);
    for (int32_t p = sv_.wordBreaker->first(); p != icu::BreakIterator::DONE; p = sv_.wordBreaker->next())
      boundary[charAt[static_cast<std::size_t>(p)]] = true;
    return boundary;
  }

  // -- numbers --------------------------------------------------------------------------
  std::size_t number(const std::vector<Char>& chars, std::size_t i) {
    std::size_t j = i;
    std::string digits;
    while (j < chars.size() &&
           (isDigit(chars[j].cp) || (chars[j].cp == ',' && j + 3 < chars.size() && isDigit(chars[j + 1].cp) &&
                                     isDigit(chars[j + 3].cp) && !digits.empty()))) {
      if (chars[j].cp != ',') digits += static_cast<char>(chars[j].cp);
      ++j;
    }
    std::string fraction;
    if (j + 1 < chars.size() && chars[j].cp == '.' && isDigit(chars[j + 1].cp)) {
      ++j;
      while (j < chars.size() && isDigit(chars[j].cp)) fraction += static_cast<char>(chars[j++].cp);
    }
    const bool percent = j < chars.size() && chars[j].cp == '%';
    const bool year = fraction.empty() && !percent && digits.size() >= 2 && digits.size() <= 4 && j < chars.size() &&
                      chars[j].cp == U'年';
    const bool afterOrdinal = i > 0 && chars[i - 1].cp == U'第';
    std::u32string spoken;
    if (digits.size() > 15 || (digits.size() > 1 && digits[0] == '0' && fraction.empty())) {
      static const std::u32string kDigits = U"〇一二三四五六七八九";
      for (char d : digits) spoken += kDigits[static_cast<std::size_t>(d - '0')];
    } else {
      const char* rules = year                                             ? "%spellout-numbering-year"
                          : (afterOrdinal || percent || !fraction.empty()) ? "%spellout-cardinal"
                                                                           : "%spellout-cardinal-alternate2";
      // A bare 2 that counts nothing is 二, not 两.
      if (digits == "2" && fraction.empty() && !(j < chars.size() && isHan(chars[j].cp))) rules = "%spellout-cardinal";
      spoken = spell(digits, rules);
      // The fraction is read digit by digit (3.14 三点一四), from its digits: no precision is lost.
      if (!fraction.empty()) {
        static const std::u32string kDigits = U"零一二三四五六七八九";
        spoken += U"点";
        for (char d : fraction) spoken += kDigits[static_cast<std::size_t>(d - '0')];
      }
      if (percent) spoken = U"百分之" + spoken;
    }
    // A minus sign before the number, not between two words or numbers (-5度 负五度, but 3-5 三五)
    if (i > 0 && (chars[i - 1].cp == '-' || chars[i - 1].cp == 0x2212) &&
        (i == 1 || !(isDigit(chars[i - 2].cp) || isLatinLetter(chars[i - 2].cp) || isHan(chars[i - 2].cp))))
      spoken = U"负" + spoken;
    if (percent) ++j;
    std::vector<Char> run;
    for (char32_t c : spoken) run.push_back({c, chars[i].line, chars[i].column});
    if (!run.empty()) hanRun(std::move(run), true);
    return j;
  }

  std::u32string spell(const std::string& value, const char* ruleSet) {
    UErrorCode status = U_ZERO_ERROR;
    if (!sv_.spellout) {
      sv_.spellout = std::make_unique<icu::RuleBasedNumberFormat>(icu::URBNF_SPELLOUT, icu::Locale("zh"), status);
      if (U_FAILURE(status)) sv_.spellout.reset();
    }
    std::u32string out;
    if (!sv_.spellout) return out;
    icu::UnicodeString text;
    icu::FieldPosition pos;
    status = U_ZERO_ERROR;
    sv_.spellout->format(static_cast<int64_t>(std::stoll(value)), icu::UnicodeString(ruleSet), text, pos, status);
    if (U_FAILURE(status)) return out;
    for (int32_t k = 0; k < text.length(); k = text.moveIndex32(k, 1)) out += static_cast<char32_t>(text.char32At(k));
    return out;
  }

  // -- Latin / pinyin ---------------------------------------------------------------------
  std::size_t latinWord(const std::vector<Char>& chars, std::size_t i) {
    std::size_t j = i;
    std::u32string cps;
    std::vector<int> cols;
    bool lastWasLetter = false;
    while (j < chars.size()) {
      char32_t c = chars[j].cp;
      bool take = false;
      if (isLatinLetter(c))
        take = true, lastWasLetter = true;
      else if (isDigit(c) && lastWasLetter && c <= '5')
        take = true, lastWasLetter = false;
      else if ((c == '\'' || c == 0x2019 || c == '-') && j + 1 < chars.size() && isLatinLetter(chars[j + 1].cp))
        take = true, lastWasLetter = false;
      else if (c == ':' && !cps.empty() && (cps.back() == 'u' || cps.back() == 'U'))
        take = true;
      if (!take) break;
      cps += c == '-' ? U'\'' : c;
      cols.push_back(chars[j].column);
      ++j;
    }
    const Char& first = chars[i];
    word_ = {cps, cols, first.line};
    std::basic_string<detail::PinyinLetter> letters;
    std::size_t bad = 0;
    if (!detail::toPinyinLetters(cps, cols, letters, &bad)) {
      notPinyin(first, cps, "it contains " + quoted(cps.substr(bad, 1)));
      return j;
    }
    // Pieces end at apostrophes and tone digits.
    std::vector<PinyinPiece> pieces(1);
    for (std::size_t k = 0; k < letters.size(); ++k) {
      const auto& l = letters[k];
      if (l.letter == '\'') {
        if (!pieces.back().letters.empty()) pieces.emplace_back();
      } else if (l.letter >= '0' && l.letter <= '9') {
        pieces.back().digitTone = l.letter == '0' ? 5 : l.letter - '0';
        // hua1r: an r after the tone number that cannot start a syllable is erhua.
        if (k + 1 < letters.size() && letters[k + 1].letter == 'r' &&
            (k + 2 >= letters.size() || !std::isalpha(static_cast<unsigned char>(letters[k + 2].letter)) ||
             std::string_view("aeiou").find(letters[k + 2].letter) == std::string_view::npos)) {
          pieces.back().erhuaAfterDigit = true;
          ++k;
        }
        pieces.emplace_back();
      } else {
        pieces.back().letters.push_back(l);
      }
    }
    if (pieces.back().letters.empty() && pieces.size() > 1) pieces.pop_back();

    std::vector<Spoken> syllables;
    bool toned = false;  // some syllable has a tone mark or number
    for (const PinyinPiece& piece : pieces) {
      if (piece.letters.empty()) continue;
      const std::string ascii = asciiOf(piece.letters, 0, piece.letters.size());
      Char at{0, first.line, piece.letters.front().column};
      // A lone r (CC-CEDICT writes 花儿 as hua1 r5) colours the syllable before it.
      if (ascii == "r") {
        if (!syllables.empty())
          syllables.back().syllable.erhua = true;
        else if (!b_.out.syllables.empty())
          b_.out.syllables.back().syllable.erhua = true;
        else
          notPinyin(at, U"r", "an erhua r needs a syllable before it", false);
        continue;
      }
      auto ends = segmentLetters(piece.letters);
      if (ends.empty()) {
        std::u32string word;
        for (auto& l : piece.letters)
          word += static_cast<char32_t>(l.letter == 'v'   ? U'ü'
                                        : l.letter == 'E' ? U'ê'
                                                          : static_cast<char32_t>(l.letter));
        std::string why;
        parseSyllable(encodeUtf8(word), &why);
        notPinyin(at, word, why.empty() ? "not a pinyin syllable" : why);
        return j;
      }
      std::size_t start = 0;
      for (std::size_t e = 0; e < ends.size(); ++e) {
        auto [end, erhua] = ends[e];
        const std::size_t letterEnd = erhua ? end - 1 : end;
        auto base = lookupSpelling(asciiOf(piece.letters, start, letterEnd));
        int tone = 0;
        for (std::size_t k = start; k < end; ++k) {
          if (piece.letters[k].toneMark == 0) continue;
          if (tone != 0) {
            notPinyin({0, first.line, piece.letters[k].column}, cps, "two tone marks in one syllable");
            return j;
          }
          tone = piece.letters[k].toneMark;
        }
        const bool last = e + 1 == ends.size();
        if (last && piece.digitTone) {
          if (tone) {
            notPinyin(at, cps, "both a tone mark and a tone number");
            return j;
          }
          tone = piece.digitTone;
        }
        toned |= tone != 0;
        Spoken sp;
        sp.syllable = Syllable{base->initial, base->final, static_cast<std::uint8_t>(tone ? tone : 5),
                               erhua || (last && piece.erhuaAfterDigit)};
        for (std::size_t k = start; k < end; ++k) sp.text += piece.letters[k].letter;
        sp.line = first.line;
        sp.column = piece.letters[start].column;
        syllables.push_back(std::move(sp));
        start = end;
      }
    }
    // In Han text, a Latin word without any tone is a word of another language that happens to
    // spell pinyin (china, mama, bus): pinyin among Han characters must carry its tones.
    if (!pinyinOnly_ && !toned && !syllables.empty()) {
      notPinyin(first, cps, "toneless Latin among Han characters is a word, not pinyin; write pinyin with its tones");
      return j;
    }
    const int word = b_.nextWord++;
    for (auto& s : syllables) {
      s.word = word;
      b_.out.syllables.push_back(std::move(s));
    }
    return j;
  }

  // A Latin word that is not pinyin: an error in pinyin text; in Han text (where it is most
  // likely a name or an abbreviation) skipped with a warning, or spelled (LatinWords::Spell).
  void notPinyin(const Char& at, std::u32string_view word, const std::string& why, bool wholeWord = true) {
    if (pinyinOnly_) throw InputError(at.line, at.column, "unknown syllable " + quoted(word) + ": " + why);
    if (latin_ == LatinWords::Spell && wholeWord) return spellWord();
    b_.warn(at, "skipped Latin word " + quoted(word) + " (" + why + ")");
  }

  // The current Latin word letter by letter, each letter a word of its own (its Mandarin name
  // from the lexicon's letter entries, A: ei1), a digit as its Han numeral.
  // A letter with a diacritic, or one the Latin alphabet's 26 spell (ß, ø, æ), is spelled as
  // the plain letters ICU's Latin-ASCII gives (é as E, ß as S S), with a warning that says so;
  // a letter with no such reading is skipped with a warning. Apostrophes and hyphens are no
  // letters and are passed over.
  void spellWord() {
    for (std::size_t k = 0; k < word_.cps.size(); ++k) {
      const char32_t c = word_.cps[k];
      const Char at{0, word_.line, word_.cols[k]};
      if ((c < 0x80 && std::isalnum(static_cast<int>(c))) || !u_isalpha(static_cast<UChar32>(c))) {
        spellLetter(c, at, c);
        continue;
      }
      const std::u32string plain = plainLetters(c);
      if (plain.empty()) {
        b_.warn(at, "skipped " + quoted(word_.cps.substr(k, 1)) + " (no letter name known)");
        continue;
      }
      b_.warn(at, "spelled " + quoted(word_.cps.substr(k, 1)) + " as " + quoted(plain));
      for (char32_t p : plain) spellLetter(p, at, c);
    }
  }

  // The ASCII letters ICU's Latin-ASCII transliterates a letter to (nothing when it has none).
  std::u32string plainLetters(char32_t c) {
    UErrorCode status = U_ZERO_ERROR;
    if (!sv_.toAscii) {
      sv_.toAscii.reset(icu::Transliterator::createInstance("Latin-ASCII", UTRANS_FORWARD, status));
      if (U_FAILURE(status)) sv_.toAscii.reset();
    }
    if (!sv_.toAscii) return {};
    icu::UnicodeString text(static_cast<UChar32>(c));
    sv_.toAscii->transliterate(text);
    std::u32string out;
    for (int32_t i = 0; i < text.length(); i = text.moveIndex32(i, 1)) {
      const UChar32 p = text.char32At(i);
      if (p >= 0x80 || !std::isalpha(static_cast<int>(p))) return {};
      out += static_cast<char32_t>(p);
    }
    return out;
  }

  // One letter (A–Z, a digit) as a word of its own: its Mandarin name from the lexicon's letter
  // entries (A: ei1), a digit as its Han numeral; `written` is the character it stands for.
  void spellLetter(char32_t letter, const Char& at, char32_t written) {
    static constexpr std::u32string_view kDigits = U"零一二三四五六七八九";
    std::u32string key;
    if (letter < 0x80 && std::isalpha(static_cast<int>(letter)))
      key = static_cast<char32_t>(std::toupper(static_cast<int>(letter)));
    else if (letter >= '0' && letter <= '9')
      key = kDigits[letter - '0'];
    else
      return;  // apostrophes, hyphens
    auto e = lex_.find(encodeUtf8(key));
    if (!e) {
      b_.warn(at, "skipped " + quoted(std::u32string(1, written)) + " (no letter name known)");
      return;
    }
    const int word = b_.nextWord++;
    for (PackedReading r : e->readings) {
      Spoken sp;
      sp.syllable = *unpackReading(r);
      sp.light = isLightReading(r);
      sp.text = encodeUtf8(std::u32string(1, written));
      sp.line = at.line;
      sp.column = at.column;
      sp.word = word;
      b_.out.syllables.push_back(std::move(sp));
    }
  }

  struct LatinWord {
    std::u32string cps;
    std::vector<int> cols;
    int line = 1;
  };

  const Lexicon& lex_;
  Frontend::Services& sv_;
  LatinWords latin_;
  LatinWord word_;  // the Latin word being read
  Builder b_;
  bool pinyinOnly_ = false;
  std::size_t lastWordChars_ = 0;
};

}  // namespace

Utterance Frontend::analyse(std::string_view utf8, bool inHanDocument) const {
  return Analyser(lexicon_, latin_, *services_).run(utf8, inHanDocument);
}

std::string formatPinyin(const std::vector<Spoken>& syllables, ToneKind kind) {
  std::string out;
  for (std::size_t i = 0; i < syllables.size(); ++i) {
    Syllable s = syllables[i].syllable;
    s.tone = toneOf(syllables[i], kind);
    if (i > 0) out += ' ';
    out += toNumbered(s, true);
    out += pausePunctuation(syllables[i].pauseAfter);
  }
  return out;
}

std::string spokenPinyin(const Spoken& spoken) {
  Syllable s = spoken.syllable;
  s.tone = spoken.surfaceTone;
  return toNumbered(s, true);
}

std::string_view pausePunctuation(Pause pause) {
  switch (pause) {
    case Pause::Short:
    case Pause::Comma: return ",";
    case Pause::Clause: return ";";
    case Pause::Sentence: return ".";
    case Pause::Long: return "...";
    default: return "";
  }
}

std::string pinyinDocument(const Frontend& frontend, std::string_view text, ToneKind kind,
                           std::vector<Warning>& warnings) {
  bool hanDocument = false;
  forEachCodePoint(text, [&](char32_t cp, std::string_view) { hanDocument = hanDocument || isHan(cp); });
  std::string out;
  std::size_t pos = 0;
  int line = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    const bool last = nl == std::string_view::npos;
    if (last) nl = text.size();
    ++line;
    const std::string_view row = text.substr(pos, nl - pos);
    if (last && row.empty() && line > 1) break;
    try {
      Utterance u = frontend.analyse(row, hanDocument);
      for (auto& w : u.warnings) w.line = line, warnings.push_back(w);
      out += formatPinyin(u.syllables, kind);
      out += '\n';
    } catch (const InputError& e) {
      throw InputError(line, e.column(), e.message());
    }
    if (last) break;
    pos = nl + 1;
  }
  return out;
}

}  // namespace kouxing::frontend
