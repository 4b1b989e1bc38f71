// stream-dump TEXT OUT_DIR RATE: the public API's two ways to run, for tests/stream_test.sh.
// Streams TEXT (the voice's timing at RATE syllables a second, 320×240, the mouth's close-up) and
// writes what it was handed: frames.rgba (every frame's pixels, in order) and audio.s16 (every
// chunk, 16-bit little-endian); then the same sentence through the one-call API as say.mp4.
#include <kouxing/kouxing.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) return std::fprintf(stderr, "usage: stream-dump TEXT OUT_DIR RATE\n"), 2;
  const std::string dir = argv[2];
  try {
    const kouxing::Assets assets;
    kouxing::PictureOptions picture;
    picture.width = 320, picture.height = 240, picture.frame = "mouth";
    kouxing::Engine engine(assets, picture);
    kouxing::Options options;
    options.rate = std::strtod(argv[3], nullptr);
    std::ofstream frames(dir + "/frames.rgba", std::ios::binary), audio(dir + "/audio.s16", std::ios::binary);
    kouxing::StreamInfo info;
    engine.stream(
        argv[1], options, [&](const kouxing::StreamInfo& i) { info = i; },
        [&](std::size_t, const kouxing::Image& image, const std::int16_t* samples, std::size_t n) {
          frames.write(reinterpret_cast<const char*>(image.rgba.data()),
                       static_cast<std::streamsize>(image.rgba.size()));
          for (std::size_t k = 0; k < n; ++k) {  // little-endian, as a WAV holds them
            const auto v = static_cast<std::uint16_t>(samples[k]);
            const char bytes[2] = {static_cast<char>(v & 0xff), static_cast<char>(v >> 8)};
            audio.write(bytes, 2);
          }
          return true;
        });
    std::printf("%zu frames %d fps %d Hz\n", info.frames, info.fps, info.sampleRate);
    engine.say(argv[1], dir + "/say.mp4", options);
  } catch (const kouxing::Error& e) {
    std::fprintf(stderr, "stream-dump: %s\n", e.what());
    return 2;
  }
  return 0;
}
