// Files other tools read, from the named shapes' weights per frame (export/solve.h) and the
// phone track: Epic's Live Link Face CSV, the JSON NVIDIA Audio2Face exports, VRM 1.0 expression
// curves, and the object TalkingHead's speakAudio takes. Pure: values in, the file's text out.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/track.h"
#include "muscle/controls.h"
#include "support/json.h"
#include "visemes/assign.h"

namespace kouxing::exporting {

// Weights per frame of named shapes (frames × names), at a frame rate.
struct WeightFrames {
  std::vector<std::string_view> names;
  std::vector<std::vector<float>> frames;
  int fps = 30;
};

// A weight or an angle in a CSV cell as the docs promise it: at most four decimals in fixed
// notation, trailing zeros dropped, never an exponent (2e-04) or a negative zero; written from
// integers, so that no locale changes the decimal point.
std::string fourDecimals(float value);

// Live Link Face's CSV: `Timecode,BlendShapeCount,` then the 52 ARKit shapes in PascalCase in
// Epic's order (Apple's, but JawForward,JawRight,JawLeft and MouthPucker,MouthRight,MouthLeft),
// then the nine head and eye rotations; one row per frame, timecode HH:MM:SS:FF.mmm from 0 (FF
// the frame within its second, .mmm the sub-frame), count 61. `arkit` holds the 52 in Apple's
// order; `rotations`, when given, each frame's HeadYaw, HeadPitch, HeadRoll, LeftEyeYaw,
// LeftEyePitch, LeftEyeRoll, RightEyeYaw, RightEyePitch, RightEyeRoll in radians (0 without).
using Rotations = std::array<float, 9>;
std::string liveLinkFaceCsv(const WeightFrames& arkit, const std::vector<Rotations>& rotations = {});
// Those rotations from kouxing's controls (head_yaw … eye_pitch: muscle/controls.h), signed as
// ARKit's head and eye transforms are read: yaw + toward the face's left, pitch + up, roll + toward
// the left shoulder.
Rotations liveLinkRotations(const muscle::Controls& controls);
// The header line alone (without its newline), for tests and readers.
std::string liveLinkFaceHeader();

// Audio2Face's blend shape export: exportFps, trackPath, numPoses, numFrames, facsNames,
// weightMat (frames × poses).
std::string audio2FaceJson(const WeightFrames& weights, std::string_view trackPath);

// VRM 1.0 expressions (aa ih ou ee oh blink) per frame: fps, the names, times in seconds and the
// weights, for a VRM player's expressionManager.
std::string vrmExpressionsJson(const WeightFrames& vrm);

// TalkingHead's speakAudio object: `audio` (16-bit little-endian mono PCM, base64, with its
// `sampleRate`), `words`/`wtimes`/`wdurations` (one word per syllable, its characters),
// `visemes`/`vtimes`/`vdurations` (Oculus codes: aa E I O U PP SS TH DD FF kk nn RR CH sil), and
// `anim` (TalkingHead's blend shape animation: a name, `dt` in ms between frames, `vs` the weights
// of each ARKit shape that moves). Times in ms from the audio's start: `pcm16` is the audio as
// long as the video (pipeline::Performance::videoAudio), which starts with the track.
// Which of its lip syncs TalkingHead is to play (it adds up all it is given): kouxing's motion as
// ARKit weights (`anim`, with empty viseme lists so that it does not make its own from the
// words), or the Oculus visemes alone (for avatars without ARKit's shapes).
enum class TalkingHeadLipSync { Anim, Visemes };
std::string talkingHeadJson(const frontend::PhoneTrack& track, const visemes::VisemeTrack& visemes,
                            std::string_view pcm16, int sampleRate, const WeightFrames& arkit,
                            TalkingHeadLipSync lipSync = TalkingHeadLipSync::Anim);

// TalkingHead's word lists (words, wtimes, wdurations: one word a syllable, its characters) and
// viseme lists (visemes, vtimes, vdurations: Oculus codes, silence left out) of the syllables and
// visemes that start from `fromMs` to before `toMs`, set in `doc` (ms from the audio's start).
void addTalkingHeadWords(support::Json& doc, const frontend::PhoneTrack& track, int fromMs, int toMs);
void addTalkingHeadVisemes(support::Json& doc, const visemes::VisemeTrack& visemes, int fromMs, int toMs);

// An Oculus viseme's name as TalkingHead spells it ("ih" → "I", "oh" → "O", "ou" → "U").
std::string talkingHeadCode(std::string_view oculus);

// Base64 (RFC 4648, with padding).
std::string base64(std::string_view bytes);

}  // namespace kouxing::exporting
