// The whole of a file, for the tests and their tools (throws naming the path it cannot read).
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kouxing::test {

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace kouxing::test
