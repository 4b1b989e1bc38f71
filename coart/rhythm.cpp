// Syllable rhythm (see rhythm.h).
#include "coart/rhythm.h"

#include <algorithm>

namespace kouxing::coart {

std::vector<NucleusPeak> nucleusPeaks(const frontend::PhoneTrack& phones, std::span<const int> timesMs,
                                      std::span<const float> values, float minRise) {
  if (timesMs.empty() || values.size() != timesMs.size()) return {};
  std::vector<NucleusPeak> out;
  for (const auto& p : phones.phones) {
    if (p.role != frontend::PhoneRole::Nucleus || p.syllable < 0) continue;
    if (!out.empty() && out.back().syllable == p.syllable) {
      out.back().endMs = p.endMs;
    } else {
      NucleusPeak n;
      n.syllable = p.syllable;
      n.startMs = p.startMs;
      n.endMs = p.endMs;
      out.push_back(n);
    }
  }
  // the signal at t, interpolated between the samples either side
  auto valueAt = [&](int t) {
    const auto after = std::lower_bound(timesMs.begin(), timesMs.end(), t);
    if (after == timesMs.begin()) return values.front();
    if (after == timesMs.end()) return values[timesMs.size() - 1];
    const std::size_t i = static_cast<std::size_t>(after - timesMs.begin());
    if (timesMs[i] == t) return values[i];
    const float u = static_cast<float>(t - timesMs[i - 1]) / static_cast<float>(timesMs[i] - timesMs[i - 1]);
    return values[i - 1] + u * (values[i] - values[i - 1]);
  };
  // the largest (or smallest) value over [from, to]: the samples inside and the ends
  auto extreme = [&](int from, int to, bool highest) {
    float v = valueAt(from);
    v = highest ? std::max(v, valueAt(to)) : std::min(v, valueAt(to));
    for (std::size_t i = 0; i < timesMs.size(); ++i)
      if (timesMs[i] >= from && timesMs[i] <= to) v = highest ? std::max(v, values[i]) : std::min(v, values[i]);
    return v;
  };
  const int first = timesMs.empty() ? 0 : timesMs.front(), last = timesMs.empty() ? 0 : timesMs.back();
  for (std::size_t k = 0; k < out.size(); ++k) {
    NucleusPeak& n = out[k];
    n.peak = extreme(n.startMs, n.endMs, true);
    n.dipBefore = extreme(k ? out[k - 1].endMs : first, n.startMs, false);
    n.dipAfter = extreme(n.endMs, k + 1 < out.size() ? out[k + 1].startMs : last, false);
    n.own = n.peak - n.dipBefore >= minRise && n.peak - n.dipAfter >= minRise;
  }
  return out;
}

}  // namespace kouxing::coart
