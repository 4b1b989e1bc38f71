// Output image sizes ("--size 640x480").
#pragma once

#include <optional>
#include <string_view>

namespace kouxing::render {

struct ImageSize {
  int width = 640, height = 480;
  friend bool operator==(const ImageSize&, const ImageSize&) = default;
};

// Parses "WxH" with 16 ≤ W, H ≤ 8192; nullopt otherwise.
std::optional<ImageSize> parseImageSize(std::string_view text);

}  // namespace kouxing::render
