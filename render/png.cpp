#include "render/png.h"

#include <png.h>

#include <cstring>
#include <stdexcept>

#include "kouxing/error.h"

namespace kouxing::render {

std::string encodePng(const Image& image) {
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  p.width = static_cast<png_uint_32>(image.width);
  p.height = static_cast<png_uint_32>(image.height);
  p.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&p, nullptr, &size, 0, image.rgba.data(), 0, nullptr))
    throw Error(ErrorKind::Internal, std::string("encodePng: ") + p.message);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&p, out.data(), &size, 0, image.rgba.data(), 0, nullptr))
    throw Error(ErrorKind::Internal, std::string("encodePng: ") + p.message);
  out.resize(size);
  return out;
}

Image decodePng(std::string_view bytes) {
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&p, bytes.data(), bytes.size()))
    throw Error(ErrorKind::Input, std::string("not a PNG: ") + p.message);
  p.format = PNG_FORMAT_RGBA;
  Image img;
  img.width = static_cast<int>(p.width);
  img.height = static_cast<int>(p.height);
  img.rgba.resize(PNG_IMAGE_SIZE(p));
  if (!png_image_finish_read(&p, nullptr, img.rgba.data(), 0, nullptr))
    throw Error(ErrorKind::Input, std::string("not a PNG: ") + p.message);
  return img;
}

}  // namespace kouxing::render
