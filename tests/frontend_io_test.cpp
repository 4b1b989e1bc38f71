// Track formats: TextGrid and syllable-table round trips, aligner input, malformed files.
#include <gtest/gtest.h>

#include <sstream>

#include "frontend/errors.h"
#include "frontend/track_io.h"
#include "test_data.h"

using namespace kouxing::frontend;
using kouxing::InputError;
using kouxing::test::durations;
using kouxing::test::frontend;

namespace {
PhoneTrack sample() {
  return timePhones(frontend().analyse("我们在银行门口等了一会儿，然后去长城。"), durations(), 4.5);
}
std::string tsv(const PhoneTrack& t) {
  std::ostringstream s;
  writeTsv(s, t);
  return s.str();
}
}  // namespace

TEST(TrackIo, TsvHeaderAndMustShowRows) {
  std::string out = tsv(timePhones(frontend().analyse("中国科大"), durations(), 4.5));
  EXPECT_EQ(out.substr(0, out.find('\n')), "start_ms\tend_ms\tphone\tinitial\tfinal\tsyllable\ttone");
  EXPECT_NE(out.find("\tʈʂ\tzh\tong\tzhong1\t1\n"), std::string::npos);
  EXPECT_NE(out.find("\tkʰ\tk\te\tke1\t1\n"), std::string::npos);
}

TEST(TrackIo, TextGridRoundTrip) {
  PhoneTrack t = sample();
  std::ostringstream grid;
  writeTextGrid(grid, t);
  PhoneTrack back = readTextGrid(grid.str(), durations());
  EXPECT_EQ(tsv(back), tsv(t));
  ASSERT_EQ(back.syllables.size(), t.syllables.size());
  for (std::size_t i = 0; i < t.syllables.size(); ++i) {
    EXPECT_EQ(back.syllables[i].startMs, t.syllables[i].startMs);
    EXPECT_EQ(back.syllables[i].pauseAfterMs, t.syllables[i].pauseAfterMs);
  }
}

TEST(TrackIo, SyllableTableRoundTrip) {
  PhoneTrack t = sample();
  std::ostringstream table;
  writeSyllableTable(table, t);
  PhoneTrack back = timeGivenSyllables(readSyllableTable(table.str()), durations());
  EXPECT_EQ(tsv(back), tsv(t));
}

TEST(TrackIo, SyllableTableErrors) {
  auto errorAt = [](const std::string& text) -> std::pair<int, int> {
    try {
      readSyllableTable(text);
    } catch (const InputError& e) {
      return {e.line(), e.column()};
    }
    return {0, 0};
  };
  EXPECT_EQ(errorAt("zhong1 200 0\nguo9 200 0\n"), std::make_pair(2, 1));
  EXPECT_EQ(errorAt("zhong1 200 0\nguo2 2x0\n"), std::make_pair(2, 6));
  EXPECT_EQ(errorAt("zhong1\n"), std::make_pair(1, 1));
  EXPECT_EQ(errorAt("# only a comment\n"), std::make_pair(1, 1));
  EXPECT_EQ(errorAt("zhong1 0\n"), std::make_pair(1, 8));
  EXPECT_EQ(errorAt("zhong1 99999999\n"), std::make_pair(1, 8));
  EXPECT_NE(errorAt("zh\xffong 1\n").first, 0);
}

// A short-format TextGrid as an aligner might write it, with MFA-style IPA labels and
// Chao tone letters, and no syllable tier: syllables are rebuilt from the phones.
TEST(TrackIo, AlignerTextGridWithIpaPhones) {
  const char* grid =
      "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1.2\n<exists>\n1\n"
      "\"IntervalTier\"\n\"speaker1 - phones\"\n0\n1.2\n9\n"
      "0\n0.1\n\"\"\n0.1\n0.18\n\"ʈʂ\"\n0.18\n0.3\n\"ʊ˥˥\"\n0.3\n0.36\n\"ŋ\"\n"
      "0.36\n0.42\n\"k\"\n0.42\n0.48\n\"w\"\n0.48\n0.6\n\"o˧˥\"\n0.6\n0.7\n\"sil\"\n0.7\n1.2\n\"aj˥˩\"\n";
  PhoneTrack t = readTextGrid(grid, durations());
  ASSERT_EQ(t.syllables.size(), 3u);
  EXPECT_EQ(toNumbered(t.syllables[0].spoken.syllable), "zhong1");
  EXPECT_EQ(toNumbered(t.syllables[1].spoken.syllable), "guo2");
  EXPECT_EQ(toNumbered(t.syllables[2].spoken.syllable), "ai4");
  EXPECT_EQ(t.syllables[0].startMs, 100);
  EXPECT_EQ(t.syllables[1].endMs, 600);
  EXPECT_EQ(t.syllables[1].pauseAfterMs, 100);
  EXPECT_EQ(t.phones.front().phone, Phone::Silence);
  EXPECT_EQ(t.phones[1].startMs, 100);
  EXPECT_EQ(t.phones[1].endMs, 180);  // the aligner's own boundary is kept
}

// A syllable tier whose phones do not tile it (an aligner's tiers a little apart: here p begins
// before the syllable): the syllable's phones are timed by the model inside it, and nothing else
// (no lead or tail of the model's own) is added or moved.
TEST(TrackIo, SyllablesTheirPhonesDoNotTileAreTimedWhereTheyLie) {
  const char* grid =
      "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n2\n"
      "\"IntervalTier\"\n\"syllables\"\n0\n1\n3\n0\n0.3\n\"\"\n0.3\n0.6\n\"ba1\"\n0.6\n1\n\"\"\n"
      "\"IntervalTier\"\n\"phones\"\n0\n1\n4\n0\n0.25\n\"\"\n0.25\n0.35\n\"p\"\n0.35\n0.6\n\"a\"\n0.6\n1\n\"\"\n";
  PhoneTrack t = readTextGrid(grid, durations());
  ASSERT_EQ(t.syllables.size(), 1u);
  ASSERT_EQ(t.phones.size(), 4u);  // silence, p, a, silence
  EXPECT_EQ(t.phones[0].endMs, 300);
  EXPECT_EQ(t.phones[1].phone, Phone::P);
  EXPECT_EQ(t.phones[1].startMs, 300);
  EXPECT_EQ(t.phones[2].endMs, 600);
  EXPECT_EQ(t.phones[3].startMs, 600);
  EXPECT_EQ(t.phones[3].endMs, 1000);
}

// Labels the tiers disagree on, or that are no phone at all, are errors at their place (issue 20).
TEST(TrackIo, UnknownLabelsAndDisagreeingTiersAreRefused) {
  auto errorOf = [](const std::string& label, const std::string& syllable = "zhong1") -> std::string {
    const std::string grid =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n2\n"
        "\"IntervalTier\"\n\"syllables\"\n0\n1\n3\n0\n0.2\n\"\"\n0.2\n0.5\n\"" +
        syllable +
        "\"\n0.5\n1\n\"\"\n"
        "\"IntervalTier\"\n\"phones\"\n0\n1\n5\n0\n0.2\n\"\"\n0.2\n0.3\n\"ʈʂ\"\n0.3\n0.4\n\"" +
        label + "\"\n0.4\n0.5\n\"ŋ\"\n0.5\n1\n\"\"\n";
    try {
      readTextGrid(grid, durations());
    } catch (const InputError& e) {
      return std::to_string(e.line()) + ":" + std::to_string(e.column()) + " " + e.message();
    }
    return "accepted";
  };
  EXPECT_EQ(errorOf("ʊ"), "accepted");
  EXPECT_EQ(errorOf("ʊ˥˥"), "accepted");  // MFA's tone letters
  auto startsWith = [](const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; };
  EXPECT_PRED2(startsWith, errorOf("ʘ"), "33:1 unknown phone label 'ʘ' (kouxing's IPA");
  EXPECT_PRED2(startsWith, errorOf("\"\""), "33:1 unknown phone label '\"' (");
  EXPECT_PRED2(startsWith, errorOf(std::string("a\0b", 3)), "33:1 unknown phone label 'a\\x00b' (");
  EXPECT_PRED2(startsWith, errorOf("x"),
               "16:1 the syllables tier says 'zhong1' (ʈʂ ʊ ŋ) where the phones tier has ʈʂ x ŋ (200–500 ms)");
  // a tier of pauses only, and an odd-length UTF-16 file
  const std::string pauses =
      "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n1\n"
      "\"IntervalTier\"\n\"phones\"\n0\n1\n1\n0\n1\n\"sil\"\n";
  EXPECT_THROW(readTextGrid(pauses, durations()), InputError);
  std::string odd = "\xFF\xFE";
  for (char c : std::string("File type")) odd += c, odd += '\0';
  odd += 'x';
  EXPECT_THROW(readTextGrid(odd, durations()), InputError);
}

// Pinyin-style phones (initials and toned finals), as from pinyin-dictionary aligners.
TEST(TrackIo, AlignerTextGridWithPinyinPhones) {
  const char* grid =
      "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\nxmin = 0\nxmax = 0.5\ntiers? <exists>\nsize = 1\n"
      "item []:\n  item [1]:\n    class = \"IntervalTier\"\n    name = \"phones\"\n    xmin = 0\n    xmax = 0.5\n"
      "    intervals: size = 4\n    intervals [1]:\n      xmin = 0\n      xmax = 0.1\n      text = \"n\"\n"
      "    intervals [2]:\n      xmin = 0.1\n      xmax = 0.25\n      text = \"i3\"\n"
      "    intervals [3]:\n      xmin = 0.25\n      xmax = 0.3\n      text = \"h\"\n"
      "    intervals [4]:\n      xmin = 0.3\n      xmax = 0.5\n      text = \"ao3\"\n";
  PhoneTrack t = readTextGrid(grid, durations());
  ASSERT_EQ(t.syllables.size(), 2u);
  EXPECT_EQ(toNumbered(t.syllables[0].spoken.syllable), "ni3");
  EXPECT_EQ(toNumbered(t.syllables[1].spoken.syllable), "hao3");
  EXPECT_EQ(t.syllables[1].startMs, 250);
}

TEST(TrackIo, MalformedTextGridsGiveLineAndColumn) {
  auto lineOf = [](const std::string& text) {
    try {
      readTextGrid(text, durations());
    } catch (const InputError& e) {
      return e.line();
    }
    return 0;
  };
  EXPECT_EQ(lineOf("hello"), 1);
  EXPECT_EQ(lineOf("File type = \"ooTextFile\"\nObject class = \"Sound\"\n"), 1);
  EXPECT_EQ(lineOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n\"IntervalTier\"\n"
                   "\"phones\"\n0\n1\n1\n0\n1\n\"qqq\"\n"),
            12);  // the interval that holds the label starts on line 12
  EXPECT_EQ(lineOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n\"IntervalTier\"\n"
                   "\"phones\"\n0\n1\n2\n0.5\n1\n\"a\"\n0.2\n0.4\n\"a\"\n"),
            15);  // out of order
  EXPECT_EQ(lineOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n\"IntervalTier\"\n"
                   "\"phones\"\n0\n1\n1\n0\n9000000\n\"a\"\n"),
            12);  // longer than a day: its times would not fit
  EXPECT_GT(lineOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n\"IntervalTier\"\n"
                   "\"words\"\n0\n1\n0\n"),
            0);  // no phones tier
  EXPECT_GT(lineOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n5\n"), 0);  // truncated
  EXPECT_GT(lineOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n\"unterminated"), 0);
}

TEST(TrackIo, Utf16TextGrid) {
  std::ostringstream grid;
  writeTextGrid(grid, sample());
  std::string utf8 = grid.str(), utf16 = "\xFF\xFE";
  std::u32string cps;
  for (std::size_t i = 0; i < utf8.size();) {
    unsigned char b = static_cast<unsigned char>(utf8[i]);
    int len = b < 0x80 ? 1 : b < 0xE0 ? 2 : b < 0xF0 ? 3 : 4;
    char32_t cp = len == 1 ? b : (b & (0xFF >> (len + 1)));
    for (int k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3F);
    cps += cp;
    i += len;
  }
  for (char32_t cp : cps) {
    utf16 += static_cast<char>(cp & 0xFF);
    utf16 += static_cast<char>((cp >> 8) & 0xFF);
  }
  EXPECT_EQ(tsv(readTextGrid(utf16, durations())), tsv(sample()));
}
