// Phone track writers and readers (see track_io.h; formats in docs/formats.md).
#include "frontend/track_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "frontend/errors.h"
#include "frontend/text.h"
#include "support/json.h"

namespace kouxing::frontend {
namespace {

std::string dashIfEmpty(std::string_view s) { return s.empty() ? "-" : std::string(s); }

}  // namespace

std::string secondsText(int ms) {
  std::string s = std::to_string(ms / 1000);
  int frac = ms % 1000;
  if (frac) {
    char buf[8];
    std::snprintf(buf, sizeof buf, ".%03d", frac);
    std::string f(buf);
    while (f.back() == '0') f.pop_back();
    s += f;
  }
  return s;
}

void writeTsv(std::ostream& out, const PhoneTrack& t) {
  out << "start_ms\tend_ms\tphone\tinitial\tfinal\tsyllable\ttone\n";
  for (const auto& p : t.phones) {
    out << p.startMs << '\t' << p.endMs << '\t' << ipa(p.phone) << '\t';
    if (p.syllable < 0) {
      out << "-\t-\t-\t-\n";
      continue;
    }
    const Spoken& s = t.syllables[static_cast<std::size_t>(p.syllable)].spoken;
    out << dashIfEmpty(initialName(s.syllable.initial)) << '\t' << finalName(s.syllable.final)
        << (s.syllable.erhua ? "r" : "") << '\t' << spokenPinyin(s) << '\t' << int(s.surfaceTone) << '\n';
  }
}

void writeJson(std::ostream& out, const PhoneTrack& t) {
  support::Json doc;
  doc["duration_ms"] = t.durationMs();
  doc["syllables"] = support::Json::array();
  for (const auto& s : t.syllables)
    doc["syllables"].push_back({{"start_ms", s.startMs},
                                {"end_ms", s.endMs},
                                {"pinyin", spokenPinyin(s.spoken)},
                                {"text", s.spoken.text},
                                {"initial", initialName(s.spoken.syllable.initial)},
                                {"final", finalName(s.spoken.syllable.final)},
                                {"erhua", s.spoken.syllable.erhua},
                                {"citation_tone", int(s.spoken.syllable.tone)},
                                {"light", s.spoken.light},
                                {"written_tone", int(s.spoken.writtenTone)},
                                {"surface_tone", int(s.spoken.surfaceTone)},
                                {"word", s.spoken.word},
                                {"line", s.spoken.line},
                                {"column", s.spoken.column},
                                {"pause_after_ms", s.pauseAfterMs}});
  doc["phones"] = support::Json::array();
  for (const auto& p : t.phones)
    doc["phones"].push_back({{"start_ms", p.startMs},
                             {"end_ms", p.endMs},
                             {"phone", ipa(p.phone)},
                             {"role", roleName(p.role)},
                             {"class", phoneClassName(phoneClass(p.phone, p.role))},
                             {"syllable", p.syllable}});
  out << support::writeJson(doc);
}

void writeTextGrid(std::ostream& out, const PhoneTrack& t) {
  const std::string end = secondsText(t.durationMs());
  out << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = " << end
      << "\ntiers? <exists>\nsize = 2\nitem []:\n";
  // Syllable tier: syllables and the pauses between them, gap-free.
  std::vector<std::tuple<int, int, std::string>> syl;
  int clock = 0;
  for (const auto& s : t.syllables) {
    if (s.startMs > clock) syl.emplace_back(clock, s.startMs, "");
    syl.emplace_back(s.startMs, s.endMs, spokenPinyin(s.spoken));
    clock = s.endMs;
  }
  if (t.durationMs() > clock) syl.emplace_back(clock, t.durationMs(), "");
  auto tier = [&](int index, const char* name, const std::vector<std::tuple<int, int, std::string>>& iv) {
    out << "    item [" << index << "]:\n        class = \"IntervalTier\"\n        name = \"" << name
        << "\"\n        xmin = 0\n        xmax = " << end << "\n        intervals: size = " << iv.size() << "\n";
    for (std::size_t i = 0; i < iv.size(); ++i) {
      std::string label = std::get<2>(iv[i]);
      std::string escaped;
      for (char c : label) escaped += c == '"' ? std::string("\"\"") : std::string(1, c);
      out << "        intervals [" << i + 1 << "]:\n            xmin = " << secondsText(std::get<0>(iv[i]))
          << "\n            xmax = " << secondsText(std::get<1>(iv[i])) << "\n            text = \"" << escaped
          << "\"\n";
    }
  };
  std::vector<std::tuple<int, int, std::string>> ph;
  for (const auto& p : t.phones)
    ph.emplace_back(p.startMs, p.endMs, p.phone == Phone::Silence ? std::string() : std::string(ipa(p.phone)));
  tier(1, "syllables", syl);
  tier(2, "phones", ph);
}

void writeSyllableTable(std::ostream& out, const PhoneTrack& t) {
  out << "# kouxing syllable table: pinyin, duration_ms, pause_after_ms\n";
  for (const auto& s : t.syllables)
    out << spokenPinyin(s.spoken) << '\t' << (s.endMs - s.startMs) << '\t' << s.pauseAfterMs << '\n';
}

// ---- syllable tables ---------------------------------------------------------------------

namespace {

// A whole number of milliseconds from `least` to 9999999 (the range the message gives is the one
// taken: a duration from 1, a pause from 0).
int parseMs(const std::string& field, int line, int column, const char* what, int least) {
  const bool digits = !field.empty() && field.size() <= 7 &&
                      std::all_of(field.begin(), field.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || std::stoi(field) < least)
    throw InputError(line, column,
                     std::string(what) + " must be a whole number of milliseconds (" + std::to_string(least) +
                         " to 9999999), not '" + field + "'");
  return std::stoi(field);
}

Spoken spokenFromPinyin(const std::string& token, int line, int column) {
  std::string why;
  auto syl = parseSyllable(token, &why);
  if (!syl) throw InputError(line, column, "unknown syllable '" + token + "': " + why);
  Spoken s;
  s.syllable = *syl;
  s.writtenTone = s.surfaceTone = syl->tone;
  s.text = token;
  s.line = line;
  s.column = column;
  return s;
}

}  // namespace

std::vector<GivenSyllable> readSyllableTable(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a BOM, as TextGrids and YAML allow
  decodeUtf8(text);                                                // reject invalid UTF-8 with its position
  std::vector<GivenSyllable> out;
  int line = 0;
  std::size_t pos = 0;
  long long total = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view row = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line;
    if (std::size_t hash = row.find('#'); hash != std::string_view::npos) row = row.substr(0, hash);
    std::vector<std::pair<std::string, int>> fields;  // text, column
    std::size_t k = 0;
    while (k < row.size()) {
      while (k < row.size() && (row[k] == ' ' || row[k] == '\t' || row[k] == '\r')) ++k;
      std::size_t start = k;
      while (k < row.size() && row[k] != ' ' && row[k] != '\t' && row[k] != '\r') ++k;
      if (k > start)
        fields.emplace_back(std::string(row.substr(start, k - start)),
                            static_cast<int>(decodeUtf8(row.substr(0, start)).size()) + 1);
    }
    if (fields.empty()) continue;
    if (fields.size() < 2 || fields.size() > 3)
      throw InputError(line, fields[0].second, "a syllable table line is 'pinyin duration_ms [pause_after_ms]'");
    GivenSyllable g;
    g.spoken = spokenFromPinyin(fields[0].first, line, fields[0].second);
    g.spoken.word = static_cast<int>(out.size());
    g.durationMs = parseMs(fields[1].first, line, fields[1].second, "the duration", 1);
    if (fields.size() == 3) g.pauseAfterMs = parseMs(fields[2].first, line, fields[2].second, "the pause", 0);
    total += g.durationMs + g.pauseAfterMs;
    if (total > 24LL * 3600 * 1000) throw InputError(line, 1, "the table lasts more than 24 hours");
    out.push_back(std::move(g));
    if (nl == text.size()) break;
  }
  if (out.empty()) throw InputError(1, 1, "the syllable table has no syllables");
  return out;
}

// ---- TextGrid ----------------------------------------------------------------------------

namespace {

struct Token {
  std::string text;
  bool quoted;
  int line, column;
};

// Praat's long and short text formats carry the same values in the same order; the long one
// adds "name =" labels and "[n]:" indices. Keeping only quoted strings, numbers and <flags>
// reads both.
std::vector<Token> tokenize(const std::vector<Char>& chars) {
  std::vector<Token> out;
  std::size_t i = 0;
  bool afterEquals = false;  // what was read last on this line is a label's '='
  while (i < chars.size()) {
    char32_t c = chars[i].cp;
    const bool valueHere = afterEquals;
    if (c != ' ' && c != '\t') afterEquals = false;
    if (c == '"') {
      Token t{"", true, chars[i].line, chars[i].column};
      ++i;
      bool closed = false;
      while (i < chars.size()) {
        if (chars[i].cp == '"') {
          if (i + 1 < chars.size() && chars[i + 1].cp == '"') {
            t.text += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        appendUtf8(t.text, chars[i].cp);
        ++i;
      }
      if (!closed) throw InputError(t.line, t.column, "unterminated string");
      out.push_back(std::move(t));
    } else if (c == '[') {
      while (i < chars.size() && chars[i].cp != ']') ++i;
      ++i;
    } else if (c == '!') {  // comment to end of line (short format)
      while (i < chars.size() && chars[i].cp != '\n') ++i;
    } else if ((c >= '0' && c <= '9') || c == '-' || c == '.' || c == '<' ||
               (valueHere && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')))) {
      // a number, a <flag>, or a bare word where a value goes ("xmax = inf"): a value, so that
      // the parser says what is wrong with it
      Token t{"", false, chars[i].line, chars[i].column};
      while (i < chars.size() &&
             !(chars[i].cp == ' ' || chars[i].cp == '\n' || chars[i].cp == '\t' || chars[i].cp == '\r')) {
        appendUtf8(t.text, chars[i].cp);
        ++i;
      }
      out.push_back(std::move(t));
    } else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) {
      // a label such as "xmin =" or "intervals: size ="
      while (i < chars.size() && chars[i].cp != '=' && chars[i].cp != '\n' && chars[i].cp != '"' && chars[i].cp != '<')
        ++i;
      if (i < chars.size() && chars[i].cp == '=') {
        ++i;
        afterEquals = true;
        continue;
      }
    } else {
      ++i;
    }
  }
  return out;
}

std::string fromUtf16(std::string_view bytes, bool bigEndian) {
  if (bytes.size() % 2 != 0) throw InputError(1, 1, "invalid UTF-16 (an odd number of bytes: the text is cut short)");
  std::u32string cps;
  for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
    auto unit = [&](std::size_t k) {
      unsigned char a = static_cast<unsigned char>(bytes[k]), b = static_cast<unsigned char>(bytes[k + 1]);
      return static_cast<char32_t>(bigEndian ? (a << 8 | b) : (b << 8 | a));
    };
    char32_t u = unit(i);
    if (u >= 0xD800 && u <= 0xDBFF && i + 3 < bytes.size()) {
      char32_t lo = unit(i + 2);
      if (lo >= 0xDC00 && lo <= 0xDFFF) {
        cps += 0x10000 + ((u - 0xD800) << 10) + (lo - 0xDC00);
        i += 2;
        continue;
      }
    }
    if (u >= 0xD800 && u <= 0xDFFF) throw InputError(1, 1, "invalid UTF-16 (lone surrogate)");
    cps += u;
  }
  return encodeUtf8(cps);
}

class TokenStream {
 public:
  explicit TokenStream(std::vector<Token> t) : t_(std::move(t)) {}
  const Token& next(const char* what) {
    if (i_ >= t_.size()) {
      int line = t_.empty() ? 1 : t_.back().line, col = t_.empty() ? 1 : t_.back().column;
      throw InputError(line, col, std::string("the TextGrid ends where ") + what + " should be");
    }
    return t_[i_++];
  }
  std::string string(const char* what) {
    const Token& t = next(what);
    if (!t.quoted)
      throw InputError(t.line, t.column,
                       std::string("expected ") + what + " (a quoted string), found '" + t.text + "'");
    return t.text;
  }
  double number(const char* what) {
    const Token& t = next(what);
    char* end = nullptr;
    double v = t.quoted ? NAN : std::strtod(t.text.c_str(), &end);
    if (t.quoted || end != t.text.c_str() + t.text.size())
      throw InputError(t.line, t.column, std::string("expected ") + what + " (a number), found '" + t.text + "'");
    if (!std::isfinite(v) || std::fabs(v) > 1e7)  // a number, but no time: inf, nan, 1e+301
      throw InputError(t.line, t.column,
                       std::string(what) + " is '" + t.text + "': a time is a finite number of seconds, at most 1e7");
    last_ = t;
    return v;
  }
  const Token& last() const { return last_; }

 private:
  std::vector<Token> t_;
  std::size_t i_ = 0;
  Token last_{};
};

constexpr double kMaxTextGridSeconds = 24 * 3600;

struct Interval {
  int startMs, endMs;
  std::string label;
  int line, column;
};

struct Tier {
  std::string name;
  std::vector<Interval> intervals;
};

std::vector<Tier> parseTiers(std::string_view raw) {
  std::string converted;
  if (raw.size() >= 2 && ((raw[0] == '\xFF' && raw[1] == '\xFE') || (raw[0] == '\xFE' && raw[1] == '\xFF'))) {
    converted = fromUtf16(raw, raw[0] == '\xFE');
    raw = converted;
  } else if (raw.substr(0, 3) == "\xEF\xBB\xBF") {
    raw.remove_prefix(3);
  }
  TokenStream ts(tokenize(decodeUtf8(raw)));
  if (ts.string("the file type") != "ooTextFile") throw InputError(1, 1, "not a Praat text file (no \"ooTextFile\")");
  if (ts.string("the object class") != "TextGrid") throw InputError(1, 1, "the Praat object is not a TextGrid");
  ts.number("xmin");
  ts.number("xmax");
  const Token& exists = ts.next("<exists>");
  if (exists.text != "<exists>") return {};
  const double tierCount = ts.number("the number of tiers");
  if (tierCount < 0 || tierCount > 1000 || tierCount != std::floor(tierCount))
    throw InputError(ts.last().line, ts.last().column, "bad number of tiers");
  std::vector<Tier> tiers;
  for (int k = 0; k < static_cast<int>(tierCount); ++k) {
    std::string cls = ts.string("the tier class");
    Tier tier;
    tier.name = ts.string("the tier name");
    ts.number("tier xmin");
    ts.number("tier xmax");
    const double count = ts.number("the number of intervals");
    if (count < 0 || count > 1e6 || count != std::floor(count))
      throw InputError(ts.last().line, ts.last().column, "bad number of intervals");
    const bool points = cls == "TextTier";
    if (!points && cls != "IntervalTier")
      throw InputError(ts.last().line, ts.last().column, "unknown tier class '" + cls + "'");
    int prevEnd = -1;
    for (int j = 0; j < static_cast<int>(count); ++j) {
      const double a = ts.number("an interval's xmin");
      const Token at = ts.last();
      const double b = points ? a : ts.number("an interval's xmax");
      std::string label = ts.string("an interval's text");
      if (a > kMaxTextGridSeconds || b > kMaxTextGridSeconds)
        throw InputError(at.line, at.column, "the TextGrid lasts more than 24 hours");
      const int am = static_cast<int>(std::lround(a * 1000)), bm = static_cast<int>(std::lround(b * 1000));
      if (!points && (bm < am || am < 0 || (prevEnd >= 0 && am < prevEnd)))
        throw InputError(at.line, at.column,
                         "interval " + std::to_string(j + 1) + " of tier '" + tier.name + "' is out of order");
      // Praat's interval tiers tile the time: each interval starts where the one before ends.
      if (!points && prevEnd >= 0 && am != prevEnd)
        throw InputError(at.line, at.column,
                         "interval " + std::to_string(j + 1) + " of tier '" + tier.name + "' starts at " +
                             std::to_string(am) + " ms, but the one before ends at " + std::to_string(prevEnd) +
                             " ms (a TextGrid's intervals leave no gaps)");
      prevEnd = bm;
      tier.intervals.push_back({am, bm, std::move(label), at.line, at.column});
    }
    if (!points) tiers.push_back(std::move(tier));
  }
  return tiers;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool tierNamed(const std::string& name, std::initializer_list<const char*> wanted) {
  const std::string n = lower(name);
  for (const char* w : wanted) {
    const std::string ws(w);
    if (n == ws || (n.size() > ws.size() && n.compare(n.size() - ws.size(), ws.size(), ws) == 0 &&
                    (n[n.size() - ws.size() - 1] == ' ' || n[n.size() - ws.size() - 1] == '-' ||
                     n[n.size() - ws.size() - 1] == '_')))
      return true;
  }
  return false;
}

// Tone from MFA's Chao tone letters (˥˧˥…) or a trailing digit; 0 when none.
int stripTone(std::string& label) {
  int tone = 0;
  if (!label.empty() && label.back() >= '0' && label.back() <= '5') {
    tone = label.back() == '0' ? 5 : label.back() - '0';
    label.pop_back();
    return tone;
  }
  std::string letters;
  static const std::string kLetters[] = {"˥", "˦", "˧", "˨", "˩"};
  bool found = true;
  while (found && !label.empty()) {
    found = false;
    for (int k = 0; k < 5; ++k) {
      const std::string& l = kLetters[k];
      if (label.size() >= l.size() && label.compare(label.size() - l.size(), l.size(), l) == 0) {
        letters.insert(0, 1, static_cast<char>('5' - k));
        label.resize(label.size() - l.size());
        found = true;
      }
    }
  }
  if (letters.empty()) return 0;
  if (letters == "55" || letters == "5" || letters == "44") return 1;
  if (letters == "35" || letters == "25" || letters == "24") return 2;
  if (letters == "214" || letters == "21" || letters == "213" || letters == "11" || letters == "212") return 3;
  if (letters == "51" || letters == "53" || letters == "52" || letters == "41") return 4;
  return 5;
}

// MFA's Mandarin IPA labels that differ from ours, as sequences of our phones (the first is
// the consonant reading when ambiguous). Labels not here are looked up as kouxing IPA.
const std::map<std::string, std::vector<Phone>>& mfaLabels() {
  static const std::map<std::string, std::vector<Phone>> m = {{"aj", {Phone::A, Phone::OffI}},
                                                              {"aw", {Phone::BackA, Phone::OffU}},
                                                              {"ej", {Phone::CloseE, Phone::OffI}},
                                                              {"ow", {Phone::O, Phone::OffU}},
                                                              {"z̩", {Phone::ApicalZ}},
                                                              {"ʐ̩", {Phone::ApicalR}},
                                                              {"ɨ", {Phone::ApicalR}},
                                                              {"ʐ", {Phone::Rr}},
                                                              {"ɻ", {Phone::Rr}},
                                                              {"ʊ", {Phone::UpsilonV}},
                                                              {"ɑ", {Phone::BackA}},
                                                              {"ə˞", {Phone::Rhotic}},
                                                              {"ɚ", {Phone::Rhotic}},
                                                              {"ŋ", {Phone::CodaNg}},
                                                              {"i̯", {Phone::OffI}},
                                                              {"u̯", {Phone::OffU}},
                                                              {"spn", {}},
                                                              {"sil", {}},
                                                              {"sp", {}},
                                                              {"", {}}};
  return m;
}

}  // namespace

// Every label of the phones tier must be a phone or a pause kouxing knows: its own IPA, the
// Montreal Forced Aligner's Mandarin labels, or (in a pinyin-style tier) pinyin initials and
// finals; anything else is an error at its place, and so is a tier with no phone at all.
namespace {
// A label as it can be printed: controls (a NUL among them) as \xNN.
std::string printable(const std::string& label) {
  std::string out;
  for (unsigned char c : label) {
    if (c < 0x20 || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

void checkPhoneLabels(const Tier& phones) {
  bool pinyinStyle = false, anyPhone = false;
  auto isIpaLabel = [](const std::string& l) { return mfaLabels().count(l) > 0 || phoneFromIpa(l) != Phone::Count; };
  auto isPinyinLabel = [](const std::string& l) {
    for (int k = 1; k < kInitialCount; ++k)
      if (initialName(static_cast<Initial>(k)) == l) return true;
    return decomposeSpelling(l).has_value();
  };
  for (const auto& iv : phones.intervals) {
    std::string label = iv.label;
    stripTone(label);
    if (!isIpaLabel(label) && isPinyinLabel(label)) pinyinStyle = true;
  }
  for (const auto& iv : phones.intervals) {
    std::string label = iv.label;
    stripTone(label);
    if (!isIpaLabel(label) && !(pinyinStyle && isPinyinLabel(label)))
      throw InputError(iv.line, iv.column,
                       "unknown phone label '" + printable(iv.label) +
                           "' (kouxing's IPA, the Montreal Forced Aligner's Mandarin labels, or pinyin initials "
                           "and finals; empty, sil, sp and spn for pauses)");
    if (auto mfa = mfaLabels().find(label); !(mfa != mfaLabels().end() && mfa->second.empty()) && iv.endMs > iv.startMs)
      anyPhone = true;
  }
  if (!anyPhone) throw InputError(1, 1, "the phones tier '" + phones.name + "' has no phone (only pauses, or nothing)");
}
}  // namespace

PhoneTrack readTextGrid(std::string_view text, const DurationModel& model) {
  std::vector<Tier> tiers = parseTiers(text);
  const Tier* phones = nullptr;
  const Tier* syllables = nullptr;
  for (const auto& t : tiers) {
    if (!phones && tierNamed(t.name, {"phones", "phone"})) phones = &t;
    if (!syllables && tierNamed(t.name, {"syllables", "syllable", "words", "word", "pinyin"})) syllables = &t;
  }
  if (!phones) throw InputError(1, 1, "the TextGrid has no tier named 'phones'");
  checkPhoneLabels(*phones);

  // Syllables from the syllable tier when every labelled interval there is one pinyin syllable.
  std::vector<std::pair<Interval, Spoken>> sylls;
  bool useSyllableTier = syllables != nullptr;
  if (syllables) {
    for (const auto& iv : syllables->intervals) {
      if (iv.label.empty() || iv.label == "sil" || iv.label == "sp") continue;
      auto syl = parseSyllable(iv.label);
      if (!syl) {
        useSyllableTier = false;
        sylls.clear();
        break;
      }
      Spoken s;
      s.syllable = *syl;
      s.writtenTone = s.surfaceTone = syl->tone;
      s.text = iv.label;
      s.line = iv.line;
      s.column = iv.column;
      s.word = static_cast<int>(sylls.size());
      sylls.emplace_back(iv, s);
    }
  }

  PhoneTrack track;
  if (useSyllableTier && !sylls.empty()) {
    // Use the aligner's phone boundaries inside each syllable when the labels are ours.
    int clock = 0;
    for (std::size_t i = 0; i < sylls.size(); ++i) {
      const auto& [iv, spoken] = sylls[i];
      if (iv.startMs > clock) track.phones.push_back({clock, iv.startMs, Phone::Silence, PhoneRole::Pause, -1});
      int pause = 0;
      const int nextStart = i + 1 < sylls.size() ? sylls[i + 1].first.startMs : iv.endMs;
      pause = nextStart - iv.endMs;
      track.syllables.push_back({iv.startMs, iv.endMs, spoken, pause});
      std::vector<Interval> inside;
      for (const auto& p : phones->intervals)
        if (p.startMs >= iv.startMs && p.endMs <= iv.endMs && !p.label.empty() && p.endMs > p.startMs)
          inside.push_back(p);
      const auto expected = syllablePhones(spoken.syllable);
      bool match = inside.size() == expected.size();
      for (std::size_t k = 0; match && k < inside.size(); ++k) {
        std::string label = inside[k].label;
        stripTone(label);
        match = ipa(expected[k].phone) == label;
      }
      // The phones tier, where every label inside is a known phone, must say the same syllable:
      // a syllable tier that contradicts it is an error, not a silent winner.
      std::vector<Phone> said;
      bool known = !inside.empty();
      for (std::size_t k = 0; known && k < inside.size(); ++k) {
        std::string label = inside[k].label;
        stripTone(label);
        if (auto mfa = mfaLabels().find(label); mfa != mfaLabels().end())
          said.insert(said.end(), mfa->second.begin(), mfa->second.end());
        else if (Phone p = phoneFromIpa(label); p != Phone::Count)
          said.push_back(p);
        else
          known = false;
      }
      // The two tiers must agree on what was said: phones inside a syllable that are not its
      // phones (read as MFA's labels where they differ from ours) are an error at the syllable.
      // (Compared as IPA: an initial n and a coda n are one label.) Phones that do not tile
      // the syllable are a timing difference between the tiers: the model splits the syllable.
      std::vector<std::string_view> wanted, heard;
      for (const auto& e : expected) wanted.push_back(ipa(e.phone));
      for (Phone ph : said) heard.push_back(ipa(ph));
      const bool tiles = !inside.empty() && inside.front().startMs == iv.startMs && inside.back().endMs == iv.endMs;
      if (known && tiles && heard != wanted) {
        std::string ours, theirs;
        for (std::string_view ph : wanted) ours += (ours.empty() ? "" : " ") + std::string(ph);
        for (const auto& ph : inside) theirs += (theirs.empty() ? "" : " ") + ph.label;
        throw InputError(spoken.line, spoken.column,
                         "the syllables tier says '" + spoken.text + "' (" + ours + ") where the phones tier has " +
                             theirs + " (" + std::to_string(iv.startMs) + "–" + std::to_string(iv.endMs) +
                             " ms); without the syllables tier the phones alone are read");
      }
      if (match && !inside.empty() && inside.front().startMs == iv.startMs && inside.back().endMs == iv.endMs) {
        for (std::size_t k = 0; k < inside.size(); ++k)
          track.phones.push_back(
              {inside[k].startMs, inside[k].endMs, expected[k].phone, expected[k].role, static_cast<int>(i)});
      } else {
        GivenSyllable g{spoken, iv.endMs - iv.startMs, 0};
        // The syllable's phones alone (not the model's lead and tail), moved to where it lies.
        PhoneTrack one = timeGivenSyllables({g}, model);
        const int shift = iv.startMs - one.syllables.front().startMs;
        for (auto p : one.phones) {
          if (p.syllable < 0) continue;
          p.startMs += shift;
          p.endMs += shift;
          p.syllable = static_cast<int>(i);
          track.phones.push_back(p);
        }
      }
      clock = iv.endMs;
    }
    const int end = phones->intervals.empty() ? clock : phones->intervals.back().endMs;
    if (end > clock) {
      track.phones.push_back({clock, end, Phone::Silence, PhoneRole::Pause, -1});
      track.syllables.back().pauseAfterMs = end - clock;
    }
    return track;
  }

  // Otherwise rebuild syllables from the phone labels. Each labelled interval becomes one or
  // more of our phones (a pinyin final or an MFA diphthong splits evenly).
  struct Unit {
    int startMs, endMs;
    Phone phone;
    int tone;
    int line, column;
    std::string pinyinInitial, pinyinFinal;  // for pinyin-style labels
  };
  std::vector<std::vector<Unit>> runs(1);  // speech runs between silences
  std::vector<std::pair<int, int>> silences;
  // The tier is pinyin-style when some label is a pinyin initial or final but no IPA phone
  // ("zh", "ao3"); then "n" and "i3" are read as pinyin too.
  auto isIpaLabel = [](const std::string& l) { return mfaLabels().count(l) > 0 || phoneFromIpa(l) != Phone::Count; };
  bool pinyinStyle = false;
  for (const auto& iv : phones->intervals) {
    std::string label = iv.label;
    stripTone(label);
    if (isIpaLabel(label)) continue;
    for (int k = 1; k < kInitialCount; ++k) pinyinStyle |= initialName(static_cast<Initial>(k)) == label;
    pinyinStyle |= decomposeSpelling(label).has_value();
  }
  for (const auto& iv : phones->intervals) {
    std::string label = iv.label;
    const int tone = stripTone(label);
    auto mfa = mfaLabels().find(label);
    if (iv.endMs <= iv.startMs) continue;
    if (mfa != mfaLabels().end() && mfa->second.empty()) {
      silences.emplace_back(iv.startMs, iv.endMs);
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    std::vector<Phone> seq;
    if (pinyinStyle) {
      // read below as an initial or a final
    } else if (mfa != mfaLabels().end()) {
      seq = mfa->second;
    } else if (Phone p = phoneFromIpa(label); p != Phone::Count) {
      seq = {p};
    }
    if (seq.empty()) {
      // pinyin-style: an initial, or a final with its tone
      std::string withV = label;
      if (auto u = withV.find("ü"); u != std::string::npos) withV.replace(u, std::string("ü").size(), "v");
      bool isInitial = false;
      for (int k = 1; k < kInitialCount; ++k)
        if (initialName(static_cast<Initial>(k)) == withV) isInitial = true;
      if (isInitial) {
        runs.back().push_back({iv.startMs, iv.endMs, Phone::Count, tone, iv.line, iv.column, withV, ""});
        continue;
      }
      bool isFinal = false;
      for (int k = 0; k < kFinalCount; ++k) {
        std::string name(finalName(static_cast<Final>(k)));
        if (auto u = name.find("ü"); u != std::string::npos) name.replace(u, std::string("ü").size(), "v");
        if (name == withV || (withV == "iu" && k == int(Final::IOU)) || (withV == "ui" && k == int(Final::UEI)) ||
            (withV == "un" && k == int(Final::UEN)) || (withV == "ix" && k == int(Final::I)) ||
            (withV == "iy" && k == int(Final::I)) || (withV == "iii" && k == int(Final::I)) ||
            (withV == "ii" && k == int(Final::I)))
          isFinal = true;
      }
      if (isFinal) {
        runs.back().push_back({iv.startMs, iv.endMs, Phone::Count, tone, iv.line, iv.column, "", withV});
        continue;
      }
      throw InputError(iv.line, iv.column, "unknown phone label '" + iv.label + "' in tier '" + phones->name + "'");
    }
    const int n = static_cast<int>(seq.size());
    for (int k = 0; k < n; ++k) {
      const int a = iv.startMs + (iv.endMs - iv.startMs) * k / n,
                b = iv.startMs + (iv.endMs - iv.startMs) * (k + 1) / n;
      runs.back().push_back({a, b, seq[static_cast<std::size_t>(k)], tone, iv.line, iv.column, "", ""});
    }
  }

  // Phone sequences of every syllable (and its erhua form) → the syllable.
  static const std::map<std::vector<Phone>, Syllable> bySequence = [] {
    std::map<std::vector<Phone>, Syllable> m;
    for (const auto& b : syllableInventory())
      for (bool erhua : {false, true}) {
        Syllable s{b.initial, b.final, 5, erhua};
        std::vector<Phone> seq;
        for (const auto& p : syllablePhones(s)) seq.push_back(p.phone == Phone::CodaN ? Phone::N : p.phone);
        m.emplace(seq, s);
      }
    return m;
  }();

  auto emitSyllable = [&](Spoken s, int a, int z, const std::vector<Unit>& units, std::size_t from, std::size_t to) {
    const int index = static_cast<int>(track.syllables.size());
    s.word = index;
    track.syllables.push_back({a, z, s, 0});
    const auto expected = syllablePhones(s.syllable);
    if (to - from == expected.size() && units[from].phone != Phone::Count) {
      for (std::size_t k = from; k < to; ++k)
        track.phones.push_back(
            {units[k].startMs, units[k].endMs, expected[k - from].phone, expected[k - from].role, index});
    } else {
      PhoneTrack one = timeGivenSyllables({GivenSyllable{s, z - a, 0}}, model);
      for (auto p : one.phones) track.phones.push_back({p.startMs + a, p.endMs + a, p.phone, p.role, index});
    }
  };

  std::size_t silenceIndex = 0;
  int clock = 0;
  auto flushSilenceUntil = [&](int ms) {
    while (silenceIndex < silences.size() && silences[silenceIndex].first < ms) {
      auto [a, z] = silences[silenceIndex++];
      a = std::max(a, clock);
      if (z > a) {
        track.phones.push_back({a, z, Phone::Silence, PhoneRole::Pause, -1});
        if (!track.syllables.empty()) track.syllables.back().pauseAfterMs += z - a;
        clock = z;
      }
    }
  };
  for (const auto& run : runs) {
    if (run.empty()) continue;
    flushSilenceUntil(run.front().startMs);
    const std::size_t n = run.size();
    if (run.front().phone == Phone::Count || run.back().phone == Phone::Count) {
      // pinyin-style: [initial] final
      std::size_t i = 0;
      while (i < n) {
        std::string ini, fin;
        std::size_t j = i;
        if (!run[j].pinyinInitial.empty()) ini = run[j++].pinyinInitial;
        if (j >= n || run[j].pinyinFinal.empty())
          throw InputError(run[i].line, run[i].column, "the initial '" + ini + "' is not followed by a final");
        fin = run[j].pinyinFinal;
        ++j;
        Initial initial = Initial::None;
        for (int k = 1; k < kInitialCount; ++k)
          if (initialName(static_cast<Initial>(k)) == ini) initial = static_cast<Initial>(k);
        auto base = initial == Initial::None ? decomposeSpelling(fin) : decomposeSpelling(ini + fin);
        if (!base || !isLegal(base->initial, base->final))
          throw InputError(run[i].line, run[i].column, "'" + ini + fin + "' is not a Mandarin syllable");
        Spoken s;
        s.syllable = {base->initial, base->final, static_cast<std::uint8_t>(run[j - 1].tone ? run[j - 1].tone : 5),
                      false};
        s.writtenTone = s.surfaceTone = s.syllable.tone;
        s.text = ini + fin;
        s.line = run[i].line;
        s.column = run[i].column;
        emitSyllable(s, run[i].startMs, run[j - 1].endMs, run, i, i);
        clock = run[j - 1].endMs;
        i = j;
      }
      continue;
    }
    // IPA: fewest syllables whose phone sequences cover the run.
    constexpr int kInf = 1 << 29;
    std::vector<int> best(n + 1, kInf);
    std::vector<std::pair<std::size_t, Syllable>> from(n + 1);
    best[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (best[i] >= kInf) continue;
      std::vector<Phone> seq;
      for (std::size_t j = i; j < n && j < i + 6; ++j) {
        if (run[j].phone == Phone::Count) break;
        seq.push_back(run[j].phone == Phone::CodaN ? Phone::N : run[j].phone);  // "n" is one label either way
        auto it = bySequence.find(seq);
        if (it != bySequence.end() && best[i] + 1 < best[j + 1]) {
          best[j + 1] = best[i] + 1;
          from[j + 1] = {i, it->second};
        }
      }
    }
    if (best[n] >= kInf)
      throw InputError(run.front().line, run.front().column, "these phones do not make Mandarin syllables");
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    std::vector<Syllable> syls;
    for (std::size_t j = n; j > 0; j = from[j].first) {
      spans.push_back({from[j].first, j});
      syls.push_back(from[j].second);
    }
    for (std::size_t k = spans.size(); k-- > 0;) {
      auto [a, z] = spans[k];
      Syllable syl = syls[k];
      int tone = 0;
      for (std::size_t u = a; u < z; ++u) tone = std::max(tone, run[u].tone);
      syl.tone = static_cast<std::uint8_t>(tone ? tone : 5);
      Spoken s;
      s.syllable = syl;
      s.writtenTone = s.surfaceTone = syl.tone;
      s.text = toNumbered(syl);
      s.line = run[a].line;
      s.column = run[a].column;
      emitSyllable(s, run[a].startMs, run[z - 1].endMs, run, a, z);
      clock = run[z - 1].endMs;
    }
  }
  flushSilenceUntil(1 << 30);
  return track;
}

}  // namespace kouxing::frontend
