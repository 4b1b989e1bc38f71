// The duration model: rate, tone effects, lengthening, pauses, table validation.
#include <gtest/gtest.h>

#include <cmath>

#include "frontend/errors.h"
#include "test_data.h"

using namespace kouxing::frontend;
using kouxing::test::durations;
using kouxing::test::frontend;

namespace {
PhoneTrack timed(const std::string& text, double rate = 4.5) {
  return timePhones(frontend().analyse(text), durations(), rate);
}
int syllableMs(const PhoneTrack& t, std::size_t i) { return t.syllables[i].endMs - t.syllables[i].startMs; }
}  // namespace

TEST(Timing, SpeechMatchesTheRateWithinTwoPercent) {
  const char* texts[] = {"中国科大", "我们在银行门口等了一会儿，然后一起去长城。", "ni3 hao3", "啊",
                         "今天天气很好，我们去公园散步吧！你觉得怎么样？"};
  for (const char* text : texts) {
    for (double rate : {2.0, 3.0, 4.5, 6.0, 8.0}) {
      PhoneTrack t = timed(text, rate);
      const double expected = t.syllables.size() * 1000.0 / rate;
      EXPECT_LE(std::fabs(t.speechMs() - expected), 0.02 * expected) << text << " @" << rate;
    }
  }
}

TEST(Timing, TrackIsGapFreeMonotoneIntegerMilliseconds) {
  PhoneTrack t = timed("你好，世界！今天……很好。", 4.5);
  ASSERT_FALSE(t.phones.empty());
  EXPECT_EQ(t.phones.front().startMs, 0);
  for (std::size_t i = 0; i < t.phones.size(); ++i) {
    EXPECT_GT(t.phones[i].endMs, t.phones[i].startMs) << i;
    if (i) {
      EXPECT_EQ(t.phones[i].startMs, t.phones[i - 1].endMs) << i;
    }
  }
  // every syllable's phones tile it exactly
  for (std::size_t s = 0; s < t.syllables.size(); ++s) {
    int first = -1, last = -1;
    for (const auto& p : t.phones)
      if (p.syllable == static_cast<int>(s)) {
        if (first < 0) first = p.startMs;
        last = p.endMs;
      }
    EXPECT_EQ(first, t.syllables[s].startMs);
    EXPECT_EQ(last, t.syllables[s].endMs);
  }
}

TEST(Timing, ThirdToneLongestNeutralShortest) {
  // the same syllable in the same position (middle of a phrase) in each tone
  auto middle = [](const char* tone) { return syllableMs(timed(std::string("ta1 ma") + tone + " ta1"), 1); };
  const int t1 = middle("1"), t2 = middle("2"), t3 = middle("3"), t4 = middle("4"), t5 = middle("5");
  EXPECT_GT(t3, t2);
  EXPECT_GT(t2, t1);
  EXPECT_GT(t1, t4);
  EXPECT_GT(t4, t5);
}

TEST(Timing, PhraseFinalLengtheningAndPausesByPunctuation) {
  PhoneTrack t = timed("ma1 ma1 ma1, ma1 ma1 ma1");
  EXPECT_GT(syllableMs(t, 2), syllableMs(t, 1));  // before the comma
  EXPECT_GT(syllableMs(t, 5), syllableMs(t, 4));  // utterance end
  auto pauseAfterFirst = [](const char* punct) {
    return timed(std::string("ma1") + punct + "ma1").syllables[0].pauseAfterMs;
  };
  EXPECT_GT(pauseAfterFirst("，"), pauseAfterFirst("、"));
  EXPECT_GT(pauseAfterFirst("；"), pauseAfterFirst("，"));
  EXPECT_GT(pauseAfterFirst("。"), pauseAfterFirst("；"));
  EXPECT_GT(pauseAfterFirst("……"), pauseAfterFirst("。"));
  EXPECT_EQ(pauseAfterFirst(" "), 0);
}

TEST(Timing, SlowRateGivesThePapersCarefulReading) {
  PhoneTrack t = timed("中国科大", 2.0);
  EXPECT_NEAR(t.speechMs(), 2000, 40);
}

TEST(Timing, RateOutsideRangeIsRefused) {
  EXPECT_THROW(timed("ma1", 0.1), kouxing::Error);
  EXPECT_THROW(timed("ma1", 100), kouxing::Error);
  EXPECT_THROW(timed("ma1", std::nan("")), kouxing::Error);
}

TEST(Timing, DeterministicBytes) { EXPECT_EQ(timed("我们在银行门口等了一会儿"), timed("我们在银行门口等了一会儿")); }

TEST(DurationTable, ErrorsCarryLineAndColumn) {
  std::string good = kouxing::test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/durations.yaml");
  auto errorAt = [](const std::string& yaml) -> std::pair<int, std::string> {
    try {
      parseDurationModel(yaml);
    } catch (const kouxing::InputError& e) {
      return {e.line(), e.message()};
    }
    return {0, ""};
  };
  // an unknown phone class, on its own line
  std::string bad = good;
  bad.replace(bad.find("  sonorant:"), 11, "  sonorantt:");
  auto [line, msg] = errorAt(bad);
  EXPECT_GT(line, 1);
  EXPECT_NE(msg.find("sonorantt"), std::string::npos);
  // out of range
  bad = good;
  bad.replace(bad.find("phrase_final_factor: 1.4"), 24, "phrase_final_factor: -3");
  EXPECT_NE(errorAt(bad).second.find("phrase_final_factor"), std::string::npos);
  // broken YAML
  EXPECT_GT(errorAt("source: x\nphone_ms: [unclosed\n").first, 0);
  // missing field
  EXPECT_NE(errorAt("source: x\n").second.find("reference_rate"), std::string::npos);
}
