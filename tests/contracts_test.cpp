// The libraries' contracts as a program calling them meets them (issue 21's table): each call
// that crashed or went on without a word now throws kouxing::Error of the kind that says whose
// fault it is, with the place as fields where an input is to blame.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "coart/blend.h"
#include "frontend/simplify.h"
#include "kouxing/error.h"
#include "muscle/face_model.h"
#include "muscle/rig.h"
#include "test_data.h"
#include "visemes/assign.h"

namespace kouxing {
namespace {

// The kind of the kouxing::Error that `call` throws; a test failure when it throws none.
std::optional<ErrorKind> kindThrown(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    EXPECT_FALSE(e.message().empty());
    return e.kind();
  }
  ADD_FAILURE() << "no kouxing::Error";
  return std::nullopt;
}

visemes::VisemeTrack track(const std::string& text) {
  return visemes::assignVisemes(frontend::timePhones(test::frontend().analyse(text), test::durations(), 4.5),
                                test::visemeTable());
}

TEST(Contracts, TheSamplerRefusesWhatItCannotSample) {
  const auto t = track("八八");
  coart::Options o;
  o.fps = 0;  // had divided by zero (SIGFPE)
  EXPECT_EQ(kindThrown([&] { coart::sampleCurves(t, test::visemeTable(), o); }), ErrorKind::Argument);
  o.fps = -5;  // had made one frame
  EXPECT_EQ(kindThrown([&] { coart::sampleCurves(t, test::visemeTable(), o); }), ErrorKind::Argument);
  o.fps = 30;
  auto unsorted = t;  // unsorted and overlapping: had made nine frames
  std::swap(unsorted[0], unsorted[2]);
  unsorted[1].endMs = unsorted[2].startMs + 50;
  EXPECT_EQ(kindThrown([&] { coart::sampleCurves(unsorted, test::visemeTable(), o); }), ErrorKind::Argument);
  auto gapped = t;  // a gap: pauses are segments of their own
  gapped[1].startMs += 10;
  EXPECT_EQ(kindThrown([&] { coart::sampleCurves(gapped, test::visemeTable(), o); }), ErrorKind::Argument);
  EXPECT_NO_THROW(coart::sampleCurves(t, test::visemeTable(), o));
}

TEST(Contracts, AFaceModelRefusesARigOutsideItsMesh) {
  const auto& model = test::faceModel();
  auto rig = model.rig();
  rig.lowerLip.push_back(static_cast<std::uint32_t>(model.rest().skin.positions.size()) +
                         7);  // had read outside (SIGSEGV)
  EXPECT_EQ(kindThrown([&] { muscle::FaceModel(model.rest(), rig); }), ErrorKind::Input);
  // the YAML reader checks the same (one validateRig for both)
  EXPECT_EQ(kindThrown([&] { muscle::parseRigYaml(muscle::writeRigYaml(rig), model.rest().skin); }), ErrorKind::Input);
}

TEST(Contracts, AMissingOpenCcDictionaryIsDataNotSilence) {
  frontend::Simplifier missing("no-such-opencc-config.json");  // had passed the text on unsimplified
  EXPECT_EQ(kindThrown([&] { missing("與時俱進"); }), ErrorKind::Data);
}

TEST(Contracts, BadInputCarriesItsPlaceAsFields) {
  try {
    test::frontend().analyse("中国\nzhong1gu\xff");
    FAIL() << "ill-formed UTF-8 read";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 9);
    const Error named = e.in("text.txt");
    EXPECT_EQ(std::string(named.what()), "text.txt:2:9: " + e.message());
    EXPECT_EQ(named.input(), "text.txt");
  }
}

// Library messages say what is wrong in the library's terms, never a flag of the CLI.
TEST(Contracts, LibraryMessagesNameNoCommandLineFlag) {
  coart::Options o;
  o.fps = 0;
  try {
    coart::sampleCurves(track("八"), test::visemeTable(), o);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  try {
    coart::methodFromName("spline");
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
}

// The header's promise, kept in the source: no library (every module but the tests, benches,
// fuzzers and tools) throws anything but a kouxing::Error (issue 39: ffmpeg that could not start
// was reported as "internal error", exit 3). std::bad_alloc, rethrown as the system's, is allowed.
TEST(Contracts, LibrariesThrowOnlyKouxingErrors) {
  namespace fs = std::filesystem;
  const fs::path root = KOUXING_SOURCE_DIR;
  int files = 0;
  for (const char* module : {"alive", "cli", "coart", "export", "frontend", "gltf", "media", "muscle", "pipeline",
                             "include", "render", "serve", "speech", "support", "viewer", "visemes", "python"}) {
    if (!fs::is_directory(root / module)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / module)) {
      const auto ext = entry.path().extension();
      if (ext != ".cpp" && ext != ".h") continue;
      std::ifstream in(entry.path());
      std::ostringstream text;
      text << in.rdbuf();
      const std::string source = text.str();
      ++files;
      // (clang-format leaves one space: "throw std::NAME")
      for (std::size_t at = source.find("throw std::"); at != std::string::npos;
           at = source.find("throw std::", at + 1)) {
        const std::size_t name = at + std::string_view("throw std::").size();
        const std::size_t end = source.find_first_not_of("abcdefghijklmnopqrstuvwxyz_", name);
        const std::string thrown = source.substr(name, end - name);
        if (thrown != "bad_alloc")
          ADD_FAILURE() << fs::relative(entry.path(), root).string() << ": throw std::" << thrown;
      }
    }
  }
  EXPECT_GT(files, 100);
}

// One table of exit statuses: docs/formats.md's rows (status | when | kind) are exitStatusOf's.
TEST(Contracts, TheExitStatusesAreTheDocsTable) {
  std::ifstream in(std::filesystem::path(KOUXING_SOURCE_DIR) / "docs" / "formats.md");
  std::string line;
  std::map<std::string, int> documented;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0 || line.size() < 5 || !std::isdigit(static_cast<unsigned char>(line[2]))) continue;
    ++rows;
    const int status = line[2] - '0';
    const std::size_t last = line.rfind('|', line.size() - 2);
    std::string kind = line.substr(last + 1, line.size() - last - 2);
    kind.erase(0, kind.find_first_not_of(' '));
    kind.erase(kind.find_last_not_of(' ') + 1);
    if (!kind.empty()) documented[kind] = status;
  }
  EXPECT_EQ(rows, 8);
  const std::pair<const char*, ErrorKind> kinds[] = {
      {"input", ErrorKind::Input}, {"argument", ErrorKind::Argument}, {"data", ErrorKind::Data},
      {"limit", ErrorKind::Limit}, {"internal", ErrorKind::Internal}, {"voice", ErrorKind::Voice}};
  EXPECT_EQ(documented.size(), std::size(kinds));
  for (const auto& [name, kind] : kinds) {
    ASSERT_TRUE(documented.count(name)) << name << " is not in docs/formats.md's table";
    EXPECT_EQ(documented[name], exitStatusOf(kind)) << name;
  }
}

// A broken invariant is an Internal error naming the function and the condition.
int checkedHalf(int even) {
  KOUXING_ASSERT(even % 2 == 0, "an even number was promised");
  return even / 2;
}

TEST(Contracts, AnAssertionNamesTheFunctionAndTheCondition) {
  EXPECT_EQ(checkedHalf(4), 2);
  try {
    checkedHalf(3);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Internal);
    EXPECT_NE(e.message().find("checkedHalf"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("an even number was promised"), std::string::npos);
    EXPECT_NE(e.message().find("even % 2 == 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace kouxing
