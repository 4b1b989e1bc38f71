// The Controls schema: the face's articulatory controls, by canonical name (`kouxing controls` lists them).
// Values are normalised: 0…1, or −1…1 for signed controls; the rig maps them to amplitudes.
// Sub-movement names follow Zhou & Wang (2008) eq. (1); muscle names Waters (1987).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace kouxing::muscle {

enum class Control : unsigned char {
  JawOpen,
  LipRadial,    // D_Rad: radial contraction of orbicularis oris
  LipClose,     // D_Clo: closure (b p m)
  LipAdduct,    // D_Add: lips drawn in against the teeth
  LipProtrude,  // D_Ptr: protrusion (u)
  LipTilt,      // D_Til: flare
  ZygomaticMajorL,
  ZygomaticMajorR,
  RisoriusL,
  RisoriusR,
  DepressorAnguliL,
  DepressorAnguliR,
  LevatorLabiiL,
  LevatorLabiiR,
  DepressorLabiiL,
  DepressorLabiiR,
  BuccinatorL,
  BuccinatorR,
  Mentalis,
  TongueTipUp,
  TongueBackUp,
  TongueOut,
  // The face beyond speech (alive/, issue "a head that is alive"): lids, gaze, brows and the
  // head's rotation. Speech never sets them; the alive layer does, and `--still` leaves them 0.
  BlinkL,  // the left upper lid down over the eye (1: closed), the lower lid a little up
  BlinkR,
  EyeYaw,      // both eyes turned toward the face's own left (+) or right (−)
  EyePitch,    // both eyes turned up (+) or down (−); the lids follow
  BrowRaiseL,  // frontalis: the left brow lifted
  BrowRaiseR,
  HeadPitch,  // the head nodded down (+, chin toward the chest) or up (−), about the neck
  HeadYaw,    // turned toward the face's own left (+) or right (−)
  HeadRoll,   // tilted toward the face's own left shoulder (+) or right (−)
  Count
};

inline constexpr int kControlCount = static_cast<int>(Control::Count);
// The controls speech drives come first; the rest are the alive layer's.
inline constexpr int kSpeechControlCount = static_cast<int>(Control::BlinkL);
inline constexpr bool isSpeechControl(Control c) { return static_cast<int>(c) < kSpeechControlCount; }
// The turns at value 1: eye_yaw and eye_pitch 30°, head_pitch, head_yaw and head_roll 20°.
inline constexpr float kGazeDegreesAtOne = 30, kHeadDegreesAtOne = 20;
inline constexpr float kGazeRadiansAtOne = kGazeDegreesAtOne * 3.14159265f / 180;
inline constexpr float kHeadRadiansAtOne = kHeadDegreesAtOne * 3.14159265f / 180;

std::string_view controlName(Control c);
std::optional<Control> controlFromName(std::string_view name);
// Lowest allowed value: −1 for signed controls, else 0. The highest is always 1.
float controlMinimum(Control c);

using Controls = std::array<float, kControlCount>;

// Clamps every value into its range; returns how many values were changed.
int clampControls(Controls& controls);

}  // namespace kouxing::muscle
