// image-compare A.png B.png: exit 0 when the two renders are within the render tolerance
// (image_difference.h), 1 when not, 2 when one cannot be read; prints the difference.
#include <cstdio>
#include <exception>

#include "image_difference.h"
#include "read_file.h"
#include "render/png.h"

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: image-compare A.png B.png\n"), 2;
  try {
    const auto a = kouxing::render::decodePng(kouxing::test::readFile(argv[1]));
    const auto b = kouxing::render::decodePng(kouxing::test::readFile(argv[2]));
    if (a.width != b.width || a.height != b.height) {
      std::printf("sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
      return 1;
    }
    const auto [mean, far] = kouxing::test::difference(a, b);
    std::printf("mean %.3f/255, %zu of %d pixels more than 16/255 apart\n", mean, far, a.width * a.height);
    return kouxing::test::withinRenderTolerance(a, b) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "image-compare: %s\n", e.what());
    return 2;
  }
}
