#include "viewer/timeline.h"

#include <algorithm>
#include <cmath>

#include "frontend/phones.h"
#include "frontend/syllable.h"
#include "frontend/text.h"
#include "support/numbers.h"
#include "visemes/assign.h"
#include "visemes/viseme_class.h"

namespace kouxing::viewer {

std::vector<TimelineItem> timelineOf(const frontend::PhoneTrack& track, const visemes::VisemeTable& table) {
  std::vector<TimelineItem> items;
  for (const auto& segment : visemes::assignVisemes(track, table)) {
    TimelineItem item;
    item.startMs = segment.startMs;
    item.endMs = segment.endMs;
    if (segment.phone != frontend::Phone::Silence) item.phone = std::string(frontend::ipa(segment.phone));
    item.viseme = std::string(visemes::visemeClassName(segment.viseme));
    if (segment.syllable >= 0 && static_cast<std::size_t>(segment.syllable) < track.syllables.size())
      item.syllable = frontend::toNumbered(track.syllables[static_cast<std::size_t>(segment.syllable)].spoken.syllable);
    items.push_back(std::move(item));
  }
  return items;
}

int itemAt(const std::vector<TimelineItem>& items, double timeMs) {
  const auto it = std::upper_bound(items.begin(), items.end(), timeMs,
                                   [](double t, const TimelineItem& item) { return t < item.startMs; });
  if (it == items.begin()) return -1;
  const auto& item = *(it - 1);
  return timeMs < item.endMs ? static_cast<int>(it - 1 - items.begin()) : -1;
}

muscle::Controls controlsAt(const coart::ControlCurves& curves, double timeMs) {
  if (curves.frames.empty()) return muscle::Controls{};
  const auto& times = curves.timesMs;
  if (timeMs <= times.front()) return curves.frames.front();
  if (timeMs >= times.back()) return curves.frames.back();
  const auto after = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), timeMs) - times.begin());
  const std::size_t before = after - 1;
  const double span = times[after] - times[before];
  const float w = span > 0 ? static_cast<float>((timeMs - times[before]) / span) : 0.0f;
  muscle::Controls out{};
  for (std::size_t c = 0; c < out.size(); ++c)
    out[c] = curves.frames[before][c] + w * (curves.frames[after][c] - curves.frames[before][c]);
  return out;
}

double durationMs(const coart::ControlCurves& curves) { return curves.timesMs.empty() ? 0 : curves.timesMs.back(); }

std::vector<char32_t> codePointsOf(std::string_view utf8) {
  std::vector<char32_t> out;
  frontend::forEachCodePoint(utf8, [&](char32_t cp, std::string_view) {
    if (cp != frontend::kIllFormed) out.push_back(cp);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string poseCommand(const muscle::Controls& controls) {
  std::string command = "kouxing pose";
  for (int i = 0; i < muscle::kControlCount; ++i) {
    const float rounded = std::round(controls[static_cast<std::size_t>(i)] * 1000.0f) / 1000.0f;
    if (rounded == 0) continue;
    command += ' ';
    command += muscle::controlName(static_cast<muscle::Control>(i));
    command += '=' + support::shortest(rounded);
  }
  return command + " -o pose.png";
}

std::uint64_t curvesDigest(const coart::ControlCurves& curves) {
  std::uint64_t hash = 14695981039346656037ull;
  const auto mix = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  };
  for (std::size_t f = 0; f < curves.frames.size(); ++f) {
    mix(&curves.timesMs[f], sizeof(int));
    mix(curves.frames[f].data(), sizeof(float) * curves.frames[f].size());
  }
  return hash;
}

}  // namespace kouxing::viewer
