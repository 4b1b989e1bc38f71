// A recording aligned to the text without a forced aligner, the way aeneas does it: the voice
// speaks the same text, both signals become mel-frequency cepstral coefficients (Davis &
// Mermelstein 1980), and dynamic time warping (Sakoe & Chiba 1978) between the two maps the
// voice's known syllable times onto the recording.
//
// Voice against voice (the voice at other paces, pitches and variants, with noise and silence
// added) the syllable boundaries land within a median of 3 ms, 95 % within 40 ms
// (bench/recording-align, docs/speech.md);
// that overstates the accuracy on a human speaker, whose voice differs from espeak-ng's far more,
// so kouxing calls the result approximate.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "speech/align.h"
#include "speech/speech.h"

namespace kouxing::speech {

inline constexpr int kMfccCount = 13;
inline constexpr int kFrameMs = 10;  // one frame of coefficients every 10 ms
using MfccFrame = std::array<float, kMfccCount>;

// The MFCCs of 16-bit mono samples: 25 ms Hamming windows every 10 ms after pre-emphasis
// (0.97), 26 triangular mel bands from 100 Hz to 7,600 Hz (or just below half the sample
// rate), the DCT-II of the log band energies (floored 60 dB below their mean). The warp removes
// each coefficient's mean over the sounded frames. A signal shorter than a window gives none.
std::vector<MfccFrame> mfcc(std::span<const std::int16_t> samples, int sampleRate);

// The longest recording aligned by warping (the band of the warp is kept in memory).
inline constexpr int kMaxWarpMs = 10 * 60 * 1000;

// For each 10 ms frame of the reference, the time in the recording it maps to (ms). Throws
// SpeechError for a reference or a recording with no frames or longer than kMaxWarpMs.
class TimeWarp {
 public:
  TimeWarp(const std::vector<MfccFrame>& reference, const std::vector<MfccFrame>& recording);
  int map(int referenceMs) const;  // monotonic; clamped to the recording
 private:
  std::vector<double> recordingMsOf_;  // per reference frame: the middle of its matched frames
};

// The reference's alignment with every time mapped into the recording.
Alignment warpAlignment(const Alignment& reference, const TimeWarp& warp);

}  // namespace kouxing::speech
