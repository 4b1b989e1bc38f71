// An SVG plot of control curves for a linguist: each active control over time, one lane each,
// with the phones and syllables drawn underneath at their times. Pure: returns the text.
#pragma once

#include <string>

#include "coart/blend.h"
#include "frontend/track.h"

namespace kouxing::coart {

std::string plotSvg(const ControlCurves& curves, const frontend::PhoneTrack& phones, const std::string& title);

// Text made safe inside XML (SVG, JUnit reports): & < > " escaped.
std::string escapeXml(const std::string& text);

}  // namespace kouxing::coart
