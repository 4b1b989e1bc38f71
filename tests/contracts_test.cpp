// The libraries' contracts as a program calling them meets them (issue 21's table): each call
// that crashed or went on without a word now throws kouxing::Error of the kind that says whose
// fault it is, with the place as fields where an input is to blame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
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

}  // namespace
}  // namespace kouxing
