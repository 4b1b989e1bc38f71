// MFCCs (Davis & Mermelstein 1980) and dynamic time warping (Sakoe & Chiba 1978) of a recording
// against the voice's reading of the same text (speech/warp.h).
#include "speech/warp.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace kouxing::speech {
namespace {

constexpr int kWindowMs = 25, kBands = 26;
constexpr double kPreEmphasis = 0.97, kLowHz = 100, kHighHz = 7600;

double melOf(double hz) { return 2595 * std::log10(1 + hz / 700); }
double hzOf(double mel) { return 700 * (std::pow(10, mel / 2595) - 1); }

struct FftwFree {
  void operator()(void* p) const { fftwf_free(p); }
};

}  // namespace

std::vector<MfccFrame> mfcc(std::span<const std::int16_t> samples, int sampleRate) {
  std::vector<MfccFrame> frames;
  if (sampleRate <= 0) return frames;
  const auto window = static_cast<std::size_t>(sampleRate * kWindowMs / 1000),
             hop = static_cast<std::size_t>(sampleRate * kFrameMs / 1000);
  if (samples.size() < window || hop == 0) return frames;
  std::size_t fftSize = 1;
  while (fftSize < window) fftSize *= 2;
  const std::size_t bins = fftSize / 2 + 1;

  // Triangular filters on the power spectrum's bins, evenly spaced in mel.
  const double high = std::min(kHighHz, sampleRate / 2.0 - 1), lowMel = melOf(kLowHz), highMel = melOf(high);
  std::array<double, kBands + 2> edgeBin{};
  for (int k = 0; k < kBands + 2; ++k)
    edgeBin[static_cast<std::size_t>(k)] =
        hzOf(lowMel + (highMel - lowMel) * k / (kBands + 1)) * static_cast<double>(fftSize) / sampleRate;
  std::vector<double> hamming(window);
  for (std::size_t n = 0; n < window; ++n)
    hamming[n] =
        0.54 - 0.46 * std::cos(2 * std::numbers::pi * static_cast<double>(n) / static_cast<double>(window - 1));

  std::unique_ptr<float, FftwFree> in(static_cast<float*>(fftwf_malloc(sizeof(float) * fftSize)));
  std::unique_ptr<fftwf_complex, FftwFree> out(static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * bins)));
  const fftwf_plan plan = fftwf_plan_dft_r2c_1d(static_cast<int>(fftSize), in.get(), out.get(), FFTW_ESTIMATE);
  std::vector<double> power(bins);
  std::vector<std::array<double, kBands>> bandEnergy;
  double meanEnergy = 0;
  for (std::size_t start = 0; start + window <= samples.size(); start += hop) {
    for (std::size_t n = 0; n < fftSize; ++n) {
      if (n >= window) {
        in.get()[n] = 0;
        continue;
      }
      const double x = samples[start + n], before = start + n > 0 ? samples[start + n - 1] : 0;
      in.get()[n] = static_cast<float>((x - kPreEmphasis * before) * hamming[n] / 32768.0);
    }
    fftwf_execute(plan);
    for (std::size_t b = 0; b < bins; ++b)
      power[b] = out.get()[b][0] * out.get()[b][0] + out.get()[b][1] * out.get()[b][1];
    std::array<double, kBands>& energy = bandEnergy.emplace_back();
    for (int k = 0; k < kBands; ++k) {
      const double lo = edgeBin[static_cast<std::size_t>(k)], mid = edgeBin[static_cast<std::size_t>(k) + 1],
                   hi = edgeBin[static_cast<std::size_t>(k) + 2];
      double e = 0;
      for (auto b = static_cast<std::size_t>(std::ceil(lo)); b < bins && static_cast<double>(b) < hi; ++b) {
        const double at = static_cast<double>(b);
        e += power[b] * (at <= mid ? (at - lo) / (mid - lo) : (hi - at) / (hi - mid));
      }
      energy[static_cast<std::size_t>(k)] = e;
      meanEnergy += e;
    }
  }
  fftwf_destroy_plan(plan);
  // The floor of the band energies: 60 dB below the signal's mean, so that digital silence and a
  // synthesiser's near-silent pause look alike.
  meanEnergy /= static_cast<double>(bandEnergy.size() * kBands);
  const double floor = std::max(meanEnergy * 1e-6, 1e-20);
  for (const auto& energy : bandEnergy) {
    MfccFrame c{};
    for (int q = 0; q < kMfccCount; ++q) {  // DCT-II of the log energies, orthonormal
      double sum = 0;
      for (int k = 0; k < kBands; ++k)
        sum += std::log(std::max(energy[static_cast<std::size_t>(k)], floor)) *
               std::cos(std::numbers::pi * q * (k + 0.5) / kBands);
      c[static_cast<std::size_t>(q)] = static_cast<float>(sum * std::sqrt((q == 0 ? 1.0 : 2.0) / kBands));
    }
    frames.push_back(c);
  }
  return frames;
}

namespace {

// A signal's loud level (the 95th percentile of c0, the log energy) and its floor (the 10th).
struct Levels {
  double loud, floor;
};
Levels levelsOf(const std::vector<MfccFrame>& frames) {
  std::vector<float> energy;
  for (const auto& f : frames) energy.push_back(f[0]);
  std::sort(energy.begin(), energy.end());
  return {energy[energy.size() * 95 / 100], energy[energy.size() / 10]};
}

// c0 falls by ln(10^(dB/10))·√26 when every band falls by dB decibels (the DCT is orthonormal).
double c0OfDecibels(double dB) { return std::log(std::pow(10.0, dB / 10)) * std::sqrt(static_cast<double>(kBands)); }

// The frames from the first to the last above `threshold` (in c0), with two frames either side.
std::pair<std::size_t, std::size_t> soundedRange(const std::vector<MfccFrame>& frames, double threshold) {
  std::size_t first = 0, last = frames.size() - 1;
  while (first < last && frames[first][0] < threshold) ++first;
  while (last > first && frames[last][0] < threshold) --last;
  return {first > 2 ? first - 2 : 0, std::min(frames.size() - 1, last + 2)};
}

// Dynamic time warping of two non-empty runs of frames, from their first frames to their last:
// for each reference frame, the middle of the recording frames the best path matches it with.
std::vector<double> warpFrames(std::span<const MfccFrame> reference, std::span<const MfccFrame> recording) {
  const std::size_t n = reference.size(), m = recording.size();
  // A band about the straight line from the first frames to the last: a quarter of the longer
  // signal either side, at least a second, at most ten.
  const std::size_t band = std::clamp<std::size_t>(std::max(n, m) / 4, 100, 1000), width = 2 * band + 1;
  auto centre = [&](std::size_t i) { return n == 1 ? 0 : (i * (m - 1) + (n - 1) / 2) / (n - 1); };
  auto lowest = [&](std::size_t i) { return centre(i) > band ? centre(i) - band : 0; };
  auto highest = [&](std::size_t i) { return std::min(m - 1, centre(i) + band); };
  auto distance = [&](std::size_t i, std::size_t j) {
    double sum = 0;
    for (std::size_t q = 0; q < kMfccCount; ++q) {
      const double d = reference[i][q] - recording[j][q];
      sum += d * d;
    }
    return std::sqrt(sum);
  };
  // Symmetric steps (a diagonal step counts its distance twice), so that no path is favoured for
  // its length. Costs in two rows; the steps kept for the way back.
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  enum Step : std::uint8_t { Diagonal, Down, Across };  // Down: the reference advances alone
  std::vector<Step> steps(n * width, Diagonal);
  std::vector<double> previous(width, kInfinite), current(width, kInfinite);
  auto costIn = [&](const std::vector<double>& row, std::size_t i, std::size_t j) {
    return j < lowest(i) || j > highest(i) ? kInfinite : row[j - lowest(i)];
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(current.begin(), current.end(), kInfinite);
    for (std::size_t j = lowest(i); j <= highest(i); ++j) {
      const double d = distance(i, j);
      double best = kInfinite;
      Step how = Diagonal;
      if (i == 0 && j == 0) {
        best = d;
      } else {
        if (i > 0 && j > 0) best = costIn(previous, i - 1, j - 1) + 2 * d;
        if (i > 0) {
          const double v = costIn(previous, i - 1, j) + d;
          if (v < best) best = v, how = Down;
        }
        if (j > lowest(i)) {
          const double v = current[j - 1 - lowest(i)] + d;
          if (v < best) best = v, how = Across;
        }
      }
      current[j - lowest(i)] = best;
      steps[i * width + (j - lowest(i))] = how;
    }
    std::swap(previous, current);
  }
  // Back from the last frames: each reference frame's first and last matched recording frames.
  std::vector<std::size_t> first(n, m), last(n, 0);
  for (std::size_t i = n - 1, j = m - 1;;) {
    first[i] = std::min(first[i], j), last[i] = std::max(last[i], j);
    if (i == 0 && j == 0) break;
    const Step how = i == 0 ? Across : j == 0 ? Down : steps[i * width + (j - lowest(i))];
    if (how == Diagonal)
      --i, --j;
    else if (how == Down)
      --i;
    else
      --j;
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = (static_cast<double>(first[i]) + static_cast<double>(last[i])) / 2;
  return out;
}

// Cepstral mean normalisation over the sounded frames: a louder or differently recorded signal
// gives the same features.
std::vector<MfccFrame> meanRemoved(std::span<const MfccFrame> frames) {
  std::array<double, kMfccCount> mean{};
  for (const auto& f : frames)
    for (std::size_t q = 0; q < kMfccCount; ++q) mean[q] += f[q];
  std::vector<MfccFrame> out(frames.begin(), frames.end());
  for (auto& f : out)
    for (std::size_t q = 0; q < kMfccCount; ++q)
      f[q] -= static_cast<float>(mean[q] / static_cast<double>(frames.size()));
  return out;
}

}  // namespace

TimeWarp::TimeWarp(const std::vector<MfccFrame>& reference, const std::vector<MfccFrame>& recording) {
  const std::size_t n = reference.size(), m = recording.size();
  constexpr std::size_t kMaxFrames = kMaxWarpMs / kFrameMs;
  if (n == 0 || m == 0) throw SpeechError("no sound to align (shorter than one 25 ms window)");
  if (n > kMaxFrames || m > kMaxFrames)
    throw SpeechError("longer than " + std::to_string(kMaxWarpMs / 60000) + " minutes: too long to align by warping");
  // Warp only where the two sound: silence before and after (a recording's lead-in, the room's
  // noise) would otherwise be matched with speech; outside, time runs as in the reference. A
  // frame sounds within 30 dB of the signal's loud frames. The voice's reading is clean: its
  // floor is its weakest consonants. A recording whose floor lies 6 dB or more nearer its loud
  // frames than the reading's has a noise floor, and sounds only above the middle between the two.
  const Levels voice = levelsOf(reference), room = levelsOf(recording);
  double recordingThreshold = room.loud - c0OfDecibels(30);
  if (room.loud - room.floor < voice.loud - voice.floor - c0OfDecibels(6))
    recordingThreshold = std::max(recordingThreshold, (room.loud + room.floor) / 2);
  const auto [ra, rb] = soundedRange(reference, voice.loud - c0OfDecibels(30));
  const auto [sa, sb] = soundedRange(recording, recordingThreshold);
  const std::vector<double> inside = warpFrames(meanRemoved(std::span(reference).subspan(ra, rb - ra + 1)),
                                                meanRemoved(std::span(recording).subspan(sa, sb - sa + 1)));
  recordingMsOf_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double frame = 0;
    if (i < ra)
      frame = std::max(0.0, static_cast<double>(sa) - static_cast<double>(ra - i));
    else if (i > rb)
      frame = std::min(static_cast<double>(m - 1), static_cast<double>(sb + (i - rb)));
    else
      frame = static_cast<double>(sa) + inside[i - ra];
    recordingMsOf_[i] = frame * kFrameMs;
  }
  for (std::size_t i = 1; i < n; ++i) recordingMsOf_[i] = std::max(recordingMsOf_[i], recordingMsOf_[i - 1]);
}

int TimeWarp::map(int referenceMs) const {
  const double frame = std::max(0.0, static_cast<double>(referenceMs) / kFrameMs);
  const auto lo = std::min(static_cast<std::size_t>(frame), recordingMsOf_.size() - 1);
  const std::size_t hi = std::min(lo + 1, recordingMsOf_.size() - 1);
  const double t = std::min(1.0, frame - static_cast<double>(lo));
  return static_cast<int>(std::lround(recordingMsOf_[lo] + (recordingMsOf_[hi] - recordingMsOf_[lo]) * t));
}

Alignment warpAlignment(const Alignment& reference, const TimeWarp& warp) {
  Alignment out = reference;
  int last = 0;
  for (AlignedSyllable& s : out.syllables) {
    s.startMs = std::max(last, warp.map(s.startMs));
    s.firstPhonemeEndMs = std::max(s.startMs, warp.map(s.firstPhonemeEndMs));
    s.endMs = std::max(s.firstPhonemeEndMs, warp.map(s.endMs));
    if (s.endMs == s.startMs) ++s.endMs;
    last = s.endMs;
  }
  return out;
}

}  // namespace kouxing::speech
