// kouxing's one XML escaper (SVG plots, JUnit reports).
#pragma once

#include <string>
#include <string_view>

namespace kouxing::support {

// Text made safe inside XML 1.0 content and attribute values: & < > " escaped, newlines and
// tabs as character references, and what XML 1.0 does not allow even as a reference (controls,
// U+FFFE, U+FFFF, ill-formed UTF-8) as U+FFFD.
std::string escapeXml(std::string_view text);

}  // namespace kouxing::support
