// The burst of a stop in recorded speech: after the quietest stretch of its closure, the first
// 2 ms window whose energy rises past a thousandth of the loudest that follows (−30 dB; a
// burst of espeak-ng's lies 15–25 dB below the vowel after it) and four times the quiet. Shared by the sync tests on
// the mesh (sync_test.cpp) and on the video's frames (frame_sync.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace kouxing::test {

// Energy of `samples` in 2 ms windows from `fromMs` to `toMs`; sample 0 lies at `audioStartMs`.
inline std::vector<double> energyWindows(const std::vector<std::int16_t>& samples, int sampleRate, int audioStartMs,
                                         int fromMs, int toMs) {
  std::vector<double> out;
  const int window = sampleRate / 500;
  for (int t = fromMs; t < toMs; t += 2) {
    const long long first = static_cast<long long>(t - audioStartMs) * sampleRate / 1000;
    double sum = 0;
    for (long long i = first; i < first + window; ++i)
      if (i >= 0 && i < static_cast<long long>(samples.size())) sum += double(samples[i]) * samples[i];
    out.push_back(sum / window);
  }
  return out;
}

// The burst of a stop whose phone spans [startMs, endMs), searched from 20 ms before it to 60 ms
// after; NAN when no rise is found.
inline double burstMs(const std::vector<std::int16_t>& samples, int sampleRate, int audioStartMs, int startMs,
                      int endMs) {
  const int from = startMs - 20, to = endMs + 60;
  const auto e = energyWindows(samples, sampleRate, audioStartMs, from, to);
  std::size_t quietest = 0;
  for (std::size_t k = 0; k < e.size() / 2 + 1 && k < e.size(); ++k)
    if (e[k] < e[quietest]) quietest = k;
  double loudest = 0;
  for (std::size_t k = quietest; k < e.size(); ++k) loudest = std::max(loudest, e[k]);
  for (std::size_t k = quietest; k < e.size(); ++k)
    if (e[k] > loudest / 1000 && e[k] > 4 * e[quietest] + 1) return from + 2.0 * static_cast<double>(k);
  return NAN;
}

}  // namespace kouxing::test
