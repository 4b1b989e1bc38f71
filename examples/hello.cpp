// kouxing as a library: a sentence's curves, one posed frame as a PNG, and the whole sentence as
// an MP4 with speech in one call.
//   hello [TEXT] [OUT_DIR]     (default 你好，我们是中国科大的学生。 and the current folder)
#include <kouxing/kouxing.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  const std::string text = argc > 1 ? argv[1] : "你好，我们是中国科大的学生。";
  const std::string dir = argc > 2 ? std::string(argv[2]) + "/" : "";
  try {
    const kouxing::Assets assets;  // the installed tables, lexicon and head
    const kouxing::Curves curves = kouxing::curves(assets, text);
    std::printf("kouxing %s: %zu frames of %zu controls for '%s'\n", kouxing::version().c_str(), curves.frames(),
                curves.controls.size(), text.c_str());

    // the frame where the jaw is lowest: the most open mouth of the sentence
    std::size_t widest = 0;
    for (std::size_t f = 0; f < curves.frames(); ++f)
      if (curves.at(f, 0) > curves.at(widest, 0)) widest = f;
    kouxing::Engine engine(assets);
    kouxing::writePng(engine.render(curves, widest), dir + "hello.png");
    std::printf("hello.png: frame %zu (%d ms)\n", widest, curves.timesMs[widest]);

    engine.say(text, dir + "hello.mp4");  // with espeak-ng's voice when the helper is installed
    std::printf("hello.mp4 written\n");
  } catch (const kouxing::Error& e) {
    std::fprintf(stderr, "hello: %s\n", e.what());
    return 2;
  }
  return 0;
}
