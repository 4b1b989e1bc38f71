// PNG encoding and decoding (libpng), in memory.
#pragma once

#include <string>
#include <string_view>

#include "kouxing/error.h"
#include "render/renderer.h"

namespace kouxing::render {

std::string encodePng(const Image& image);
// Throws kouxing::Error (ErrorKind::Input) for data that is not a PNG.
Image decodePng(std::string_view bytes);

}  // namespace kouxing::render
