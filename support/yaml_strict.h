// What yaml-cpp lets through and kouxing's tables must not: a key given twice in one map (the
// last would win without a word). Header-only, used by every YAML loader (frontend, visemes,
// muscle, the check command), so that all of them refuse the same things.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <utility>

namespace kouxing::support {

// The first key that repeats within a map anywhere under `node` (its place and text), or
// nothing. An alias shares its anchor's node, which is walked once (an alias bomb stays cheap).
inline std::optional<std::pair<YAML::Mark, std::string>> firstDuplicateKey(const YAML::Node& node) {
  std::set<int> visited;  // positions of the maps and sequences already walked
  std::optional<std::pair<YAML::Mark, std::string>> found;
  auto walk = [&](auto& self, const YAML::Node& n, int depth) -> void {
    if (found || depth > 256 || !(n.IsMap() || n.IsSequence()) || !visited.insert(n.Mark().pos).second) return;
    if (n.IsMap()) {
      std::set<std::string> keys;
      for (const auto& kv : n) {
        if (kv.first.IsScalar() && !keys.insert(kv.first.Scalar()).second) {
          found = std::make_pair(kv.first.Mark(), kv.first.Scalar());
          return;
        }
        self(self, kv.second, depth + 1);
      }
    } else {
      for (const auto& item : n) self(self, item, depth + 1);
    }
  };
  walk(walk, node, 0);
  return found;
}

}  // namespace kouxing::support
