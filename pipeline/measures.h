// Measures of a sentence beyond the lips' sizes: how far each vowel gets toward its target
// (`kouxing measure --centres`).
#pragma once

#include <string>
#include <vector>

#include "coart/blend.h"
#include "frontend/track.h"
#include "muscle/face_model.h"
#include "visemes/table.h"

namespace kouxing::pipeline {

// Each vowel nucleus's share of its sustained target (docs/lips-measured.md §3): (value − rest)
// / (sustained − rest) of the quantity that defines its class (aperture for a, width for u, ü, i
// and o), the sustained value that of the same syllable alone at 2 syllables a second, at its
// nucleus's centre, as "%.3f". `frames` are the controls at each segment's centre. Empty for the
// other rows.
std::vector<std::string> sustainedShares(const frontend::PhoneTrack& phones, const visemes::VisemeTrack& track,
                                         const visemes::VisemeTable& table, const std::vector<muscle::Controls>& frames,
                                         const muscle::FaceModel& model, const frontend::DurationModel& durations,
                                         const coart::Options& options);

}  // namespace kouxing::pipeline
