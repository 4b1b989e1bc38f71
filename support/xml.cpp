// The XML escaper (support/xml.h), walking UTF-8 with ICU's U8_NEXT.
#include "support/xml.h"

#include <unicode/utf8.h>

namespace kouxing::support {

std::string escapeXml(std::string_view s) {
  std::string out;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(s.data());
  const auto length = static_cast<std::int32_t>(s.size());
  std::int32_t i = 0;
  while (i < length) {
    const std::int32_t start = i;
    UChar32 cp = 0;
    U8_NEXT(bytes, i, length, cp);
    if (cp == '<')
      out += "&lt;";
    else if (cp == '>')
      out += "&gt;";
    else if (cp == '&')
      out += "&amp;";
    else if (cp == '"')
      out += "&quot;";
    else if (cp == '\n')
      out += "&#10;";
    else if (cp == '\t')
      out += "&#9;";
    else if (cp < 0 || (cp < 0x20 && cp != '\r') || cp == 0xFFFE || cp == 0xFFFF)
      out += "\uFFFD";  // not allowed in XML 1.0, even as a character reference
    else
      out.append(s.substr(static_cast<std::size_t>(start), static_cast<std::size_t>(i - start)));
  }
  return out;
}

}  // namespace kouxing::support
