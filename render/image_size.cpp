#include "render/image_size.h"

#include <charconv>

namespace kouxing::render {

std::optional<ImageSize> parseImageSize(std::string_view text) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  ImageSize s;
  auto parse = [](std::string_view part, int& out) {
    auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && end == part.data() + part.size() && out >= 16 && out <= kMaxImageSide;
  };
  if (!parse(text.substr(0, x), s.width) || !parse(text.substr(x + 1), s.height)) return std::nullopt;
  return s;
}

}  // namespace kouxing::render
