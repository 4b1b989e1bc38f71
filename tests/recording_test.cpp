// A speaker's recording decoded and checked before any work (speech/recording.h; issue 20).
#include "speech/recording.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "read_file.h"

using kouxing::speech::decodeRecording;
using kouxing::speech::RecordingError;

namespace {

// A 16-bit PCM WAV file of `frames` frames of a ramp at `rate` Hz over `channels` channels.
std::string wav(std::uint32_t rate, std::uint32_t frames, std::uint16_t channels = 1) {
  std::string out;
  auto put = [&](std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out += static_cast<char>(v >> (8 * i));
  };
  const std::uint32_t data = frames * channels * 2;
  out += "RIFF", put(36 + data, 4), out += "WAVEfmt ", put(16, 4), put(1, 2), put(channels, 2), put(rate, 4);
  put(rate * channels * 2, 4), put(channels * 2, 2), put(16, 2), out += "data", put(data, 4);
  for (std::uint32_t f = 0; f < frames * channels; ++f) put(static_cast<std::uint16_t>(f % 2 ? 1000 : 3000), 2);
  return out;
}

std::string errorOf(const std::string& bytes) {
  try {
    decodeRecording(bytes);
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(Recording, ChannelsAreAveragedAtTheFilesOwnRate) {
  const auto s = decodeRecording(wav(16000, 3200, 2));
  EXPECT_EQ(s.sampleRate, 16000);
  ASSERT_EQ(s.samples.size(), 3200u);
  EXPECT_EQ(s.samples[0], 2000);  // (3000 + 1000) / 2
}

TEST(Recording, WhatCannotBeSpeechIsRefusedWithItsReason) {
  EXPECT_EQ(errorOf(wav(16000, 0)), "only 0 ms long: too short to hold speech (at least 100 ms)");
  EXPECT_EQ(errorOf(wav(16000, 1599)), "only 99 ms long: too short to hold speech (at least 100 ms)");
  EXPECT_EQ(errorOf(wav(16000, 1600)), "accepted");
  EXPECT_EQ(errorOf(wav(4000, 4000)), "sample rate 4000 Hz, which the video's AAC encoder cannot take (8000–96000 Hz)");
  EXPECT_EQ(errorOf(wav(0, 100)).substr(0, 34), "its header does not describe audio");
  EXPECT_EQ(errorOf("plain text, not audio"), "not an audio file libsndfile can read (WAV, FLAC, Ogg Vorbis, AIFF, …)");
  std::string cut = wav(16000, 16000);
  cut.resize(cut.size() / 2);
  EXPECT_NE(errorOf(cut).find("cut short"), std::string::npos);
  // a header that claims SF_COUNT_MAX frames (found by fuzz_recording): refused, no overflow
  EXPECT_NE(
      errorOf(kouxing::test::readFile(std::string(KOUXING_SOURCE_DIR) + "/fuzz/corpus/fuzz_recording/frames-max")),
      "accepted");
}
