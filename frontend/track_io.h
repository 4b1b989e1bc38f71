// Reading and writing phone tracks as text: TSV, JSON, Praat TextGrid, syllable tables.
// Writers take an ostream; readers take the text and throw InputError with line:column.
// Formats: docs/formats.md.
#pragma once

#include <ostream>
#include <string_view>

#include "frontend/track.h"

namespace kouxing::frontend {

void writeTsv(std::ostream& out, const PhoneTrack& track);
void writeJson(std::ostream& out, const PhoneTrack& track);
void writeTextGrid(std::ostream& out, const PhoneTrack& track);
void writeSyllableTable(std::ostream& out, const PhoneTrack& track);

// Syllable table: one syllable a line, "PINYIN DURATION_MS [PAUSE_AFTER_MS]", '#' comments.
std::vector<GivenSyllable> readSyllableTable(std::string_view text);

// A Praat TextGrid (long or short text format, UTF-8 or UTF-16) with a phones tier, as written
// by kouxing or by a forced aligner such as the Montreal Forced Aligner. Phone labels may be
// kouxing's IPA, MFA's Mandarin IPA set (tone letters allowed), or pinyin initials and finals
// with tone numbers ("zh", "ong1"). A syllables (or words) tier in pinyin, if present, gives the
// syllables; otherwise they are rebuilt from the phones.
PhoneTrack readTextGrid(std::string_view text, const DurationModel& model);

// Shortest decimal for milliseconds as seconds: 1250 → "1.25".
std::string secondsText(int ms);

}  // namespace kouxing::frontend
