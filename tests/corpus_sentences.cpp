// corpus-sentences: sentences that nobody on this project wrote, for the voice's corpus test
// (tests/voice_corpus.sh) and bench/voice-corpus. They come from Debian's fortunes-zh, installed
// by scripts/setup and read at test time (never committed):
//   - chinese: modern prose, records between "%" lines, coloured attributions ("-- Debian …")
//     dropped, lines rejoined across their breaks (a space between Latin letters), cut after
//     。！？!? (and after ； when a sentence would be long), with its punctuation, digits and
//     Latin words as they are;
//   - tang300 and song100: verse, one line a sentence, under a coloured title and author.
// Terminal colour codes are removed. Every fourth sentence is converted to traditional
// characters with OpenCC's s2t, so that both scripts are read.
//   corpus-sentences FORTUNES_DIR COUNT   COUNT sentences spread evenly over the corpus, one a line
#include <opencc/opencc.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/text.h"

namespace {

using namespace kouxing;

// The text's code points (frontend/text.h; an ill-formed byte counts as one).
std::vector<char32_t> codePoints(const std::string& s) {
  std::vector<char32_t> out;
  frontend::forEachCodePoint(s, [&](char32_t cp, std::string_view) { out.push_back(cp); });
  return out;
}

int hanCount(const std::string& s) {
  int n = 0;
  for (char32_t c : codePoints(s)) n += frontend::isHan(c);
  return n;
}

std::string withoutColour(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\x1b' && i + 1 < line.size() && line[i + 1] == '[') {
      i += 2;
      while (i < line.size() && !(line[i] >= '@' && line[i] <= '~')) ++i;
      continue;
    }
    out += line[i];
  }
  return out;
}

// Without white space at either end: ASCII's, the no-break space and the ideographic space.
std::string trimmed(std::string s) {
  for (bool cut = true; cut;) {
    cut = false;
    for (const std::string_view space : {" ", "\t", "\r", "\n", "\f", "\v", "\xc2\xa0", "\xe3\x80\x80"}) {
      while (s.starts_with(space)) s.erase(0, space.size()), cut = true;
      while (s.ends_with(space)) s.erase(s.size() - space.size()), cut = true;
    }
  }
  return s;
}

std::vector<std::vector<std::string>> records(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "corpus-sentences: cannot read " << path << " (scripts/setup installs fortunes-zh)\n";
    std::exit(2);
  }
  std::vector<std::vector<std::string>> out(1);
  for (std::string line; std::getline(in, line);) {
    if (line == "%") {
      out.emplace_back();
      continue;
    }
    out.back().push_back(line);
  }
  return out;
}

bool asciiLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

// Prose sentences with at least 4 Han characters and at most 80 characters.
void prose(const std::string& path, std::vector<std::string>& out) {
  for (const auto& record : records(path)) {
    std::vector<std::string> paragraphs(1);
    for (const std::string& raw : record) {
      const std::string line = trimmed(withoutColour(raw));
      if (line.starts_with("--") || raw.find('\x1b') != std::string::npos) continue;  // attributions
      if (line.empty()) {
        paragraphs.emplace_back();
        continue;
      }
      std::string& p = paragraphs.back();
      if (!p.empty() && asciiLetter(p.back()) && asciiLetter(line.front())) p += ' ';
      p += line;
    }
    for (const std::string& paragraph : paragraphs) {
      std::string sentence;
      auto keep = [&] {
        const std::string s = trimmed(sentence);
        if (hanCount(s) >= 4 && codePoints(s).size() <= 80) out.push_back(s);
        sentence.clear();
      };
      frontend::forEachCodePoint(paragraph, [&](char32_t c, std::string_view raw) {
        sentence += raw;
        if (c == U'。' || c == U'！' || c == U'？' || c == U'!' || c == U'?' ||
            (c == U'；' && codePoints(sentence).size() > 40))
          keep();
      });
      keep();
    }
  }
}

// Verse lines: every uncoloured line of a record (the title and author are coloured).
void verse(const std::string& path, std::vector<std::string>& out) {
  for (const auto& record : records(path))
    for (const std::string& raw : record) {
      if (raw.find('\x1b') != std::string::npos) continue;
      const std::string s = trimmed(raw);
      if (hanCount(s) >= 4 && codePoints(s).size() <= 80) out.push_back(s);
    }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: corpus-sentences FORTUNES_DIR COUNT\n";
    return 2;
  }
  const std::string dir = argv[1];
  const long count = std::strtol(argv[2], nullptr, 10);
  std::vector<std::string> all;
  prose(dir + "/chinese", all);
  verse(dir + "/tang300", all);
  verse(dir + "/song100", all);
  if (count <= 0 || static_cast<std::size_t>(count) > all.size()) {
    std::cerr << "corpus-sentences: " << all.size() << " sentences in " << dir << "; asked for " << argv[2] << "\n";
    return 2;
  }
  opencc_t toTraditional = opencc_open("s2t.json");
  if (toTraditional == reinterpret_cast<opencc_t>(-1)) {
    std::cerr << "corpus-sentences: OpenCC's s2t.json cannot be opened\n";
    return 2;
  }
  for (long k = 0; k < count; ++k) {
    std::string s = all[static_cast<std::size_t>(k) * all.size() / static_cast<std::size_t>(count)];
    if (k % 4 == 3) {
      char* converted = opencc_convert_utf8(toTraditional, s.data(), s.size());
      if (converted) s = converted, opencc_convert_utf8_free(converted);
    }
    std::cout << s << "\n";
  }
  opencc_close(toTraditional);
  return 0;
}
