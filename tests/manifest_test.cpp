// The batch manifest's lines (pipeline/manifest.h): fields as text, ids checked, one source,
// known outputs, TSV by its header, and every wrong line an error of its own.
#include "pipeline/manifest.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "kouxing/error.h"
#include "support/files.h"

namespace kouxing::pipeline {
namespace {

TEST(Manifest, JsonLinesGiveTheirFieldsAsText) {
  ManifestParser p(false, {"mp4"});
  EXPECT_FALSE(p.line("", 1));
  EXPECT_FALSE(p.line("# a comment", 2));
  const auto line =
      p.line(R"({"id": "s1", "text": "你好", "rate": 4.5, "fps": 25, "still": true, "outputs": ["mp4", "wav"]})", 3);
  ASSERT_TRUE(line);
  EXPECT_EQ(line->error, "");
  EXPECT_EQ(line->number, 3u);
  EXPECT_EQ(line->index, 0u);
  EXPECT_EQ(line->fields.at("rate"), "4.5");
  EXPECT_EQ(line->fields.at("fps"), "25");
  EXPECT_EQ(line->fields.at("still"), "true");
  EXPECT_EQ(line->outputs, (std::vector<std::string>{"mp4", "wav"}));
  const auto plain = p.line(R"({"id": "s2", "syllables": "s2.tsv"})", 4);
  EXPECT_EQ(plain->outputs, std::vector<std::string>{"mp4"});  // the batch's default
  EXPECT_EQ(plain->index, 1u);
}

TEST(Manifest, EachWrongLineSaysWhy) {
  ManifestParser p(false, {"mp4"});
  auto error = [&](const char* text) { return p.line(text, 1)->error; };
  EXPECT_EQ(error(R"({"id": "a", "text": "x"})"), "");
  EXPECT_EQ(error(R"({"id": "a", "text": "y"})"), "the id a is also an earlier line's");
  EXPECT_EQ(error(R"({"id": "../a", "text": "y"})"), "the id starts with '.'");
  EXPECT_EQ(error(R"({"id": "b/c", "text": "y"})"), "the id has a path separator");
  EXPECT_EQ(error(R"({"id": "b c", "text": "y"})").substr(0, 40), "the id has a character that file names s");
  EXPECT_EQ(error(R"({"text": "y"})"), "the id is empty");
  EXPECT_EQ(error(R"({"id": "d", "text": "y", "textgrid": "d.TextGrid"})"), "give one of text, syllables or textgrid");
  EXPECT_EQ(error(R"({"id": "e", "text": "y", "colour": 1})"), "unknown field 'colour'");
  EXPECT_EQ(error(R"({"id": "f", "text": "y", "outputs": ["avi"]})"),
            "unknown output 'avi' (mp4, wav, textgrid, curves or glb)");
  EXPECT_EQ(error(R"({"id": "g", "text": "y", "still": "yes"})"), "still must be true or false");
  EXPECT_EQ(error("[1, 2]"), "not a JSON object");
  EXPECT_EQ(error("{\"id\": \"\xff\", \"text\": \"y\"}"), "not a JSON object");  // not UTF-8
  EXPECT_EQ(p.line(R"({"id": "h", "text": "y"})", 20)->index, 12u);              // wrong lines count too
}

TEST(Manifest, TsvByItsHeader) {
  ManifestParser p(true, {"mp4"});
  EXPECT_FALSE(p.line("id\ttext\trate\toutputs", 1));
  const auto line = p.line("t1\t你好\t\tcurves,textgrid", 2);
  EXPECT_EQ(line->error, "");
  EXPECT_FALSE(line->fields.count("rate"));  // an empty cell is unset
  EXPECT_EQ(line->outputs, (std::vector<std::string>{"curves", "textgrid"}));
  EXPECT_EQ(p.line("t2\t中国\t3\tmp4\textra", 3)->error, "more cells (5) than the header's columns");
  ManifestParser noId(true, {"mp4"});
  EXPECT_THROW(noId.line("name\ttext", 1), Error);
  ManifestParser unknown(true, {"mp4"});
  EXPECT_THROW(unknown.line("id\tcolour", 1), Error);
}

// A UTF-8 byte order mark before the first line (as spreadsheets save a TSV) is not part of it.
TEST(Manifest, AByteOrderMarkBeforeTheFirstLineIsSkipped) {
  ManifestParser tsv(true, {"mp4"});
  EXPECT_FALSE(tsv.line("\xEF\xBB\xBFid\ttext", 1));
  EXPECT_EQ(tsv.line("t1\t你好", 2)->fields.at("id"), "t1");
  ManifestParser json(false, {"mp4"});
  EXPECT_EQ(json.line("\xEF\xBB\xBF{\"id\": \"a\", \"text\": \"八\"}", 1)->error, "");
  // in a later line of a TSV it is the line's own (the JSON reader skips one wherever it is)
  EXPECT_EQ(tsv.line("\xEF\xBB\xBFt2\t中国", 3)->fields.at("id"), "\xEF\xBB\xBFt2");
}

// The stream batch reads its manifest through (support::InputLines): every line once, the last
// without its line end too, a line over the cap an error naming it, a FIFO with no writer given
// up on after the wait.
TEST(InputLines, ReadsEachLineOnceAndStopsAtTheCapOrTheWait) {
  const auto folder = std::filesystem::temp_directory_path() / ("kouxing-lines-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto file = (folder / "m.jsonl").string();
  std::ofstream(file, std::ios::binary) << "one\r\n\ntwo\n" << std::string(100, 'x') << "\nlast";
  support::InputLines lines(file, 100, 1);
  std::string line;
  std::vector<std::string> got;
  while (lines.next(line)) got.push_back(line);
  EXPECT_EQ(got, (std::vector<std::string>{"one\r", "", "two", std::string(100, 'x'), "last"}));
  EXPECT_EQ(lines.number(), 5u);
  EXPECT_FALSE(lines.isStream());

  std::ofstream(file, std::ios::binary) << "one\n" << std::string(101, 'x') << "\nthree\n";
  support::InputLines capped(file, 100, 1);
  ASSERT_TRUE(capped.next(line));
  try {
    capped.next(line);
    ADD_FAILURE() << "a line over the cap was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("longer than"), std::string::npos) << e.what();
  }

  const auto fifo = (folder / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  support::InputLines waiting(fifo, 100, 0.2);  // opening does not wait for a writer
  EXPECT_TRUE(waiting.isStream());
  EXPECT_THROW(waiting.next(line), Error);
  EXPECT_THROW(support::InputLines(folder.string(), 100, 1), Error);  // a folder is no stream
  EXPECT_THROW(support::InputLines("/dev/zero", 100, 1), Error);      // nor is a device
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace kouxing::pipeline
