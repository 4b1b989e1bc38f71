// Text in: strict UTF-8 decoding with positions, and per-character compatibility
// normalisation (NFKC: full-width forms → ASCII) that keeps each character's column.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace kouxing::frontend {

struct Char {
  char32_t cp;
  int line;    // 1-based
  int column;  // 1-based, in Unicode scalar values from the start of the line
};

// Decodes UTF-8; throws InputError at the first ill-formed sequence (overlong forms,
// surrogates and values above U+10FFFF are ill-formed).
std::vector<Char> decodeUtf8(std::string_view bytes);

// NFKC per character, so that each output character keeps the position of its source.
std::vector<Char> normaliseWidth(const std::vector<Char>& in);

std::string encodeUtf8(std::u32string_view cps);
void appendUtf8(std::string& out, char32_t cp);

bool isHan(char32_t cp);

// Each code point of `bytes` in order with its bytes, or kIllFormed with the one byte of an
// ill-formed sequence (for showing any bytes safely: messages, reports).
constexpr char32_t kIllFormed = 0xFFFFFFFF;
void forEachCodePoint(std::string_view bytes, const std::function<void(char32_t cp, std::string_view raw)>& visit);

// Controls that reorder or hide text on a terminal: C0 and C1 controls, DEL, and the
// bidirectional formatting characters (U+061C, U+200E–U+200F, U+202A–U+202E, U+2066–U+2069).
bool isControl(char32_t cp);

}  // namespace kouxing::frontend
