// The lines of a batch manifest (pipeline/manifest.h).
#include "pipeline/manifest.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "frontend/text.h"
#include "kouxing/error.h"
#include "support/json.h"
#include "support/numbers.h"

namespace kouxing::pipeline {

namespace {

std::vector<std::string> splitOn(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= text.size(); ++k)
    if (k == text.size() || text[k] == separator) {
      parts.emplace_back(text.substr(start, k - start));
      start = k + 1;
    }
  return parts;
}

bool knownField(const std::string& key) {
  return key == "id" || key == "outputs" ||
         std::find(kManifestFields.begin(), kManifestFields.end(), key) != kManifestFields.end();
}

// A name as messages show it: ill-formed bytes and controls as \xNN, at most 40 bytes.
std::string shownName(std::string_view name) {
  std::string out;
  frontend::forEachCodePoint(name.substr(0, 40), [&](char32_t cp, std::string_view raw) {
    if (cp == frontend::kIllFormed || cp < 0x20 || frontend::isControl(cp)) {
      char hex[8];
      for (unsigned char c : raw) std::snprintf(hex, sizeof hex, "\\x%02X", c), out += hex;
    } else {
      out += raw;
    }
  });
  return "'" + out + (name.size() > 40 ? "…'" : "'");
}

}  // namespace

std::vector<std::string> manifestList(std::string_view text) { return splitOn(text, ','); }

std::string manifestIdProblem(std::string_view id) {
  if (id.empty()) return "the id is empty";
  if (id.size() > kManifestIdBytes) return "the id is longer than " + std::to_string(kManifestIdBytes) + " bytes";
  if (id.front() == '.') return "the id starts with '.'";
  std::string problem;
  frontend::forEachCodePoint(id, [&](char32_t cp, std::string_view) {
    if (!problem.empty()) return;
    if (cp == frontend::kIllFormed)
      problem = "the id is not UTF-8";
    else if (cp == '/' || cp == '\\')
      problem = "the id has a path separator";
    else if (cp < 0x20 || frontend::isControl(cp) ||
             (cp < 0x80 && std::string_view(" :*?\"<>|").find(static_cast<char>(cp)) != std::string_view::npos))
      problem = "the id has a character that file names should not (space, control, or one of :*?\"<>|)";
  });
  return problem;
}

ManifestParser::ManifestParser(bool tsv, std::vector<std::string> defaultOutputs)
    : tsv_(tsv), defaultOutputs_(std::move(defaultOutputs)) {}

std::optional<ManifestLine> ManifestParser::line(std::string_view text, std::size_t number) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  // the byte order mark that spreadsheets and Windows editors write before the first line
  if (number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  if (text.find_first_not_of(" \t") == std::string_view::npos || text.front() == '#') return std::nullopt;
  ManifestLine line;
  line.number = number;
  if (tsv_ && header_.empty()) {
    header_ = splitOn(text, '\t');
    if (std::find(header_.begin(), header_.end(), "id") == header_.end())
      throw Error(ErrorKind::Input, "the TSV header must name an id column", {}, static_cast<int>(number));
    for (const auto& column : header_)
      if (!knownField(column))
        throw Error(ErrorKind::Input, "unknown column " + shownName(column), {}, static_cast<int>(number));
    return std::nullopt;
  }
  if (tsv_) {
    const auto cells = splitOn(text, '\t');
    if (cells.size() > header_.size())
      line.error = "more cells (" + std::to_string(cells.size()) + ") than the header's columns";
    else
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (!cells[k].empty()) line.fields[header_[k]] = cells[k];
    return checked(std::move(line));
  }
  const support::Json object = support::Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (object.is_discarded() || !object.is_object()) {
    line.error = "not a JSON object";
    return checked(std::move(line));
  }
  for (const auto& [key, value] : object.items()) {
    if (!knownField(key)) {
      line.error = "unknown field " + shownName(key);
      break;
    }
    if (key == "outputs" && value.is_array()) {
      std::string joined;
      for (const auto& v : value) {
        if (!v.is_string()) {
          line.error = "\"outputs\" must be a list of names";
          break;
        }
        joined += (joined.empty() ? "" : ",") + v.get<std::string>();
      }
      line.fields[key] = joined;
    } else if (value.is_string()) {
      line.fields[key] = value.get<std::string>();
    } else if (value.is_boolean()) {
      line.fields[key] = value.get<bool>() ? "true" : "false";
    } else if (value.is_number_integer()) {
      line.fields[key] = value.is_number_unsigned() ? std::to_string(value.get<unsigned long long>())
                                                    : std::to_string(value.get<long long>());
    } else if (value.is_number()) {
      line.fields[key] = support::shortest(static_cast<float>(value.get<double>()));
    } else if (!value.is_null()) {
      line.error = "\"" + key + "\" must be a string, a number or true/false";
    }
    if (!line.error.empty()) break;
  }
  return checked(std::move(line));
}

ManifestLine ManifestParser::checked(ManifestLine line) {
  line.index = index_++;
  if (!line.error.empty()) return line;
  auto& f = line.fields;
  line.id = f.count("id") ? f["id"] : "";
  if (auto problem = manifestIdProblem(line.id); !problem.empty()) return line.error = problem, line;
  // an id once (the outputs are named by it): the second line with it is the wrong one
  if (!ids_.insert(line.id).second) return line.error = "the id " + line.id + " is also an earlier line's", line;
  const auto sources = f.count("text") + f.count("syllables") + f.count("textgrid");
  if (sources != 1) return line.error = "give one of text, syllables or textgrid", line;
  if (f.count("still") && f["still"] != "true" && f["still"] != "false")
    return line.error = "still must be true or false", line;
  line.outputs = f.count("outputs") ? manifestList(f["outputs"]) : defaultOutputs_;
  for (const auto& o : line.outputs)
    if (std::find(kManifestOutputs.begin(), kManifestOutputs.end(), o) == kManifestOutputs.end())
      return line.error = "unknown output " + shownName(o) + " (mp4, wav, textgrid, curves or glb)", line;
  if (line.outputs.empty()) return line.error = "no outputs", line;
  return line;
}

}  // namespace kouxing::pipeline
