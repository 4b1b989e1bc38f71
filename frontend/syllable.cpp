// Mandarin syllable inventory and pinyin spelling rules.
// Source of the inventory: the standard Hanyu Pinyin syllable table (普通话音节表), every legal
// initial + final combination, plus the interjections ê, m, n, ng, hm, hng (MODELS.md §4.2–4.3).
#include "frontend/syllable.h"

#include <unicode/normalizer2.h>
#include <unicode/uchar.h>
#include <unicode/unistr.h>

#include <algorithm>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace kouxing::frontend {
namespace {

constexpr std::array<std::string_view, kInitialCount> kInitialNames = {
    "", "b", "p", "m", "f", "d", "t", "n", "l", "g", "k", "h", "j", "q", "x", "zh", "ch", "sh", "r", "z", "c", "s"};

// ASCII names of finals as used internally: v = ü, eh = ê.
constexpr std::array<std::string_view, kFinalCount> kFinalAscii = {
    "a",   "o",   "e",   "eh",  "er",   "ai",   "ei", "ao",   "ou",  "an",   "en", "ang", "eng", "ong",
    "i",   "ia",  "ie",  "iao", "iou",  "ian",  "in", "iang", "ing", "iong", "io", "u",   "ua",  "uo",
    "uai", "uei", "uan", "uen", "uang", "ueng", "v",  "ve",   "van", "vn",   "m",  "n",   "ng"};

constexpr std::array<std::string_view, kFinalCount> kFinalNames = {
    "a",   "o",   "e",   "ê",   "er",   "ai",   "ei", "ao",   "ou",  "an",   "en", "ang", "eng", "ong",
    "i",   "ia",  "ie",  "iao", "iou",  "ian",  "in", "iang", "ing", "iong", "io", "u",   "ua",  "uo",
    "uai", "uei", "uan", "uen", "uang", "ueng", "ü",  "üe",   "üan", "ün",   "m",  "n",   "ng"};

// The legal syllables, spelled in ASCII pinyin (v = ü), one row per initial.
constexpr std::array<std::string_view, kInitialCount> kTable = {
    // zero initial
    "a o e eh er ai ei ao ou an en ang eng "
    "yi ya ye yao you yan yin yang ying yong yo "
    "wu wa wo wai wei wan wen wang weng yu yue yuan yun m n ng",
    "ba bo bai bei bao ban ben bang beng bi bie biao bian bin bing bu",             // b
    "pa po pai pei pao pou pan pen pang peng pi pie piao pian pin ping pu",         // p
    "ma mo me mai mei mao mou man men mang meng mi mie miao miu mian min ming mu",  // m
    "fa fo fei fou fan fen fang feng fu",                                           // f
    "da de dai dei dao dou dan den dang deng dong di dia die diao diu dian ding "
    "du duo dui duan dun",                                                                 // d
    "ta te tai tei tao tou tan tang teng tong ti tie tiao tian ting tu tuo tui tuan tun",  // t
    "na ne nai nei nao nou nan nen nang neng nong ni nie niao niu nian nin niang ning "
    "nu nuo nuan nv nve",  // n
    "la lo le lai lei lao lou lan lang leng long li lia lie liao liu lian lin liang ling "
    "lu luo luan lun lv lve",                                                                  // l
    "ga ge gai gei gao gou gan gen gang geng gong gu gua guo guai gui guan gun guang",         // g
    "ka ke kai kei kao kou kan ken kang keng kong ku kua kuo kuai kui kuan kun kuang",         // k
    "ha he hai hei hao hou han hen hang heng hong hu hua huo huai hui huan hun huang hm hng",  // h
    "ji jia jie jiao jiu jian jin jiang jing jiong ju jue juan jun",                           // j
    "qi qia qie qiao qiu qian qin qiang qing qiong qu que quan qun",                           // q
    "xi xia xie xiao xiu xian xin xiang xing xiong xu xue xuan xun",                           // x
    "zha zhe zhi zhai zhei zhao zhou zhan zhen zhang zheng zhong zhu zhua zhuo zhuai zhui "
    "zhuan zhun zhuang",  // zh
    "cha che chi chai chao chou chan chen chang cheng chong chu chua chuo chuai chui chuan "
    "chun chuang",  // ch
    "sha she shi shai shei shao shou shan shen shang sheng shu shua shuo shuai shui shuan "
    "shun shuang",                                                          // sh
    "re ri rao rou ran ren rang reng rong ru rua ruo rui ruan run",         // r
    "za ze zi zai zei zao zou zan zen zang zeng zong zu zuo zui zuan zun",  // z
    "ca ce ci cai cao cou can cen cang ceng cong cu cuo cui cuan cun",      // c
    "sa se si sai sao sou san sen sang seng song su suo sui suan sun",      // s
};

std::optional<Final> finalFromAscii(std::string_view s) {
  for (int i = 0; i < kFinalCount; ++i)
    if (kFinalAscii[i] == s) return static_cast<Final>(i);
  return std::nullopt;
}

bool inRow(Final f, Final first, Final last) { return f >= first && f <= last; }
bool isIRow(Final f) { return inRow(f, Final::I, Final::IO); }
bool isURow(Final f) { return inRow(f, Final::U, Final::UENG); }
bool isVRow(Final f) { return inRow(f, Final::V, Final::VN); }
bool isSyllabicNasal(Final f) { return inRow(f, Final::M, Final::NG); }

struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

struct Tables {
  std::vector<SyllableBase> inventory;
  std::array<std::array<std::int16_t, kFinalCount>, kInitialCount> index{};
  // Every accepted spelling, alternatives included, so that a lookup is one hash probe
  // (run-together pinyin probes many substrings that are no syllable at all).
  std::unordered_map<std::string, SyllableBase, StringHash, std::equal_to<>> bySpelling;
};

const Tables& tables() {
  static const Tables built = [] {
    Tables t;
    for (auto& row : t.index) row.fill(-1);
    for (int ini = 0; ini < kInitialCount; ++ini) {
      std::string_view row = kTable[ini];
      std::size_t pos = 0;
      while (pos < row.size()) {
        std::size_t end = row.find(' ', pos);
        if (end == std::string_view::npos) end = row.size();
        std::string_view spelling = row.substr(pos, end - pos);
        pos = end + 1;
        if (spelling.empty()) continue;
        auto base = decomposeSpelling(spelling);
        // A table row that does not decompose is a bug in the table above; fail loudly at start.
        if (!base || static_cast<int>(base->initial) != ini) std::abort();
        t.index[ini][static_cast<int>(base->final)] = static_cast<std::int16_t>(t.inventory.size());
        t.inventory.push_back(*base);
      }
    }
    for (const auto& b : t.inventory) {
      const std::string canonical = spell(b.initial, b.final, true);
      t.bySpelling.emplace(canonical, b);
      // Alternatives that decomposeSpelling accepts: jv for ju, yv for yu, lue for lüe.
      std::string alt = canonical;
      if (const auto u = alt.find('u');
          u == 1 && (alt[0] == 'j' || alt[0] == 'q' || alt[0] == 'x' || alt[0] == 'y') && isVRow(b.final)) {
        alt[1] = 'v';
        t.bySpelling.emplace(alt, b);
      }
      if ((b.initial == Initial::L || b.initial == Initial::N) && b.final == Final::VE)
        t.bySpelling.emplace(std::string(1, alt[0]) + "ue", b);
    }
    return t;
  }();
  return built;
}

}  // namespace

std::string_view initialName(Initial initial) { return kInitialNames[static_cast<int>(initial)]; }
std::string_view finalName(Final final) { return kFinalNames[static_cast<int>(final)]; }

bool isLegal(Initial initial, Final final) { return baseIndex(initial, final) >= 0; }

int baseIndex(Initial initial, Final final) {
  if (initial >= Initial::Count || final >= Final::Count) return -1;
  return tables().index[static_cast<int>(initial)][static_cast<int>(final)];
}

std::span<const SyllableBase> syllableInventory() { return tables().inventory; }

std::string illegalReason(Initial initial, Final final) {
  if (isLegal(initial, final)) return {};
  const std::string ini(initialName(initial));
  switch (initial) {
    case Initial::J:
    case Initial::Q:
    case Initial::X:
      if (!isIRow(final) && !isVRow(final)) return "j, q, x combine only with i and ü finals";
      break;
    case Initial::G:
    case Initial::K:
    case Initial::H:
      if (isIRow(final) || isVRow(final)) return "g, k, h never precede i or ü";
      break;
    case Initial::Z:
    case Initial::C:
    case Initial::S:
    case Initial::ZH:
    case Initial::CH:
    case Initial::SH:
    case Initial::R:
      if ((isIRow(final) && final != Final::I) || isVRow(final))
        return "z, c, s, zh, ch, sh, r never precede the medials i or ü";
      break;
    case Initial::B:
    case Initial::P:
    case Initial::M:
    case Initial::F:
      if (isVRow(final)) return "b, p, m, f never precede ü";
      if (isURow(final) && final != Final::U) return "b, p, m, f never precede the medial u";
      break;
    case Initial::D:
    case Initial::T:
      if (isVRow(final)) return "d, t never precede ü";
      break;
    default: break;
  }
  if (isSyllabicNasal(final)) return "the syllabic nasals m, n, ng stand alone (or after h)";
  if (final == Final::ER && initial != Initial::None) return "er takes no initial";
  if (final == Final::EH && initial != Initial::None) return "ê takes no initial";
  if (initial == Initial::None) return "not a syllable of Mandarin";
  return ini + " + " + std::string(finalName(final)) + " is not a syllable of Mandarin";
}

std::string spell(Initial initial, Final final, bool uAsV) {
  std::string f(kFinalAscii[static_cast<int>(final)]);
  std::string out;
  // Appending to a std::string built from the prefix (rather than "y" + f) also keeps
  // GCC 12's -Wrestrict false positive (PR 105329) away.
  auto prefixed = [&f](std::string_view prefix, std::size_t drop) {
    std::string s(prefix);
    s.append(std::string_view(f).substr(drop));
    return s;
  };
  if (initial == Initial::None) {
    if (final == Final::EH) return "ê";
    if (isIRow(final)) {
      const bool keepI = final == Final::I || final == Final::IN || final == Final::ING;
      out = prefixed("y", keepI ? 0 : 1);
    } else if (isURow(final)) {
      out = final == Final::U ? std::string("wu") : prefixed("w", 1);
    } else if (isVRow(final)) {
      out = prefixed("yu", 1);
    } else {
      out = f;
    }
    return out;  // no ü remains after y
  }
  if (final == Final::IOU)
    f = "iu";
  else if (final == Final::UEI)
    f = "ui";
  else if (final == Final::UEN)
    f = "un";
  if (isVRow(final) && (initial == Initial::J || initial == Initial::Q || initial == Initial::X)) {
    f[0] = 'u';
  }
  out = initialName(initial);
  out += f;
  if (!uAsV) {
    std::size_t v = out.find('v');
    if (v != std::string::npos) out.replace(v, 1, "ü");
  }
  return out;
}

std::optional<SyllableBase> decomposeSpelling(std::string_view s) {
  if (s.empty()) return std::nullopt;
  // Interjections first: m, n, ng, hm, hng, ê.
  if (s == "m") return SyllableBase{Initial::None, Final::M};
  if (s == "n") return SyllableBase{Initial::None, Final::N};
  if (s == "ng") return SyllableBase{Initial::None, Final::NG};
  if (s == "hm") return SyllableBase{Initial::H, Final::M};
  if (s == "hng") return SyllableBase{Initial::H, Final::NG};
  if (s == "eh" || s == "E") return SyllableBase{Initial::None, Final::EH};

  Initial initial = Initial::None;
  std::string rest;
  auto starts = [&](std::string_view p) { return s.substr(0, p.size()) == p; };
  if (starts("zh") || starts("ch") || starts("sh")) {
    initial = s[0] == 'z' ? Initial::ZH : s[0] == 'c' ? Initial::CH : Initial::SH;
    rest = s.substr(2);
  } else {
    static constexpr std::string_view kOneLetter = "bpmfdtnlgkhjqxrzcs";
    std::size_t k = kOneLetter.find(s[0]);
    if (k != std::string_view::npos) {
      static constexpr std::array<Initial, 18> kInit = {
          Initial::B, Initial::P, Initial::M, Initial::F, Initial::D, Initial::T, Initial::N, Initial::L, Initial::G,
          Initial::K, Initial::H, Initial::J, Initial::Q, Initial::X, Initial::R, Initial::Z, Initial::C, Initial::S};
      initial = kInit[k];
      rest = s.substr(1);
    } else if (s[0] == 'y') {
      // y-spellings of the i and ü rows.
      std::string_view r = s.substr(1);
      if (r.substr(0, 1) == "u" || r.substr(0, 1) == "v")
        rest = "v" + std::string(r.substr(1));
      else if (r.substr(0, 1) == "i")
        rest = std::string(r);
      else
        rest = "i" + std::string(r);
      if (rest == "iou" || rest == "iu") rest = "iou";  // you
      if (r == "ou") rest = "iou";
      if (r == "o") rest = "io";
    } else if (s[0] == 'w') {
      std::string_view r = s.substr(1);
      rest = r.substr(0, 1) == "u" ? std::string(r) : "u" + std::string(r);
      if (r == "ei") rest = "uei";
      if (r == "en") rest = "uen";
    } else {
      rest = std::string(s);
    }
  }
  if (initial != Initial::None) {
    const bool palatal = initial == Initial::J || initial == Initial::Q || initial == Initial::X;
    if (palatal && !rest.empty() && rest[0] == 'u') rest[0] = 'v';
    if (rest == "iu")
      rest = "iou";
    else if (rest == "ui")
      rest = "uei";
    else if (rest == "un")
      rest = "uen";
    else if (rest == "vn" && !palatal)
      return std::nullopt;
    // lue / nue are common ASCII stand-ins for lüe / nüe, which have no other reading.
    if ((initial == Initial::L || initial == Initial::N) && rest == "ue") rest = "ve";
  }
  auto final = finalFromAscii(rest);
  if (!final) return std::nullopt;
  return SyllableBase{initial, *final};
}

std::optional<SyllableBase> lookupSpelling(std::string_view ascii) {
  const auto& t = tables();
  auto it = t.bySpelling.find(ascii);
  if (it != t.bySpelling.end()) return it->second;
  if (ascii == "eh" || ascii == "E") return SyllableBase{Initial::None, Final::EH};
  return std::nullopt;
}

namespace {

// Index into the ASCII spelling of the vowel that carries the tone mark.
std::size_t toneMarkPosition(const std::string& s) {
  std::size_t a = s.find('a');
  if (a != std::string::npos) return a;
  std::size_t e = s.find_first_of("eE");
  if (e != std::string::npos) return e;
  std::size_t ou = s.find("ou");
  if (ou != std::string::npos) return ou;
  std::size_t last = s.find_last_of("iouvü");
  if (last != std::string::npos) return last;
  return s.find_first_of("mn");  // m, n, ng, hm, hng
}

constexpr std::array<char32_t, 5> kCombiningTone = {0, 0x0304, 0x0301, 0x030C, 0x0300};

}  // namespace

std::string toNumbered(const Syllable& syl, bool uAsV) {
  std::string s = spell(syl.initial, syl.final, uAsV);
  s += static_cast<char>('0' + syl.tone);
  if (syl.erhua) s += 'r';
  return s;
}

std::ostream& operator<<(std::ostream& out, const Syllable& syl) { return out << toNumbered(syl); }

std::string toMarked(const Syllable& syl) {
  std::string ascii = spell(syl.initial, syl.final, true);
  if (syl.final == Final::EH) ascii = "E";
  icu::UnicodeString u;
  std::size_t mark = syl.tone >= 1 && syl.tone <= 4 ? toneMarkPosition(ascii) : std::string::npos;
  for (std::size_t i = 0; i < ascii.size(); ++i) {
    char c = ascii[i];
    if (c == 'v')
      u.append(static_cast<UChar32>(0x00FC));
    else if (c == 'E')
      u.append(static_cast<UChar32>(0x00EA));
    else
      u.append(static_cast<UChar32>(c));
    if (i == mark) u.append(static_cast<UChar32>(kCombiningTone[syl.tone]));
  }
  if (syl.erhua) u.append(static_cast<UChar32>('r'));
  UErrorCode status = U_ZERO_ERROR;
  const icu::Normalizer2* nfc = icu::Normalizer2::getNFCInstance(status);
  icu::UnicodeString composed = nfc->normalize(u, status);
  std::string out;
  (U_SUCCESS(status) ? composed : u).toUTF8String(out);
  return out;
}

namespace detail {

bool toPinyinLetters(std::span<const char32_t> cps, std::span<const int> columns, std::basic_string<PinyinLetter>& out,
                     std::size_t* bad) {
  UErrorCode status = U_ZERO_ERROR;
  const icu::Normalizer2* nfd = icu::Normalizer2::getNFDInstance(status);
  out.clear();
  for (std::size_t i = 0; i < cps.size(); ++i) {
    char32_t cp = cps[i];
    int col = columns[i];
    if (cp < 0x80) {
      char c = static_cast<char>(cp);
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
      if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '\'') {
        out.push_back({c, 0, col});
        continue;
      }
      if (c == ':' && !out.empty() && out.back().letter == 'u') {  // u: = ü
        out.back().letter = 'v';
        continue;
      }
      if (bad) *bad = i;
      return false;
    }
    if (cp == 0x2019 || cp == 0x2018) {  // typographic apostrophes
      out.push_back({'\'', 0, col});
      continue;
    }
    if (cp >= 0x0300 && cp <= 0x036F) {  // a combining mark on the previous letter (NFD input)
      if (out.empty()) {
        if (bad) *bad = i;
        return false;
      }
      PinyinLetter& prev = out.back();
      if (cp == 0x0308 && prev.letter == 'u')
        prev.letter = 'v';
      else if (cp == 0x0302 && prev.letter == 'e')
        prev.letter = 'E';
      else {
        auto tone = std::find(kCombiningTone.begin() + 1, kCombiningTone.end(), cp);
        if (tone == kCombiningTone.end() || prev.toneMark != 0) {
          if (bad) *bad = i;
          return false;
        }
        prev.toneMark = static_cast<std::uint8_t>(tone - kCombiningTone.begin());
      }
      continue;
    }
    // A precomposed letter: decompose it and lower-case the base.
    icu::UnicodeString d =
        nfd->normalize(icu::UnicodeString(static_cast<UChar32>(u_tolower(static_cast<UChar32>(cp)))), status);
    if (U_FAILURE(status) || d.length() < 2) {
      if (bad) *bad = i;
      return false;
    }
    std::vector<char32_t> parts;
    for (int32_t k = 0; k < d.length(); k = d.moveIndex32(k, 1)) parts.push_back(d.char32At(k));
    if (parts[0] >= 0x80) {
      if (bad) *bad = i;
      return false;
    }
    std::array<int, 4> cols;
    cols.fill(col);
    std::basic_string<PinyinLetter> sub;
    if (parts.size() > cols.size() ||
        !toPinyinLetters(parts, std::span<const int>(cols.data(), parts.size()), sub, nullptr)) {
      if (bad) *bad = i;
      return false;
    }
    out += sub;
  }
  return true;
}

}  // namespace detail

std::optional<Syllable> parseSyllable(std::string_view utf8, std::string* reason) {
  auto fail = [&](std::string why) -> std::optional<Syllable> {
    if (reason) *reason = std::move(why);
    return std::nullopt;
  };
  icu::UnicodeString u = icu::UnicodeString::fromUTF8(icu::StringPiece(utf8.data(), static_cast<int32_t>(utf8.size())));
  std::vector<char32_t> cps;
  std::vector<int> cols;
  for (int32_t k = 0; k < u.length(); k = u.moveIndex32(k, 1)) {
    cps.push_back(static_cast<char32_t>(u.char32At(k)));
    cols.push_back(static_cast<int>(cols.size()) + 1);
  }
  std::basic_string<detail::PinyinLetter> letters;
  std::size_t bad = 0;
  if (!detail::toPinyinLetters(cps, cols, letters, &bad)) return fail("unexpected character");
  std::string ascii;
  int tone = 0;
  bool digitSeen = false;
  for (const auto& l : letters) {
    if (l.letter >= '0' && l.letter <= '9') {
      if (tone != 0) return fail("more than one tone");
      if (l.letter > '5') return fail("tone numbers are 1 to 5 (or 0)");
      tone = l.letter == '0' ? 5 : l.letter - '0';
      digitSeen = true;
      continue;
    }
    if (l.letter == '\'') return fail("an apostrophe separates syllables");
    if (digitSeen && l.letter != 'r') return fail("the tone number goes at the end");
    if (l.toneMark) {
      if (tone != 0) return fail("more than one tone");
      tone = l.toneMark;
    }
    ascii += l.letter == 'E' ? std::string("eh") : std::string(1, l.letter);
  }
  if (tone == 0) tone = 5;
  Syllable syl;
  syl.tone = static_cast<std::uint8_t>(tone);
  if (auto b = lookupSpelling(ascii)) {
    syl.initial = b->initial;
    syl.final = b->final;
    return syl;
  }
  if (ascii.size() > 1 && ascii.back() == 'r') {
    if (auto b = lookupSpelling(ascii.substr(0, ascii.size() - 1)); b && b->final != Final::ER) {
      syl.initial = b->initial;
      syl.final = b->final;
      syl.erhua = true;
      return syl;
    }
  }
  if (auto d = decomposeSpelling(ascii)) return fail(illegalReason(d->initial, d->final));
  return fail("not a pinyin syllable");
}

}  // namespace kouxing::frontend
