#include "muscle/controls.h"

#include <algorithm>
#include <cmath>

namespace kouxing::muscle {
namespace {
constexpr std::array<std::string_view, kControlCount> kNames = {
    "jaw_open",           "lip_radial",         "lip_close",         "lip_adduct",      "lip_protrude",
    "lip_tilt",           "zygomatic_major_l",  "zygomatic_major_r", "risorius_l",      "risorius_r",
    "depressor_anguli_l", "depressor_anguli_r", "levator_labii_l",   "levator_labii_r", "depressor_labii_l",
    "depressor_labii_r",  "buccinator_l",       "buccinator_r",      "mentalis",        "tongue_tip_up",
    "tongue_back_up",     "tongue_out",         "blink_l",           "blink_r",         "eye_yaw",
    "eye_pitch",          "brow_raise_l",       "brow_raise_r",      "head_pitch",      "head_yaw",
    "head_roll"};
}  // namespace

std::string_view controlName(Control c) { return kNames[static_cast<int>(c)]; }

std::optional<Control> controlFromName(std::string_view name) {
  for (int i = 0; i < kControlCount; ++i)
    if (kNames[i] == name) return static_cast<Control>(i);
  return std::nullopt;
}

// Tilt flares outward or curls inward; the tongue can retract; eyes and head turn either way.
// Everything else is one-sided.
float controlMinimum(Control c) {
  switch (c) {
    case Control::LipTilt:
    case Control::TongueOut:
    case Control::EyeYaw:
    case Control::EyePitch:
    case Control::HeadPitch:
    case Control::HeadYaw:
    case Control::HeadRoll: return -1.0f;
    default: return 0.0f;
  }
}

int clampControls(Controls& controls) {
  int changed = 0;
  for (int i = 0; i < kControlCount; ++i) {
    float v = controls[i];
    float lo = controlMinimum(static_cast<Control>(i));
    float clamped = std::isnan(v) ? 0.0f : std::clamp(v, lo, 1.0f);
    changed += clamped != v || std::isnan(v);
    controls[i] = clamped;
  }
  return changed;
}

}  // namespace kouxing::muscle
