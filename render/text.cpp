// Text into images (see text.h): fontconfig to find the font file, FreeType to render glyphs.
#include "render/text.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace kouxing::render {
namespace {

// The code points of UTF-8 text; malformed bytes are skipped.
std::vector<char32_t> codePoints(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) {
      ++i;
      continue;
    }
    char32_t cp = n == 1 ? c : c & (0x7f >> n);
    for (int k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
    out.push_back(cp);
    i += n;
  }
  return out;
}

}  // namespace

struct TextPainter::State {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::string file;
};

std::string fontFileFor(const std::string& family) {
  FcConfig* config = FcInitLoadConfigAndFonts();
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result;
  FcPattern* match = FcFontMatch(config, pattern, &result);
  FcChar8* file = nullptr;
  std::string path;
  if (match && FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch)
    path = reinterpret_cast<const char*>(file);
  if (match) FcPatternDestroy(match);
  FcPatternDestroy(pattern);
  FcConfigDestroy(config);
  if (path.empty()) throw NoFont("no font found for '" + family + "' (fontconfig)");
  return path;
}

TextPainter::TextPainter(const std::string& family) : state_(std::make_unique<State>()) {
  state_->file = fontFileFor(family);
  if (FT_Init_FreeType(&state_->library) != 0) throw NoFont("FreeType did not start");
  if (FT_New_Face(state_->library, state_->file.c_str(), 0, &state_->face) != 0) {
    FT_Done_FreeType(state_->library);
    throw NoFont("FreeType cannot read the font " + state_->file);
  }
}

TextPainter::~TextPainter() {
  if (state_->face) FT_Done_Face(state_->face);
  if (state_->library) FT_Done_FreeType(state_->library);
}

int TextPainter::measure(std::string_view utf8, int pixels) const {
  FT_Set_Pixel_Sizes(state_->face, 0, static_cast<FT_UInt>(pixels));
  long width = 0;
  for (char32_t cp : codePoints(utf8)) {
    const FT_UInt glyph = FT_Get_Char_Index(state_->face, cp);
    if (glyph == 0 || FT_Load_Glyph(state_->face, glyph, FT_LOAD_DEFAULT) != 0) continue;
    width += state_->face->glyph->advance.x >> 6;
  }
  return static_cast<int>(width);
}

void TextPainter::draw(Image& image, int x, int baseline, std::string_view utf8, int pixels,
                       std::array<std::uint8_t, 3> rgb) const {
  FT_Set_Pixel_Sizes(state_->face, 0, static_cast<FT_UInt>(pixels));
  int penX = x;
  for (char32_t cp : codePoints(utf8)) {
    const FT_UInt glyph = FT_Get_Char_Index(state_->face, cp);
    if (glyph == 0 || FT_Load_Glyph(state_->face, glyph, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = state_->face->glyph;
    const FT_Bitmap& bitmap = g->bitmap;
    for (unsigned row = 0; row < bitmap.rows; ++row)
      for (unsigned col = 0; col < bitmap.width; ++col) {
        const int px = penX + g->bitmap_left + static_cast<int>(col),
                  py = baseline - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        const float coverage = bitmap.buffer[row * static_cast<unsigned>(bitmap.pitch) + col] / 255.0f;
        std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(py) * image.width + px) * 4];
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(p[k] + coverage * (rgb[k] - p[k])));
      }
    penX += static_cast<int>(g->advance.x >> 6);
  }
}

}  // namespace kouxing::render
