// Aligning espeak-ng's speech to kouxing's script (speech/align.h): units from the events, then
// a banded edit-distance alignment (Needleman & Wunsch 1970) of units to syllables.
#include "speech/align.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

namespace kouxing::speech {
namespace {

using frontend::Initial;

// The name espeak-ng's cmn-latn-pinyin voice (espeak-ng 1.51) gives the consonant it speaks for
// each pinyin initial, as its phoneme events report it for every syllable spoken alone
// (bench/espeak-inventory lists them). The zero initial has none: its syllables begin with a
// vowel or a glide (j, w, ;).
constexpr std::array<std::string_view, frontend::kInitialCount> kInitialPhoneme = {
    "",      // None
    "p",     // b
    "ph",    // p
    "m",     // m
    "f",     // f
    "t",     // d
    "th",    // t
    "n",     // n
    "l",     // l
    "k",     // g
    "kh",    // k
    "X",     // h
    "tS;",   // j
    "tS;h",  // q
    "S;",    // x
    "ts.",   // zh
    "ts.h",  // ch
    "s.",    // sh
    "z.",    // r
    "ts",    // z
    "tsh",   // c
    "s",     // s
};

bool isInitialConsonant(std::string_view phoneme) {
  return std::find(kInitialPhoneme.begin() + 1, kInitialPhoneme.end(), phoneme) != kInitialPhoneme.end();
}

// The costs of the alignment: a unit that matches no syllable, a syllable sounded by no unit,
// and, for a match, a word event at another place in the script (or none) and a first phoneme
// that is not the syllable's initial. A mismatched pair (at most 2.5) costs less than leaving
// both out (4): where espeak-ng said something else at a syllable's place, it is that syllable.
constexpr double kExtraUnit = 2.0, kUnsounded = 2.0;
constexpr double kOtherPlace = 1.5, kNoPlace = 0.5, kOtherInitial = 1.0;

double matchCost(const ScriptSyllable& syllable, const SpokenUnit& unit) {
  double cost = unit.textPosition == 0 ? kNoPlace : unit.textPosition == syllable.textPosition ? 0 : kOtherPlace;
  const std::string_view first = unit.phonemes.front();
  const Initial initial = syllable.syllable.initial;
  if (initial == Initial::None)
    cost += isInitialConsonant(first) ? kOtherInitial : 0;
  else
    cost += first == kInitialPhoneme[static_cast<std::size_t>(initial)] ? 0 : kOtherInitial;
  return cost;
}

// A syllable that espeak-ng did not sound takes a free gap beside it when there is this much per
// syllable (a short syllable's length at a fast rate), at most kMostMs per syllable; otherwise
// it shares its neighbour's span.
constexpr int kLeastMs = 60, kMostMs = 250;

}  // namespace

Script makeScript(const std::vector<frontend::Spoken>& syllables) {
  Script script;
  for (std::size_t i = 0; i < syllables.size(); ++i) {
    frontend::Syllable s = syllables[i].syllable;
    s.tone = syllables[i].surfaceTone;
    if (i > 0) script.text += ' ';
    script.syllables.push_back({static_cast<int>(script.text.size()) + 1, s});  // pinyin here is ASCII
    script.text += frontend::toNumbered(s, true);
    script.text += frontend::pausePunctuation(syllables[i].pauseAfter);
  }
  return script;
}

std::vector<SpokenUnit> spokenUnits(const Speech& speech) {
  std::vector<SpokenUnit> units;
  bool open = false;
  auto close = [&](int ms) {
    if (!open) return;
    open = false;
    SpokenUnit& u = units.back();
    if (u.phonemes.empty()) {
      units.pop_back();  // a word event with no sound (espeak-ng sends one after a clause)
      return;
    }
    u.endMs = std::max(ms, u.startMs + 1);
  };
  for (const SpeechEvent& e : speech.events) {
    switch (e.kind) {
      case SpeechEvent::Kind::Word: {
        close(e.ms);
        int position = 0;
        for (char c : e.name) {
          if (c < '0' || c > '9' || position > 100'000'000) {
            position = 0;
            break;
          }
          position = position * 10 + (c - '0');
        }
        units.push_back({position, e.ms, e.ms, e.ms, {}});
        open = true;
        break;
      }
      case SpeechEvent::Kind::Phoneme:
        if (e.name.starts_with('_')) {  // "_|" a syllable's end, "_:" and "_" pauses
          close(e.ms);
        } else if (e.name != "-") {  // an empty name: nothing sounded
          if (!open) units.push_back({0, e.ms, e.ms, e.ms, {}}), open = true;
          SpokenUnit& u = units.back();
          if (u.phonemes.empty()) u.startMs = e.ms;
          if (u.phonemes.size() == 1) u.firstPhonemeEndMs = e.ms;
          u.phonemes.push_back(e.name);
          u.endMs = e.ms;
        }
        break;
      case SpeechEvent::Kind::End: close(e.ms); break;
    }
  }
  if (open) close(std::max(units.back().endMs, speech.durationMs()));
  for (SpokenUnit& u : units)
    if (u.phonemes.size() < 2) u.firstPhonemeEndMs = u.startMs;
  return units;
}

Alignment alignSpeech(const Speech& speech, const Script& script) {
  const std::vector<SpokenUnit> units = spokenUnits(speech);
  const std::size_t n = script.syllables.size(), m = units.size();
  Alignment out;
  if (n == 0) return out;
  if (m == 0) throw AlignmentError("the voice made no sound for the text", 0);

  // Banded dynamic programming over (syllables done, units done), around the diagonal from (0,0)
  // to (n,m); wide enough for every unit beyond the syllables' count (or the other way round).
  const std::size_t band = 32 + (n > m ? n - m : m - n);
  if (static_cast<double>(n + 1) * static_cast<double>(2 * band + 1) > 64e6)
    throw AlignmentError("the voice spoke " + std::to_string(m) + " syllables for the text's " + std::to_string(n), 0);
  const std::size_t width = 2 * band + 1;
  auto centre = [&](std::size_t i) { return i * m / n; };
  auto inBand = [&](std::size_t i, std::size_t j) {
    const std::size_t c = centre(i);
    return j + band >= c && j <= c + band && j <= m;
  };
  auto cell = [&](std::size_t i, std::size_t j) { return i * width + (j + band - centre(i)); };
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  enum Step : std::uint8_t { None, Match, SkipUnit, SkipSyllable };
  std::vector<double> cost((n + 1) * width, kInfinite);
  std::vector<Step> step((n + 1) * width, None);
  cost[cell(0, 0)] = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    const std::size_t c = centre(i), lo = c > band ? c - band : 0, hi = std::min(m, c + band);
    for (std::size_t j = lo; j <= hi; ++j) {
      if (i == 0 && j == 0) continue;
      double best = kInfinite;
      Step how = None;
      if (i > 0 && j > 0 && inBand(i - 1, j - 1)) {
        const double v = cost[cell(i - 1, j - 1)] + matchCost(script.syllables[i - 1], units[j - 1]);
        if (v < best) best = v, how = Match;
      }
      if (j > 0 && inBand(i, j - 1)) {
        const double v = cost[cell(i, j - 1)] + kExtraUnit;
        if (v < best) best = v, how = SkipUnit;
      }
      if (i > 0 && inBand(i - 1, j)) {
        const double v = cost[cell(i - 1, j)] + kUnsounded;
        if (v < best) best = v, how = SkipSyllable;
      }
      cost[cell(i, j)] = best;
      step[cell(i, j)] = how;
    }
  }
  // Back from (n, m): which unit each syllable got (-1 for none).
  std::vector<int> unitOf(n, -1);
  for (std::size_t i = n, j = m; i > 0 || j > 0;) {
    switch (step[cell(i, j)]) {
      case Match: unitOf[--i] = static_cast<int>(--j); break;
      case SkipUnit: --j, ++out.extraUnits; break;
      case SkipSyllable: --i; break;
      case None: i = j = 0; break;  // unreachable: (0,0) is the only cell without a step
    }
  }

  out.syllables.resize(n);
  std::size_t longestRun = 0, longestAt = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (unitOf[i] < 0) continue;
    const SpokenUnit& u = units[static_cast<std::size_t>(unitOf[i])];
    out.syllables[i] = {u.startMs, u.firstPhonemeEndMs, u.endMs, static_cast<int>(u.phonemes.size()), true};
  }
  // Runs of unsounded syllables: a free gap beside them, or a share of the neighbour's span.
  const int speechEnd = std::max(speech.durationMs(), units.back().endMs);
  for (std::size_t r0 = 0; r0 < n;) {
    if (unitOf[r0] >= 0) {
      ++r0;
      continue;
    }
    std::size_t r1 = r0;
    while (r1 < n && unitOf[r1] < 0) ++r1;
    const int count = static_cast<int>(r1 - r0);
    out.unsounded += count;
    if (r1 - r0 > longestRun) longestRun = r1 - r0, longestAt = r0;
    const bool before = r0 > 0, after = r1 < n;
    if (!before && !after) throw AlignmentError("the voice spoke none of the text's syllables", 0);
    const int gapStart = before ? out.syllables[r0 - 1].endMs : 0;
    const int gapEnd = after ? out.syllables[r1].startMs : speechEnd;
    int from = 0, to = 0;
    std::size_t first = r0, last = r1;  // the syllables sharing [from, to)
    if (gapEnd - gapStart >= count * kLeastMs) {
      from = gapStart, to = gapEnd;
      if (!before) from = std::max(gapStart, gapEnd - count * kMostMs);
      if (!after) to = std::min(gapEnd, gapStart + count * kMostMs);
      if (before && after) to = std::min(gapEnd, gapStart + count * kMostMs);
    } else if (before) {
      first = r0 - 1;  // merged into the syllable before
      from = out.syllables[first].startMs, to = gapEnd;
    } else {
      last = r1 + 1;  // merged into the syllable after
      from = gapStart, to = out.syllables[r1].endMs;
    }
    const int parts = static_cast<int>(last - first);
    for (std::size_t k = first; k < last; ++k) {
      const int q = static_cast<int>(k - first);
      AlignedSyllable& s = out.syllables[k];
      const int start = from + (to - from) * q / parts, end = from + (to - from) * (q + 1) / parts;
      if (unitOf[k] >= 0) {  // the sounded neighbour keeps its initial where it still fits
        s.startMs = start, s.endMs = std::max(end, start + 1);
        s.firstPhonemeEndMs = std::clamp(s.firstPhonemeEndMs, s.startMs, s.endMs);
        if (s.firstPhonemeEndMs >= s.endMs) s.firstPhonemeEndMs = s.startMs;
      } else {
        s = {start, start, std::max(end, start + 1), 0, false};
      }
    }
    r0 = r1;
  }
  if (out.unsounded > 2 && out.unsounded * 4 > static_cast<int>(n))
    throw AlignmentError("the voice did not speak " + std::to_string(out.unsounded) + " of the text's " +
                             std::to_string(n) + " syllables",
                         static_cast<int>(longestAt));
  return out;
}

}  // namespace kouxing::speech
