// How far two renders are apart, and the render tolerance every picture test uses. llvmpipe is
// deterministic for one Mesa build, but another Mesa version or CPU feature set (AVX2 vs AVX-512
// paths) may round shading and MSAA coverage differently at silhouettes; so a pixel may differ by
// up to 16/255 in any channel, at most 1 % of pixels may differ by more, and the mean difference
// stays under 1/255. A change of framing, shading or geometry exceeds all three.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "render/renderer.h"

namespace kouxing::test {

// Mean per-pixel difference (max over channels) and the count of pixels above 16/255.
inline std::pair<double, std::size_t> difference(const render::Image& a, const render::Image& b) {
  std::size_t far = 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.rgba[i + c] - b.rgba[i + c]));
    far += worst > 16;
    sum += worst;
  }
  return {sum / (static_cast<double>(a.rgba.size()) / 4.0), far};
}

inline bool withinRenderTolerance(const render::Image& a, const render::Image& b) {
  if (a.width != b.width || a.height != b.height) return false;
  const auto [mean, far] = difference(a, b);
  return static_cast<double>(far) <= static_cast<double>(a.rgba.size()) / 4.0 * 0.01 && mean < 1.0;
}

}  // namespace kouxing::test
