// Pitch and loudness per frame (prosody.h). YIN after de Cheveigné & Kawahara (2002), steps 1–5
// (difference function, cumulative mean normalisation, absolute threshold 0.15, parabolic
// interpolation); tone shapes after Chao's five-level tone letters.
#include "alive/prosody.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kouxing::alive {
namespace {

constexpr float kMinF0 = 60, kMaxF0 = 500, kYinThreshold = 0.15f, kVoicedFloorDb = -45;

int frameMs(std::size_t k, int fps) { return static_cast<int>((static_cast<long long>(k) * 1000) / fps); }

// F0 of the window x (length ≥ 2 × the longest period), or 0.
float yin(std::span<const float> x, int sampleRate) {
  const int tauMin = std::max(2, static_cast<int>(sampleRate / kMaxF0));
  const int tauMax = static_cast<int>(sampleRate / kMinF0);
  const int window = static_cast<int>(x.size()) - tauMax;
  if (window < tauMax / 2) return 0;
  std::vector<float> d(static_cast<std::size_t>(tauMax + 2), 0.0f);
  for (int tau = 1; tau <= tauMax + 1; ++tau) {
    double sum = 0;
    for (int j = 0; j < window; ++j) {
      const double diff = x[j] - x[j + tau];
      sum += diff * diff;
    }
    d[tau] = static_cast<float>(sum);
  }
  // cumulative mean normalised difference
  std::vector<float> cmnd(d.size(), 1.0f);
  double running = 0;
  for (int tau = 1; tau <= tauMax + 1; ++tau) {
    running += d[tau];
    cmnd[tau] = running > 0 ? static_cast<float>(d[tau] * tau / running) : 1.0f;
  }
  int best = -1;
  for (int tau = tauMin; tau <= tauMax; ++tau)
    if (cmnd[tau] < kYinThreshold) {
      while (tau + 1 <= tauMax && cmnd[tau + 1] < cmnd[tau]) ++tau;
      best = tau;
      break;
    }
  if (best < 0) return 0;
  const float a = cmnd[best - 1], b = cmnd[best], c = cmnd[best + 1];
  const float denominator = a - 2 * b + c;
  const float shift = std::fabs(denominator) > 1e-9f ? 0.5f * (a - c) / denominator : 0.0f;
  const float period = static_cast<float>(best) + std::clamp(shift, -1.0f, 1.0f);
  return period > 0 ? static_cast<float>(sampleRate) / period : 0.0f;
}

}  // namespace

Prosody prosodyFromAudio(std::span<const std::int16_t> samples, int sampleRate, int audioStartMs, int fps,
                         std::size_t frames) {
  Prosody p;
  p.fps = fps;
  p.fromAudio = true;
  p.f0Hz.assign(frames, 0.0f);
  p.energyDb.assign(frames, -100.0f);
  if (sampleRate <= 0 || samples.empty()) return p;
  const long long pitchHalf = sampleRate * 20LL / 1000, energyHalf = sampleRate * 15LL / 1000;
  const long long n = static_cast<long long>(samples.size());
  std::vector<float> window;
  for (std::size_t k = 0; k < frames; ++k) {
    const long long centre = (static_cast<long long>(frameMs(k, fps)) - audioStartMs) * sampleRate / 1000;
    if (centre < 0 || centre >= n) continue;
    double sum = 0;
    long long count = 0;
    for (long long i = std::max(0LL, centre - energyHalf); i < std::min(n, centre + energyHalf); ++i, ++count)
      sum += double(samples[i]) * samples[i];
    const double rms = count ? std::sqrt(sum / double(count)) / 32768.0 : 0.0;
    p.energyDb[k] = rms > 1e-5 ? static_cast<float>(20 * std::log10(rms)) : -100.0f;
    if (p.energyDb[k] < kVoicedFloorDb) continue;
    window.clear();
    for (long long i = centre - pitchHalf; i < centre + pitchHalf; ++i)
      window.push_back(i >= 0 && i < n ? samples[i] / 32768.0f : 0.0f);
    p.f0Hz[k] = yin(window, sampleRate);
  }
  return p;
}

Prosody prosodyFromTrack(const frontend::PhoneTrack& track, int fps, std::size_t frames) {
  using frontend::PhoneClass;
  Prosody p;
  p.fps = fps;
  p.f0Hz.assign(frames, 0.0f);
  p.energyDb.assign(frames, -100.0f);
  // the phrase each syllable belongs to starts after the last pause before it
  int phraseStartMs = 0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const int t = frameMs(k, fps);
    while (at + 1 < track.phones.size() && track.phones[at].endMs <= t) ++at;
    if (at >= track.phones.size()) break;
    const auto& phone = track.phones[at];
    if (phone.syllable < 0 || phone.endMs <= t) {
      phraseStartMs = phone.endMs;
      continue;
    }
    const auto& syllable = track.syllables[static_cast<std::size_t>(phone.syllable)];
    const PhoneClass c = frontend::phoneClass(phone.phone, phone.role);
    const bool voiced = c == PhoneClass::Sonorant || c == PhoneClass::Glide || c == PhoneClass::Vowel ||
                        c == PhoneClass::OffGlide || c == PhoneClass::NasalCoda || c == PhoneClass::RhoticCoda;
    p.energyDb[k] = phone.role == frontend::PhoneRole::Initial ? -24.0f : -12.0f;
    if (!voiced) continue;
    const float s =
        std::clamp(float(t - syllable.startMs) / float(std::max(1, syllable.endMs - syllable.startMs)), 0.0f, 1.0f);
    float level = 0;  // Chao's letters, 1 (low) … 5 (high), as semitones about 3
    switch (syllable.spoken.surfaceTone) {
      case 1: level = 5; break;
      case 2: level = 3 + 2 * s; break;
      case 3: level = s < 0.6f ? 2 - s / 0.6f : 1 + 3 * (s - 0.6f) / 0.4f; break;
      case 4: level = 5 - 4 * s; break;
      default: level = 3 - s; break;
    }
    const float semitones = 2.5f * (level - 3) - 2.0f * float(t - phraseStartMs) / 1000;  // declination
    p.f0Hz[k] = 200.0f * std::pow(2.0f, semitones / 12);
  }
  return p;
}

float medianF0(const Prosody& prosody) {
  std::vector<float> voiced;
  for (float f : prosody.f0Hz)
    if (f > 0) voiced.push_back(f);
  if (voiced.empty()) return 0;
  std::nth_element(voiced.begin(), voiced.begin() + static_cast<std::ptrdiff_t>(voiced.size() / 2), voiced.end());
  return voiced[voiced.size() / 2];
}

std::vector<float> syllablePeakSemitones(const frontend::PhoneTrack& track, const Prosody& prosody) {
  const float median = medianF0(prosody);
  std::vector<float> peak(track.syllables.size(), 0.0f);
  if (median <= 0) return peak;
  for (std::size_t s = 0; s < track.syllables.size(); ++s) {
    const auto& syllable = track.syllables[s];
    bool any = false;
    float most = -1e9f;
    for (std::size_t k = 0; k < prosody.f0Hz.size(); ++k) {
      const int t = frameMs(k, prosody.fps);
      if (t < syllable.startMs || t >= syllable.endMs || prosody.f0Hz[k] <= 0) continue;
      most = std::max(most, 12 * std::log2(prosody.f0Hz[k] / median));
      any = true;
    }
    peak[s] = any ? most : 0.0f;
  }
  return peak;
}

std::vector<float> syllableProminence(const frontend::PhoneTrack& track, const Prosody& prosody) {
  const std::size_t n = track.syllables.size();
  std::vector<float> loudness(n, -100.0f);
  for (std::size_t s = 0; s < n; ++s) {
    double sum = 0;
    int count = 0;
    for (std::size_t k = 0; k < prosody.energyDb.size(); ++k) {
      const int t = frameMs(k, prosody.fps);
      if (t >= track.syllables[s].startMs && t < track.syllables[s].endMs) sum += prosody.energyDb[k], ++count;
    }
    if (count) loudness[s] = static_cast<float>(sum / count);
  }
  const std::vector<float> peak = syllablePeakSemitones(track, prosody);
  auto zscores = [](std::vector<float> v) {
    if (v.empty()) return v;
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    double var = 0;
    for (float x : v) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / double(v.size()));
    for (float& x : v) x = sd > 1e-6 ? static_cast<float>((x - mean) / sd) : 0.0f;
    return v;
  };
  const auto a = zscores(loudness), b = zscores(peak);
  std::vector<float> out(n);
  for (std::size_t s = 0; s < n; ++s) out[s] = a[s] + b[s];
  return out;
}

}  // namespace kouxing::alive
