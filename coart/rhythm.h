// Syllable rhythm in a track: does each syllable show as its own movement? For a signal
// sampled over the utterance (the lip aperture of `kouxing measure`), each syllable's nucleus
// has its own peak when the signal's largest value inside the nucleus rises at least `minRise`
// above the lowest value between it and the previous nucleus, and above the lowest between it
// and the next (the first and last nuclei compare with the silences around the utterance).
// LIPS.md §3: the aperture of running speech rises and falls once per syllable.
#pragma once

#include <span>
#include <vector>

#include "frontend/track.h"

namespace kouxing::coart {

struct NucleusPeak {
  int syllable = 0;                   // index into PhoneTrack::syllables
  int startMs = 0, endMs = 0;         // the nucleus (its first nucleus phone to its last)
  float peak = 0;                     // the largest value inside it
  float dipBefore = 0, dipAfter = 0;  // the lowest between it and its neighbours
  bool own = false;
};

// `timesMs` ascending, one value per time. Syllables without a nucleus phone are left out.
std::vector<NucleusPeak> nucleusPeaks(const frontend::PhoneTrack& phones, std::span<const int> timesMs,
                                      std::span<const float> values, float minRise);

}  // namespace kouxing::coart
