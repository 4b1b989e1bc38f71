#include "viewer/timeline.h"

#include <algorithm>
#include <cmath>

#include "frontend/phones.h"
#include "frontend/syllable.h"
#include "frontend/text.h"
#include "frontend/utterance.h"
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
    if (segment.syllable >= 0 && static_cast<std::size_t>(segment.syllable) < track.syllables.size()) {
      const auto& spoken = track.syllables[static_cast<std::size_t>(segment.syllable)].spoken;
      item.syllable = frontend::spokenPinyin(spoken);
      item.written = spoken.text;
      item.syllableIndex = segment.syllable;
    }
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

double playbackStartMs(const coart::ControlCurves& curves, const std::vector<std::int16_t>* samples, int sampleRate) {
  if (curves.frames.empty()) return 0;
  // the face: the last frame before one that is 1 % of a control's range away from the first
  double start = curves.timesMs.back();
  for (std::size_t f = 1; f < curves.frames.size(); ++f) {
    bool moved = false;
    for (std::size_t c = 0; c < curves.frames[f].size() && !moved; ++c)
      moved = std::abs(curves.frames[f][c] - curves.frames[0][c]) > 0.01f;
    if (moved) {
      start = curves.timesMs[f - 1];
      break;
    }
  }
  // the voice: a frame before its first sample that is not silence
  if (samples && sampleRate > 0) {
    const auto sound = std::find_if(samples->begin(), samples->end(), [](std::int16_t v) { return v != 0; });
    if (sound != samples->end())
      start = std::min(start, static_cast<double>(sound - samples->begin()) * 1000.0 / sampleRate -
                                  1000.0 / std::max(1, curves.fps));
  }
  return std::max(0.0, start);
}

std::vector<int> movingControls(const coart::ControlCurves& curves, const coart::ControlCurves* compare,
                                std::size_t most) {
  std::vector<int> out;
  for (int c = 0; c < muscle::kControlCount && out.size() < most; ++c) {
    float lo = 0, hi = 0;
    for (const auto* run : {&curves, compare})
      if (run)
        for (const auto& f : run->frames)
          lo = std::min(lo, f[static_cast<std::size_t>(c)]), hi = std::max(hi, f[static_cast<std::size_t>(c)]);
    if (hi - lo > 0.02f) out.push_back(c);
  }
  return out;
}

namespace {

// A line 2 px wide from (x0, y0) to (x1, y1), its edge anti-aliased by the pixel's distance.
void drawSegment(PlotImage& image, float x0, float y0, float x1, float y1, std::uint32_t rgb, float halfWidth) {
  const int left = std::max(0, static_cast<int>(std::floor(std::min(x0, x1) - halfWidth - 1)));
  const int right = std::min(image.width - 1, static_cast<int>(std::ceil(std::max(x0, x1) + halfWidth + 1)));
  const int top = std::max(0, static_cast<int>(std::floor(std::min(y0, y1) - halfWidth - 1)));
  const int bottom = std::min(image.height - 1, static_cast<int>(std::ceil(std::max(y0, y1) + halfWidth + 1)));
  const float dx = x1 - x0, dy = y1 - y0, length2 = dx * dx + dy * dy;
  for (int y = top; y <= bottom; ++y)
    for (int x = left; x <= right; ++x) {
      const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
      const float t = length2 > 0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / length2, 0.0f, 1.0f) : 0.0f;
      const float ex = px - (x0 + t * dx), ey = py - (y0 + t * dy);
      const float coverage = std::clamp(halfWidth + 0.5f - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
      if (coverage <= 0) continue;
      std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                     static_cast<std::size_t>(x)) *
                                    4];
      for (int k = 0; k < 3; ++k) {
        const float colour = static_cast<float>((rgb >> (16 - 8 * k)) & 255);
        p[k] = static_cast<std::uint8_t>(std::lround(p[k] + (colour - p[k]) * coverage));
      }
    }
}

}  // namespace

PlotImage plotCurves(const coart::ControlCurves& curves, const coart::ControlCurves* compare,
                     const std::vector<int>& controls, const std::vector<std::uint32_t>& colours, int width,
                     int height) {
  PlotImage image;
  image.width = std::max(1, width);
  image.height = std::max(1, height);
  image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    image.rgba[i] = 30, image.rgba[i + 1] = 32, image.rgba[i + 2] = 36, image.rgba[i + 3] = 255;
  if (curves.frames.empty() || colours.empty()) return image;
  float lo = 0, hi = 1;
  for (int c : controls)
    for (const auto* run : {&curves, compare})
      if (run)
        for (const auto& f : run->frames)
          lo = std::min(lo, f[static_cast<std::size_t>(c)]), hi = std::max(hi, f[static_cast<std::size_t>(c)]);
  const double end = std::max(1.0, durationMs(curves));
  const float margin = 3;
  const auto xOf = [&](int ms) { return static_cast<float>(ms / end) * static_cast<float>(image.width - 1); };
  const auto yOf = [&](float v) {
    return margin + (hi - v) / (hi - lo) * (static_cast<float>(image.height) - 2 * margin);
  };
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const auto c = static_cast<std::size_t>(controls[k]);
    const std::uint32_t colour = colours[k % colours.size()];
    for (const auto* run : {&curves, compare}) {
      if (!run) continue;
      const bool dashed = run == compare;
      const std::size_t n = std::min(run->frames.size(), run->timesMs.size());
      for (std::size_t f = 1; f < n; f += dashed ? 2 : 1)
        drawSegment(image, xOf(run->timesMs[f - 1]), yOf(run->frames[f - 1][c]), xOf(run->timesMs[f]),
                    yOf(run->frames[f][c]), colour, dashed ? 0.5f : 1.0f);
    }
  }
  return image;
}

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
