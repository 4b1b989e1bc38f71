// Viseme tables: the phone → viseme class mapping, each class's target controls and its
// coarticulation dominance per articulator group (Cohen & Massaro 1993). Data, not code:
// assets/visemes.yaml is the default; `--table FILE` swaps in another. Format: docs/formats.md.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "frontend/errors.h"
#include "frontend/phones.h"
#include "muscle/controls.h"
#include "visemes/viseme_class.h"

namespace kouxing::visemes {

// Articulator groups that a segment dominates separately (lips, jaw, tongue).
enum class Group : unsigned char { Lips, Jaw, Tongue, Count };
inline constexpr int kGroupCount = static_cast<int>(Group::Count);
Group groupOf(muscle::Control c);

struct Dominance {
  float alpha = 1;             // magnitude
  float thetaBefore = 0.025f;  // per ms, anticipation (before the segment's centre)
  float thetaAfter = 0.025f;   // per ms, carry-over
  friend bool operator==(const Dominance&, const Dominance&) = default;
};

struct ClassEntry {
  muscle::Controls target{};
  std::array<Dominance, kGroupCount> dominance{};  // per articulator group
  // Per control: the group's dominance unless the table names the control itself.
  std::array<Dominance, muscle::kControlCount> controlDominance{};
  bool perControl = false;  // some control overrides its group
  friend bool operator==(const ClassEntry&, const ClassEntry&) = default;
};

// How the blend keeps up with running speech (LIPS.md §3, docs/lips.md): dominance functions
// keep their shape relative to the syllable, and a bilabial's seal ends at its burst.
struct RunningSpeech {
  // A syllable shorter than this (the calibration's pace, 2 syllables a second) scales its
  // segments' distances from their plateaus, and their minimum hold, by this / its length.
  int referenceSyllableMs = 500;
  // A bilabial seals for `closureShare` of its syllable, within [minimum, maximum] ms, or for
  // its whole phone if longer, ending where the phone ends (the burst, or the nasal's release
  // into the vowel); the lips close over `onsetMs` before (at the syllable's pace) and part
  // within `releaseMs` after.
  float closureShare = 0.3f;
  int closureMinimumMs = 45, closureMaximumMs = 100, onsetMs = 80, releaseMs = 20;
  // The jaw's speed limit, in jaw_open per second (0: none): where the blend would move it
  // faster, the openings between constrictions are lowered until it need not (the lower
  // Lipschitz envelope: consonants keep their jaw, vowels undershoot).
  float jawSpeedPerS = 11;
  friend bool operator==(const RunningSpeech&, const RunningSpeech&) = default;
};

struct VisemeTable {
  std::string source;
  float exponent = 1;  // c
  int minimumHoldMs = 60;
  int restPauseMs = 300;
  RunningSpeech runningSpeech;
  std::array<VisemeClass, frontend::kPhoneCount> classOfPhone{};
  std::array<ClassEntry, kVisemeClassCount> classes{};
  friend bool operator==(const VisemeTable&, const VisemeTable&) = default;
};

// Throws InputError (line and column) for unknown names, missing fields and values out of
// range; every phone and every class must be covered.
VisemeTable parseVisemeTable(std::string_view yamlText);

}  // namespace kouxing::visemes
