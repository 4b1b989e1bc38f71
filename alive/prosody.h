// The voice's pitch and loudness per video frame, for the head and brows to follow: measured on
// the audio (a speaker's recording as well as the synthetic voice), or, without audio, made from
// the phone track's tones and phrases.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "frontend/track.h"

namespace kouxing::alive {

struct Prosody {
  int fps = 30;
  std::vector<float> f0Hz;      // per frame; 0 where unvoiced or silent
  std::vector<float> energyDb;  // per frame, RMS in dB below full scale (−100: silence)
  bool fromAudio = false;
};

// F0 by YIN (de Cheveigné & Kawahara 2002: the cumulative mean normalised difference, its first
// dip below 0.15, refined by a parabola), 60–500 Hz, over 40 ms around each frame; energy over
// 30 ms. Frame k lies at k × 1000 / fps ms of the video, whose audio starts at audioStartMs.
Prosody prosodyFromAudio(std::span<const std::int16_t> samples, int sampleRate, int audioStartMs, int fps,
                         std::size_t frames);

// Without audio: F0 from each syllable's surface tone (Chao's tone letters: 55, 35, 214, 51, a
// short mid neutral tone) on a falling phrase line (declination), voiced on sonorants and vowels;
// energy high on the final, lower on the initial, silence in pauses.
Prosody prosodyFromTrack(const frontend::PhoneTrack& track, int fps, std::size_t frames);

// Each syllable's prominence: its loudness and its F0 peak against the sentence's, as z-scores
// added (0 for a syllable with no frames).
std::vector<float> syllableProminence(const frontend::PhoneTrack& track, const Prosody& prosody);
// Each syllable's highest F0 in semitones above the sentence's median F0 (0 when unvoiced).
std::vector<float> syllablePeakSemitones(const frontend::PhoneTrack& track, const Prosody& prosody);
// The median F0 of the voiced frames (0 if none).
float medianF0(const Prosody& prosody);

}  // namespace kouxing::alive
