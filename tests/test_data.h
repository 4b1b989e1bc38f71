// Shared fixtures: the built lexicon and duration table, loaded once per test process.
#pragma once

#include <string>

#include "frontend/track.h"
#include "frontend/utterance.h"

namespace kouxing::test {

std::string readFile(const std::string& path);
const frontend::Frontend& frontend();
const frontend::DurationModel& durations();
// Tone-numbered pinyin of a text (written tones unless asked otherwise).
std::string pinyin(const std::string& text, frontend::ToneKind kind = frontend::ToneKind::Written);

}  // namespace kouxing::test
