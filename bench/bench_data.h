// The built data (build/assets) that the benchmarks read, by file name.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace kouxing::bench {

inline std::string readData(const std::string& name) {
  std::ifstream in(std::string(KOUXING_DATA_DIR) + "/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace kouxing::bench
