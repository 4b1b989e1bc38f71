// kouxing serve's pure parts: the protocol's messages and limits, the Host and Origin checks, and
// a sentence cut into chunks (serve/protocol.h, serve/server.h, serve/sentence.h).
#include <gtest/gtest.h>

#include "export/shapes.h"
#include "serve/protocol.h"
#include "serve/sentence.h"
#include "serve/server.h"
#include "test_data.h"
#include "visemes/assign.h"

namespace kouxing::serve {
namespace {

using support::Json;

std::string codeOf(std::string_view text, const Limits& limits = {}) {
  try {
    parseClientMessage(text, limits);
  } catch (const ProtocolError& e) {
    return e.code;
  }
  return "";
}

TEST(ServeProtocol, ParsesASayWithItsOptions) {
  const auto m = parseClientMessage(
      R"({"type":"say","v":1,"id":"a","text":"你好","rate":4,"voice":"espeak+f2","pitch":60,"sampleRate":16000,"chunkMs":100,"pace":"realtime","aheadMs":250,"still":true,"seed":7})",
      {});
  const auto& say = std::get<SayRequest>(m);
  EXPECT_EQ(say.id, "a");
  EXPECT_EQ(say.text, "你好");
  EXPECT_EQ(*say.rate, 4);
  EXPECT_EQ(*say.voice, "espeak+f2");
  EXPECT_EQ(*say.pitch, 60);
  EXPECT_EQ(say.sampleRate, 16000);
  EXPECT_EQ(say.chunkMs, 100);
  EXPECT_EQ(say.pace, Pace::RealTime);
  EXPECT_EQ(say.aheadMs, 250);
  EXPECT_EQ(say.still, true);
  EXPECT_EQ(say.seed, 7u);
  const auto plain = std::get<SayRequest>(parseClientMessage(R"({"type":"say","text":"ni3"})", {}));
  EXPECT_FALSE(plain.still);  // as the service was started
  EXPECT_FALSE(plain.seed);
  EXPECT_FALSE(std::get<StopRequest>(parseClientMessage(R"({"type":"stop"})", {})).id);
  EXPECT_EQ(*std::get<StopRequest>(parseClientMessage(R"({"type":"stop","id":"a"})", {})).id, "a");
  EXPECT_TRUE(std::holds_alternative<PingRequest>(parseClientMessage(R"({"type":"ping"})", {})));
}

TEST(ServeProtocol, SaysWhatIsWrongWithABadMessage) {
  EXPECT_EQ(codeOf("not json"), "bad-json");
  EXPECT_EQ(codeOf("\xff\xfe"), "bad-json");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"\xff"})"), "bad-json");  // ill-formed UTF-8 in a string
  EXPECT_EQ(codeOf("[]"), "bad-message");
  EXPECT_EQ(codeOf("{}"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"dance"})"), "unknown-type");
  EXPECT_EQ(codeOf(R"({"type":"say","v":2,"text":"a"})"), "unsupported-version");
  EXPECT_EQ(codeOf(R"({"type":"say"})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":5})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","rate":0.1})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","rate":"fast"})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","sampleRate":1e9})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","chunkMs":33.5})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","voice":"/bin/sh"})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","pace":"slow"})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","still":1})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","seed":-1})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","seed":1.5})"), "bad-message");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"ni3","seed":1e300})"), "bad-message");
  Limits small;
  small.textBytes = 6;
  EXPECT_EQ(codeOf(R"({"type":"say","text":"你好吗"})", small), "text-too-long");
  EXPECT_EQ(codeOf(R"({"type":"say","text":"你好"})", small), "");
  small.messageBytes = 10;
  EXPECT_EQ(codeOf(R"({"type":"ping","pad":"xxxxxxxx"})", small), "bad-message");
}

TEST(ServeProtocol, MessagesCarryTypeAndVersionFirst) {
  const Json end = Json::parse(endMessage("s1", 3, 300, "stop"));
  EXPECT_EQ(endMessage("s1", 3, 300, "stop").rfind("{\"type\":\"end\",\"v\":1,", 0), 0u);
  EXPECT_EQ(end["interrupted"], true);
  EXPECT_EQ(end["reason"], "stop");
  EXPECT_EQ(Json::parse(endMessage("s1", 3, 300))["interrupted"], false);
  const Json error = Json::parse(errorMessage({"bad-json", "no", "x"}));
  EXPECT_EQ(error["type"], "error");
  EXPECT_EQ(error["id"], "x");
}

TEST(ServeProtocol, FileRequestsNameAFormat) {
  EXPECT_EQ(parseFileRequest(R"({"text":"ni3"})", {}).format, "mp4");
  EXPECT_EQ(parseFileRequest(R"({"text":"ni3","format":"glb"})", {}).format, "glb");
  EXPECT_THROW(parseFileRequest(R"({"text":"ni3","format":"../../etc/passwd"})", {}), ProtocolError);
  EXPECT_THROW(parseFileRequest(R"({"format":"wav"})", {}), ProtocolError);
}

TEST(ServeSecurity, HostMustNameTheService) {
  EXPECT_TRUE(hostAllowed("127.0.0.1:8765", "127.0.0.1", 8765));
  EXPECT_TRUE(hostAllowed("localhost:8765", "127.0.0.1", 8765));
  EXPECT_TRUE(hostAllowed("LOCALHOST:8765", "127.0.0.1", 8765));
  EXPECT_FALSE(hostAllowed("evil.example:8765", "127.0.0.1", 8765));  // DNS rebinding
  EXPECT_FALSE(hostAllowed("localhost:8766", "127.0.0.1", 8765));
  EXPECT_FALSE(hostAllowed("", "127.0.0.1", 8765));
  EXPECT_TRUE(hostAllowed("192.168.1.5:80", "192.168.1.5", 80));
  EXPECT_TRUE(hostAllowed("192.168.1.5", "192.168.1.5", 80));
  EXPECT_FALSE(hostAllowed("10.0.0.1:80", "192.168.1.5", 80));
}

TEST(ServeSecurity, OriginMustBeTheServicesOwnPageOrAllowed) {
  EXPECT_TRUE(originAllowed("", "127.0.0.1", 8765, {}));  // not a browser
  EXPECT_TRUE(originAllowed("http://127.0.0.1:8765", "127.0.0.1", 8765, {}));
  EXPECT_TRUE(originAllowed("http://localhost:8765", "127.0.0.1", 8765, {}));
  EXPECT_FALSE(originAllowed("https://evil.example", "127.0.0.1", 8765, {}));
  EXPECT_FALSE(originAllowed("null", "127.0.0.1", 8765, {}));
  EXPECT_FALSE(originAllowed("http://localhost:8765.evil.example", "127.0.0.1", 8765, {}));
  EXPECT_TRUE(originAllowed("https://app.example", "127.0.0.1", 8765, {"https://app.example"}));
}

// A performance of a few frames with a made-up sound, cut into chunks.
pipeline::Performance madeUpPerformance() {
  pipeline::Performance p;
  p.fps = 30;
  p.spoken.track = frontend::timePhones(test::frontend().analyse("ba1 ma1"), test::durations(), 4.5);
  p.curves = pipeline::controlCurves(p.spoken.track, test::visemeTable(), {});
  speech::Speech speech;
  speech.sampleRate = 22050;
  for (int i = 0; i < 22050 * p.spoken.track.durationMs() / 1000 - 500; ++i)
    speech.samples.push_back(static_cast<std::int16_t>((i * 37) % 2000 - 1000));
  p.spoken.speech = speech;
  p.spoken.audioStartMs = 20;
  return p;
}

TEST(ServeSentence, ChunksAddUpToTheWholeSentence) {
  const auto performance = madeUpPerformance();
  const auto shapes = exporting::parseShapeTable(
      test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/shapes.yaml"), test::visemeTable());
  const exporting::ShapeSolver solver(test::faceModel(), shapes[exporting::ShapeSet::Arkit]);
  SayRequest request;
  request.id = "t";
  request.chunkMs = 100;
  SentenceStream stream("t", performance, visemes::assignVisemes(performance.spoken.track, test::visemeTable()),
                        request, solver);
  const std::size_t frames = performance.curves.frames.size();
  EXPECT_EQ(stream.chunks(), (frames + 2) / 3);  // 3 frames a chunk at 30 fps
  // the audio is the lead silence and the speech, unpadded
  const std::size_t lead = 22050 * 20 / 1000;
  ASSERT_EQ(stream.audio().size(), lead + performance.spoken.speech->samples.size());
  EXPECT_EQ(stream.audio()[lead + 5], performance.spoken.speech->samples[5]);
  std::size_t samples = 0, weightRows = 0, visemes = 0;
  for (std::size_t k = 0; k < stream.chunks(); ++k) {
    const Json chunk = Json::parse(stream.chunk(k));
    EXPECT_EQ(chunk["seq"], k);
    EXPECT_EQ(chunk["startMs"], stream.chunkStartMs(k));
    EXPECT_EQ(chunk["samples"], stream.chunkSamples(k));
    EXPECT_EQ(chunk["audio"].get<std::string>().size(), (2 * stream.chunkSamples(k) + 2) / 3 * 4);
    EXPECT_EQ(chunk["arkit"]["frame"], 3 * k);
    for (const auto& row : chunk["arkit"]["weights"]) EXPECT_EQ(row.size(), 52u);
    weightRows += chunk["arkit"]["weights"].size();
    const auto& th = chunk["talkinghead"];
    for (std::size_t i = 0; i < th["vtimes"].size(); ++i) {
      EXPECT_GE(th["vtimes"][i].get<int>(), stream.chunkStartMs(k));
      if (k + 1 < stream.chunks()) {
        EXPECT_LT(th["vtimes"][i].get<int>(), stream.chunkStartMs(k + 1));
      }
    }
    visemes += th["visemes"].size();
    EXPECT_EQ(th["anims"][0]["delay"], stream.chunkStartMs(k));
    samples += stream.chunkSamples(k);
  }
  EXPECT_EQ(samples, stream.audio().size());
  EXPECT_EQ(weightRows, frames);
  EXPECT_EQ(visemes, 4u);  // b a m a
  const Json start = Json::parse(stream.start());
  EXPECT_EQ(start["frames"], frames);
  EXPECT_EQ(start["syllables"].size(), 2u);
  EXPECT_EQ(start["syllables"][0]["pinyin"], "ba1");
  EXPECT_EQ(start["phones"].size(), performance.spoken.track.phones.size());
}

TEST(ServeSentence, ResamplesToTheRateAsked) {
  const auto performance = madeUpPerformance();
  const auto at16k = streamAudio(performance, 16000);
  const auto own = streamAudio(performance, 0);
  EXPECT_NEAR(static_cast<double>(at16k.size()), own.size() * 16000.0 / 22050, 2);
  EXPECT_EQ(streamAudio(performance, 22050), own);
  EXPECT_EQ(streamAudio(performance, 16000), at16k);  // deterministic
}

}  // namespace
}  // namespace kouxing::serve
