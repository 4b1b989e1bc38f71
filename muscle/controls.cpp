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
    "tongue_back_up",     "tongue_out"};
}  // namespace

std::string_view controlName(Control c) { return kNames[static_cast<int>(c)]; }

std::optional<Control> controlFromName(std::string_view name) {
  for (int i = 0; i < kControlCount; ++i)
    if (kNames[i] == name) return static_cast<Control>(i);
  return std::nullopt;
}

// Tilt flares outward or curls inward; the tongue can retract. Everything else is one-sided.
float controlMinimum(Control c) { return (c == Control::LipTilt || c == Control::TongueOut) ? -1.0f : 0.0f; }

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
