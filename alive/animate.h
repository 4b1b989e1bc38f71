// The alive layer: blinks, gaze, head motion and brows for a spoken sentence, made from what the
// pipeline already has (the timed phones, the speech's control curves, the voice's prosody) and
// the alive table, into the curves' alive controls (muscle/controls.h: blink_l … head_roll).
// Deterministic: the same inputs and seed give the same values.
#pragma once

#include <cstdint>
#include <vector>

#include "alive/prosody.h"
#include "alive/table.h"
#include "coart/blend.h"
#include "frontend/track.h"

namespace kouxing::alive {

inline constexpr std::uint64_t kDefaultSeed = 1;

struct Options {
  bool blink = true, gaze = true, head = true, brows = true;
  std::uint64_t seed = kDefaultSeed;
  bool any() const { return blink || gaze || head || brows; }
};

// A blink: the lids start down at startMs, are closed from closedMs to openingMs, open at endMs.
struct Blink {
  int startMs = 0, closedMs = 0, openingMs = 0, endMs = 0;
  bool inPause = false;  // its closed hold is at a break between phrases (within 150 ms of it)
};
// A gaze shift: from startMs the eyes move, taking durationMs, to (yaw, pitch) in degrees.
struct Saccade {
  int startMs = 0, durationMs = 0;
  float yawDegrees = 0, pitchDegrees = 0;
  bool away = false;  // away from the camera (or back to it)
};
// A nod: the head goes down and back, deepest at peakMs.
struct Nod {
  int peakMs = 0;
  float degrees = 0;
  int syllable = -1;
  bool phraseEnd = false;
};
struct BrowRaise {
  int peakMs = 0;
  float value = 0;
  int syllable = -1;
};

struct Motion {
  std::vector<Blink> blinks;
  std::vector<Saccade> saccades;
  std::vector<Nod> nods;
  std::vector<BrowRaise> brows;
};

// Frames where the lips are sealed for a bilabial (lip_close above this): no blink overlaps them.
inline constexpr float kClosureFrameValue = 0.05f;

// The events of a sentence: `speech` is its curves (their frames and the lip closures),
// `prosody` its voice per frame (prosodyFromAudio, or prosodyFromTrack without audio).
Motion plan(const frontend::PhoneTrack& track, const coart::ControlCurves& speech, const Prosody& prosody,
            const AliveTable& table, const Options& options);

// The curves with the motion's channels written into their alive controls (the rest untouched).
coart::ControlCurves animate(coart::ControlCurves curves, const Motion& motion, const frontend::PhoneTrack& track,
                             const Prosody& prosody, const AliveTable& table, const Options& options);

// Blink's lid value (0 open … 1 closed) at time t: eased closing, hold, slower eased opening.
float blinkValue(const Blink& b, float tMs);

}  // namespace kouxing::alive
