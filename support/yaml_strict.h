// What yaml-cpp lets through and kouxing's tables must not: a key given twice in one map (the
// last would win without a word). Header-only, used by every YAML loader (frontend, visemes,
// muscle, the check command), so that all of them refuse the same things.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <string_view>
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

// What yaml-cpp does not say well, refused before it parses, each at its place (line and column
// from 0, as yaml-cpp's marks): an empty file (nothing but blanks and comments), collections
// nested deeper than kMaxYamlDepth (yaml-cpp's own guard says only "bad file"), and a second
// document (yaml-cpp's Load would ignore it). Then the one document, parsed.
inline constexpr int kMaxYamlDepth = 64;
inline YAML::Node loadYamlDocument(std::string_view text) {
  auto at = [&](std::size_t pos, int line, int column, const std::string& message) {
    YAML::Mark mark;
    mark.pos = static_cast<int>(pos), mark.line = line, mark.column = column;
    return YAML::ParserException(mark, message);
  };
  bool content = false;  // a line with something other than blanks, comments and a leading ---
  int line = 0, flowDepth = 0;
  std::size_t lineStart = 0;
  // where a document marker after content stands: content after it is a second document
  int endLine = -1;
  std::size_t endPos = 0;
  while (lineStart <= text.size()) {
    std::size_t end = text.find('\n', lineStart);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view row = text.substr(lineStart, end - lineStart);
    const bool marker = row.rfind("---", 0) == 0 || row.rfind("...", 0) == 0;
    if (marker && content && endLine < 0) endLine = line, endPos = lineStart;
    char quote = 0;
    int indent = -1;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const char c = row[k];
      if (indent < 0 && c != ' ') indent = static_cast<int>(k);
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '#' && (k == 0 || row[k - 1] == ' ' || row[k - 1] == '\t')) break;
      if (c == '"' || c == '\'') {
        if (k == 0 || std::string_view(" \t[{,:-").find(row[k - 1]) != std::string_view::npos) quote = c;
        continue;
      }
      if (c != ' ' && c != '\t' && c != '\r' && !(marker && k < 3)) {
        if (endLine >= 0) throw at(endPos, endLine, 0, "a second YAML document (a file holds one)");
        content = true;
      }
      if (c == '[' || c == '{') {
        if (++flowDepth > kMaxYamlDepth)
          throw at(lineStart + k, line, static_cast<int>(k),
                   "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
      } else if ((c == ']' || c == '}') && flowDepth > 0) {
        --flowDepth;
      }
    }
    // block nesting: each level indents at least one more space, or is one more "- " on the line
    std::size_t dashes = 0, k = indent < 0 ? row.size() : static_cast<std::size_t>(indent);
    while (k + 1 < row.size() && row[k] == '-' && (row[k + 1] == ' ' || row[k + 1] == '\t')) {
      ++dashes, k += 2;
      while (k < row.size() && (row[k] == ' ' || row[k] == '\t')) ++k;
    }
    if ((indent > 2 * kMaxYamlDepth || dashes > static_cast<std::size_t>(kMaxYamlDepth)) && content)
      throw at(lineStart, line, std::max(indent, 0),
               "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
    ++line;
    lineStart = end + 1;
  }
  if (!content) throw at(0, 0, 0, "the file is empty (a YAML map was expected)");
  return YAML::Load(std::string(text));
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
