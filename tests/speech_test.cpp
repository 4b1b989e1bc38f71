// Speech from the helper (speech/speech.h): its output parsed or refused with a reason, its
// syllables found from espeak-ng's events, and kouxing's phones retimed to follow them.
#include "speech/speech.h"

#include <gtest/gtest.h>

#include <string>

#include "test_data.h"

using namespace kouxing;

namespace {

// espeak-ng 1.51's events for "zhong1 guo2 ke1 da4" (cmn-latn-pinyin, 22,050 Hz; FACTS.md),
// with `samples` samples of a ramp.
std::string helperOutput(int samples = 24043) {
  std::string out =
      "kouxing-speak 1\nrate 22050\n"
      "event 0 word 1\nevent 11 phoneme ts.\nevent 125 phoneme ong\nevent 392 phoneme _|\n"
      "event 392 word 8\nevent 431 phoneme k\nevent 457 phoneme uo\nevent 612 phoneme _|\n"
      "event 612 word 13\nevent 651 phoneme kh\nevent 718 phoneme o-\nevent 862 phoneme _|\n"
      "event 862 word 17\nevent 901 phoneme t\nevent 921 phoneme A\nevent 1083 phoneme _|\n"
      "event 1083 phoneme _:\nevent 1090 phoneme _\nevent 1090 end -\n";
  out += "samples " + std::to_string(samples) + "\n";
  for (int i = 0; i < samples; ++i) {
    const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(i % 200 - 100));
    out += static_cast<char>(v & 0xff);
    out += static_cast<char>(v >> 8);
  }
  return out;
}

}  // namespace

TEST(Speech, ParsesTheHelpersOutput) {
  const auto s = speech::parseSpeech(helperOutput());
  EXPECT_EQ(s.sampleRate, 22050);
  EXPECT_EQ(s.samples.size(), 24043u);
  EXPECT_EQ(s.samples[0], -100);
  EXPECT_EQ(s.samples[150], 50);
  EXPECT_EQ(s.durationMs(), 1090);
  ASSERT_EQ(s.events.size(), 19u);
  EXPECT_EQ(s.events[1], (speech::SpeechEvent{11, speech::SpeechEvent::Kind::Phoneme, "ts."}));
}

TEST(Speech, RefusesOutputThatIsNotTheHelpers) {
  const std::string good = helperOutput(10);
  auto refused = [](const std::string& text, const char* why) {
    try {
      speech::parseSpeech(text);
      ADD_FAILURE() << "accepted: " << why;
    } catch (const speech::SpeechError& e) {
      EXPECT_FALSE(std::string(e.what()).empty()) << why;
    }
  };
  refused("", "empty");
  refused("espeak 1\n", "another header");
  refused(good.substr(0, good.size() - 3), "samples cut short");
  refused(good + "xx", "more samples than announced");
  refused("kouxing-speak 1\nrate 2\nsamples 0\n", "a sample rate below 8 kHz");
  refused("kouxing-speak 1\nrate 22050\nevent 5 word 1\nevent 4 phoneme a\nsamples 0\n", "time going back");
  refused("kouxing-speak 1\nrate 22050\nevent 5 sound x\nsamples 0\n", "an unknown kind");
  refused("kouxing-speak 1\nrate 22050\nevent -1 word 1\nsamples 0\n", "a negative time");
  refused("kouxing-speak 1\nrate 22050\nevent 1 word", "a line without its end");
}

TEST(Speech, FindsTheSpokenSyllables) {
  const auto syllables = speech::spokenSyllables(speech::parseSpeech(helperOutput()));
  ASSERT_EQ(syllables.size(), 4u);
  EXPECT_EQ(syllables[0].startMs, 11);  // the first phoneme, not the word event at 0
  EXPECT_EQ(syllables[0].firstPhonemeEndMs, 125);
  EXPECT_EQ(syllables[0].endMs, 392);
  EXPECT_EQ(syllables[1].startMs, 431);
  EXPECT_EQ(syllables[3].firstPhonemeEndMs, 921);
  EXPECT_EQ(syllables[3].endMs, 1083);
}

// The phones follow the voice: each syllable where espeak-ng said it (after the leading
// silence), its initial ending with espeak-ng's first phoneme, the track gap-free from 0 to the
// speech's end plus the tail.
TEST(Speech, PhonesFollowTheSpeech) {
  const auto track = frontend::timePhones(test::frontend().analyse("中国科大"), test::durations(), 4.5);
  const auto s = speech::parseSpeech(helperOutput());
  const auto followed = speech::followSpeech(track, s, 200, 300);
  ASSERT_EQ(followed.syllables.size(), 4u);
  EXPECT_EQ(followed.syllables[0].startMs, 211);
  EXPECT_EQ(followed.syllables[2].startMs, 200 + 651);
  EXPECT_EQ(followed.syllables[3].endMs, 200 + 1083);
  EXPECT_EQ(followed.phones.front().startMs, 0);
  EXPECT_EQ(followed.phones.back().endMs, 200 + 1090 + 300);
  for (std::size_t p = 1; p < followed.phones.size(); ++p) {
    EXPECT_EQ(followed.phones[p].startMs, followed.phones[p - 1].endMs) << p;
    EXPECT_LE(followed.phones[p].startMs, followed.phones[p].endMs) << p;
  }
  // 科's initial kʰ: from espeak-ng's kh to its o-
  for (const auto& p : followed.phones)
    if (p.syllable == 2 && p.role == frontend::PhoneRole::Initial) {
      EXPECT_EQ(p.startMs, 200 + 651);
      EXPECT_EQ(p.endMs, 200 + 718);
    }
  // another number of syllables: refused
  const auto three = frontend::timePhones(test::frontend().analyse("中国科"), test::durations(), 4.5);
  EXPECT_THROW(speech::followSpeech(three, s, 200, 300), speech::SpeechError);
}

TEST(Speech, AudioStartsAfterTheLeadAndLastsTheVideo) {
  const auto s = speech::parseSpeech(helperOutput(441));  // 20 ms
  const std::string pcm = speech::pcmBytes(s, 200, 1000);
  ASSERT_EQ(pcm.size(), 22050u * 2);                           // 1 s
  EXPECT_EQ(pcm[4409 * 2], 0);                                 // still silence just before 200 ms
  EXPECT_EQ(static_cast<unsigned char>(pcm[4410 * 2]), 0x9c);  // −100, the first sample
  EXPECT_EQ(pcm[(4410 + 441) * 2 + 1], 0);                     // silence after the speech
}
