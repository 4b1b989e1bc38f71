#include "frontend/text.h"

#include <unicode/normalizer2.h>
#include <unicode/uscript.h>
#include <unicode/utf8.h>

#include <algorithm>
#include <climits>
#include <cstdint>

#include "frontend/errors.h"

namespace kouxing::frontend {

std::vector<Char> decodeUtf8(std::string_view s) {
  std::vector<Char> out;
  out.reserve(s.size());
  int line = 1, column = 1;
  std::size_t i = 0;
  while (i < s.size()) {
    unsigned char b = static_cast<unsigned char>(s[i]);
    char32_t cp;
    int len;
    if (b < 0x80)
      cp = b, len = 1;
    else if (b >= 0xC2 && b <= 0xDF)
      cp = b & 0x1F, len = 2;
    else if (b >= 0xE0 && b <= 0xEF)
      cp = b & 0x0F, len = 3;
    else if (b >= 0xF0 && b <= 0xF4)
      cp = b & 0x07, len = 4;
    else
      throw InputError(line, column,
                       "invalid UTF-8 (byte 0x" + std::string(1, "0123456789abcdef"[b >> 4]) +
                           std::string(1, "0123456789abcdef"[b & 15]) + ")");
    if (i + len > s.size()) throw InputError(line, column, "invalid UTF-8 (sequence cut short at the end)");
    for (int k = 1; k < len; ++k) {
      unsigned char c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xC0) != 0x80) throw InputError(line, column, "invalid UTF-8 (bad continuation byte)");
      cp = (cp << 6) | (c & 0x3F);
    }
    if ((len == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)))
      throw InputError(line, column, "invalid UTF-8 (overlong form or surrogate)");
    out.push_back({cp, line, column});
    i += len;
    if (cp == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return out;
}

std::vector<Char> normaliseWidth(const std::vector<Char>& in) {
  UErrorCode status = U_ZERO_ERROR;
  const icu::Normalizer2* nfkc = icu::Normalizer2::getNFKCInstance(status);
  std::vector<Char> out;
  out.reserve(in.size());
  for (const Char& c : in) {
    // Combining marks (tone marks in NFD pinyin) and plain ASCII stay as they are.
    if (c.cp < 0x80 || (c.cp >= 0x0300 && c.cp <= 0x036F) || U_FAILURE(status) ||
        nfkc->isInert(static_cast<UChar32>(c.cp))) {
      out.push_back(c);
      continue;
    }
    icu::UnicodeString n = nfkc->normalize(icu::UnicodeString(static_cast<UChar32>(c.cp)), status);
    if (U_FAILURE(status)) {
      status = U_ZERO_ERROR;
      out.push_back(c);
      continue;
    }
    for (int32_t k = 0; k < n.length(); k = n.moveIndex32(k, 1))
      out.push_back({static_cast<char32_t>(n.char32At(k)), c.line, c.column});
  }
  return out;
}

void appendUtf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

std::string encodeUtf8(std::u32string_view cps) {
  std::string out;
  out.reserve(cps.size() * 3);
  for (char32_t c : cps) appendUtf8(out, c);
  return out;
}

bool isHan(char32_t cp) {
  if (cp == 0x3007) return true;  // 〇, the numeral zero
  if (cp < 0x2E80) return false;
  UErrorCode status = U_ZERO_ERROR;
  return uscript_getScript(static_cast<UChar32>(cp), &status) == USCRIPT_HAN && U_SUCCESS(status) &&
         !(cp >= 0x3000 && cp <= 0x303F && cp != 0x3005 && cp != 0x303B);  // 々 〻: iteration marks
}

void forEachCodePoint(std::string_view bytes, const std::function<void(char32_t cp, std::string_view raw)>& visit) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  const auto length = static_cast<std::int32_t>(std::min<std::size_t>(bytes.size(), INT32_MAX));
  std::int32_t i = 0;
  while (i < length) {
    const std::int32_t start = i;
    UChar32 c;
    U8_NEXT(data, i, length, c);  // ICU: c < 0 for an ill-formed sequence, i past its bytes
    if (c < 0) {
      i = start + 1;
      visit(kIllFormed, bytes.substr(static_cast<std::size_t>(start), 1));
    } else {
      visit(static_cast<char32_t>(c),
            bytes.substr(static_cast<std::size_t>(start), static_cast<std::size_t>(i - start)));
    }
  }
}

bool isControl(char32_t cp) {
  return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x061C || cp == 0x200E || cp == 0x200F ||
         (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

}  // namespace kouxing::frontend
