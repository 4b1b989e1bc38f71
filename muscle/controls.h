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
  Count
};

inline constexpr int kControlCount = static_cast<int>(Control::Count);

std::string_view controlName(Control c);
std::optional<Control> controlFromName(std::string_view name);
// Lowest allowed value: −1 for signed controls, else 0. The highest is always 1.
float controlMinimum(Control c);

using Controls = std::array<float, kControlCount>;

// Clamps every value into its range; returns how many values were changed.
int clampControls(Controls& controls);

}  // namespace kouxing::muscle
