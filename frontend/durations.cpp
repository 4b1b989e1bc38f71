// Duration model. Syllable weights: the intrinsic durations of its phones (Mandarin initial
// and final durations in connected read speech; MODELS.md §4.4), the final stretched by tone
// (T3 longest, neutral shortest: Wu & Kenstowicz 2015; Wu, Adda-Decker & Lamel 2020) and by
// phrase-final lengthening. The weights are then normalised so that the speech (pauses
// excluded) takes exactly syllables / rate seconds; boundaries are rounded from cumulative
// sums so that no rounding error accumulates.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frontend/track.h"
#include "kouxing/error.h"

namespace kouxing::frontend {
namespace {

struct Weighted {
  std::vector<SyllablePhone> phones;
  std::vector<double> weight;
  double total = 0;
};

Weighted weigh(const Spoken& s, bool phraseFinal, const DurationModel& m) {
  Weighted w;
  w.phones = syllablePhones(s.syllable);
  const double finalStretch = m.toneFactor[s.surfaceTone] * (phraseFinal ? m.phraseFinalFactor : 1.0);
  for (const auto& p : w.phones) {
    double ms = m.phoneMs[static_cast<int>(phoneClass(p.phone, p.role))];
    if (p.role != PhoneRole::Initial) ms *= finalStretch;
    w.weight.push_back(ms);
    w.total += ms;
  }
  return w;
}

// Splits [start, start + duration) among the phones by weight; every phone gets ≥ 1 ms when
// the syllable has room.
void splitSyllable(const Weighted& w, int start, int duration, int syllableIndex, std::vector<TimedPhone>& out) {
  double acc = 0;
  int prev = start;
  const int n = static_cast<int>(w.phones.size());
  for (int k = 0; k < n; ++k) {
    acc += w.weight[k];
    int end = k + 1 == n ? start + duration : start + static_cast<int>(std::lround(duration * acc / w.total));
    const int minEnd = duration >= n ? prev + 1 : prev;
    const int maxEnd = duration >= n ? start + duration - (n - k - 1) : start + duration;
    end = std::clamp(end, minEnd, maxEnd);
    out.push_back({prev, end, w.phones[k].phone, w.phones[k].role, syllableIndex});
    prev = end;
  }
}

int scaledPause(const DurationModel& m, Pause p, double rate) {
  const double ms = m.pauseMs[static_cast<int>(p)] * (m.pausesScaleWithRate ? m.referenceRate / rate : 1.0);
  return static_cast<int>(std::lround(ms));
}

void addPause(PhoneTrack& t, int& clock, int ms) {
  if (ms <= 0) return;
  t.phones.push_back({clock, clock + ms, Phone::Silence, PhoneRole::Pause, -1});
  clock += ms;
}

// The utterance's final silence lasts at least the model's tail (a sentence's own final pause
// counts toward it).
void addTail(PhoneTrack& t, int& clock, const DurationModel& m) {
  if (t.phones.empty()) return;
  if (t.phones.back().phone == Phone::Silence) {
    const int missing = m.tailMs - (t.phones.back().endMs - t.phones.back().startMs);
    if (missing > 0) t.phones.back().endMs += missing, clock += missing;
  } else {
    addPause(t, clock, m.tailMs);
  }
}

}  // namespace

int PhoneTrack::speechMs() const {
  int total = 0;
  for (const auto& p : phones)
    if (p.phone != Phone::Silence) total += p.endMs - p.startMs;
  return total;
}

PhoneTrack timePhones(const Utterance& u, const DurationModel& m, double rate) {
  if (!(rate >= kMinRate && rate <= kMaxRate))
    throw Error(ErrorKind::Argument, "timePhones: rate must be between 0.5 and 20 syllables per second");
  const std::size_t n = u.syllables.size();
  std::vector<Weighted> weights;
  weights.reserve(n);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool phraseFinal = i + 1 == n || u.syllables[i].pauseAfter >= Pause::Comma;
    weights.push_back(weigh(u.syllables[i], phraseFinal, m));
    sum += weights.back().total;
  }
  const double speechMs = static_cast<double>(n) * 1000.0 / rate;
  PhoneTrack t;
  t.syllables.reserve(n);
  t.phones.reserve(n * 4);
  int clock = 0;
  addPause(t, clock, m.leadMs);
  double cumulative = 0;
  int speechClock = 0;
  for (std::size_t i = 0; i < n; ++i) {
    cumulative += weights[i].total;
    const int speechEnd = static_cast<int>(std::lround(speechMs * cumulative / sum));
    const int duration = speechEnd - speechClock;
    speechClock = speechEnd;
    const int pause = u.syllables[i].pauseAfter == Pause::None ? 0 : scaledPause(m, u.syllables[i].pauseAfter, rate);
    t.syllables.push_back({clock, clock + duration, u.syllables[i], pause});
    splitSyllable(weights[i], clock, duration, static_cast<int>(i), t.phones);
    clock += duration;
    addPause(t, clock, pause);
  }
  addTail(t, clock, m);
  return t;
}

PhoneTrack timeGivenSyllables(const std::vector<GivenSyllable>& given, const DurationModel& m) {
  PhoneTrack t;
  int clock = 0;
  addPause(t, clock, m.leadMs);
  for (std::size_t i = 0; i < given.size(); ++i) {
    const auto& g = given[i];
    const bool phraseFinal = i + 1 == given.size() || g.pauseAfterMs > 0;
    t.syllables.push_back({clock, clock + g.durationMs, g.spoken, g.pauseAfterMs});
    splitSyllable(weigh(g.spoken, phraseFinal, m), clock, g.durationMs, static_cast<int>(i), t.phones);
    clock += g.durationMs;
    addPause(t, clock, g.pauseAfterMs);
  }
  addTail(t, clock, m);
  return t;
}

}  // namespace kouxing::frontend
