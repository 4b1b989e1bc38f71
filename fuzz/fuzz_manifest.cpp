// Fuzz target: a batch manifest's lines (pipeline/manifest.h), as JSON Lines and as TSV. A line it
// accepts names files safely (its id passes the check, nothing repeats an earlier id), has one
// source and known outputs; a wrong header is a kouxing::Error; nothing else escapes.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>

#include "kouxing/error.h"
#include "pipeline/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool tsv : {false, true}) {
    kouxing::pipeline::ManifestParser parser(tsv, {"mp4"});
    std::set<std::string> ids;
    std::size_t number = 0, start = 0, sentences = 0;
    try {
      for (std::size_t k = 0; k <= text.size(); ++k) {
        if (k < text.size() && text[k] != '\n') continue;
        const auto line = parser.line(text.substr(start, k - start), ++number);
        start = k + 1;
        if (!line) continue;
        if (line->number != number || line->index != sentences++) std::abort();
        if (!line->error.empty()) continue;
        if (!kouxing::pipeline::manifestIdProblem(line->id).empty() || !ids.insert(line->id).second) std::abort();
        if (line->fields.count("text") + line->fields.count("syllables") + line->fields.count("textgrid") != 1)
          std::abort();
        if (line->outputs.empty()) std::abort();
        for (const auto& o : line->outputs)
          if (std::find(kouxing::pipeline::kManifestOutputs.begin(), kouxing::pipeline::kManifestOutputs.end(), o) ==
              kouxing::pipeline::kManifestOutputs.end())
            std::abort();
      }
    } catch (const kouxing::Error&) {
      if (!tsv) std::abort();  // only a TSV header is an error of the whole manifest
    }
  }
  return 0;
}
