// The lines of a batch manifest (kouxing batch, docs/corpus.md), parsed as values: JSON Lines (an
// object a line) or TSV (a header line naming the columns), each sentence's id, fields and outputs
// checked. The file is read by the caller, a line at a time.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace kouxing::pipeline {

// The outputs a line can ask for, and the fields it can set (besides id and outputs).
inline const std::vector<std::string> kManifestOutputs = {"mp4", "wav", "textgrid", "curves", "glb"};
inline const std::vector<std::string> kManifestFields = {"text",  "syllables",  "textgrid", "audio", "rate",
                                                         "voice", "pitch",      "view",     "size",  "fps",
                                                         "frame", "background", "seed",     "still"};
inline constexpr std::size_t kManifestIdBytes = 100;

// One sentence of the manifest.
struct ManifestLine {
  std::size_t number = 0;  // in the file, from 1
  std::size_t index = 0;   // among its sentences, from 0 (what shards count)
  std::string id;
  std::map<std::string, std::string> fields;  // as text: numbers as written, true/false
  std::vector<std::string> outputs;
  std::string error;  // what is wrong with the line; empty when nothing
};

// "mp4,wav" → {"mp4", "wav"}: a list as a TSV cell or --outputs writes it ("" is one empty name).
std::vector<std::string> manifestList(std::string_view text);

// Why `id` cannot name files (empty when it can): empty, over kManifestIdBytes, starting with '.',
// not UTF-8, a path separator, a space, a control or one of :*?"<>|.
std::string manifestIdProblem(std::string_view id);

class ManifestParser {
 public:
  ManifestParser(bool tsv, std::vector<std::string> defaultOutputs);
  // The line `number` of the file (without its line end): a sentence (its error set when it is
  // wrong), or nothing for a blank line, a comment (#…) and the TSV header. A TSV header that
  // names no id column or an unknown one throws kouxing::Error (the manifest is wrong).
  std::optional<ManifestLine> line(std::string_view text, std::size_t number);

 private:
  ManifestLine checked(ManifestLine line);

  bool tsv_;
  std::vector<std::string> defaultOutputs_, header_;
  std::size_t index_ = 0;
  std::unordered_set<std::string> ids_;  // seen, to refuse a second line with one
};

}  // namespace kouxing::pipeline
