// The alive layer's table (assets/alive.yaml; docs/formats.md): rates, durations and amplitudes
// of blinks, gaze, head motion and brows, each group with where its numbers come from.
#pragma once

#include <string>
#include <string_view>

#include "kouxing/error.h"

namespace kouxing::alive {

struct BlinkTable {
  std::string source;
  double perMinute = 18;       // while speaking
  double minIntervalMs = 800;  // no two blinks closer, start to start
  double closeMs = 90, closedMs = 40, openMs = 190;
  double jitter = 0.2;           // each phase × (1 ± this), uniform
  double pauseWindowMs = 1200;   // a blink due this near a pause moves into it …
  double pausePreference = 0.8;  // … this often
  double firstAfterMs = 300;     // none before this
};

struct GazeTable {
  std::string source;
  double saccadeIntervalMs = 1500;                      // mean time between small saccades about the camera
  double saccadeDegrees = 1.2;                          // their spread (standard deviation) about the camera, per axis
  double saccadeBaseMs = 21, saccadeMsPerDegree = 2.2;  // duration D = base + per degree × amplitude
  double awayChance = 0.35;                             // at a phrase's start, the speaker looks away this often …
  double awayDegrees = 7;                               // … this far (sideways, a little down) …
  double awayHoldMs = 900;                              // … for about this long, then back to the camera
};

struct HeadTable {
  std::string source;
  double nodDegrees = 2.5;         // down, at a prominent syllable
  double phraseEndNodDegrees = 3;  // at a phrase's last syllable
  double nodMs = 420;              // the whole nod, down and back
  double nodShare = 0.3;           // of the syllables, the most prominent ones nod
  double minNodGapMs = 700;
  double pitchPerOctave = 2;  // the head rises this many degrees per octave of F0 above the speaker's median
  double yawDegrees = 3, rollDegrees = 1.5;  // spread of the slow turn and tilt, new each phrase
  double driftMs = 900;                      // how long the head takes to move to a phrase's turn
  double settleMs = 800;  // toward rest after the last word (the head stops within 100 ms of silence)
};

struct BrowTable {
  std::string source;
  double raise = 0.5;   // brow_raise at a raise
  double share = 0.35;  // of the nodding syllables, those with the highest F0 lift the brows
  double raiseMs = 500;
};

struct AliveTable {
  std::string source;
  BlinkTable blink;
  GazeTable gaze;
  HeadTable head;
  BrowTable brows;
};

// Parses the table; InputError (line, column) for a missing group or field, a value out of its
// range, an unknown field or a key given twice.
struct InputError : Error {
  InputError(int line, int column, const std::string& message) : Error(ErrorKind::Input, message, {}, line, column) {}
};
AliveTable parseAliveTable(std::string_view yamlText);

}  // namespace kouxing::alive
