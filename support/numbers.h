// Numbers as kouxing prints them, the same in every output and message.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace kouxing::support {

// The shortest form that reads back as the same float ("0.15", "1e-05").
inline std::string shortest(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// Three decimals ("%.3f"), never "-0.000".
inline std::string fixed3(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
  const std::string s = buf;
  return s == "-0.000" ? "0.000" : s;
}

}  // namespace kouxing::support
