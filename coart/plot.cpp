#include "coart/plot.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string_view>

#include "frontend/text.h"
#include "support/xml.h"

namespace kouxing::coart {

using support::escapeXml;
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::string plotSvg(const std::vector<PlotSeries>& series, const frontend::PhoneTrack& phones,
                    const std::string& title) {
  std::vector<int> active;
  for (int k = 0; k < muscle::kControlCount; ++k)
    if (std::any_of(series.begin(), series.end(), [&](const PlotSeries& s) {
          return std::any_of(s.curves->frames.begin(), s.curves->frames.end(),
                             [&](const auto& f) { return f[k] != 0; });
        }))
      active.push_back(k);
  // A left/right pair that moves alike shares one lane ("risorius_l = _r").
  auto sameAsLeft = [&](int k) {
    const std::string_view name = muscle::controlName(static_cast<muscle::Control>(k));
    if (k == 0 || !name.ends_with("_r")) return false;
    const std::string_view left = muscle::controlName(static_cast<muscle::Control>(k - 1));
    if (left.substr(0, left.size() - 2) != name.substr(0, name.size() - 2) || !left.ends_with("_l")) return false;
    return std::all_of(series.begin(), series.end(), [&](const PlotSeries& s) {
      return std::all_of(s.curves->frames.begin(), s.curves->frames.end(),
                         [&](const auto& f) { return f[k] == f[k - 1]; });
    });
  };
  std::vector<int> kept;
  std::vector<bool> paired(muscle::kControlCount, false);
  for (const int k : active) {
    if (!kept.empty() && kept.back() == k - 1 && sameAsLeft(k))
      paired[k - 1] = true;
    else
      kept.push_back(k);
  }
  std::vector<PlotLane> lanes;
  for (const int k : kept) {
    const auto c = static_cast<muscle::Control>(k);
    const float minimum = muscle::controlMinimum(c);
    PlotLane lane{std::string(muscle::controlName(c)) + (paired[k] ? " = _r" : ""),
                  minimum,
                  1,
                  minimum < 0 ? "-1" : "0",
                  "1",
                  {}};
    for (const auto& s : series) {
      lane.values.emplace_back();
      for (const auto& f : s.curves->frames) lane.values.back().push_back(f[k]);
    }
    lanes.push_back(std::move(lane));
  }
  std::vector<PlotTimeline> timelines;
  for (const auto& s : series) timelines.push_back({&s.curves->timesMs, s.label});
  return plotLanesSvg(lanes, timelines, phones, title);
}

std::string plotLanesSvg(const std::vector<PlotLane>& lanes, const std::vector<PlotTimeline>& series,
                         const frontend::PhoneTrack& phones, const std::string& title) {
  static constexpr const char* kColour[] = {"#1f5fa8", "#d9730d"};
  static constexpr const char* kDash[] = {"", " stroke-dasharray=\"5,3\""};
  int lastTime = 1;
  for (const auto& s : series)
    if (!s.timesMs->empty()) lastTime = std::max(lastTime, s.timesMs->back());
  const int duration = std::max(phones.durationMs(), lastTime);
  const double left = 130, right = 20, laneHeight = 46, top = series.size() > 1 ? 58 : 40;
  const double width = std::clamp(duration * 0.8, 600.0, 4000.0);
  const double plotWidth = width - left - right;
  const double lanesBottom = top + laneHeight * static_cast<double>(lanes.size());
  const double height = lanesBottom + 96;
  auto x = [&](double ms) { return left + plotWidth * ms / std::max(duration, 1); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << fmt(left) << "\" y=\"22\" font-size=\"15\">" << escapeXml(title) << "</text>\n";
  if (series.size() > 1)  // legend
    for (std::size_t s = 0; s < series.size() && s < 2; ++s) {
      const double lx = left + 260.0 * static_cast<double>(s);
      o << "<line x1=\"" << fmt(lx) << "\" y1=\"38\" x2=\"" << fmt(lx + 30) << "\" y2=\"38\" stroke=\"" << kColour[s]
        << "\" stroke-width=\"1.6\"" << kDash[s] << "/>\n<text x=\"" << fmt(lx + 36) << "\" y=\"42\">"
        << escapeXml(series[s].label) << "</text>\n";
    }
  // phone boundaries across all lanes
  for (const auto& p : phones.phones)
    o << "<line x1=\"" << fmt(x(p.startMs)) << "\" y1=\"" << fmt(top) << "\" x2=\"" << fmt(x(p.startMs)) << "\" y2=\""
      << fmt(lanesBottom + 50) << "\" stroke=\"#ddd\"/>\n";
  for (std::size_t lane = 0; lane < lanes.size(); ++lane) {
    const PlotLane& l = lanes[lane];
    const double y0 = top + laneHeight * static_cast<double>(lane), y1 = y0 + laneHeight - 8;
    o << "<text x=\"" << fmt(left - 22) << "\" y=\"" << fmt((y0 + y1) / 2 + 4) << "\" text-anchor=\"end\">"
      << escapeXml(l.name) << "</text>\n";
    // the lane's range: its top is hi, its baseline lo
    o << "<text x=\"" << fmt(left - 4) << "\" y=\"" << fmt(y0 + 8) << "\" text-anchor=\"end\" font-size=\"9\" "
      << "fill=\"#888\">" << escapeXml(l.hiLabel) << "</text>\n<text x=\"" << fmt(left - 4) << "\" y=\"" << fmt(y1)
      << "\" text-anchor=\"end\" font-size=\"9\" fill=\"#888\">" << escapeXml(l.loLabel) << "</text>\n";
    o << "<line x1=\"" << fmt(left) << "\" y1=\"" << fmt(y0) << "\" x2=\"" << fmt(left + plotWidth) << "\" y2=\""
      << fmt(y0) << "\" stroke=\"#f0f0f0\"/>\n";
    o << "<line x1=\"" << fmt(left) << "\" y1=\"" << fmt(y1) << "\" x2=\"" << fmt(left + plotWidth) << "\" y2=\""
      << fmt(y1) << "\" stroke=\"#999\"/>\n";
    for (std::size_t s = std::min(series.size(), l.values.size()); s-- > 0;) {  // the first series on top
      const auto& times = *series[s].timesMs;
      o << "<polyline fill=\"none\" stroke=\"" << kColour[std::min<std::size_t>(s, 1)] << "\" stroke-width=\"1.6\""
        << kDash[std::min<std::size_t>(s, 1)] << " points=\"";
      for (std::size_t i = 0; i < l.values[s].size() && i < times.size(); ++i) {
        const double v = (l.values[s][i] - l.lo) / std::max(l.hi - l.lo, 1e-9f);
        o << fmt(x(times[i])) << "," << fmt(y1 - v * (y1 - y0)) << " ";
      }
      o << "\"/>\n";
    }
  }
  // phones and syllables underneath
  const double phoneY = lanesBottom + 20, syllableY = lanesBottom + 44;
  for (const auto& p : phones.phones)
    if (p.phone != frontend::Phone::Silence)
      o << "<text x=\"" << fmt((x(p.startMs) + x(p.endMs)) / 2) << "\" y=\"" << fmt(phoneY)
        << "\" text-anchor=\"middle\">" << escapeXml(std::string(frontend::ipa(p.phone))) << "</text>\n";
  for (const auto& s : phones.syllables) {
    frontend::Syllable syl = s.spoken.syllable;
    syl.tone = s.spoken.surfaceTone;
    o << "<rect x=\"" << fmt(x(s.startMs)) << "\" y=\"" << fmt(syllableY - 14) << "\" width=\""
      << fmt(x(s.endMs) - x(s.startMs)) << "\" height=\"20\" fill=\"#eef3fa\" stroke=\"#9ab\"/>\n<text x=\""
      << fmt((x(s.startMs) + x(s.endMs)) / 2) << "\" y=\"" << fmt(syllableY) << "\" text-anchor=\"middle\">"
      << escapeXml(frontend::toNumbered(syl) + " " + s.spoken.text) << "</text>\n";
  }
  // time axis: a tick every 100 ms (200, 500 or 1000 when the utterance is long), labelled
  const double axisY = syllableY + 16;
  const int step = duration <= 2000 ? 100 : duration <= 5000 ? 200 : duration <= 15000 ? 500 : 1000;
  o << "<line x1=\"" << fmt(left) << "\" y1=\"" << fmt(axisY) << "\" x2=\"" << fmt(left + plotWidth) << "\" y2=\""
    << fmt(axisY) << "\" stroke=\"#999\"/>\n";
  for (int ms = 0; ms <= duration; ms += step) {
    o << "<line x1=\"" << fmt(x(ms)) << "\" y1=\"" << fmt(axisY) << "\" x2=\"" << fmt(x(ms)) << "\" y2=\""
      << fmt(axisY + 4) << "\" stroke=\"#999\"/>\n";
    if (ms % (2 * step) == 0)
      o << "<text x=\"" << fmt(x(ms)) << "\" y=\"" << fmt(axisY + 15) << "\" fill=\"#666\" font-size=\"10\" "
        << "text-anchor=\"middle\">" << ms << "</text>\n";
  }
  o << "<text x=\"" << fmt(left + plotWidth) << "\" y=\"" << fmt(height - 4) << "\" fill=\"#666\" text-anchor=\"end\">"
    << "ms (" << duration << ")</text>\n</svg>\n";
  return o.str();
}

}  // namespace kouxing::coart
