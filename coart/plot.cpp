#include "coart/plot.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace kouxing::coart {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string plotSvg(const ControlCurves& curves, const frontend::PhoneTrack& phones, const std::string& title) {
  std::vector<int> active;
  for (int k = 0; k < muscle::kControlCount; ++k)
    if (std::any_of(curves.frames.begin(), curves.frames.end(), [&](const auto& f) { return f[k] != 0; }))
      active.push_back(k);
  const int duration = std::max(phones.durationMs(), curves.timesMs.empty() ? 1 : curves.timesMs.back());
  const double left = 130, right = 20, laneHeight = 46, top = 40;
  const double width = std::clamp(duration * 0.8, 600.0, 4000.0);
  const double plotWidth = width - left - right;
  const double lanesBottom = top + laneHeight * static_cast<double>(active.size());
  const double height = lanesBottom + 80;
  auto x = [&](double ms) { return left + plotWidth * ms / std::max(duration, 1); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << fmt(left) << "\" y=\"22\" font-size=\"15\">" << escapeXml(title) << "</text>\n";
  // phone boundaries across all lanes
  for (const auto& p : phones.phones)
    o << "<line x1=\"" << fmt(x(p.startMs)) << "\" y1=\"" << fmt(top) << "\" x2=\"" << fmt(x(p.startMs)) << "\" y2=\""
      << fmt(lanesBottom + 50) << "\" stroke=\"#ddd\"/>\n";
  for (std::size_t lane = 0; lane < active.size(); ++lane) {
    const int k = active[lane];
    const double y0 = top + laneHeight * lane, y1 = y0 + laneHeight - 8;
    const double minimum = muscle::controlMinimum(static_cast<muscle::Control>(k));
    o << "<text x=\"" << fmt(left - 8) << "\" y=\"" << fmt((y0 + y1) / 2 + 4) << "\" text-anchor=\"end\">"
      << muscle::controlName(static_cast<muscle::Control>(k)) << "</text>\n";
    o << "<line x1=\"" << fmt(left) << "\" y1=\"" << fmt(y1) << "\" x2=\"" << fmt(left + plotWidth) << "\" y2=\""
      << fmt(y1) << "\" stroke=\"#999\"/>\n<polyline fill=\"none\" stroke=\"#1f5fa8\" stroke-width=\"1.6\" points=\"";
    for (std::size_t i = 0; i < curves.frames.size(); ++i) {
      const double v = (curves.frames[i][k] - minimum) / (1 - minimum);
      o << fmt(x(curves.timesMs[i])) << "," << fmt(y1 - v * (y1 - y0)) << " ";
    }
    o << "\"/>\n";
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
  o << "<text x=\"" << fmt(left) << "\" y=\"" << fmt(height - 6) << "\" fill=\"#666\">0 ms</text>\n";
  o << "<text x=\"" << fmt(left + plotWidth) << "\" y=\"" << fmt(height - 6) << "\" fill=\"#666\" text-anchor=\"end\">"
    << duration << " ms</text>\n</svg>\n";
  return o.str();
}

}  // namespace kouxing::coart
