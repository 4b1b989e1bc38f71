// Fuzz target: the whole frontend on arbitrary bytes — analysis (Latin words skipped, and
// spelled when the first byte is odd), timing and every writer.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "frontend/errors.h"
#include "frontend/track_io.h"
#include "frontend/utterance.h"

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
struct Setup {
  kouxing::frontend::Frontend frontend;
  kouxing::frontend::Frontend speller;
  kouxing::frontend::DurationModel durations;
};
Setup& setup() {
  const char* dir = std::getenv("KOUXING_DATA");
  std::string base = dir ? dir : "assets";
  using kouxing::frontend::Frontend;
  using kouxing::frontend::Lexicon;
  static Setup s{Frontend(Lexicon::fromBytes(slurp(base + "/lexicon.bin"))),
                 Frontend(Lexicon::fromBytes(slurp(base + "/lexicon.bin")), kouxing::frontend::LatinWords::Spell),
                 kouxing::frontend::parseDurationModel(slurp(base + "/durations.yaml"))};
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kouxing::frontend;
  Setup& s = setup();
  try {
    const Frontend& fe = size > 0 && (data[0] & 1) ? s.speller : s.frontend;
    Utterance u = fe.analyse(std::string_view(reinterpret_cast<const char*>(data), size));
    formatPinyin(u.syllables, ToneKind::Surface);
    formatPinyin(u.syllables, ToneKind::Neutral);
    if (u.syllables.empty()) return 0;
    PhoneTrack t = timePhones(u, s.durations, 4.5);
    if (t.speechMs() <= 0) std::abort();
    std::ostringstream out;
    writeTsv(out, t);
    writeJson(out, t);
    std::ostringstream grid;
    writeTextGrid(grid, t);
    // our own TextGrid must read back
    if (readTextGrid(grid.str(), s.durations).syllables.size() != t.syllables.size()) std::abort();
  } catch (const kouxing::InputError&) {
  }
  return 0;
}
