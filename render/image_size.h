// Output image sizes ("--size 640x480").
#pragma once

#include <optional>
#include <string_view>

namespace kouxing::render {

struct ImageSize {
  int width = 640, height = 480;
  friend bool operator==(const ImageSize&, const ImageSize&) = default;
};

// The largest picture side: a 4096×4096 picture takes about 0.8 GB to draw (four samples a
// pixel, colour and depth), 8192×8192 2.7 GB, more than a small machine has.
inline constexpr int kMaxImageSide = 4096;
// Parses "WxH" with 16 ≤ W, H ≤ kMaxImageSide; nullopt otherwise.
std::optional<ImageSize> parseImageSize(std::string_view text);

}  // namespace kouxing::render
