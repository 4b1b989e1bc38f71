// Phones → viseme segments: each timed phone becomes a segment of its class (pauses become
// SIL), carrying the class's target and dominance. A pure function of the track and table.
#pragma once

#include <vector>

#include "frontend/track.h"
#include "visemes/table.h"

namespace kouxing::visemes {

struct VisemeSegment {
  int startMs = 0, endMs = 0;
  VisemeClass viseme = VisemeClass::SIL;
  frontend::Phone phone = frontend::Phone::Silence;
  int syllable = -1;  // index into the phone track's syllables; -1 for a pause
  friend bool operator==(const VisemeSegment&, const VisemeSegment&) = default;
};

using VisemeTrack = std::vector<VisemeSegment>;

VisemeTrack assignVisemes(const frontend::PhoneTrack& phones, const VisemeTable& table);

}  // namespace kouxing::visemes
