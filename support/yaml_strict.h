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

// yaml-cpp's message in words a table's author can act on ("bad conversion" says nothing), and
// its place, 1-based (a mark yaml-cpp left unset reads as line 1, column 1, never 0:0).
inline std::string yamlMessage(const YAML::Exception& e) {
  if (e.msg.rfind("bad conversion", 0) == 0)
    return "the value here has the wrong type (a text, a number, a list or a map, as docs/formats.md says)";
  return e.msg;
}
inline int yamlLine(const YAML::Exception& e) { return e.mark.line >= 0 ? e.mark.line + 1 : 1; }
inline int yamlColumn(const YAML::Exception& e) { return e.mark.column >= 0 ? e.mark.column + 1 : 1; }

}  // namespace kouxing::support
