// The public API (include/kouxing/kouxing.h) as a program sees it: only the header and
// libkouxing.so, the data found beside the library as an installation finds it under its prefix.
#include <gtest/gtest.h>
#include <kouxing/kouxing.h>

#include <numeric>

namespace {

const kouxing::Assets& assets() {
  static const kouxing::Assets a;
  return a;
}

kouxing::Options silent(int fps = 30) {
  kouxing::Options o;
  o.voice = "none";
  o.fps = fps;
  return o;
}

std::optional<kouxing::ErrorKind> kindThrown(const std::function<void()>& call) {
  try {
    call();
  } catch (const kouxing::Error& e) {
    return e.kind();
  }
  return std::nullopt;
}

TEST(Api, VersionIsTheProjects) { EXPECT_EQ(kouxing::version(), KOUXING_VERSION_STRING); }

TEST(Api, PhonesAndCurvesOfASentence) {
  const auto phones = kouxing::phones(assets(), "中国");
  ASSERT_GE(phones.size(), 5u);  // a pause, zh o ng, g u o, a pause
  EXPECT_EQ(phones[1].ipa, "ʈʂ");
  EXPECT_EQ(phones[1].pinyin, "zhong1");
  // the tones as spoken, as the CLI's phones prints them (issue 39: the library gave ni3 hao3)
  std::vector<std::string> spoken;
  for (const auto& p : kouxing::phones(assets(), "你好"))
    if (!p.pinyin.empty() && (spoken.empty() || spoken.back() != p.pinyin)) spoken.push_back(p.pinyin);
  EXPECT_EQ(spoken, (std::vector<std::string>{"ni2", "hao3"}));
  EXPECT_EQ(phones.front().syllable, -1);
  const auto c = kouxing::curves(assets(), "中国科大");
  EXPECT_EQ(c.controls, kouxing::Assets::controlNames());
  EXPECT_EQ(c.controls.front(), "jaw_open");
  EXPECT_EQ(c.values.size(), c.frames() * c.controls.size());
  EXPECT_GT(*std::max_element(c.values.begin(), c.values.end()), 0.3f);  // the jaw opens for 大
  EXPECT_EQ(kouxing::curves(assets(), "中国科大").values, c.values);     // the same input, the same values
}

TEST(Api, OptionsOutOfRangeAreArgumentErrors) {
  using kouxing::ErrorKind;
  kouxing::Options o = silent(0);
  EXPECT_EQ(kindThrown([&] { kouxing::curves(assets(), "中国", o); }), ErrorKind::Argument);
  o = silent(-5);
  EXPECT_EQ(kindThrown([&] { kouxing::curves(assets(), "中国", o); }), ErrorKind::Argument);
  o = silent();
  o.rate = 0.1;
  EXPECT_EQ(kindThrown([&] { kouxing::curves(assets(), "中国", o); }), ErrorKind::Argument);
  o = silent();
  o.voice = "festival";
  EXPECT_EQ(kindThrown([&] { kouxing::curves(assets(), "中国", o); }), ErrorKind::Argument);
  o = silent();
  o.coarticulation = "spline";
  EXPECT_EQ(kindThrown([&] { kouxing::curves(assets(), "中国", o); }), ErrorKind::Argument);
  kouxing::PictureOptions p;
  p.width = 8;
  EXPECT_EQ(kindThrown([&] { kouxing::Engine(assets(), p); }), ErrorKind::Argument);
}

TEST(Api, BadTextAndMissingDataSayWhereAndWhat) {
  try {
    kouxing::curves(assets(), "中国\xff");
    FAIL();
  } catch (const kouxing::Error& e) {
    EXPECT_EQ(e.kind(), kouxing::ErrorKind::Input);
    EXPECT_EQ(e.input(), "<text>");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 3);
  }
  kouxing::AssetOptions missing;
  missing.dataDir = "/nonexistent/kouxing";
  try {
    kouxing::Assets a(missing);
    FAIL();
  } catch (const kouxing::Error& e) {
    EXPECT_EQ(e.kind(), kouxing::ErrorKind::Data);
    EXPECT_NE(e.input().find("/nonexistent/kouxing"), std::string::npos) << e.what();
  }
}

TEST(Api, PosesAndFramesDrawTheHead) {
  kouxing::PictureOptions p;
  p.width = 160, p.height = 120, p.frame = "mouth";
  kouxing::Engine engine(assets(), p);
  const kouxing::Image rest = engine.pose({});
  ASSERT_EQ(rest.width, 160);
  ASSERT_EQ(rest.rgba.size(), 160u * 120 * 4);
  const kouxing::Image open = engine.pose({{"jaw_open", 1.0f}});
  EXPECT_NE(open.rgba, rest.rgba);
  EXPECT_EQ(engine.pose({}).rgba, rest.rgba);  // zero activation: the rest pose again
  EXPECT_EQ(kindThrown([&] { engine.pose({{"jaw_opne", 1.0f}}); }), kouxing::ErrorKind::Argument);
  const auto c = kouxing::curves(assets(), "大");
  EXPECT_EQ(kindThrown([&] { engine.render(c, c.frames()); }), kouxing::ErrorKind::Argument);
}

// The stream's frames are the frames of the sentence's curves, in order, and its audio chunks
// add up to the sound track; a callback that returns false stops it.
TEST(Api, StreamHandsOverEveryFrameInOrder) {
  kouxing::PictureOptions p;
  p.width = 96, p.height = 72, p.frame = "mouth";
  kouxing::Engine engine(assets(), p);
  const kouxing::Options o = silent(25);
  const auto c = kouxing::curves(assets(), "八百", o);
  kouxing::StreamInfo info;
  std::size_t frames = 0, samples = 0;
  engine.stream(
      "八百", o, [&](const kouxing::StreamInfo& i) { info = i; },
      [&](std::size_t index, const kouxing::Image& image, const std::int16_t*, std::size_t n) {
        EXPECT_EQ(index, frames);
        EXPECT_EQ(image.rgba, engine.render(c, index).rgba) << index;
        ++frames, samples += n;
        return true;
      });
  EXPECT_EQ(info.frames, c.frames());
  EXPECT_EQ(frames, c.frames());
  EXPECT_EQ(info.sampleRate, 0);
  EXPECT_EQ(samples, 0u);
  std::size_t seen = 0;
  engine.stream("八百", o, {},
                [&](std::size_t, const kouxing::Image&, const std::int16_t*, std::size_t) { return ++seen < 3; });
  EXPECT_EQ(seen, 3u);
}

}  // namespace
