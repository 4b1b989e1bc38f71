// The alive layer (animate.h). Sources of the numbers are in assets/alive.yaml; the rules here:
//  - Blinks come as a renewal process (a shifted exponential between blinks, mean 60/rate s),
//    each one moved, when a pause is near, to the pause's start (speakers blink at breaks in
//    their speech: Nakano & Kitazawa 2010), then shifted to the nearest time where none of its
//    frames meets a bilabial closure. Its closed hold is at least a frame long and holds a frame
//    time, so that every blink shows closed on the video. Both eyes blink together.
//  - Gaze: fixations on the camera with small saccades about it, and at some phrase starts a
//    look away and back (speakers look away as they begin to speak: Kendon 1967); each saccade
//    takes the main sequence's duration for its amplitude, with a minimum-jerk profile.
//  - Head: a nod down and back at the most prominent syllables (loudness and F0 peak), a larger
//    one at the last syllable of a phrase (Hadar et al. 1983: head movement at stress and at
//    junctures); the head's pitch follows F0 a little (up with higher pitch: Yehia, Kuratate &
//    Vatikiotis-Bateson 2002), and each phrase takes a new slow turn and tilt. Outside speech
//    the head settles and holds.
//  - Brows rise with the nods whose syllables have the highest F0 peaks (Cavé et al. 1996: brow
//    raises go with F0 rises, not every one).
#include "alive/animate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "muscle/controls.h"

namespace kouxing::alive {
namespace {

using muscle::Control;

// Deterministic numbers: the standard fixes mt19937_64's sequence, not its distributions, so
// those are made here.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double exponential(double mean) { return -mean * std::log(1 - uniform()); }
  double normal() {  // Box–Muller
    const double u = 1 - uniform(), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }

 private:
  std::mt19937_64 engine_;
};

struct Span {
  int startMs = 0, endMs = 0;
};

// A phrase ends at punctuation (the frontend's pause after a syllable), whether or not the voice
// leaves a silence there: espeak-ng runs sentences together (0 ms at a full stop) and pauses
// 150–200 ms at a comma.
bool endsPhrase(const frontend::PhoneTrack& track, std::size_t syllable) {
  return syllable + 1 == track.syllables.size() || track.syllables[syllable].spoken.pauseAfter != frontend::Pause::None;
}

// The breaks between phrases: from the end of each phrase's last syllable to the start of the
// next one (the silence there, however short).
std::vector<Span> breaksOf(const frontend::PhoneTrack& track) {
  std::vector<Span> out;
  for (std::size_t s = 0; s + 1 < track.syllables.size(); ++s)
    if (endsPhrase(track, s)) out.push_back({track.syllables[s].endMs, track.syllables[s + 1].startMs});
  return out;
}

// How near a break a blink's closed middle counts as at it.
constexpr int kAtBreakMs = 150;

int frameTime(std::size_t k, int fps) { return static_cast<int>(static_cast<long long>(k) * 1000 / fps); }

// 0 … 1 … 0 over `width` centred on 0 (raised cosine).
float bump(float t, float width) {
  if (std::fabs(t) >= width / 2) return 0;
  return 0.5f * (1 + std::cos(2 * std::numbers::pi_v<float> * t / width));
}

float minimumJerk(float s) {
  s = std::clamp(s, 0.0f, 1.0f);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

// Where speech is: the first sound's start and the last one's end.
Span speechSpan(const frontend::PhoneTrack& track) {
  Span s{0, 0};
  bool any = false;
  for (const auto& p : track.phones)
    if (p.syllable >= 0) {
      if (!any) s.startMs = p.startMs;
      s.endMs = p.endMs;
      any = true;
    }
  return s;
}

std::vector<Blink> planBlinks(const frontend::PhoneTrack& track, const coart::ControlCurves& speech,
                              const BlinkTable& t, Random& random) {
  std::vector<Blink> out;
  const int fps = speech.fps > 0 ? speech.fps : 30;
  const std::size_t frames = speech.frames.size();
  if (frames == 0 || t.perMinute <= 0) return out;
  const int endMs = frameTime(frames - 1, fps);
  std::vector<char> closure(frames, 0);
  for (std::size_t k = 0; k < frames; ++k)
    closure[k] = speech.frames[k][static_cast<int>(Control::LipClose)] > kClosureFrameValue;
  auto meetsClosure = [&](int from, int to) {
    for (std::size_t k = static_cast<std::size_t>(std::max(0, from * fps / 1000)); k < frames; ++k) {
      const int tk = frameTime(k, fps);
      if (tk >= to) break;
      if (tk > from && closure[k]) return true;
    }
    return false;
  };
  const std::vector<Span> pauses = breaksOf(track);
  const double mean = 60000.0 / t.perMinute;
  const double frameMs = 1000.0 / fps;
  double due = t.firstAfterMs + random.uniform() * mean;
  int lastStart = -1000000;
  while (due < endMs) {
    const auto phase = [&](double ms) { return ms * (1 + t.jitter * (2 * random.uniform() - 1)); };
    const double close = phase(t.closeMs), open = phase(t.openMs);
    const double closed = std::max(phase(t.closedMs), frameMs + 1);
    const bool toPause = random.uniform() < t.pausePreference;
    double start = due;
    if (toPause) {  // the closed hold centred on the nearest break
      double nearest = 1e18;
      for (const auto& p : pauses) {
        const double middle = 0.5 * (p.startMs + p.endMs);
        if (std::fabs(middle - due) <= t.pauseWindowMs && std::fabs(middle - due) < std::fabs(nearest - due))
          nearest = middle;
      }
      if (nearest < 1e17) start = nearest - close - closed / 2;
    }
    // Its closed hold takes in a frame time; then clear of every closure, nearest first.
    auto aligned = [&](double s) {
      const double closedAt = s + close;
      return std::ceil(closedAt / frameMs) * frameMs - close;
    };
    const double length = close + closed + open;
    bool placed = false;
    for (int step = 0; step <= 200 && !placed; ++step) {
      const double shift = (step % 2 ? 1 : -1) * 10.0 * ((step + 1) / 2);
      const double s = aligned(start + shift);
      if (s < t.firstAfterMs || s + length > endMs || s - lastStart < t.minIntervalMs) continue;
      if (meetsClosure(static_cast<int>(s), static_cast<int>(std::ceil(s + length)))) continue;
      Blink b;
      b.startMs = static_cast<int>(std::lround(s));
      b.closedMs = static_cast<int>(std::lround(s + close));
      b.openingMs = static_cast<int>(std::lround(s + close + closed));
      b.endMs = static_cast<int>(std::ceil(s + length));
      const int middle = (b.closedMs + b.openingMs) / 2;
      for (const auto& p : pauses)
        b.inPause = b.inPause || (middle >= p.startMs - kAtBreakMs && middle < p.endMs + kAtBreakMs);
      out.push_back(b);
      lastStart = b.startMs;
      placed = true;
      due = s + t.minIntervalMs + random.exponential(std::max(0.0, mean - t.minIntervalMs));
    }
    if (!placed) due += t.minIntervalMs;
  }
  return out;
}

std::vector<Saccade> planGaze(const frontend::PhoneTrack& track, int endMs, const GazeTable& t, Random& random) {
  struct Away {
    int startMs, endMs;
  };
  std::vector<Away> away;
  // phrase starts (the first phrase too)
  for (std::size_t s = 0; s < track.syllables.size(); ++s) {
    if (!(s == 0 || endsPhrase(track, s - 1)) || random.uniform() >= t.awayChance) continue;
    const int start = std::max(0, track.syllables[s].startMs - 100);
    const int hold = static_cast<int>(t.awayHoldMs * random.between(0.7, 1.3));
    if (!away.empty() && start < away.back().endMs + 400) continue;
    away.push_back({start, std::min(endMs, start + hold)});
  }
  std::vector<Saccade> out;
  float yaw = 0, pitch = 0;
  auto saccade = [&](int at, float toYaw, float toPitch, bool isAway) {
    const float amplitude = std::hypot(toYaw - yaw, toPitch - pitch);
    Saccade s;
    s.startMs = at;
    s.durationMs = static_cast<int>(std::lround(t.saccadeBaseMs + t.saccadeMsPerDegree * amplitude));
    s.yawDegrees = toYaw, s.pitchDegrees = toPitch, s.away = isAway;
    out.push_back(s);
    yaw = toYaw, pitch = toPitch;
  };
  auto aboutCamera = [&]() {
    return std::pair{static_cast<float>(t.saccadeDegrees * random.normal()),
                     static_cast<float>(t.saccadeDegrees * random.normal())};
  };
  double at = random.exponential(t.saccadeIntervalMs);
  std::size_t next = 0;
  while (true) {
    const double nextAway = next < away.size() ? away[next].startMs : 1e18;
    if (std::min(at, nextAway) >= endMs) break;
    if (nextAway <= at) {
      const Away& a = away[next++];
      const float side = random.uniform() < 0.5 ? -1.0f : 1.0f;
      saccade(a.startMs, side * static_cast<float>(t.awayDegrees * random.between(0.7, 1.0)),
              -static_cast<float>(t.awayDegrees * random.between(0.1, 0.4)), true);
      if (a.endMs < endMs) {
        const auto [y, p] = aboutCamera();
        saccade(a.endMs, y, p, true);
      }
      at = a.endMs + random.exponential(t.saccadeIntervalMs);
      continue;
    }
    const auto [y, p] = aboutCamera();
    saccade(static_cast<int>(at), y, p, false);
    at += std::max(250.0, random.exponential(t.saccadeIntervalMs));
  }
  return out;
}

int nucleusMiddle(const frontend::PhoneTrack& track, int syllable) {
  for (const auto& p : track.phones)
    if (p.syllable == syllable && p.role == frontend::PhoneRole::Nucleus) return (p.startMs + p.endMs) / 2;
  const auto& s = track.syllables[static_cast<std::size_t>(syllable)];
  return (s.startMs + s.endMs) / 2;
}

void planHead(const frontend::PhoneTrack& track, const Prosody& prosody, const AliveTable& table, Random& random,
              Motion& m, bool nods, bool brows) {
  const HeadTable& t = table.head;
  const std::size_t n = track.syllables.size();
  if (n == 0) return;
  const std::vector<float> prominence = syllableProminence(track, prosody);
  const std::vector<float> peak = syllablePeakSemitones(track, prosody);
  std::vector<char> phraseEnd(n, 0);
  for (std::size_t s = 0; s < n; ++s) phraseEnd[s] = endsPhrase(track, s);
  std::vector<Nod> chosen;
  // Accent nods keep min_nod_gap_ms from each other, and a nod's length from a phrase end's.
  auto clear = [&](int at) {
    for (const auto& c : chosen)
      if (std::abs(c.peakMs - at) < (c.phraseEnd ? t.nodMs : t.minNodGapMs)) return false;
    return true;
  };
  for (std::size_t s = 0; s < n; ++s)
    if (phraseEnd[s]) {  // deepest on the last syllable's vowel, back up by the break
      const int at = nucleusMiddle(track, static_cast<int>(s));
      if (clear(at))
        chosen.push_back({at, static_cast<float>(t.phraseEndNodDegrees * random.between(0.8, 1.0)), int(s), true});
    }
  std::vector<std::size_t> order(n);
  for (std::size_t s = 0; s < n; ++s) order[s] = s;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return prominence[a] > prominence[b]; });
  const std::size_t wanted = static_cast<std::size_t>(std::lround(t.nodShare * double(n)));
  std::size_t taken = 0;
  std::vector<Nod> accents;
  for (std::size_t s : order) {
    if (taken >= wanted) break;
    if (phraseEnd[s]) continue;
    const int at = nucleusMiddle(track, static_cast<int>(s));
    ++taken;
    if (!clear(at)) continue;
    const Nod nod{at, static_cast<float>(t.nodDegrees * random.between(0.7, 1.0)), int(s), false};
    chosen.push_back(nod);
    accents.push_back(nod);
  }
  std::sort(chosen.begin(), chosen.end(), [](const Nod& a, const Nod& b) { return a.peakMs < b.peakMs; });
  if (nods) m.nods = chosen;
  if (brows) {
    std::stable_sort(accents.begin(), accents.end(), [&](const Nod& a, const Nod& b) {
      return peak[std::size_t(a.syllable)] > peak[std::size_t(b.syllable)];
    });
    const std::size_t raised = static_cast<std::size_t>(std::lround(table.brows.share * double(accents.size())));
    for (std::size_t i = 0; i < raised && i < accents.size(); ++i)
      m.brows.push_back({accents[i].peakMs - 60,
                         static_cast<float>(std::min(1.0, table.brows.raise * random.between(0.8, 1.2))),
                         accents[i].syllable});
    std::sort(m.brows.begin(), m.brows.end(),
              [](const BrowRaise& a, const BrowRaise& b) { return a.peakMs < b.peakMs; });
  }
}

}  // namespace

float blinkValue(const Blink& b, float t) {
  if (t <= b.startMs || t >= b.endMs) return 0;
  if (t < b.closedMs) {
    const float s = (t - b.startMs) / float(std::max(1, b.closedMs - b.startMs));
    return s * s * (3 - 2 * s);
  }
  if (t <= b.openingMs) return 1;
  // the lid rises slower than it fell, its speed peaking early and tailing off (s^0.7 skews a
  // smooth step toward the start)
  const float s = std::pow((t - b.openingMs) / float(std::max(1, b.endMs - b.openingMs)), 0.7f);
  return 1 - s * s * (3 - 2 * s);
}

Motion plan(const frontend::PhoneTrack& track, const coart::ControlCurves& speech, const Prosody& prosody,
            const AliveTable& table, const Options& options) {
  Motion m;
  const int fps = speech.fps > 0 ? speech.fps : 30;
  const int endMs = speech.frames.empty() ? 0 : frameTime(speech.frames.size() - 1, fps);
  // one stream of numbers per part, so that turning one part off leaves the others as they were
  if (options.blink) {
    Random random(options.seed * 4 + 0);
    m.blinks = planBlinks(track, speech, table.blink, random);
  }
  if (options.gaze) {
    Random random(options.seed * 4 + 1);
    m.saccades = planGaze(track, endMs, table.gaze, random);
  }
  if (options.head || options.brows) {
    Random random(options.seed * 4 + 2);
    planHead(track, prosody, table, random, m, options.head, options.brows);
  }
  return m;
}

coart::ControlCurves animate(coart::ControlCurves curves, const Motion& m, const frontend::PhoneTrack& track,
                             const Prosody& prosody, const AliveTable& table, const Options& options) {
  const std::size_t frames = curves.frames.size();
  const int fps = curves.fps > 0 ? curves.fps : 30;
  // each frame's time: the curves' own, or the frame's at the rate
  std::vector<int> timeMs(frames);
  for (std::size_t k = 0; k < frames; ++k)
    timeMs[k] = curves.timesMs.size() == frames ? curves.timesMs[k] : frameTime(k, fps);
  auto set = [&](std::size_t k, Control c, float v) {
    curves.frames[k][static_cast<int>(c)] = std::clamp(v, muscle::controlMinimum(c), 1.0f) + 0.0f;  // no −0
  };
  // blinks
  std::size_t first = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const float t = static_cast<float>(timeMs[k]);
    while (first < m.blinks.size() && m.blinks[first].endMs <= t) ++first;
    float lid = 0;
    for (std::size_t b = first; b < m.blinks.size() && m.blinks[b].startMs < t; ++b)
      lid = std::max(lid, blinkValue(m.blinks[b], t));
    if (!m.blinks.empty()) set(k, Control::BlinkL, lid), set(k, Control::BlinkR, lid);
  }
  // gaze
  if (!m.saccades.empty()) {
    std::size_t at = 0;
    float fromYaw = 0, fromPitch = 0;
    for (std::size_t k = 0; k < frames; ++k) {
      const int t = timeMs[k];
      while (at < m.saccades.size() && m.saccades[at].startMs + m.saccades[at].durationMs <= t)
        fromYaw = m.saccades[at].yawDegrees, fromPitch = m.saccades[at].pitchDegrees, ++at;
      float yaw = fromYaw, pitch = fromPitch;
      if (at < m.saccades.size() && m.saccades[at].startMs < t) {
        const auto& s = m.saccades[at];
        const float e = minimumJerk(float(t - s.startMs) / float(std::max(1, s.durationMs)));
        yaw += e * (s.yawDegrees - fromYaw), pitch += e * (s.pitchDegrees - fromPitch);
      }
      set(k, Control::EyeYaw, yaw / muscle::kGazeDegreesAtOne);
      set(k, Control::EyePitch, pitch / muscle::kGazeDegreesAtOne);
    }
  }
  // head
  if (options.head && frames > 0) {
    const HeadTable& t = table.head;
    const Span speech = speechSpan(track);
    const float median = medianF0(prosody);
    // F0 above the median raises the head; unvoiced frames hold the last value
    std::vector<float> follow(frames, 0.0f);
    float held = 0;
    for (std::size_t k = 0; k < frames; ++k) {
      if (k < prosody.f0Hz.size() && prosody.f0Hz[k] > 0 && median > 0)
        held = -static_cast<float>(t.pitchPerOctave) * std::log2(prosody.f0Hz[k] / median);
      follow[k] = held;
    }
    // smoothed both ways (no lag), 120 ms
    const float alpha = 1 - std::exp(-1000.0f / (120.0f * float(fps)));
    for (int pass = 0; pass < 2; ++pass) {
      float y = follow[pass ? frames - 1 : 0];
      for (std::size_t i = 0; i < frames; ++i) {
        const std::size_t k = pass ? frames - 1 - i : i;
        y += alpha * (follow[k] - y);
        follow[k] = y;
      }
    }
    // each phrase a new turn and tilt, approached over drift_ms (after the last word the wanted turn
    // is rest, but the head holds still in silence, below)
    Random random(options.seed * 4 + 3);
    // (each within two spreads: a normal draw's rare tail would turn the head away)
    std::vector<std::pair<int, std::pair<float, float>>> targets;  // from when, (yaw, roll)
    auto draw = [&](double spread) { return static_cast<float>(spread * std::clamp(random.normal(), -2.0, 2.0)); };
    for (std::size_t s = 0; s < track.syllables.size(); ++s)
      if (s == 0 || endsPhrase(track, s - 1)) {
        const float yaw = draw(t.yawDegrees), roll = draw(t.rollDegrees);
        targets.push_back({track.syllables[s].startMs, {yaw, roll}});
      }
    float yaw = 0, roll = 0;
    std::size_t target = 0;
    std::size_t nod = 0;
    std::vector<std::array<float, 3>> wanted(frames);  // pitch, yaw, roll in degrees
    for (std::size_t k = 0; k < frames; ++k) {
      const int tk = timeMs[k];
      while (target < targets.size() && targets[target].first <= tk) ++target;
      const bool after = tk > speech.endMs;
      const float wantYaw = after || target == 0 ? 0 : targets[target - 1].second.first;
      const float wantRoll = after || target == 0 ? 0 : targets[target - 1].second.second;
      const float tau = static_cast<float>(after ? t.settleMs : t.driftMs) / 3;  // ~95 % in the time given
      const float step = 1 - std::exp(-1000.0f / (tau * float(fps)));
      yaw += step * (wantYaw - yaw), roll += step * (wantRoll - roll);
      // F0's part fades in before the first word and out after the last
      const float gate = tk < speech.startMs ? 0.0f
                         : tk <= speech.endMs
                             ? 1.0f
                             : std::exp(-float(tk - speech.endMs) / (static_cast<float>(t.settleMs) / 3));
      float pitch = gate * follow[k];
      while (nod < m.nods.size() && m.nods[nod].peakMs + t.nodMs / 2 < tk) ++nod;
      for (std::size_t j = nod; j < m.nods.size() && m.nods[j].peakMs - t.nodMs / 2 < tk; ++j)
        pitch += m.nods[j].degrees * bump(float(tk - m.nods[j].peakMs), static_cast<float>(t.nodMs));
      wanted[k] = {pitch, yaw, roll};
    }
    // Still in silence: the head moves as wanted while a syllable sounds, and within 100 ms of a
    // silence's start it holds where it is (a nod's return, a settle) until speech comes back,
    // when it catches up with what was wanted over about 300 ms.
    std::vector<char> sounding(frames, 0);
    std::size_t syllable = 0;  // times ascend, syllables too: one pass
    for (std::size_t k = 0; k < frames; ++k) {
      while (syllable < track.syllables.size() && track.syllables[syllable].endMs <= timeMs[k]) ++syllable;
      sounding[k] = syllable < track.syllables.size() && timeMs[k] >= track.syllables[syllable].startMs;
    }
    const float catchUp = 1 - std::exp(-1000.0f / (300.0f * float(fps)));
    std::array<float, 3> head = wanted.empty() ? std::array<float, 3>{} : wanted[0];
    float quietMs = 0;
    for (std::size_t k = 0; k < frames; ++k) {
      quietMs = sounding[k] ? 0.0f : quietMs + 1000.0f / float(fps);
      const float moving = std::clamp(1 - quietMs / 100.0f, 0.0f, 1.0f);
      for (int axis = 0; axis < 3; ++axis) {
        const float change = k == 0 ? 0.0f : wanted[k][axis] - wanted[k - 1][axis];
        head[axis] += moving * (change + catchUp * (wanted[k][axis] - head[axis] - change));
      }
      set(k, Control::HeadPitch, head[0] / muscle::kHeadDegreesAtOne);
      set(k, Control::HeadYaw, head[1] / muscle::kHeadDegreesAtOne);
      set(k, Control::HeadRoll, head[2] / muscle::kHeadDegreesAtOne);
    }
  }
  // brows
  if (!m.brows.empty())
    for (std::size_t k = 0; k < frames; ++k) {
      const int tk = timeMs[k];
      float v = 0;
      for (const auto& b : m.brows) v = std::max(v, b.value * bump(float(tk - b.peakMs), float(table.brows.raiseMs)));
      set(k, Control::BrowRaiseL, v), set(k, Control::BrowRaiseR, v);
    }
  return curves;
}

}  // namespace kouxing::alive
