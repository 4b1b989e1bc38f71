// Tone sandhi of Standard Mandarin (Chao 1968; Duanmu 2007, ch. 11):
//  - 一 yī: yí before a fourth tone, yì before tones 1–3; unchanged at the end of a phrase, in
//    ordinals and digit strings (第一, 一〇〇八, 十一) and before the heads of ordinal names
//    (一号, 一楼, 一年级), neutral between reduplicated verbs (看一看).
//  - 不 bù: bú before a fourth tone; neutral in A-not-A questions (是不是).
//  - 3 + 3 → 2 + 3 within a prosodic group; a run of third tones becomes 2 … 2 3. Groups follow
//    the foot formation of Chen (2000, ch. 9) in simplified form: lexical words, with
//    monosyllabic words paired into feet.
#include <string_view>

#include "frontend/utterance.h"

namespace kouxing::frontend {
namespace {

bool isNumeralChar(std::string_view t) {
  static constexpr std::string_view kNumerals[] = {"〇", "零", "一", "二", "三", "四", "五",
                                                   "六", "七", "八", "九", "十", "两"};
  for (auto n : kNumerals)
    if (t == n) return true;
  return false;
}
bool isNumeralUnit(std::string_view t) { return t == "百" || t == "千" || t == "万" || t == "亿"; }

// Morphemes after which 一 names a place in an order — a number, not a count — and keeps yī
// (Chao 1968, §7.2: yī stays in ordinals and numbers used as names): 一号 No. 1, 一楼 the
// first floor, 一中 School No. 1, 一线 Line 1 / the front line, 一班 Class 1, 一期 phase one,
// 一等 first-class, 一级 grade one, 一审 first instance, 一环 the first ring road, 一月
// January, 一年级 the first year (一年 alone is a year, yì nián), 一频道 channel 1, 一单元
// entrance 1, and a broadcaster's channel (中央一台, 央视一套; 一台电脑 is a count).
// The head must stand alone or end its word, unless the word holds the 一 too (一等奖): the start
// of another word is not a head (一中午 a whole noon, 一期间, 一环境).
bool namesAnOrdinal(const std::vector<Spoken>& s, std::size_t next) {
  static constexpr std::string_view kHeads[] = {"号", "楼", "中", "线", "班", "期", "等", "级", "审", "环", "月"};
  const bool continues = next + 1 < s.size() && s[next].pauseAfter == Pause::None;
  // Two-character heads; after a demonstrative 这一单元 is this unit, a count.
  struct TwoCharacterHead {
    std::string_view first, second;
    bool countAfterDemonstrative;
  };
  static constexpr TwoCharacterHead kTwoCharacterHeads[] = {
      {"年", "级", false}, {"频", "道", false}, {"单", "元", true}, {"月", "份", false}};
  const bool demonstrative =
      next >= 2 && (s[next - 2].text == "这" || s[next - 2].text == "那" || s[next - 2].text == "每");
  for (const auto& h : kTwoCharacterHeads)
    if (s[next].text == h.first && continues && s[next + 1].text == h.second)
      return !(h.countAfterDemonstrative && demonstrative);
  if (s[next].text == "台" || s[next].text == "套")  // a broadcaster's channel: 中央一台, 央视一套
    return next >= 2 && s[next - 2].pauseAfter == Pause::None && (s[next - 2].text == "央" || s[next - 2].text == "视");
  if (s[next].text == "年") return false;  // 一年 a year
  const bool startsAnotherWord = continues && s[next + 1].word == s[next].word && s[next].word != s[next - 1].word;
  if (startsAnotherWord) return false;
  for (auto h : kHeads)
    if (s[next].text == h) return true;
  return false;
}

}  // namespace

void applyToneSandhi(std::vector<Spoken>& s) {
  const std::size_t n = s.size();
  for (auto& x : s) x.writtenTone = x.syllable.tone;
  for (std::size_t i = 0; i < n; ++i) {
    const bool hasNext = i + 1 < n && s[i].pauseAfter == Pause::None;
    const bool hasPrev = i > 0 && s[i - 1].pauseAfter == Pause::None;
    if (s[i].text == "一" && s[i].syllable.tone == 1) {
      if (!hasNext) continue;
      const Spoken& next = s[i + 1];
      if (hasPrev && (s[i - 1].text == "第" || (isNumeralChar(s[i - 1].text) && !isNumeralUnit(next.text)))) continue;
      if (isNumeralChar(next.text) && !isNumeralUnit(next.text)) continue;
      if (s[i].numeral && !isNumeralUnit(next.text)) continue;
      if (namesAnOrdinal(s, i + 1)) continue;
      if (hasPrev && s[i - 1].text == next.text && s[i - 1].syllable.tone != 5) {
        s[i].writtenTone = 5;  // 看一看
        continue;
      }
      s[i].writtenTone = next.syllable.tone == 4 ? 2 : (next.syllable.tone == 5 ? 2 : 4);
    } else if (s[i].text == "不" && s[i].syllable.tone == 4 && hasNext) {
      if (hasPrev && s[i - 1].text == s[i + 1].text)
        s[i].writtenTone = 5;  // 是不是
      else if (s[i + 1].syllable.tone == 4)
        s[i].writtenTone = 2;
    }
  }
  for (auto& x : s) x.surfaceTone = x.light ? 5 : x.writtenTone;
  // Third-tone sandhi inside prosodic groups: a run of third tones becomes 2 … 2 3.
  // Groups: each lexical word; adjacent monosyllabic words pair into feet left to right
  // (我想|买五), and a monosyllable left over joins the word after it (把|雨伞 → 把雨伞).
  std::vector<int> group(n, 0);
  int current = -1;
  bool openSingle = false;  // the current group is one monosyllable waiting for a partner
  for (std::size_t i = 0; i < n;) {
    std::size_t end = i + 1;
    while (end < n && s[end].word == s[i].word && s[end - 1].pauseAfter == Pause::None) ++end;
    const bool single = end - i == 1;
    const bool joinsPrevious = openSingle && i > 0 && s[i - 1].pauseAfter == Pause::None;
    if (!joinsPrevious) ++current;
    for (std::size_t k = i; k < end; ++k) group[k] = current;
    openSingle = single && !joinsPrevious;
    i = end;
  }
  // A monosyllable left alone at the end of a phrase joins the group before it (展览|馆).
  for (std::size_t i = 1; i < n; ++i) {
    const bool alone = group[i] != group[i - 1] && (i + 1 == n || group[i + 1] != group[i]);
    const bool phraseEnd = i + 1 == n || s[i].pauseAfter != Pause::None;
    if (alone && phraseEnd && s[i - 1].pauseAfter == Pause::None) group[i] = group[i - 1];
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (s[i].surfaceTone != 3) continue;
    std::size_t j = i;
    while (j + 1 < n && group[j + 1] == group[i] && s[j + 1].surfaceTone == 3) ++j;
    for (std::size_t k = i; k < j; ++k) s[k].surfaceTone = 2;
    i = j;
  }
}

std::uint8_t toneOf(const Spoken& s, ToneKind kind) {
  switch (kind) {
    case ToneKind::Citation: return s.syllable.tone;
    case ToneKind::Written: return s.writtenTone;
    case ToneKind::Neutral: return s.light ? 5 : s.writtenTone;
    case ToneKind::Surface: return s.surfaceTone;
  }
  return s.syllable.tone;
}

}  // namespace kouxing::frontend
