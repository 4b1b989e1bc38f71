// Text drawn into images, for labelled sheets (kouxing keyframes): FreeType renders the glyphs
// of a font that fontconfig picks for the family (DejaVu Sans on Debian: Latin, pinyin's tone
// marks and IPA). Characters the font lacks are left out.
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "kouxing/error.h"
#include "render/renderer.h"

namespace kouxing::render {

struct NoFont : Error {
  explicit NoFont(const std::string& message) : Error(ErrorKind::Data, message) {}
};

// The file of the font fontconfig picks for `family` (its nearest match: another family when that
// one is not installed). Throws NoFont when it finds none.
std::string fontFileFor(const std::string& family);

class TextPainter {
 public:
  // Throws NoFont when fontconfig finds no font for `family`.
  explicit TextPainter(const std::string& family = "DejaVu Sans");
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  // Width in pixels of `utf8` at `pixels` height.
  int measure(std::string_view utf8, int pixels) const;
  // Draws `utf8` with its baseline at y, starting at x, blended over the image in `rgb`.
  void draw(Image& image, int x, int baseline, std::string_view utf8, int pixels,
            std::array<std::uint8_t, 3> rgb) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace kouxing::render
