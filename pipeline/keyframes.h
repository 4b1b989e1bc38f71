// Key frames of a sentence, as in Zhou & Wang's (2008) figure 7: one column per syllable at its
// most characteristic moment, the front view above the side view, the syllable and the phone
// under each (`kouxing keyframes`).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "coart/blend.h"
#include "frontend/track.h"
#include "muscle/face_model.h"
#include "pipeline/pipeline.h"
#include "render/renderer.h"
#include "visemes/table.h"

namespace kouxing::pipeline {

// The largest sheet: 100 syllables (a long sentence or two), 16384 px across (what image viewers
// and browsers still open).
inline constexpr std::size_t kMaxSheetSyllables = 100;
inline constexpr long long kMaxSheetWidth = 16384;

struct KeyFrame {
  int timeMs = 0;
  muscle::Controls controls{};
  std::string syllable, phone;  // tone-numbered pinyin; the phone at that moment (IPA)
};

// Each syllable's moment in its vowel where the lips are least like rest: the largest sum of the
// changes in aperture, mouth width and upper-lip protrusion (mm), sampled every 5 ms; the whole
// syllable when it has no vowel (m, n, ng).
std::vector<KeyFrame> keyFrames(const frontend::PhoneTrack& phones, const visemes::VisemeTable& table,
                                const coart::Options& options, const muscle::FaceModel& model);

// One row of a sheet: each key frame's head, drawn from `view`, and a line about it under the
// column (none: nothing).
struct SheetRow {
  render::View view = render::View::Front;
  std::function<muscle::Head(const KeyFrame&)> pose;
  std::function<std::string(const KeyFrame&)> note;
};

// The sheet: a column of `picture.options.size` per key frame, a picture per row (the front view
// above the side view, posed by the muscle core, unless `rows` say otherwise), labelled. An Error
// (ErrorKind::Limit) past the largest sheet; ErrorKind::Data without a font for the labels.
render::Image keyframeSheet(const std::vector<KeyFrame>& keys, const muscle::FaceModel& model, Picture picture,
                            std::vector<SheetRow> rows = {});

}  // namespace kouxing::pipeline
