// Speech from the helper (speech/speech.h): its output parsed or refused with a reason, its
// sounds aligned to the script's syllables (speech/align.h), and kouxing's phones retimed to follow them.
#include "speech/speech.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "speech/align.h"
#include "speech/voice.h"
#include "speech/warp.h"
#include "test_data.h"

using namespace kouxing;

namespace {

// espeak-ng 1.51's events for "zhong1 guo2 ke1 da4" (cmn-latn-pinyin, 22,050 Hz, as measured on Debian 12),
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

TEST(Speech, FindsTheSpokenUnits) {
  const auto units = speech::spokenUnits(speech::parseSpeech(helperOutput()));
  ASSERT_EQ(units.size(), 4u);
  EXPECT_EQ(units[0].startMs, 11);  // the first phoneme, not the word event at 0
  EXPECT_EQ(units[0].firstPhonemeEndMs, 125);
  EXPECT_EQ(units[0].endMs, 392);
  EXPECT_EQ(units[0].textPosition, 1);
  EXPECT_EQ(units[0].phonemes, (std::vector<std::string>{"ts.", "ong"}));
  EXPECT_EQ(units[1].startMs, 431);
  EXPECT_EQ(units[3].textPosition, 17);
  EXPECT_EQ(units[3].firstPhonemeEndMs, 921);
  EXPECT_EQ(units[3].endMs, 1083);
}

TEST(Speech, ScriptsTheSurfacePinyinWithItsPlaces) {
  const auto script = speech::makeScript(test::frontend().analyse("你好，中国。").syllables);
  EXPECT_EQ(script.text, "ni2 hao3, zhong1 guo2.");
  ASSERT_EQ(script.syllables.size(), 4u);
  EXPECT_EQ(script.syllables[0].textPosition, 1);
  EXPECT_EQ(script.syllables[1].textPosition, 5);
  EXPECT_EQ(script.syllables[2].textPosition, 11);
  EXPECT_EQ(script.syllables[3].textPosition, 18);
  EXPECT_EQ(script.syllables[0].syllable.tone, 2);  // third-tone sandhi
}

namespace {

// espeak-ng 1.51's events for 然后回家吃饭，晚上看书 (ran2 hou4 hui2 jia1 chi1 fan4, wan3 shang5
// kan4 shu1): after the clause's end it sends a word event (at 31, the space after the comma)
// that sounds nothing. Counting word events found 11 syllables for 10.
const char* kClauseEvents =
    "event 0 word 1\nevent 11 phoneme z.\nevent 72 phoneme a\nevent 200 phoneme n\nevent 293 phoneme _|\n"
    "event 293 word 6\nevent 305 phoneme X\nevent 410 phoneme ou\nevent 561 phoneme _|\n"
    "event 561 word 11\nevent 573 phoneme X\nevent 678 phoneme uei\nevent 821 phoneme _|\n"
    "event 821 word 16\nevent 860 phoneme tS;\nevent 940 phoneme iA\nevent 1073 phoneme _|\n"
    "event 1073 word 21\nevent 1085 phoneme ts.h\nevent 1208 phoneme i.\nevent 1352 phoneme _|\n"
    "event 1352 word 26\nevent 1364 phoneme f\nevent 1440 phoneme a\nevent 1576 phoneme n\nevent 1671 phoneme _|\n"
    "event 1671 phoneme _:\nevent 1821 phoneme _\nevent 1821 end -\n"
    "event 1821 word 32\nevent 1821 phoneme w\nevent 1908 phoneme A\nevent 2000 phoneme n\nevent 2090 phoneme _|\n"
    "event 2090 word 37\nevent 2102 phoneme s.\nevent 2194 phoneme a\nevent 2342 phoneme N\nevent 2424 phoneme _|\n"
    "event 2424 word 44\nevent 2463 phoneme kh\nevent 2530 phoneme a\nevent 2652 phoneme n\nevent 2750 phoneme _|\n"
    "event 2750 word 49\nevent 2762 phoneme s.\nevent 2854 phoneme u\nevent 3018 phoneme _|\n"
    "event 3018 phoneme _:\nevent 3025 word 31\nevent 3037 phoneme _\nevent 3037 end -\n";

speech::Speech speechOf(const std::string& events, int ms = 3037) {
  const int samples = ms * 22050 / 1000 + 1;
  return speech::parseSpeech("kouxing-speak 1\nrate 22050\n" + events + "samples " + std::to_string(samples) + "\n" +
                             std::string(static_cast<std::size_t>(samples) * 2, '\0'));
}

// The events with the unit of the word event at `position` (up to its "_|") left out.
std::string without(const std::string& events, int position) {
  const std::string word = " word " + std::to_string(position) + "\n";
  const std::size_t at = events.find(word), lineStart = events.rfind('\n', at) + 1;
  const std::size_t end = events.find("_|\n", at) + 3;
  return events.substr(0, lineStart) + events.substr(end);
}

}  // namespace

TEST(SpeechAlignment, AWordEventWithNoSoundShiftsNothing) {
  const auto script = speech::makeScript(test::frontend().analyse("然后回家吃饭，晚上看书").syllables);
  ASSERT_EQ(script.text, "ran2 hou4 hui2 jia1 chi1 fan4, wan3 shang5 kan4 shu1");
  const auto aligned = speech::alignSpeech(speechOf(kClauseEvents), script);
  ASSERT_EQ(aligned.syllables.size(), 10u);
  EXPECT_EQ(aligned.unsounded, 0);
  EXPECT_EQ(aligned.extraUnits, 0);
  const int starts[] = {11, 305, 573, 860, 1085, 1364, 1821, 2102, 2463, 2762};
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(aligned.syllables[i].startMs, starts[i]) << i;
    EXPECT_TRUE(aligned.syllables[i].sounded) << i;
  }
  EXPECT_EQ(aligned.syllables[5].endMs, 1671);  // 饭 ends at its "_|", before the comma's pause
  EXPECT_EQ(aligned.syllables[9].firstPhonemeEndMs, 2854);
}

// espeak-ng said one syllable fewer (回 merged away) or one more: the alignment absorbs it where
// it happened, and every other syllable keeps the time it was spoken at.
TEST(SpeechAlignment, AMergedOrAddedSyllableStaysLocal) {
  const auto script = speech::makeScript(test::frontend().analyse("然后回家吃饭，晚上看书").syllables);
  const auto full = speech::alignSpeech(speechOf(kClauseEvents), script);
  const auto merged = speech::alignSpeech(speechOf(without(kClauseEvents, 11)), script);
  EXPECT_EQ(merged.unsounded, 1);
  EXPECT_FALSE(merged.syllables[2].sounded);
  EXPECT_GE(merged.syllables[2].startMs, merged.syllables[1].startMs);
  EXPECT_LE(merged.syllables[2].endMs, merged.syllables[3].startMs);
  for (std::size_t i : {0u, 3u, 4u, 5u, 6u, 7u, 8u, 9u})
    EXPECT_EQ(merged.syllables[i].startMs, full.syllables[i].startMs) << i;

  std::string added = kClauseEvents;  // an "a" after 家, sounded with no word event of its own
  added.insert(added.find("event 1073 word 21"), "event 1073 phoneme a\nevent 1073 phoneme _|\n");
  const auto extra = speech::alignSpeech(speechOf(added), script);
  EXPECT_EQ(extra.unsounded, 0);
  EXPECT_EQ(extra.extraUnits, 1);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(extra.syllables[i].startMs, full.syllables[i].startMs) << i;
  for (std::size_t i = 1; i < 10; ++i) EXPECT_GE(extra.syllables[i].startMs, extra.syllables[i - 1].endMs) << i;
}

TEST(SpeechAlignment, SpeechThatIsNotTheTextIsRefusedWithThePlace) {
  const auto script = speech::makeScript(test::frontend().analyse("然后回家吃饭，晚上看书").syllables);
  EXPECT_THROW(speech::alignSpeech(speechOf("event 0 end -\n", 10), script), speech::AlignmentError);
  // the voice stopped after 然后回: the first syllable not spoken is 家
  const std::string events = kClauseEvents;
  try {
    speech::alignSpeech(speechOf(events.substr(0, events.find("event 821 word 16"))), script);
    ADD_FAILURE() << "accepted";
  } catch (const speech::AlignmentError& e) {
    EXPECT_EQ(e.syllable, 3);
  }
}

// The phones follow the voice: each syllable where espeak-ng said it (after the leading
// silence), its initial ending with espeak-ng's first phoneme, the track gap-free from 0 to the
// speech's end plus the tail.
TEST(Speech, PhonesFollowTheSpeech) {
  const auto u = test::frontend().analyse("中国科大");
  const auto track = frontend::timePhones(u, test::durations(), 4.5);
  const auto s = speech::parseSpeech(helperOutput());
  const auto aligned = speech::alignSpeech(s, speech::makeScript(u.syllables));
  const auto followed = speech::followSpeech(track, aligned, s.durationMs(), 200, 300);
  ASSERT_EQ(followed.syllables.size(), 4u);
  EXPECT_EQ(followed.syllables[0].startMs, 211);
  // 科 starts where 国 ends: the silence before espeak-ng's kh (612–651 ms) is kʰ's closure
  EXPECT_EQ(followed.syllables[2].startMs, 200 + 612);
  EXPECT_EQ(followed.syllables[1].endMs, followed.syllables[2].startMs);
  EXPECT_EQ(followed.syllables[3].endMs, 200 + 1083);
  EXPECT_EQ(followed.phones.front().startMs, 0);
  EXPECT_EQ(followed.phones.back().endMs, 200 + 1090 + 300);
  for (std::size_t p = 1; p < followed.phones.size(); ++p) {
    EXPECT_EQ(followed.phones[p].startMs, followed.phones[p - 1].endMs) << p;
    EXPECT_LE(followed.phones[p].startMs, followed.phones[p].endMs) << p;
  }
  // 科's initial kʰ is its closure, ending at the burst, where espeak-ng's kh begins; the
  // aspiration (espeak-ng's kh, to its o-) is the vowel's onset
  for (const auto& p : followed.phones)
    if (p.syllable == 2) {
      if (p.role == frontend::PhoneRole::Initial) {
        EXPECT_EQ(p.startMs, 200 + 612);
        EXPECT_EQ(p.endMs, 200 + 651);
      } else if (p.role == frontend::PhoneRole::Nucleus) {
        EXPECT_EQ(p.startMs, 200 + 651);
      }
    }
  // an alignment of another number of syllables: refused
  const auto three = frontend::timePhones(test::frontend().analyse("中国科"), test::durations(), 4.5);
  EXPECT_THROW(speech::followSpeech(three, aligned, s.durationMs(), 200, 300), speech::SpeechError);
}

TEST(Speech, AudioStartsAfterTheLeadAndLastsTheVideo) {
  const auto s = speech::parseSpeech(helperOutput(441));  // 20 ms
  const std::string pcm = speech::pcmBytes(s, 200, 1000);
  ASSERT_EQ(pcm.size(), 22050u * 2);                           // 1 s
  EXPECT_EQ(pcm[4409 * 2], 0);                                 // still silence just before 200 ms
  EXPECT_EQ(static_cast<unsigned char>(pcm[4410 * 2]), 0x9c);  // −100, the first sample
  EXPECT_EQ(pcm[(4410 + 441) * 2 + 1], 0);                     // silence after the speech
}

// The recording warp (speech/warp.h) on signals whose truth is known.
namespace {

std::vector<std::int16_t> tone(int ms, double hz, int rate = 16000, double amplitude = 8000) {
  std::vector<std::int16_t> out(static_cast<std::size_t>(rate * ms / 1000));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] =
        static_cast<std::int16_t>(amplitude * std::sin(2 * 3.141592653589793 * hz * static_cast<double>(i) / rate));
  return out;
}

std::vector<std::int16_t> joined(std::initializer_list<std::vector<std::int16_t>> parts) {
  std::vector<std::int16_t> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace

TEST(RecordingWarp, FramesEveryTenMilliseconds) {
  EXPECT_EQ(speech::mfcc(tone(1000, 440), 16000).size(), 98u);  // (1000 - 25) / 10 + 1
  EXPECT_EQ(speech::mfcc(tone(1000, 440, 22050), 22050).size(), 98u);
  EXPECT_TRUE(speech::mfcc(tone(20, 440), 16000).empty());
  EXPECT_TRUE(speech::mfcc({}, 16000).empty());
  // another pitch, another spectrum
  const auto low = speech::mfcc(tone(100, 300), 16000), high = speech::mfcc(tone(100, 3000), 16000);
  double d = 0;
  for (std::size_t q = 1; q < speech::kMfccCount; ++q) d += std::abs(low[3][q] - high[3][q]);
  EXPECT_GT(d, 1.0);
}

// Sounds of three pitches; the recording has them longer, shorter, after silence and quieter:
// each change of sound maps to its place in the recording.
TEST(RecordingWarp, MapsEachSoundToItsPlaceInTheRecording) {
  const auto reference = joined({tone(300, 400), tone(200, 1500), tone(400, 3000)});
  const auto recording =
      joined({std::vector<std::int16_t>(16000 * 700 / 1000, 0), tone(450, 400, 16000, 3000),
              tone(120, 1500, 16000, 3000), tone(400, 3000, 16000, 3000), std::vector<std::int16_t>(16000 / 2, 0)});
  const speech::TimeWarp warp(speech::mfcc(reference, 16000), speech::mfcc(recording, 16000));
  EXPECT_NEAR(warp.map(300), 700 + 450, 20);
  EXPECT_NEAR(warp.map(500), 700 + 450 + 120, 20);
  for (int t = 10; t < 900; t += 10) EXPECT_GE(warp.map(t), warp.map(t - 10)) << t;
  const auto same = speech::TimeWarp(speech::mfcc(reference, 16000), speech::mfcc(reference, 16000));
  for (int t : {0, 300, 500, 850}) EXPECT_NEAR(same.map(t), t, 10) << t;
  EXPECT_THROW(speech::TimeWarp({}, speech::mfcc(reference, 16000)), speech::SpeechError);
}

// Voice against voice (bench/recording-align measures more): the voice at 6 syllables a second
// as a female variant, after half a second of silence, warped against its default reading; the
// syllable boundaries within the goal (median 30 ms, 95th percentile 80 ms).
TEST(RecordingWarp, AlignsTheVoiceAtAnotherPaceAndVariant) {
  if (!std::getenv("KOUXING_SPEAK")) ::setenv("KOUXING_SPEAK", KOUXING_SPEAK_PATH, 1);
  if (::access(std::getenv("KOUXING_SPEAK"), X_OK) != 0) GTEST_SKIP() << "no speech helper (libespeak-ng-dev)";
  std::vector<double> errors;
  for (const char* text :
       {"今天天气很好，我们一起去公园散步吧。", "春眠不觉晓，处处闻啼鸟。", "写一封长信给远方的朋友。"}) {
    const auto script = speech::makeScript(test::frontend().analyse(text).syllables);
    std::string notInstalled;
    const auto reading = speech::speak(script.text, {}, notInstalled);
    auto recording = speech::speak(script.text, {"f2", -1, 6.0}, notInstalled);
    ASSERT_TRUE(reading && recording) << notInstalled;
    const auto truth = speech::alignSpeech(*recording, script);
    const std::size_t lead = static_cast<std::size_t>(recording->sampleRate) / 2;
    recording->samples.insert(recording->samples.begin(), lead, 0);
    const speech::TimeWarp warp(speech::mfcc(reading->samples, reading->sampleRate),
                                speech::mfcc(recording->samples, recording->sampleRate));
    const auto warped = speech::warpAlignment(speech::alignSpeech(*reading, script), warp);
    for (std::size_t i = 0; i < truth.syllables.size(); ++i) {
      errors.push_back(std::abs(warped.syllables[i].startMs - (truth.syllables[i].startMs + 500)));
      errors.push_back(std::abs(warped.syllables[i].endMs - (truth.syllables[i].endMs + 500)));
    }
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LE(errors[errors.size() / 2], 30);
  EXPECT_LE(errors[errors.size() * 95 / 100], 80);
}
