// One sentence as `kouxing serve` sends it: the performance `say` plays (pipeline/pipeline.h)
// cut into chunks of audio and weights, each a message a client can play as it comes
// (serve/protocol.h, docs/serve.md). Pure but for the ARKit solve, which each chunk does for its
// own frames, so that the first chunk goes out before the last frames are solved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "export/solve.h"
#include "pipeline/pipeline.h"
#include "serve/protocol.h"
#include "visemes/assign.h"

namespace kouxing::serve {

// The audio the stream carries: the speech placed where the video has it (after its lead
// silence), not padded to the video's length; at `rate` (libsamplerate's best sinc converter when
// it is not the voice's own). Empty when the performance is silent.
std::vector<std::int16_t> streamAudio(const pipeline::Performance& performance, int rate);

class SentenceStream {
 public:
  // `solver` (ARKit's 52 shapes, in shapeNames' order) is used by chunk() and must outlive this.
  SentenceStream(std::string id, pipeline::Performance performance, visemes::VisemeTrack visemes,
                 const SayRequest& request, const exporting::ShapeSolver& solver);

  std::size_t chunks() const { return chunks_; }
  int sampleRate() const { return sampleRate_; }
  const std::vector<std::int16_t>& audio() const { return audio_; }
  const pipeline::Performance& performance() const { return performance_; }
  // Where chunk `k` starts, in ms from the sentence's start (its first frame and sample).
  int chunkStartMs(std::size_t k) const;

  // "start": sample rate, fps, frames, duration, chunks, the phones and syllables with their times.
  std::string start() const;
  // "chunk" k: its audio (base64 of 16-bit little-endian PCM), its frames' ARKit weights, and
  // TalkingHead's streamAudio fields for it (visemes, words and an ARKit anim starting in it).
  // Chunks asked for in order reuse the weights of the frame before (one solve a frame).
  std::string chunk(std::size_t k);
  // How many samples chunk `k` carries.
  std::size_t chunkSamples(std::size_t k) const;

 private:
  std::string id_;
  pipeline::Performance performance_;
  visemes::VisemeTrack visemes_;
  const exporting::ShapeSolver& solver_;
  std::vector<std::int16_t> audio_;
  int sampleRate_ = 0, fps_ = 30, chunkMs_ = 200;
  std::size_t framesPerChunk_ = 1, chunks_ = 0;
  std::size_t sampleAt(std::size_t frame) const;
  std::vector<float> weightsAt(std::size_t frame);
  std::size_t lastSolvedFrame_ = static_cast<std::size_t>(-1);
  std::vector<float> lastSolved_;
};

}  // namespace kouxing::serve
