// Text in: strict UTF-8 decoding with positions, and per-character compatibility
// normalisation (NFKC: full-width forms → ASCII) that keeps each character's column.
#pragma once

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

}  // namespace kouxing::frontend
